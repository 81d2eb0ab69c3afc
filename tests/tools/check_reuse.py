#!/usr/bin/env python3
"""MueLu's hierarchy is kept across Newton iterations and time steps (issue 14): on a 12^3
lattice at 100 x the explicit time step, three steps with CG + MueLu build the hierarchy fewer
than half as often as Newton iterates, say so in the summary (`preconditioner_builds`, absent
from a run that keeps none), solve every direction by CG (its coarse solve, KLU2, on one rank)
and end where the default solver ends, on 1 and 2 ranks."""
import argparse
import math
import os
import sys
import tempfile

from hooke_tools import (lattice_scene, mpi_env, mpi_launcher, read_summary, read_triples,
                         run_printed, write_file)

DT = 100 * 2 / math.sqrt(2 * 3600 / 0.001)  # 100 x 2 / omega_max, an inner node's springs


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", required=True)
    p.add_argument("--preset", required=True, help="xml-params/linear-solver/cg-muelu.xml")
    args = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="hooke-reuse-") as tmp:
        scene = os.path.join(tmp, "scene.xml")
        write_file(scene, lattice_scene(12, DT, 3, quiet=True))

        def run(name, ranks, *extra):
            out = os.path.join(tmp, name)
            cmd = mpi_launcher(ranks) + [args.hooke, scene, "--output-dir", out, *extra]
            if run_printed(cmd, env=mpi_env()).returncode != 0:
                sys.exit(f"{name}: hooke failed")
            return read_summary(out), read_triples(os.path.join(out, "positions.txt"))

        reference, at = run("default", 1)
        if "preconditioner_builds" in reference["totals"]:
            sys.exit("the default run reports preconditioner builds, but keeps none")
        size = math.dist([min(x[a] for x in at) for a in range(3)],
                         [max(x[a] for x in at) for a in range(3)])
        for ranks in (1, 2):
            summary, positions = run(f"muelu-np{ranks}", ranks, "--linear-solver", args.preset)
            totals = summary["totals"]
            builds, newton = totals.get("preconditioner_builds"), totals["newton_iterations"]
            apart = max(abs(a - b) for x, y in zip(positions, at) for a, b in zip(x, y)) / size
            print(f"{ranks} rank(s): {builds} builds in {newton} Newton iterations, "
                  f"{totals['linear_iterations']} CG; {apart:.1e} of the size from the default")
            if summary["status"] != "completed" or builds is None or not 1 <= builds < newton / 2:
                sys.exit(f"{ranks} rank(s): {summary['status']}, {builds} builds for {newton} "
                         "Newton iterations: the hierarchy is not kept")
            # Every direction CG's, none the indefinite solver's: a coarse solve through
            # Amesos2 on a level spread over two ranks (wrong in Trilinos 13.2) broke CG down at
            # every iteration but the first, and the directions were KLU2's on rank 0.
            fallback = sum(step["indefinite_solves"] for step in summary["steps"])
            if fallback:
                sys.exit(f"{ranks} rank(s): {fallback} directions were not CG's")
            if not apart <= 1e-9:
                sys.exit(f"{ranks} rank(s): {apart:.1e} of the size from the default's answer")


if __name__ == "__main__":
    main()
