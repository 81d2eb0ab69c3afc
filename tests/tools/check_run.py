#!/usr/bin/env python3
"""Runs a hooke command in a fresh folder (as a user would, outputs in ./hooke-output) and checks
what it wrote: the positions and velocities files (one node a line, three numbers), a completed
summary with the expected step count, and the VTK series."""
import argparse
import math
import os
import subprocess
import sys
import tempfile

from hooke_tools import read_rows, read_summary


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--nodes", type=int, required=True)
    p.add_argument("--steps", type=int, required=True)
    p.add_argument("--vtk", type=int, default=0, help="expected .vtu frames")
    p.add_argument("cmd", nargs=argparse.REMAINDER)
    args = p.parse_args()
    cmd = args.cmd[1:] if args.cmd[0] == "--" else args.cmd
    with tempfile.TemporaryDirectory(prefix="hooke-run-") as cwd:
        run = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
        print(run.stdout + run.stderr)
        if run.returncode != 0:
            sys.exit(f"exit code {run.returncode}")
        out = os.path.join(cwd, "hooke-output")
        for name in ("positions.txt", "velocities.txt"):
            # Blank lines kept: they break the one-node-a-line format this checks.
            rows = read_rows(os.path.join(out, name), skip_blank=False)
            if len(rows) != args.nodes or any(len(r) != 3 for r in rows):
                sys.exit(f"{name}: {len(rows)} lines, expected {args.nodes} of 3 numbers")
            if not all(math.isfinite(float(v)) for r in rows for v in r):
                sys.exit(f"{name}: non-finite values")
        summary = read_summary(out)
        if summary["status"] != "completed" or len(summary["steps"]) != args.steps:
            sys.exit(f"summary: {summary['status']}, {len(summary['steps'])} steps")
        for step in summary["steps"]:
            norms = len(step["residual_norms"])
            if not step["converged"] or norms != step["newton_iterations"] + 1:
                sys.exit(f"summary: step {step['step']} is inconsistent")
        frames = [f for f in os.listdir(out) if f.endswith(".vtu")]
        if len(frames) != args.vtk or (args.vtk and
                                       not os.path.exists(os.path.join(out, "hooke.pvd"))):
            sys.exit(f"{len(frames)} .vtu frames, expected {args.vtk}")


if __name__ == "__main__":
    main()
