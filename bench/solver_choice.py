#!/usr/bin/env python3
"""Choosing the preconditioner: on compare.sh's lattices (../shared/peers/make_lattice.py), at
steps of several multiples of the explicit limit, Hooke with CG + block SGS
(xml-params/linear-solver/cg-block-sgs.xml), with CG + MueLu (cg-muelu-unsmoothed.xml), and with
no linear solver named, where it chooses one of the two (solvers/linear_solver.hpp's
chooseLinearSolver), and at steps of 100x and more with smoothed aggregation (cg-muelu.xml),
one after another on 1 and 2 ranks; then the section "Choosing the preconditioner" of
docs/performance.md, its data (docs/performance/solver-choice.json), whether the choice was
the faster of the two at every point, and plain against smoothed aggregation.

    python3 bench/solver_choice.py                          # 30^3 and 50^3, 10x ... 1000x, 3 rounds
    python3 bench/solver_choice.py --sizes 30 --factors 50 100
    python3 bench/solver_choice.py --from-json docs/performance/solver-choice.json
    python3 bench/solver_choice.py --generated --sizes 6 --factors 10 --out /tmp/c   # the tests
Needs a built hooke (build/bin/hooke) and, unless --generated, ../shared/peers/make_lattice.py.
"""
import argparse
import math
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(REPO, "tests", "tools"))
from hooke_tools import (add_bench_options, lattice_scene, mpi_env,  # noqa: E402
                         mpi_launcher, peer_lattice_scene, read_json, read_rows, read_summary,
                         read_text, splice, write_file, write_json)

PEERS = os.path.join(os.path.dirname(REPO), "shared", "peers")
PRESETS = os.path.join(REPO, "xml-params", "linear-solver")
DOC = os.path.join(REPO, "docs", "performance.md")
BEGIN, END = "<!-- solver-choice: begin (bench/solver_choice.py) -->", "<!-- solver-choice: end -->"
SMOOTHED_BEGIN = "<!-- smoothed-aggregation: begin (bench/solver_choice.py) -->"
SMOOTHED_END = "<!-- smoothed-aggregation: end -->"
MASS, STEPS = 0.001, 2  # compare.sh's node mass (peer_lattice_scene's)
SOLVERS = {"sgs": "cg-block-sgs.xml", "muelu": "cg-muelu-unsmoothed.xml", "default": None,
           "smoothed": "cg-muelu.xml"}
# Smoothed aggregation, against the plain aggregation the default takes, where the default takes
# MueLu: at large steps only.
SMOOTHED_FROM = 100


def explicit_limit(folder, generated):
    """compare.sh's explicit limit 2 / w_max, w_max^2 = max_k 2 sum_j S_jk / m."""
    if generated:  # bench/perf_kernels.cpp's lattice: an inner node's 6 axis and 12 diagonals
        return 2 / math.sqrt(2 * (6 * 300 + 12 * 150) / MASS)
    sums = {}
    for i, j, k, *_ in read_rows(os.path.join(folder, "net.spring"))[1:]:
        for node in (i, j):
            sums[node] = sums.get(node, 0.0) + float(k)
    return 2 / math.sqrt(2 * max(sums.values()) / MASS)


def scene(folder, size, dt, generated):
    path = os.path.join(folder, "scene-%r.xml" % dt)
    if generated:
        return write_file(path, lattice_scene(size, dt, STEPS, quiet=True))
    return write_file(path, peer_lattice_scene(dt, STEPS, frames=False))


