#!/usr/bin/env python3
"""What the node numbering costs, and what Distribution buys back: the same jittered lattice
(tests/tools/check_partition.py's, every effect on) numbered in lattice order and shuffled, on
1 and 2 ranks, with the defaults (Partition and Renumber Automatic) and with the input's order
kept (Partition = Blocks, Renumber = None: Hooke before Distribution) and each renumbering.
Seconds per step are medians of --repeats runs taken round robin, so that every ratio comes from
one run of this script; then the peak memory of every rank on 1, 2 and 4 ranks, and what it
says of a network of 1e9 links. Writes docs/performance/partition.json and the tables between the
'partition table' markers of docs/performance.md, and prints it.

    python3 bench/partition.py [--hooke build/bin/hooke] [--size 40] [--steps 3] [--repeats 3]
    python3 bench/partition.py --quick   # tiny, into a scratch folder (the tests run it)
"""
import argparse
import os
import statistics
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "tools"))
from check_partition import lattice, write_case  # noqa: E402
from hooke_tools import (mpi_env, mpi_launcher, need, read_text, run_summary,  # noqa: E402
                         splice_file, write_json)

np = need("numpy")

KEEP_ORDER = ["--set", "Distribution/Partition=Blocks", "--set", "Distribution/Renumber=None"]
CONFIGS = [  # (numbering, label, extra arguments)
    ("ordered", "defaults", []),
    ("shuffled", "defaults", []),
    ("shuffled", "input order kept", KEEP_ORDER),
    ("shuffled", "Renumber = Hilbert", ["--set", "Distribution/Renumber=Hilbert"]),
    ("shuffled", "Renumber = RCM", ["--set", "Distribution/Renumber=RCM"]),
]


def run(hooke, ranks, scene, out, extra):
    cmd = (mpi_launcher(ranks) if ranks > 1 else []) + [hooke, scene, "--output-dir", out] + extra
    s = run_summary(cmd, out, env=mpi_env())
    t = s["totals"]
    return {"seconds_per_step": t["wall_seconds"]["steps"] / t["steps"],
            "cg_per_newton": t["linear_iterations"] / max(1, t["newton_iterations"]),
            "setup_seconds": s["setup_seconds"], "partition": s["partition"]}


def memory_run(hooke, ranks, scene, out):
    """Peak resident memory of every rank (/usr/bin/time around each), and the summary's
    partition."""
    record = os.path.join(out, "rss")
    os.makedirs(out, exist_ok=True)
    timed = f"/usr/bin/time -f %M -o {record}.${{OMPI_COMM_WORLD_RANK:-0}} {hooke} {scene} " \
            f"--output-dir {out} --set 'Time Integration/Number of Steps=1'"
    cmd = (mpi_launcher(ranks) if ranks > 1 else []) + ["sh", "-c", timed]
    s = run_summary(cmd, out, env=mpi_env())
    rss = [int(read_text(f"{record}.{r}").split()[-1]) * 1024 for r in range(ranks)]
    return {"ranks": ranks, "rss": rss, "links": s["links"], "nodes": s["nodes"],
            "partition": s["partition"]}


def memory_table(runs, baseline):
    """Per-rank memory against ranks, and what it says of a 1e9-link network on 64 machines.
    `baseline`: the peak of a run of 8 nodes, what the process takes before any network."""
    # Every rank's peak = R + D / P: R what every rank holds whatever P (libraries and
    # buffers), D what is shared out. Rank 0 lets a network read from files go once it has sent
    # the blocks, before the matrix and the solver are built, so its peak is the others' here;
    # what it holds while it reads and sends (below) is counted from the arrays, not fitted.
    rows, peaks = [], []
    for r in runs:
        for rss in r["rss"]:
            rows.append([1.0, 1.0 / r["ranks"]])
            peaks.append(rss)
    (R, D), *_ = np.linalg.lstsq(np.array(rows), np.array(peaks, float), rcond=None)
    R = max(R - baseline, 0.0)
    links, nodes = runs[0]["links"], runs[0]["nodes"]
    lines = ["| ranks | peak RSS of rank 0 (MiB) | of the others (largest) | smallest "
             "| ghosts per rank (largest) | halo per CG iteration per rank |",
             "| --- | --- | --- | --- | --- | --- |"]
    for r in runs:
        ghosts = max(x["ghosts"] for x in r["partition"]["ranks"])
        others = f"{max(r['rss'][1:]) / 2**20:.0f}" if r["ranks"] > 1 else "–"
        lines.append(f"| {r['ranks']} | {r['rss'][0] / 2**20:.0f} | {others} | "
                     f"{min(r['rss']) / 2**20:.0f} | {ghosts} | {ghosts * 24 / 1024:.0f} kB |")
    # The halo of a box of m nodes in a lattice: c m^(2/3) ghosts, c from the largest run.
    last = runs[-1]
    m = nodes / last["ranks"]
    c = max(x["ghosts"] for x in last["partition"]["ranks"]) / m ** (2 / 3)
    big_links, machines = 1e9, 64
    big_nodes = big_links * nodes / links
    # Rank 0 reads a vertex or spring file a chunk of records at a time (io/block_files.cpp):
    # 65 536 springs of 5 values (i j S R0 line), and the copy it sends a rank.
    chunk = 2 * 65536 * 5 * 8

    lines += ["", f"Fit over every rank of these runs: peak per rank = {baseline / 2**20:.0f} MiB "
              f"(a run of 8 nodes: libraries and buffers) + {R / 2**20:.0f} MiB + "
              f"{D / 2**20:.0f} MiB / ranks: {D / links:.0f} bytes per link shared out "
              f"({links} links). Every rank holds a block of the network, and the blocks are "
              f"dealt to the owners in one exchange: rank 0's peak is the others'. No rank holds "
              f"the whole network at any time: its vertex and spring files (as this one's) are "
              f"read by rank 0 a chunk of 65 536 records at a time, sent to the blocks' "
              f"holders as it goes ({chunk / 2**20:.1f} MiB of buffers), and a generated grid "
              f"is built a block on each rank. The "
              f"{R / 2**20:.0f} MiB every rank adds whatever the ranks (a rank's buffers for its "
              f"peers, and the fit's share of the halo) is taken as fixed below: one network "
              f"cannot tell it from a cost per link."]
    for ranks in (machines, machines * 32):
        per = D / links * big_links / ranks
        halo = c * (big_nodes / ranks) ** (2 / 3)
        lines.append(
            f"A network of 1e9 links ({big_nodes:.2g} nodes, this lattice's links per node) on "
            f"{ranks} ranks ({machines} machines{'' if ranks == machines else ', 32 ranks each'}): "
            f"{(per + R + baseline) / 2**30:.1f} GiB a rank, a halo of {halo:.2g} nodes "
            f"({halo * 24 / 2**20:.1f} MiB a CG iteration a rank, one Import per SpMV), "
            f"whether it is generated or read from IBAMR's files (one structure or several, with "
            f"cross springs and massive points) or from a mesh. The effects' files (targets, "
            f"anchors, point loads, beams) reach the owners of their nodes the same way (issue "
            f"19).")
    return "\n".join(lines)


