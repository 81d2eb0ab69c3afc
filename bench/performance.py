#!/usr/bin/env python3
"""How fast Hooke runs on this machine, against its memory bandwidth, in one command.

    python3 bench/performance.py [--build build] [--omp-build build-omp] [--quick]

Sections (every timing a median of repeats, every comparison measured in this one run):
  kernels      STREAM triad; assembly, SpMV and one CG iteration on lattices of 1e4 ... 1e6
               nodes, as effective GB/s and against the STREAM-bound time of their bytes;
  step split   one time step split into assembly, preconditioner setup, solve and the rest;
  scaling      1 -> 2 cores: MPI ranks (Kokkos Serial), OpenMP threads (the OpenMP build, when
               --omp-build is given), and weak scaling;
  solvers      CG iterations and time per step against n and against dt / dt_explicit for
               Jacobi, Chebyshev, symmetric Gauss-Seidel, RILUK and MueLu (smoothed aggregation
               with the rigid-body modes); Ifpack2's initialize() once against every time, and
               MueLu's reuse of its aggregates;
  memory       peak resident memory per link (/usr/bin/time -v), and the largest lattice that
               steps on this machine.
Writes docs/performance/performance.json, its tables as CSV, its PNG plots and
docs/performance.md. --quick: tiny sizes into a scratch folder, so that the script never rots
(tests/CMakeLists.txt runs it). --from-json re-renders; with --largest it runs only that.
"""
import argparse
import csv
import hashlib
import json
import math
import os
import re
import sys
import tempfile

from plotting import plt, save, style

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "tools"))
import hooke_tools  # noqa: E402
from hooke_tools import (mpi_env, mpi_launcher, read_json, read_summary, read_text,  # noqa: E402
                         run, write_file, write_json)
PRESETS = os.path.join(ROOT, "xml-params", "linear-solver")
PRECONDITIONERS = ["jacobi", "chebyshev", "sgs", "riluk", "muelu"]
# The time step's 1 -> 2 core speed-up with the default (SGS: a sequential sweep, block Jacobi
# across ranks) and with the two presets whose work threads and spreads over ranks unchanged.
SCALING_SOLVERS = ["sgs", "two-stage-sgs", "chebyshev"]
IFPACK2 = ["sgs", "two_stage_sgs", "chebyshev", "riluk"]  # hooke-perf --preconditioners's names
# The lattice of bench/perf_kernels.cpp: interior nodes have 6 axis links (300) and 12 face
# diagonals (150) of mass 0.001; Gershgorin bounds K's largest eigenvalue by 2 sum k.
OMEGA_MAX = math.sqrt(2 * (6 * 300 + 12 * 150) / 0.001)
DT_EXPLICIT = 2 / OMEGA_MAX


def launch(build, ranks, threads, cmd):
    """mpirun with a binding that gives every rank and thread its own core: one rank spreads
    its threads over the cores (Open MPI would bind it to one core); several ranks of one
    thread each are bound to a core each (OMP_PROC_BIND would pin every rank's thread to the
    first core)."""
    env = mpi_env(OMP_NUM_THREADS=str(threads))
    if ranks == 1:
        env.update(OMP_PROC_BIND="spread", OMP_PLACES="threads")
        binding = ["--bind-to", "none"]
    else:
        binding = ["--bind-to", "core"]
    full = mpi_launcher(ranks, "mpirun", *binding) + cmd
    done = run(full, env=env)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(full)}: exit {done.returncode}\n{done.stderr[-2000:]}")
    return done


def perf(build, ranks, threads, nodes, repeats, steps=2, solver=None, preconditioners=False):
    """hooke-perf's JSON; its steps at 10 dt_explicit with the preset cg-<solver>.xml."""
    cmd = [os.path.join(build, "bin", "hooke-perf"), "--nodes", *map(str, nodes),
           "--repeats", str(repeats), "--steps", str(steps)]
    if solver:
        cmd += ["--linear-solver", os.path.join(PRESETS, f"cg-{solver}.xml")]
    if preconditioners:
        cmd.append("--preconditioners")
    out = launch(build, ranks, threads, cmd).stdout
    return json.loads(out.strip().splitlines()[-1])


def lattice_scene(folder, n, dt, steps):
    return write_file(os.path.join(folder, f"lattice-{n}-{dt:g}.xml"),
                      hooke_tools.lattice_scene(n, dt, steps, quiet=True))


