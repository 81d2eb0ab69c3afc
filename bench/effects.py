#!/usr/bin/env python3
"""What each effect costs: one lattice scene (>= 1e5 links) run springs-only, then with each
other effect enabled in turn, interleaved repeats, medians. Writes the table into
docs/effects.md between the 'cost table' markers and prints it.

    python3 bench/effects.py [--hooke build/bin/hooke] [--repeats 3] [--nodes 30] [--steps 10]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

EFFECTS = {
    "Gravity": "<ParameterList name='Gravity'/>",
    "Pinned Nodes": "<ParameterList name='Pinned Nodes'><Parameter name='File' type='string' value='top.anchor'/></ParameterList>",
    "Point Loads": "<ParameterList name='Point Loads'><Parameter name='File' type='string' value='loads.txt'/></ParameterList>",
    "Dashpots": "<ParameterList name='Dashpots'><Parameter name='Damping' type='double' value='0.02'/></ParameterList>",
    "Target Points": "<ParameterList name='Target Points'><Parameter name='File' type='string' value='net.target'/></ParameterList>",
    "Ground": "<ParameterList name='Ground'><Parameter name='Offset' type='double' value='0.01'/></ParameterList>",
}


def scene(n, steps, effects):
    return f"""<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Nodes X" type="int" value="{n}"/><Parameter name="Nodes Y" type="int" value="{n}"/>
      <Parameter name="Nodes Z" type="int" value="{n}"/><Parameter name="Spacing" type="double" value="0.02"/>
      <Parameter name="Stiffness" type="double" value="300"/><Parameter name="Diagonal Stiffness" type="double" value="150"/>
      <Parameter name="Position Jitter" type="double" value="0.05"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.001"/>
    <ParameterList name="Effects">{effects}</ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.002"/><Parameter name="Number of Steps" type="int" value="{steps}"/>
  </ParameterList>
</ParameterList>
"""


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
        with open(os.path.join(tmp, "top.anchor"), "w") as f:
            f.write(f"{len(top)}\n" + "".join(f"{k}\n" for k in top))
        loads = list(range(0, n ** 3, max(1, n ** 3 // 100)))
        with open(os.path.join(tmp, "loads.txt"), "w") as f:
            f.write(f"{len(loads)}\n" + "".join(f"{k} 0 0 -0.01\n" for k in loads))
        with open(os.path.join(tmp, "net.target"), "w") as f:
            f.write(f"{len(loads)}\n" + "".join(f"{k} 10 0.1\n" for k in loads))
        for r in range(args.repeats):
            for label, xml in configs:
                path = os.path.join(tmp, "scene.xml")
                with open(path, "w") as f:
                    f.write(scene(n, args.steps, xml))
                out = os.path.join(tmp, f"out-{r}")
                subprocess.run([args.hooke, path, "--output-dir", out], check=True, capture_output=True)
                runs[label].append(json.load(open(os.path.join(out, "summary.json"))))
    first = runs["Springs only"][0]
    lines = [f"Lattice {n}³ ({first['nodes']} nodes, {first['links']} links), {args.steps} backward-Euler steps, "
             f"1 rank, default solver; medians of {args.repeats} interleaved runs "
             f"(`python3 bench/effects.py`).", "",
             "| scene | ms / step | vs springs only | Newton its / step | effect's share of the step | effect ms / evaluation |",
             "| --- | --- | --- | --- | --- | --- |"]
    base = None
    for label, _ in configs:
        rs = runs[label]
        per_step = statistics.median(s["totals"]["wall_seconds"]["steps"] for s in rs) / args.steps * 1e3
        base = base or per_step
        newton = rs[0]["totals"]["newton_iterations"] / args.steps
        name = label[2:] if label.startswith("+ ") else "Springs"
        cost = [statistics.median(e["seconds"] for s in rs for e in s["effects"] if e["name"] == name)]
        evals = [e["evaluations"] for e in rs[0]["effects"] if e["name"] == name][0]
        share = cost[0] / (per_step * args.steps / 1e3)
        lines.append(f"| {label} | {per_step:.1f} | {per_step / base:.2f}× | {newton:.2f} | "
                     f"{100 * share:.1f} % | {1e3 * cost[0] / evals:.3f} |")
    table = "\n".join(lines)
    print(table)
    if args.no_docs:
        return
    docs = os.path.join(ROOT, "docs", "effects.md")
    text = open(docs).read()
    start, end = "<!-- cost table start -->", "<!-- cost table end -->"
    a, b = text.index(start) + len(start), text.index(end)
    open(docs, "w").write(text[:a] + "\n" + table + "\n" + text[b:])


if __name__ == "__main__":
    main()
