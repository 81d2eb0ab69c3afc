#!/usr/bin/env python3
"""Start-up against PETSc and Eigen: the process's wall time outside its time steps (reading
the files, building the solver, writing the outputs, MPI's start and end), on compare.sh's
lattice (../shared/peers/make_lattice.py), one step each, the programs round-robin, medians
over the rounds; then the section "Start-up" of docs/performance.md and its data
(docs/performance/startup.json).

Hooke runs twice a round: as users run it, and with Open MPI left to its cluster defaults
(its choice among every point-to-point layer; alone, with the daemon), the share of its
start-up that Hooke's choice of transport on one machine saves (core/mpi_start.hpp).

    python3 bench/startup.py                       # 30^3, 5 rounds, 1 and 2 ranks
    python3 bench/startup.py --size 50 --rounds 3
    python3 bench/startup.py --from-json docs/performance/startup.json   # re-render only
    python3 bench/startup.py --programs hooke --generated --size 6 --rounds 1 --out /tmp/s
                                                   # the tests: Hooke's generator, no files
Needs the peers built (../shared/peers/Makefile: petsc-dev, libeigen3-dev) unless --programs
hooke; and a built hooke (build/bin/hooke).
"""
import argparse
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(REPO, "tests", "tools"))
from hooke_tools import (add_bench_options, lattice_scene, mpi_env,  # noqa: E402
                         mpi_launcher, peer_lattice_scene, read_json, read_summary, read_text,
                         splice, write_file, write_json)

PEERS = os.path.join(os.path.dirname(REPO), "shared", "peers")
DOC = os.path.join(REPO, "docs", "performance.md")
BEGIN, END = "<!-- startup: begin (bench/startup.py) -->", "<!-- startup: end -->"
MASS, DT = 0.001, 1e-4  # compare.sh's node mass; a step far below the explicit limit
# Open MPI choosing among all its point-to-point layers, as unset (the monitoring layer is only
# ever taken when asked for), and the daemon.
CLUSTER_MPI = dict(OMPI_MCA_pml="^monitoring", OMPI_MCA_ess_singleton_isolated="0")


def scene(folder, generated):
    """Hooke's scene of the lattice files, or of its Lattice generator (the same network)."""
    path = os.path.join(folder, "scene.xml")
    if generated:
        write_file(path, lattice_scene(generated, DT, 1, quiet=True))
        return path
    write_file(path, peer_lattice_scene(DT, 1))
    return path


def programs(folder, hooke, peers, chosen, generated):
    """label -> (ranks, command, extra environment, seconds of the steps from the output)."""
    out = lambda label: os.path.join(folder, "out", label)  # noqa: E731
    hooke_steps = lambda label: read_summary(out(label))["totals"]["wall_seconds"]["steps"]  # noqa: E731,E501
    peer_steps = lambda label: read_summary(out(label))["step_seconds"]  # noqa: E731
    runs, xml = {}, scene(folder, generated)
    for ranks in (1, 2):
        for label, env in ((f"hooke-np{ranks}", {}), (f"hooke-np{ranks}-cluster-mpi", CLUSTER_MPI)):
            runs[label] = (ranks, [hooke, xml, "--output-dir", out(label)], env, hooke_steps)
        runs[f"petsc-np{ranks}-sor"] = (
            ranks, [os.path.join(peers, "petsc_peer"), "-vertex", "net.vertex", "-spring",
                    "net.spring", "-mass", str(MASS), "-dt", str(DT), "-steps", "1",
                    "-pc_type", "sor", "-out", os.path.join(out(f"petsc-np{ranks}-sor"), "x.txt"),
                    "-summary",
                    os.path.join(out(f"petsc-np{ranks}-sor"), "summary.json")], {}, peer_steps)
    runs["eigen-cg-diag"] = (
        1, [os.path.join(peers, "eigen_peer"), "--vertex", "net.vertex", "--spring",
            "net.spring", "--mass", str(MASS), "--dt", str(DT), "--steps", "1", "--solver",
            "cg-diag", "--out", os.path.join(out("eigen-cg-diag"), "x.txt"), "--summary",
            os.path.join(out("eigen-cg-diag"), "summary.json")], {}, peer_steps)
    return {k: v for k, v in runs.items() if k.split("-")[0] in chosen}