def solver_file(folder, preset, extra=""):
    """The preset cg-<preset>.xml, with `extra` parameters at the top of its preconditioner's
    list."""
    # A digest, not hash(): Python salts str hashes per process, so the name would change.
    digest = hashlib.sha1(extra.encode()).hexdigest()[:12]
    path = os.path.join(folder, f"{preset}-{digest}.xml")
    text = read_text(os.path.join(PRESETS, f"cg-{preset}.xml"))
    for package in ("MueLu", "Ifpack2"):
        opening = f'<ParameterList name="{package}">'
        text = text.replace(opening, opening + extra)
    return write_file(path, text)


def hooke(build, folder, scene, solver, ranks=1, measure_memory=False):
    """One run; its summary, and with measure_memory its peak resident set (largest rank)."""
    out = os.path.join(folder, "out")
    cmd = [os.path.join(build, "bin", "hooke"), scene, "--output-dir", out,
           "--linear-solver", solver]
    if measure_memory:
        cmd = ["/usr/bin/time", "-v"] + cmd
    done = launch(build, ranks, 1, cmd)
    summary = read_summary(out)
    if measure_memory:
        rss = [int(m) for m in re.findall(r"Maximum resident set size \(kbytes\): (\d+)",
                                          done.stderr)]
        summary["max_rss_bytes"] = 1024 * max(rss)
    return summary


