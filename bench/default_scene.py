#!/usr/bin/env python3
"""Times the default scene on 1 and 2 MPI ranks (same run, interleaved repeats) and prints a
Markdown table of medians: wall time per step, its split, Newton iterations per step and CG
iterations per Newton iteration.

    python3 bench/default_scene.py [--hooke build/bin/hooke] [--repeats 5]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile


def run(hooke, ranks, out):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    subprocess.run(["mpirun", "--oversubscribe", "-np", str(ranks), hooke, "--output-dir", out],
                   check=True, capture_output=True, env=env)
    return json.load(open(os.path.join(out, "summary.json")))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", default=os.path.join(here, "..", "build", "bin", "hooke"))
    p.add_argument("--repeats", type=int, default=5)
    args = p.parse_args()
    results = {1: [], 2: []}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.repeats):
            for ranks in (1, 2):
                results[ranks].append(run(args.hooke, ranks, os.path.join(tmp, f"{ranks}-{r}")))
    print("| ranks | ms / step | assembly | linear solve | rest | Newton its / step | CG its / Newton it |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    base = None
    for ranks, runs in results.items():
        t = runs[0]["totals"]
        steps = t["steps"]
        med = lambda key: statistics.median(s["totals"]["wall_seconds"][key] for s in runs) / steps * 1e3
        per_step = med("steps")
        base = base or per_step
        print(f"| {ranks} | {per_step:.1f} ({base / per_step:.2f}x) | {med('assembly'):.1f} | "
              f"{med('linear_solve'):.1f} | {med('rest'):.1f} | {t['newton_iterations'] / steps:.2f} | "
              f"{t['linear_iterations'] / t['newton_iterations']:.1f} |")
    print(f"\nmedians of {args.repeats} interleaved runs; {runs[0]['nodes']} nodes, "
          f"{runs[0]['links']} links, {steps} steps")


if __name__ == "__main__":
    main()