def run_one(folder, xml, label, ranks, preset, hooke):
    """s/step, Newton and CG iterations, peak RSS of one rank (MiB), and the default's choice."""
    out = os.path.join(folder, "out", label)
    os.makedirs(out, exist_ok=True)
    timing = os.path.join(out, "time.txt")
    cmd = ["/usr/bin/time", "-f", "%M", "-o", timing]
    cmd += (mpi_launcher(ranks) if ranks > 1 else []) + [hooke, xml, "--output-dir", out]
    if preset:
        cmd += ["--linear-solver", os.path.join(PRESETS, preset)]
    subprocess.run(cmd, cwd=folder, env=mpi_env(), check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    s = read_summary(out)
    totals = s["totals"]
    return dict(s_per_step=totals["wall_seconds"]["steps"] / totals["steps"],
                newton=totals["newton_iterations"], cg=totals["linear_iterations"],
                rss_mib=float(read_text(timing).split()[-1]) / 1024,
                choice=s.get("linear_solver_choice"))


def median_run(runs):
    """One configuration's rounds: the median s/step, the rest from the first (the same)."""
    return dict(runs[0], s_per_step=statistics.median(r["s_per_step"] for r in runs),
                rounds=[r["s_per_step"] for r in runs])


def measure(sizes, factors, rounds, hooke, runs_dir, generated):
    rows = []
    for size in sizes:
        folder = os.path.join(runs_dir, "n%d" % size)
        os.makedirs(folder, exist_ok=True)
        if not generated and not os.path.exists(os.path.join(folder, "net.spring")):
            subprocess.run([sys.executable, os.path.join(PEERS, "make_lattice.py"), str(size),
                            "net"], cwd=folder, check=True, stdout=subprocess.DEVNULL)
        limit = explicit_limit(folder, generated)
        for factor in factors:
            xml = scene(folder, size, factor * limit, generated)
            for ranks in (1, 2):
                row = dict(size=size, factor=factor, ranks=ranks)
                solvers = {name: preset for name, preset in SOLVERS.items()
                           if name != "smoothed" or factor >= SMOOTHED_FROM}
                samples = {name: [] for name in solvers}
                for _ in range(rounds):
                    for name, preset in solvers.items():
                        label = "%s-%gx-np%d" % (name, factor, ranks)
                        samples[name].append(run_one(folder, xml, label, ranks, preset, hooke))
                row.update({name: median_run(runs) for name, runs in samples.items()})
                rows.append(row)
                print(row_line(row), flush=True)
    load = read_text("/proc/loadavg").split()[:3]
    return dict(steps=STEPS, rounds=rounds, generated=generated, load=" ".join(load),
                rows=rows)


def chosen(row):
    c = row["default"]["choice"]
    return "muelu" if c and c["preconditioner"] == "MueLu" else "sgs"


def row_line(row):
    c = row["default"]["choice"] or {}
    sgs, muelu = row["sgs"]["s_per_step"], row["muelu"]["s_per_step"]
    pick = chosen(row)
    faster = "muelu" if muelu < sgs else "sgs"
    loss = row[pick]["s_per_step"] / min(sgs, muelu)
    scale = ("%.1f" % (1 / math.sqrt(c["step_over_explicit_limit"] ** -2 +
                                     c["extent_in_links"] ** -2))
             if c.get("step_over_explicit_limit") else "")
    return "| %d³ | %g | %d | %s | %s | %.3f (%d, %d) | %.3f (%d, %d) | %.2f | %s | %.3f | %s |" % (
        row["size"], row["factor"], row["ranks"],
        "%.1f" % c["step_over_explicit_limit"] if c.get("step_over_explicit_limit") else "",
        scale, sgs, row["sgs"]["newton"], row["sgs"]["cg"], muelu, row["muelu"]["newton"],
        row["muelu"]["cg"], muelu / sgs, {"sgs": "SGS", "muelu": "MueLu"}[pick],
        row["default"]["s_per_step"],
        "yes" if pick == faster else "no (%.2f× the faster)" % loss)


def write_doc(data, doc):
    rows = data["rows"]
    right = sum(1 for r in rows if chosen(r) == ("muelu" if r["muelu"]["s_per_step"] <
                                                 r["sgs"]["s_per_step"] else "sgs"))
    memory = [r["muelu"]["rss_mib"] / r["sgs"]["rss_mib"] for r in rows]
    body = ("Measured by `python3 bench/solver_choice.py` (data: "
            "`docs/performance/solver-choice.json`): %s, %d backward-Euler steps from rest, "
            "each point's three runs round-robin, %d rounds, the median: CG + block SGS "
            "(`cg-block-sgs.xml`), CG + MueLu (`cg-muelu-unsmoothed.xml`), and no linear solver "
            "named, "
            "where Hooke chooses. dt / dt_explicit is compare.sh's (its Gershgorin bound, "
            "2 Σ S / m); h / dt_explicit is Hooke's, from the tangent's Gershgorin discs, "
            "which are tighter. In brackets: Newton and CG iterations of the run. "
            "Load average at the end: %s.\n\n"
            "| lattice | dt / dt_explicit | ranks | h / dt_explicit (Hooke) | scale | "
            "CG + SGS s/step | CG + MueLu s/step | MueLu ÷ SGS | chosen | default s/step | "
            "chose the faster? |\n|---|---|---|---|---|---|---|---|---|---|---|\n%s\n\n"
            "The choice was the faster of the two at %d of %d points. MueLu's peak memory "
            "is %.1f–%.1f× block SGS's." % (
                "Hooke's Lattice generator" if data["generated"]
                else "the lattices of `../shared/peers/compare.sh`", data["steps"],
                data["rounds"], data["load"],
                "\n".join(row_line(r) for r in rows), right, len(rows), min(memory),
                max(memory)))
    # An earlier run's copy in --out is built on, unless it predates a section.
    base = read_text(doc) if os.path.exists(doc) else ""
    if SMOOTHED_BEGIN not in base:
        base = read_text(DOC)
    text = splice(base, BEGIN, END, body)
    write_file(doc, splice(text, SMOOTHED_BEGIN, SMOOTHED_END, smoothed_table(data)))


def smoothed_table(data):
    """Plain aggregation (the default's MueLu) against smoothed aggregation, where both ran."""
    rows = [r for r in data["rows"] if "smoothed" in r]
    lines = ["| lattice | dt / dt_explicit | ranks | smoothed: s, CG, MiB | plain: s, CG, MiB | "
             "time ratio |", "|---|---|---|---|---|---|"]
    for r in rows:
        sa, pa = r["smoothed"], r["muelu"]
        lines.append("| %d³ | %g | %d | %.2f, %d, %.0f | %.2f, %d, %.0f | %.2f |" % (
            r["size"], r["factor"], r["ranks"], sa["s_per_step"], sa["cg"], sa["rss_mib"],
            pa["s_per_step"], pa["cg"], pa["rss_mib"], pa["s_per_step"] / sa["s_per_step"]))
    if not rows:
        return "No point at dt / dt_explicit >= %d was measured." % SMOOTHED_FROM
    return ("Measured by `python3 bench/solver_choice.py` in the same runs as the table above "
            "(`cg-muelu.xml` a fourth configuration of the round-robin at dt / dt_explicit >= "
            "%d): seconds a step (the median), CG iterations of the run, peak memory of a rank. "
            "Time ratio: plain ÷ smoothed.\n\n%s" % (SMOOTHED_FROM, "\n".join(lines)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[30, 50])
    parser.add_argument("--factors", type=float, nargs="+", default=[10, 30, 50, 100, 1000])
    parser.add_argument("--rounds", type=int, default=3)
    add_bench_options(parser, REPO, "solver-choice", "Hooke's Lattice generator instead of the "
                      "lattice files (nothing from ../shared is needed)")
    args = parser.parse_args()
    if args.from_json:
        data = read_json(args.from_json)
    else:
        data = measure(args.sizes, args.factors, args.rounds, os.path.abspath(args.hooke),
                       args.out or args.runs, args.generated)
        if not args.out:
            write_json(args.json, data, indent=1)
    docs = args.out or os.path.join(REPO, "docs")
    os.makedirs(docs, exist_ok=True)
    write_doc(data, os.path.join(docs, "performance.md"))


if __name__ == "__main__":
    main()