def measure(size, rounds, hooke, chosen, folder, generated):
    os.makedirs(folder, exist_ok=True)
    if not generated and not os.path.exists(os.path.join(folder, "net.spring")):
        subprocess.run([sys.executable, os.path.join(PEERS, "make_lattice.py"), str(size),
                        "net"], cwd=folder, check=True, stdout=subprocess.DEVNULL)
    peers = os.path.join(REPO, "peer-runs", "bin")
    if chosen != {"hooke"}:
        os.makedirs(peers, exist_ok=True)
        subprocess.run(["make", "-s", "-C", PEERS, "OUT=" + peers, "all"], check=True)
    runs = programs(folder, hooke, peers, chosen, size if generated else 0)
    samples = {label: [] for label in runs}
    for _ in range(rounds):
        for label, (ranks, cmd, env, steps) in runs.items():
            os.makedirs(os.path.join(folder, "out", label), exist_ok=True)
            launch = mpi_launcher(ranks) if ranks > 1 else []
            start = time.perf_counter()
            subprocess.run(launch + cmd, cwd=folder, env=mpi_env(**env), check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            wall = time.perf_counter() - start
            samples[label].append(dict(wall=wall, steps=steps(label)))
    load = read_text("/proc/loadavg").split()[:3]
    return dict(size=size, rounds=rounds, load=" ".join(load), generated=bool(generated),
                runs=[dict(label=label, ranks=runs[label][0], samples=s)
                      for label, s in samples.items()])


def startup(run):
    return statistics.median(s["wall"] - s["steps"] for s in run["samples"])


def table(data):
    runs = {r["label"]: r for r in data["runs"]}
    lines = ["| run | ranks | process s (median) | steps s | start-up s | against PETSc's |",
             "|---|---|---|---|---|---|"]
    for r in data["runs"]:
        petsc = runs.get(f"petsc-np{r['ranks']}-sor")
        lines.append("| %s | %d | %.3f | %.3f | %.3f | %s |" % (
            r["label"], r["ranks"], statistics.median(s["wall"] for s in r["samples"]),
            statistics.median(s["steps"] for s in r["samples"]), startup(r),
            "%.2f" % (startup(r) / startup(petsc)) if petsc else ""))
    return "\n".join(lines)


def write_doc(data, doc):
    body = ("Measured by `python3 bench/startup.py` (data: `docs/performance/startup.json`): "
            "the %d³ lattice of `../shared/peers/compare.sh`%s, one step of %g s (far below the "
            "explicit limit), each program %d times round-robin; start-up is the process's wall "
            "time less its own seconds of the step, a median. `cluster-mpi`: Hooke with Open "
            "MPI's defaults for a cluster (%s), which `core/mpi_start.hpp` replaces on one "
            "machine. Load average at the end: %s.\n\n%s" % (
                data["size"], " (Hooke's Lattice generator)" if data.get("generated") else "",
                DT, data["rounds"],
                ", ".join("%s=%s" % kv for kv in CLUSTER_MPI.items()), data["load"],
                table(data)))
    text = read_text(doc if os.path.exists(doc) else DOC)
    write_file(doc, splice(text, BEGIN, END, body))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--size", type=int, default=30)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--programs", nargs="+", default=["hooke", "petsc", "eigen"],
                        choices=["hooke", "petsc", "eigen"])
    add_bench_options(parser, REPO, "startup", "Hooke's Lattice generator instead of the "
                      "lattice files (with --programs hooke: nothing from ../shared is needed)")
    args = parser.parse_args()
    if args.from_json:
        data = read_json(args.from_json)
    else:
        if args.generated and set(args.programs) != {"hooke"}:
            parser.error("--generated runs Hooke alone (--programs hooke)")
        data = measure(args.size, args.rounds, os.path.abspath(args.hooke), set(args.programs),
                       os.path.join(args.runs, "n%d" % args.size), args.generated)
        if not args.out:
            write_json(args.json, data, indent=1)
    docs = args.out or os.path.join(REPO, "docs")
    os.makedirs(docs, exist_ok=True)
    write_doc(data, os.path.join(docs, "performance.md"))
    print(table(data))


if __name__ == "__main__":
    main()
