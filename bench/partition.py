#!/usr/bin/env python3
"""What the node numbering costs, and what Distribution buys back: the same jittered lattice
(tests/tools/check_partition.py's, every effect on) numbered in lattice order and shuffled, on
1 and 2 ranks, with the defaults (Partition and Renumber Automatic) and with the input's order
kept (Partition = Blocks, Renumber = None: Hooke before Distribution) and each renumbering.
Seconds per step are medians of --repeats runs taken round robin, so that every ratio comes from
one run of this script. Writes docs/performance/partition.json and the table between the
'partition table' markers of docs/performance.md, and prints it.

    python3 bench/partition.py [--hooke build/bin/hooke] [--size 40] [--steps 3] [--repeats 3]
    python3 bench/partition.py --quick   # tiny, into a scratch folder (the tests run it)
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "tools"))
from check_partition import lattice, need, write_case  # noqa: E402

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
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = (["mpirun", "--oversubscribe", "-np", str(ranks)] if ranks > 1 else []) + \
        [hooke, scene, "--output-dir", out] + extra
    subprocess.run(cmd, check=True, capture_output=True, env=env)
    s = json.load(open(os.path.join(out, "summary.json")))
    t = s["totals"]
    return {"seconds_per_step": t["wall_seconds"]["steps"] / t["steps"],
            "cg_per_newton": t["linear_iterations"] / max(1, t["newton_iterations"]),
            "setup_seconds": s["setup_seconds"], "partition": s["partition"]}


def table(rows, size):
    lines = [f"{size}³ lattice ({size ** 3} nodes), every effect on; seconds per step the median "
             f"of the repeats, against the ordered lattice's with the defaults on as many ranks.",
             "",
             "| ranks | numbering | settings | partition | renumbered | cut links | ghosts per rank "
             "| CG per Newton | s/step | vs ordered | set-up s |",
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
                             seconds_per_step=statistics.median(r["seconds_per_step"] for r in runs),
                             setup_seconds=statistics.median(r["setup_seconds"] for r in runs)))
        for r in rows:
            ref = next(x for x in rows if x["ranks"] == r["ranks"] and x["numbering"] == "ordered")
            r["ratio"] = r["seconds_per_step"] / ref["seconds_per_step"]
        text = table(rows, args.size)
        print(text)
        if args.quick:
            return
        folder = os.path.join(ROOT, "docs", "performance")
        with open(os.path.join(folder, "partition.json"), "w") as f:
            json.dump({"size": args.size, "steps": args.steps, "repeats": args.repeats,
                       "rows": rows}, f, indent=1)
        doc = os.path.join(ROOT, "docs", "performance.md")
        start, end = "<!-- partition table start -->", "<!-- partition table end -->"
        page = open(doc).read()
        head, rest = page.split(start)
        page = head + start + "\n" + text + "\n" + end + rest.split(end)[1]
        open(doc, "w").write(page)


if __name__ == "__main__":
    main()