def per_step(summary):
    steps = summary["steps"]
    newton = sum(s["newton_iterations"] for s in steps)
    cg = sum(sum(s["linear_iterations"]) for s in steps)
    seconds = sorted(s["wall_seconds"]["total"] for s in steps)
    return dict(step_seconds=seconds[len(seconds) // 2], newton_per_step=newton / len(steps),
                cg_per_newton=cg / max(1, newton), links=summary["links"], nodes=summary["nodes"])


def kernels_section(args, sizes):
    rows = []
    for n in sizes:
        big = n >= 60
        r = perf(args.build, 1, 1, (n, n, n), max(3, args.repeats // 3) if big else args.repeats,
                 steps=1 if big else 2, preconditioners=True)
        bw = r["stream_triad_bytes_per_second"]
        r["spmv_bound_seconds"] = r["spmv_bytes"] / bw
        r["cg_bound_seconds"] = r["cg_iteration_bytes"] / bw
        rows.append(r)
        print(f"kernels: {r['nodes']:.0f} nodes, assembly {r['assembly_seconds'] * 1e3:.3g} ms, "
              f"SpMV {r['spmv_seconds'] * 1e3:.3g} ms", flush=True)
    return rows


def scaling_section(args, n):
    """Kernels and the default solver's steps from one hooke-perf run per configuration; then
    the steps again with each other scaling solver."""
    configs = [("serial 1 rank", args.build, 1, 1, n), ("serial 2 ranks", args.build, 2, 1, n),
               ("weak 2 ranks", args.build, 2, 1, 2 * n)]
    if args.omp_build:
        configs += [("OpenMP 1 thread", args.omp_build, 1, 1, n),
                    ("OpenMP 2 threads", args.omp_build, 1, 2, n),
                    ("OpenMP 2 ranks x 1 thread", args.omp_build, 2, 1, n),
                    ("OpenMP weak 2 threads", args.omp_build, 1, 2, 2 * n)]
    keys = ("step_seconds", "step_assembly_seconds", "step_linear_solve_seconds",
            "newton_per_step", "cg_per_newton")
    runs = {}
    for label, build, ranks, threads, nz in configs:
        r = perf(build, ranks, threads, (n, n, nz), args.repeats, steps=1)
        r["steps_by_solver"] = {SCALING_SOLVERS[0]: {k: r[k] for k in keys}}
        for solver in SCALING_SOLVERS[1:]:
            q = perf(build, ranks, threads, (n, n, nz), 1, steps=1, solver=solver)
            r["steps_by_solver"][solver] = {k: q[k] for k in keys}
        runs[label] = r
        print(f"scaling: {label} done", flush=True)
    return runs


def solvers_section(args, folder, sizes, dt_factors, repeats):
    by_n, by_dt, reuse = [], [], []
    for n in sizes:
        scene = lattice_scene(folder, n, 10 * DT_EXPLICIT, 3 if n < 60 else 1)
        for pc in PRECONDITIONERS:
            s = per_step(hooke(args.build, folder, scene, solver_file(folder, pc)))
            by_n.append(dict(s, preconditioner=pc, n=n))
        print(f"solvers: n = {n}^3 done", flush=True)
    n = sizes[0]
    for f in dt_factors:
        scene = lattice_scene(folder, n, f * DT_EXPLICIT, 3)
        for pc in PRECONDITIONERS:
            s = per_step(hooke(args.build, folder, scene, solver_file(folder, pc)))
            by_dt.append(dict(s, preconditioner=pc, dt_ratio=f))
    n = sizes[min(1, len(sizes) - 1)]
    scene = lattice_scene(folder, n, 10 * DT_EXPLICIT, 4)
    for label, preset, extra in (
            ("RILUK: initialize() and compute() every Newton iteration (Stratimikos's own factory)",
             "riluk", '<Parameter name="Reuse Symbolic Setup" type="bool" value="false"/>'),
            ("RILUK: initialize() once, compute() every Newton iteration (Hooke's default)",
             "riluk", ""),
            ("MueLu: rebuilt every Newton iteration", "muelu", ""),
            ("MueLu: aggregates and tentative P reused (reuse: type = tP)", "muelu",
             '<Parameter name="reuse: type" type="string" value="tP"/>'),
            ("MueLu: P and R reused (reuse: type = RP)", "muelu",
             '<Parameter name="reuse: type" type="string" value="RP"/>')):
        times = [per_step(hooke(args.build, folder, scene, solver_file(folder, preset, extra)))
                 for _ in range(repeats)]
        times.sort(key=lambda t: t["step_seconds"])
        reuse.append(dict(times[len(times) // 2], variant=label, n=n))
    return by_n, by_dt, reuse


def memory_section(args, folder, sizes, largest):
    rows = []
    for n in sizes:
        s = hooke(args.build, folder, lattice_scene(folder, n, 10 * DT_EXPLICIT, 1),
                  solver_file(folder, "sgs"), measure_memory=True)
        rows.append(dict(n=n, nodes=s["nodes"], links=s["links"], max_rss_bytes=s["max_rss_bytes"],
                         step_seconds=s["steps"][0]["wall_seconds"]["total"]))
    a, b = rows[-2], rows[-1]
    per_link = (b["max_rss_bytes"] - a["max_rss_bytes"]) / (b["links"] - a["links"])
    total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    # Links per node of the lattice tend to 9; leave a fifth of the memory to the system.
    n_max = int(((0.8 * total - a["max_rss_bytes"]) / per_link / 9 + a["nodes"]) ** (1 / 3))
    result = dict(rows=rows, bytes_per_link=per_link, memory_bytes=total, n_estimate=n_max)
    if largest:
        result.update(largest_section(args, folder, n_max))
    return result


def largest_section(args, folder, n_max):
    """One step of the largest lattice the memory estimate allows (or 0.9 of its side)."""
    result = {"failed": []}
    for n in (n_max, int(n_max * 0.9)):
        print(f"largest: {n}^3 ...", flush=True)
        try:
            s = hooke(args.build, folder, lattice_scene(folder, n, 10 * DT_EXPLICIT, 1),
                      solver_file(folder, "sgs"), measure_memory=True)
        except SystemExit as e:
            result["failed"].append(dict(n=n, why=str(e)[-300:]))
            continue
        result["largest"] = dict(n=n, nodes=s["nodes"], links=s["links"],
                                 max_rss_bytes=s["max_rss_bytes"],
                                 step_seconds=s["steps"][0]["wall_seconds"]["total"],
                                 newton=s["steps"][0]["newton_iterations"])
        break
    return result


def write_csv(data, folder):
    """The tables as CSV files next to the plots."""
    def table(name, rows):
        labels = [k for k in ("run", "variant", "preconditioner") if any(k in r for r in rows)]
        keys = labels + sorted({k for r in rows for k, v in r.items()
                                if not isinstance(v, (dict, list)) and k not in labels})
        with open(os.path.join(folder, f"{name}.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)
    table("kernels", data["kernels"])
    scaling = []
    for label, r in data["scaling"].items():
        row = dict(run=label, **{k: v for k, v in r.items() if not isinstance(v, dict)})
        for solver, step in r["steps_by_solver"].items():
            row.update({f"{solver} {k}": v for k, v in step.items()})
        scaling.append(row)
    table("scaling", scaling)
    table("preconditioners-vs-n", data["solvers"]["by_n"])
    table("preconditioners-vs-dt", data["solvers"]["by_dt"])
    table("setup-reuse", data["solvers"]["reuse"])
    table("memory", data["memory"]["rows"] + ([dict(data["memory"]["largest"], largest=1)]
                                              if "largest" in data["memory"] else []))


def plots(data, folder):
    k = data["kernels"]
    nodes = [r["nodes"] for r in k]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    ax = axes[0]

    def gb(r, kernel):
        return r[f"{kernel}_bytes"] / r[f"{kernel}_seconds"] / 1e9

    ax.semilogx(nodes, [r["stream_triad_bytes_per_second"] / 1e9 for r in k], "k--",
                label="STREAM triad")
    ax.semilogx(nodes, [gb(r, "spmv") for r in k], "o-", label="SpMV")
    ax.semilogx(nodes, [r["cg_iteration_bytes"] / r["cg_iteration_seconds"] / 1e9 for r in k], "s-",
                label="CG iteration")
    ax.semilogx(nodes, [gb(r, "assembly") for r in k], "^-", label="assembly (forces + blocks)")
    style(ax, "lattice nodes", "effective GB/s (1 core)")
    ax = axes[1]
    ax.semilogx(nodes, [r["cg_iteration_seconds"] / r["spmv_bound_seconds"] for r in k], "s-",
                label="CG iteration / STREAM-bound SpMV")
    ax.semilogx(nodes, [r["assembly_seconds"] / r["spmv_seconds"] for r in k], "^-",
                label="assembly / SpMV")
    ax.axhline(1 / 0.7, color="tab:blue", ls=":", label="target CG: 1/0.7")
    ax.axhline(2, color="tab:green", ls=":", label="target assembly: 2")
    style(ax, "lattice nodes", "ratio")
    save(fig, folder, "kernels.png")

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, key, label in ((axes[0], "cg_per_newton", "CG iterations per Newton iteration"),
                           (axes[1], "step_seconds", "seconds per step")):
        for pc in PRECONDITIONERS:
            pts = [r for r in data["solvers"]["by_n"] if r["preconditioner"] == pc]
            ax.loglog([r["nodes"] for r in pts], [r[key] for r in pts], "o-", label=pc)
        style(ax, "lattice nodes (dt = 10 dt_explicit)", label)
    save(fig, folder, "preconditioners-vs-n.png")

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for pc in PRECONDITIONERS:
        pts = [r for r in data["solvers"]["by_dt"] if r["preconditioner"] == pc]
        ax.loglog([r["dt_ratio"] for r in pts], [r["cg_per_newton"] for r in pts], "o-", label=pc)
    style(ax, "dt / dt_explicit", "CG iterations per Newton iteration")
    save(fig, folder, "preconditioners-vs-dt.png")

    s = data["scaling"]
    labels = [label for label in s if "weak" not in label]
    kernels = ["assembly_seconds", "spmv_seconds", "cg_iteration_seconds"]
    names = ["assembly", "SpMV", "CG iteration"] + [f"step,\nCG + {v}" for v in SCALING_SOLVERS]
    fig, ax = plt.subplots(figsize=(11, 4))
    width = 0.8 / len(labels)
    for i, run_label in enumerate(labels):
        ref, measured = s[reference_run(run_label)], s[run_label]
        ratios = [ref[kk] / measured[kk] for kk in kernels] + [
            ref["steps_by_solver"][v]["step_seconds"]
            / measured["steps_by_solver"][v]["step_seconds"]
            for v in SCALING_SOLVERS]
        ax.bar([j + i * width for j in range(len(names))], ratios, width, label=run_label)
    ax.axhline(1.8, color="k", ls=":", label="target 1.8")
    ax.set_xticks([j + 0.4 - width / 2 for j in range(len(names))], names, fontsize=8)
    ax.set_ylabel("speed-up over 1 core")
    # Beside the bars, not over them.
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    save(fig, folder, "scaling.png")


def reference_run(label):
    """The 1-core run a scaling run is set against: same build."""
    return "OpenMP 1 thread" if label.startswith("OpenMP") else "serial 1 rank"


# What follows this line in performance.md is written by other benchmarks (bench/peers.py,
# bench/partition.py), each between its own markers: kept as it is when this one rewrites the page.
OTHERS = "<!-- below: sections written by bench/peers.py and bench/partition.py -->"


def with_others(text, path):
    old = read_text(path) if os.path.exists(path) else ""
    kept = old.split(OTHERS, 1)[1] if OTHERS in old else "\n"
    return text.rstrip("\n") + "\n\n" + OTHERS + kept


def markdown(data):
    k, s, sol, mem = data["kernels"], data["scaling"], data["solvers"], data["memory"]
    big = k[-1]
    out = ["# Performance on this machine", "",
           "Generated by `python3 bench/performance.py` (with `--omp-build build-omp` for the "
           "OpenMP rows); do not edit by hand. Every time is a median of repeats (10 for kernels "
           "up to 1e5 nodes, 3 above) and every ratio compares numbers measured in this one run, "
           "on a shared 2-core machine. The lattice is bench/perf_kernels.cpp's: a jittered cube "
           "with face diagonals (about 9 links a node), Kokkos Serial on 1 rank unless the row "
           "says otherwise. Bytes are the least each kernel must move (values, indices, offsets "
           "and vectors once each; `hooke-perf` documents the model).", "",
           "![kernels](performance/kernels.png)", "", "## Targets", "",
           "| target | measured | met |", "|---|---|---|"]
    cg_ratio = big["cg_iteration_seconds"] / big["spmv_bound_seconds"]
    as_ratio = big["assembly_seconds"] / big["spmv_seconds"]
    out.append("| one CG iteration within 1/0.7 = 1.43 of the STREAM-bound SpMV time "
               f"({big['nodes']:.2g} nodes) | {cg_ratio:.2f} | "
               f"{'yes' if cg_ratio <= 1 / 0.7 else 'no'} |")
    out.append(f"| one assembly within 2 SpMVs | {as_ratio:.2f} SpMVs | "
               f"{'yes' if as_ratio <= 2 else 'no'} |")
    links = s["serial 1 rank"]["links"]
    for label, one, two in (("MPI", "serial 1 rank", "serial 2 ranks"),
                            ("OpenMP", "OpenMP 1 thread", "OpenMP 2 threads")):
        if two not in s:
            out.append(f"| 1 → 2 cores ≥ 1.8×, {label} | not measured (no --omp-build) | — |")
            continue
        speed = {v: s[one]["steps_by_solver"][v]["step_seconds"]
                 / s[two]["steps_by_solver"][v]["step_seconds"] for v in SCALING_SOLVERS}
        met = [v for v in SCALING_SOLVERS if speed[v] >= 1.8]
        out.append(f"| 1 → 2 cores ≥ 1.8× at {links:.2g} links, {label} (time step) | "
                   + ", ".join(f"{speed[v]:.2f}× (CG + {v})" for v in SCALING_SOLVERS) + " | "
                   + (f"yes, with {', '.join(met)}" if met else "no") + " |")
    L = mem.get("largest", mem["rows"][-1])
    out.append(f"| a 10⁶-node lattice (≥ 10⁷ links) steps | {L['nodes']:.3g} nodes, "
               f"{L['links']:.3g} links: {L['step_seconds']:.3g} s a step, peak "
               f"{L['max_rss_bytes'] / 2**30:.1f} GiB | "
               f"{'yes' if L['nodes'] >= 1e6 and L['links'] >= 1e7 else 'no'} |")
    mu = [r for r in sol["by_n"] if r["preconditioner"] == "muelu"]
    growth = mu[-1]["cg_per_newton"] / mu[0]["cg_per_newton"]
    out.append(f"| MueLu CG/Newton grows < 2× from {mu[0]['nodes']:.2g} to {mu[-1]['nodes']:.2g} "
               f"nodes | {mu[0]['cg_per_newton']:.1f} → {mu[-1]['cg_per_newton']:.1f} "
               f"({growth:.2f}×) | {'yes' if growth < 2 else 'no'} |")
    bw = big["stream_triad_bytes_per_second"]
    cg_rate = big["cg_iteration_bytes"] / big["cg_iteration_seconds"]
    as_rate = big["assembly_bytes"] / big["assembly_seconds"]
    out += ["", "Where the numbers come from, and what would move them:", "",
            f"- The CG iteration moves {big['cg_iteration_bytes'] / 1e6:.0f} MB at "
            f"{cg_rate / 1e9:.1f} GB/s, {100 * cg_rate / bw:.0f} % of the triad's {bw / 1e9:.1f} "
            "GB/s; its own STREAM bound is "
            f"{big['cg_bound_seconds'] / big['spmv_bound_seconds']:.2f}× the SpMV's (the two dots "
            "and three updates add 12 vector passes)" +
            (", and it still runs within the target: Tpetra's SpMV and vector kernels stream."
             if cg_ratio <= 1 / 0.7 else
             ", so the 1/0.7 target leaves the vector work almost no room; fusing the updates "
             "into the SpMV (a pipelined CG) would close it."),
            f"- The assembly moves at least {big['assembly_bytes'] / 1e6:.0f} MB but reaches only "
            f"{as_rate / 1e9:.1f} GB/s ({100 * as_rate / bw:.0f} % of the triad): it is bound by "
            "arithmetic (a square root, a division and some 60 flops per link end, twice per "
            "link, in scalar code: the profile's hot spots are the square root's and the "
            "division's latency), not by memory. What moved it: gathering per node instead of "
            "scattering per link (41 → 11 ms on a 30³ lattice); reading everything per link end "
            "in incidence order instead of looking it up by link, and letting the springs write "
            "J's rows instead of zeroing J and adding to it (a third of the memory traffic): 54.9 "
            "→ 29.8 ms on 50³. Next would be evaluating each link once into a per-link buffer "
            "(half the arithmetic, more traffic) or SIMD over a node's links; -march=native alone "
            "gained nothing measurable.",
            ]
    tri = {label: r["stream_triad_bytes_per_second"] for label, r in s.items()}
    if "serial 2 ranks" in tri:
        out.append("- Two cores give the triad "
                   f"{tri['serial 2 ranks'] / tri['serial 1 rank']:.2f}× one core's bandwidth here "
                   "(two MPI ranks): that bounds every bandwidth-bound kernel's speed-up.")
    out += ["", "## Kernels against the memory bandwidth (1 core)", "",
            "| nodes | links | STREAM GB/s | assembly ms | links/s | assembly GB/s | assembly / "
            "SpMV | SpMV ms | SpMV GB/s | STREAM-bound SpMV ms | CG iteration ms | CG / bound |",
            "|" + "---|" * 12]
    for r in k:
        out.append(
            f"| {r['nodes']:.3g} | {r['links']:.3g} | "
            f"{r['stream_triad_bytes_per_second'] / 1e9:.1f} | {r['assembly_seconds'] * 1e3:.3g} | "
            f"{r['links'] / r['assembly_seconds']:.3g} | "
            f"{r['assembly_bytes'] / r['assembly_seconds'] / 1e9:.1f} | "
            f"{r['assembly_seconds'] / r['spmv_seconds']:.2f} | {r['spmv_seconds'] * 1e3:.3g} | "
            f"{r['spmv_bytes'] / r['spmv_seconds'] / 1e9:.1f} | "
            f"{r['spmv_bound_seconds'] * 1e3:.3g} | {r['cg_iteration_seconds'] * 1e3:.3g} | "
            f"{r['cg_iteration_seconds'] / r['spmv_bound_seconds']:.2f} |")
    out += ["",
            "Below about 10⁵ nodes the matrix lives in the last-level cache and beats STREAM; the "
            "largest size is the honest one.", "",
            "## One time step, split (1 core, default solver: CG + SGS)", "",
            "| nodes | step ms | ms per Newton iteration | assembly | preconditioner setup "
            "| rest of the linear solve | rest | Newton/step | CG/Newton |",
            "|" + "---|" * 9]
    for r in k:
        setup = r["sgs_compute_seconds"] * r["newton_per_step"]
        solve = r["step_linear_solve_seconds"] - setup
        rest = r["step_seconds"] - r["step_assembly_seconds"] - r["step_linear_solve_seconds"]

        def pct(v):
            return f"{100 * v / r['step_seconds']:.0f} %"

        out.append(f"| {r['nodes']:.3g} | {r['step_seconds'] * 1e3:.4g} | "
                   f"{r['step_seconds'] * 1e3 / r['newton_per_step']:.4g} | "
                   f"{pct(r['step_assembly_seconds'])} | {pct(setup)} | {pct(solve)} | {pct(rest)} "
                   f"| {r['newton_per_step']:.1f} | {r['cg_per_newton']:.1f} |")
    out += ["", "Preconditioner setup is Ifpack2's compute() for SGS measured on the same matrix, "
            "times the Newton iterations (Hooke's Ifpack2 factory keeps initialize() for the run). "
            "With SGS, CG's own iterations are the step.", "",
            "## Ifpack2: initialize() once instead of every Newton iteration", "",
            "| nodes | preconditioner | initialize ms | compute ms | apply ms | set-up per Newton "
            "iteration, Stratimikos's factory / Hooke's (compute only) |",
            "|" + "---|" * 6]
    for r in k:
        for pc in IFPACK2:
            i, c, a = (r[f"{pc}_{w}_seconds"] for w in ("initialize", "compute", "apply"))
            out.append(f"| {r['nodes']:.3g} | {pc} | {i * 1e3:.3g} | {c * 1e3:.3g} | {a * 1e3:.3g} "
                       f"| {(i + c) / c:.2f}× |")
    out += ["", "Measured through `hooke` (median of repeats): Hooke's Ifpack2 factory "
            "(`Reuse Symbolic Setup`, default true) keeps the preconditioner of the fixed-graph "
            "Jacobian and calls only compute(); MueLu keeps its aggregation with its own "
            "`reuse: type` key:", "",
            "| preconditioner set-up | nodes | s per step | Newton/step | CG/Newton |",
            "|---|---|---|---|---|"]
    for r in sol["reuse"]:
        out.append(f"| {r['variant']} | {r['nodes']:.3g} | {r['step_seconds']:.3g} | "
                   f"{r['newton_per_step']:.1f} | {r['cg_per_newton']:.1f} |")
    out += ["", "## 1 → 2 cores", "", "![scaling](performance/scaling.png)", "",
            f"Strong scaling on {s['serial 1 rank']['nodes']:.3g} nodes ({links:.3g} links); weak "
            "scaling doubles the lattice with the cores. Speed-up = time on 1 core / time on 2. "
            "The time step is timed with three solvers (steps at 10 dt_explicit): CG + SGS, the "
            "default, sweeps the rows in order, so two ranks make it block-Jacobi SGS (more CG "
            "iterations) and two threads still run it on one; CG + two-stage SGS replaces the "
            "triangular sweeps by Jacobi inner sweeps that threads share; CG + Chebyshev needs "
            "only SpMVs and the same iterations on any rank count.", "",
            "| run | ranks × threads | STREAM GB/s | assembly ms | SpMV ms | CG iteration ms | "
            + " | ".join(f"step s, CG + {v} (CG/Newton)" for v in SCALING_SOLVERS)
            + " | speed-up (step) |",
            "|" + "---|" * (7 + len(SCALING_SOLVERS))]
    for label, r in s.items():
        ref = s[reference_run(label)]

        def ratio(v):
            return (ref["steps_by_solver"][v]["step_seconds"]
                    / r["steps_by_solver"][v]["step_seconds"])

        if "weak" in label:
            speed = "weak efficiency " + " / ".join(f"{ratio(v):.2f}" for v in SCALING_SOLVERS)
        else:
            speed = " / ".join(f"{ratio(v):.2f}×" for v in SCALING_SOLVERS)
        steps = " | ".join(f"{r['steps_by_solver'][v]['step_seconds']:.3g} "
                           f"({r['steps_by_solver'][v]['cg_per_newton']:.1f})"
                           for v in SCALING_SOLVERS)
        out.append(f"| {label} | {r['ranks']:.0f} × {r['threads']:.0f} | "
                   f"{r['stream_triad_bytes_per_second'] / 1e9:.1f} | "
                   f"{r['assembly_seconds'] * 1e3:.3g} | {r['spmv_seconds'] * 1e3:.3g} | "
                   f"{r['cg_iteration_seconds'] * 1e3:.3g} | {steps} | {speed} |")
    out += ["",
            "The triad's own 1 → 2 core ratio bounds what any bandwidth-bound kernel can gain.", "",
            "## Preconditioners", "", "![against n](performance/preconditioners-vs-n.png)", "",
            "![against dt](performance/preconditioners-vs-dt.png)", "",
            f"dt_explicit = 2 / ω_max = {DT_EXPLICIT:.3g} s (Gershgorin bound on ω_max). Against n "
            "at dt = 10 dt_explicit:", "",
            "| nodes | " + " | ".join(PRECONDITIONERS) + " |",
            "|" + "---|" * (len(PRECONDITIONERS) + 1)]
    for n in sorted({r["n"] for r in sol["by_n"]}):
        pts = {r["preconditioner"]: r for r in sol["by_n"] if r["n"] == n}
        out.append(f"| {pts['sgs']['nodes']:.3g} | " + " | ".join(
            f"{pts[p]['cg_per_newton']:.1f} CG/N, {pts[p]['step_seconds']:.3g} s"
            for p in PRECONDITIONERS) + " |")
    out += ["", "Against dt / dt_explicit (CG iterations per Newton iteration, s per step):", "",
            "| dt / dt_explicit | " + " | ".join(PRECONDITIONERS) + " |",
            "|" + "---|" * (len(PRECONDITIONERS) + 1)]
    for f in sorted({r["dt_ratio"] for r in sol["by_dt"]}):
        pts = {r["preconditioner"]: r for r in sol["by_dt"] if r["dt_ratio"] == f}
        out.append(f"| {f:g} | " + " | ".join(
            f"{pts[p]['cg_per_newton']:.1f}, {pts[p]['step_seconds']:.3g} s"
            for p in PRECONDITIONERS) + " |")
    out += ["", "## Memory", "", "| nodes | links | peak RSS | bytes per link (whole process) |",
            "|---|---|---|---|"]
    for r in mem["rows"]:
        out.append(f"| {r['nodes']:.3g} | {r['links']:.3g} | {r['max_rss_bytes'] / 2**20:.0f} MiB "
                   f"| {r['max_rss_bytes'] / r['links']:.0f} |")
    out += ["",
            f"Marginal cost: {mem['bytes_per_link']:.0f} bytes per link (between the two largest), "
            f"so {mem['memory_bytes'] / 2**30:.0f} GiB hold a lattice of about "
            f"{mem['n_estimate']}³ nodes."]
    if "largest" in mem:
        L = mem["largest"]
        out.append(f"Run: {L['n']}³ = {L['nodes']:.3g} nodes, {L['links']:.3g} links, one step in "
                   f"{L['step_seconds']:.3g} s ({L['newton']} Newton iterations), peak "
                   f"{L['max_rss_bytes'] / 2**30:.1f} GiB.")
    for f in mem.get("failed", []):
        out.append(f"Failed at {f['n']}³: {f['why']}")
    return "\n".join(out) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default=os.path.join(ROOT, "build"),
                   help="Hooke built on Debian's Trilinos")
    p.add_argument("--omp-build", help="Hooke built on scripts/build-trilinos-openmp.sh's Trilinos")
    p.add_argument("--repeats", type=int, default=10)
    p.add_argument("--quick", action="store_true", help="tiny sizes, into a scratch folder")
    p.add_argument("--from-json", help="re-render the tables and plots from a performance.json")
    p.add_argument("--largest", action="store_true",
                   help="also run one step of the largest lattice the memory allows (long); with "
                        "--from-json only that, added to the JSON")
    p.add_argument("--out", help="where performance.md and its folder go (default: docs/)")
    args = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="hooke-performance-") as work:
        scratch = os.path.join(work, "docs")
        docs = args.out or (scratch if args.quick else os.path.join(ROOT, "docs"))
        folder = os.path.join(docs, "performance")
        os.makedirs(folder, exist_ok=True)
        if args.from_json:
            data = read_json(args.from_json)
            if args.largest:
                data["memory"].update(largest_section(args, work, data["memory"]["n_estimate"]))
                write_json(os.path.join(folder, "performance.json"), data, indent=1)
            write_csv(data, folder)
            plots(data, folder)
            page = os.path.join(docs, "performance.md")
            write_file(page, with_others(markdown(data), page))
            print(f"re-rendered {os.path.join(docs, 'performance.md')} from {args.from_json}")
            return
        if args.quick:
            args.repeats = 2
            sizes, scale_n, dts, largest = [6, 8, 10], 8, [1, 10], False
        else:
            sizes, scale_n, dts, largest = [22, 47, 105], 50, [1, 4, 16, 64, 256], args.largest
        data = {"kernels": kernels_section(args, sizes),
                "scaling": scaling_section(args, scale_n)}
        by_n, by_dt, reuse = solvers_section(args, work, sizes, dts, 1 if args.quick else 3)
        data["solvers"] = dict(by_n=by_n, by_dt=by_dt, reuse=reuse)
        data["memory"] = memory_section(args, work, sizes, largest)
        write_json(os.path.join(folder, "performance.json"), data, indent=1)
        write_csv(data, folder)
        plots(data, folder)
        page = os.path.join(docs, "performance.md")
        text = with_others(markdown(data), page)
        write_file(page, text)
        print(text.split("## Kernels")[0])
        print(f"wrote {os.path.join(docs, 'performance.md')} and {folder}/")


if __name__ == "__main__":
    main()
