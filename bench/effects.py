#!/usr/bin/env python3
"""What each effect costs: one lattice scene (>= 1e5 links) run springs-only, then with each
other effect enabled in turn, interleaved repeats, medians. Writes the table into
docs/effects.md between the 'cost table' markers and prints it.

    python3 bench/effects.py [--hooke build/bin/hooke] [--repeats 3] [--nodes 30] [--steps 10]
"""
import argparse
import os
import statistics
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "tools"))
from hooke_tools import (lattice_scene, run_summary, splice_file, write_counted,  # noqa: E402
                         write_file)


def sublist(name, parameter=""):
    """The XML of the effect's sublist, with one parameter of the form (name, type, value)."""
    if not parameter:
        return f"<ParameterList name='{name}'/>"
    key, kind, value = parameter
    return (f"<ParameterList name='{name}'><Parameter name='{key}' type='{kind}' "
            f"value='{value}'/></ParameterList>")


EFFECTS = {
    "Gravity": sublist("Gravity"),
    "Pinned Nodes": sublist("Pinned Nodes", ("File", "string", "top.anchor")),
    "Point Loads": sublist("Point Loads", ("File", "string", "loads.txt")),
    "Dashpots": sublist("Dashpots", ("Damping", "double", "0.02")),
    "Target Points": sublist("Target Points", ("File", "string", "net.target")),
    "Ground": sublist("Ground", ("Offset", "double", "0.01")),
}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", default=os.path.join(ROOT, "build", "bin", "hooke"))
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--nodes", type=int, default=30, help="lattice nodes per side")
    p.add_argument("--steps", type=int, default=10)
    p.add_argument("--no-docs", action="store_true", help="print only")
    args = p.parse_args()
    n = args.nodes
    configs = [("Springs only", "")] + [(f"+ {name}", xml) for name, xml in EFFECTS.items()]
    runs = {label: [] for label, _ in configs}
    with tempfile.TemporaryDirectory() as tmp:
        top = [k for k in range(n ** 3) if k // (n * n) == n - 1]
        write_counted(os.path.join(tmp, "top.anchor"), [f"{k}" for k in top])
        loads = list(range(0, n ** 3, max(1, n ** 3 // 100)))
        write_counted(os.path.join(tmp, "loads.txt"), [f"{k} 0 0 -0.01" for k in loads])
        write_counted(os.path.join(tmp, "net.target"), [f"{k} 10 0.1" for k in loads])
        for r in range(args.repeats):
            for label, xml in configs:
                path = write_file(os.path.join(tmp, "scene.xml"),
                                  lattice_scene(n, 0.002, args.steps, effects=xml))
                out = os.path.join(tmp, f"out-{r}")
                runs[label].append(run_summary([args.hooke, path, "--output-dir", out], out))
    first = runs["Springs only"][0]
    lines = [f"Lattice {n}³ ({first['nodes']} nodes, {first['links']} links), {args.steps} "
             f"backward-Euler steps, 1 rank, default solver; medians of {args.repeats} "
             f"interleaved runs (`python3 bench/effects.py`).", "",
             "| scene | ms / step | vs springs only | Newton its / step "
             "| effect's share of the step | effect ms / evaluation |",
             "| --- | --- | --- | --- | --- | --- |"]
    base = None
    for label, _ in configs:
        rs = runs[label]
        per_step = statistics.median(s["totals"]["wall_seconds"]["steps"]
                                     for s in rs) / args.steps * 1e3
        base = base or per_step
        newton = rs[0]["totals"]["newton_iterations"] / args.steps
        name = label[2:] if label.startswith("+ ") else "Springs"
        cost = [statistics.median(e["seconds"] for s in rs for e in s["effects"]
                                  if e["name"] == name)]
        evals = [e["evaluations"] for e in rs[0]["effects"] if e["name"] == name][0]
        share = cost[0] / (per_step * args.steps / 1e3)
        lines.append(f"| {label} | {per_step:.1f} | {per_step / base:.2f}× | {newton:.2f} | "
                     f"{100 * share:.1f} % | {1e3 * cost[0] / evals:.3f} |")
    table = "\n".join(lines)
    print(table)
    if args.no_docs:
        return
    splice_file(os.path.join(ROOT, "docs", "effects.md"), "<!-- cost table start -->",
                "<!-- cost table end -->", table)


if __name__ == "__main__":
    main()