def table(rows, size):
    lines = [f"{size}³ lattice ({size ** 3} nodes), every effect on; seconds per step the median "
             f"of the repeats, against the ordered lattice's with the defaults on as many ranks.",
             "",
             "| ranks | numbering | settings | partition | renumbered | cut links "
             "| ghosts per rank | CG per Newton | s/step | vs ordered | set-up s |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        p = r["partition"]
        lines.append(
            f"| {r['ranks']} | {r['numbering']} | {r['label']} | {p['method']} | "
            f"{'yes' if p['renumbered'] else 'no'} | {p['cut_links']} | "
            f"{', '.join(str(x['ghosts']) for x in p['ranks'])} | {r['cg_per_newton']:.1f} | "
            f"{r['seconds_per_step']:.3f} | {r['ratio']:.2f} | {r['setup_seconds']:.2f} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--hooke", default=os.path.join(ROOT, "build", "bin", "hooke"))
    ap.add_argument("--size", type=int, default=40)
    ap.add_argument("--steps", type=int, default=3)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", help="folder for the runs and the JSON (default: a scratch folder)")
    args = ap.parse_args()
    if args.quick:
        args.size, args.steps, args.repeats = 6, 1, 1
    net = lattice(args.size, seed=7)
    n = len(net[0])
    perms = {"ordered": np.arange(n), "shuffled": np.random.default_rng(11).permutation(n)}
    with tempfile.TemporaryDirectory() as tmp:
        out = args.out or tmp
        scenes = {k: write_case(os.path.join(out, k), p, net, args.steps) for k, p in perms.items()}
        samples = {}
        for _ in range(args.repeats):
            for ranks in args.ranks:
                for numbering, label, extra in CONFIGS:
                    r = run(args.hooke, ranks, scenes[numbering], os.path.join(out, "run"), extra)
                    samples.setdefault((ranks, numbering, label), []).append(r)
        rows = []
        for (ranks, numbering, label), runs in samples.items():
            rows.append(dict(runs[-1], ranks=ranks, numbering=numbering, label=label,
                             seconds_per_step=statistics.median(r["seconds_per_step"]
                                                                for r in runs),
                             setup_seconds=statistics.median(r["setup_seconds"] for r in runs)))
        for r in rows:
            ref = next(x for x in rows if x["ranks"] == r["ranks"] and x["numbering"] == "ordered")
            r["ratio"] = r["seconds_per_step"] / ref["seconds_per_step"]
        text = table(rows, args.size)
        memory = [memory_run(args.hooke, ranks, scenes["ordered"], os.path.join(out, f"mem{ranks}"))
                  for ranks in ([1, 2] if args.quick else [1, 2, 4])]
        tiny = write_case(os.path.join(out, "tiny"), np.arange(8), lattice(2, seed=7), 1)
        baseline = max(memory_run(args.hooke, 1, tiny, os.path.join(out, "mem-tiny"))["rss"])
        text += "\n\nMemory per rank, the ordered lattice with the defaults (one step, " \
                "ranks oversubscribed past 2; /usr/bin/time around each rank):\n\n" + \
                memory_table(memory, baseline)
        print(text)
        if args.quick:
            return
        folder = os.path.join(ROOT, "docs", "performance")
        write_json(os.path.join(folder, "partition.json"),
                   {"size": args.size, "steps": args.steps, "repeats": args.repeats,
                    "rows": rows, "memory": memory, "baseline_rss": baseline}, indent=1)
        splice_file(os.path.join(ROOT, "docs", "performance.md"),
                    "<!-- partition table start -->", "<!-- partition table end -->", text)


if __name__ == "__main__":
    main()
