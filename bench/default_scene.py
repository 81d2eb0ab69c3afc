#!/usr/bin/env python3
"""Times the default scene on 1 and 2 MPI ranks (same run, interleaved repeats) and prints a
Markdown table of medians: wall time per step, its split, Newton iterations per step and CG
iterations per Newton iteration.

    python3 bench/default_scene.py [--hooke build/bin/hooke] [--repeats 5]
"""
import argparse
import os
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "tests", "tools"))
from hooke_tools import mpi_env, mpi_launcher, run_summary  # noqa: E402


def run(hooke, ranks, out):
    return run_summary(mpi_launcher(ranks) + [hooke, "--output-dir", out], out, env=mpi_env())


def median_ms(runs, key, steps):
    """The median over the runs of the wall time `key`, in milliseconds a step."""
    return statistics.median(s["totals"]["wall_seconds"][key] for s in runs) / steps * 1e3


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
    print("| ranks | ms / step | assembly | linear solve | rest | Newton its / step "
          "| CG its / Newton it |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    base = None
    for ranks, runs in results.items():
        t = runs[0]["totals"]
        steps = t["steps"]
        per_step = median_ms(runs, "steps", steps)
        base = base or per_step
        print(f"| {ranks} | {per_step:.1f} ({base / per_step:.2f}x) | "
              f"{median_ms(runs, 'assembly', steps):.1f} | "
              f"{median_ms(runs, 'linear_solve', steps):.1f} | "
              f"{median_ms(runs, 'rest', steps):.1f} | "
              f"{t['newton_iterations'] / steps:.2f} | "
              f"{t['linear_iterations'] / t['newton_iterations']:.1f} |")
    print(f"\nmedians of {args.repeats} interleaved runs; {runs[0]['nodes']} nodes, "
          f"{runs[0]['links']} links, {steps} steps")


if __name__ == "__main__":
    main()
