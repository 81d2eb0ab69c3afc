#!/usr/bin/env python3
"""Hooke's default linear solver is chosen for the step (issue 14, item 3): on a 30^3 lattice
(27 000 nodes, 36 links across) CG + MueLu at 100 x the explicit limit and above, CG + block
Gauss-Seidel at 20 x, and below 20 000 nodes whatever the step; the MueLu it chooses is plain
aggregation. The summary says what was
chosen and why, its step ratio is Velocity Verlet's stability limit of the same network over
the step (BDF2's h = 2 dt / 3), the same on 2 ranks, and a scene that names a linear solver
(a list, a file, or one key) keeps it. Newton's matrix is the lower blocks alone where the
solve is CG with block SGS by Eisenstat's trick, point rows otherwise (`newton_matrix`)."""
import argparse
import math
import os
import sys
import tempfile

from hooke_tools import lattice_scene, mpi_env, mpi_launcher, read_summary, run_printed, write_file

METHOD = '<Parameter name="Method" type="string" value="{}"/>'


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", required=True)
    p.add_argument("--preset", required=True, help="xml-params/linear-solver/cg-block-sgs.xml")
    args = p.parse_args()
    failures = []

    with tempfile.TemporaryDirectory(prefix="hooke-choice-") as tmp:

        def run(name, n, dt, steps, method="Backward Euler", ranks=1, extra=()):
            scene = write_file(os.path.join(tmp, name + ".xml"),
                               lattice_scene(n, dt, steps, quiet=True).replace(
                                   '<ParameterList name="Time Integration">',
                                   '<ParameterList name="Time Integration">\n    ' +
                                   METHOD.format(method)))
            out = os.path.join(tmp, name)
            cmd = mpi_launcher(ranks) + [args.hooke, scene, "--output-dir", out, *extra]
            if run_printed(cmd, env=mpi_env()).returncode != 0:
                sys.exit(f"{name}: hooke failed")
            summary = read_summary(out)
            if summary["status"] != "completed":
                sys.exit(f"{name}: {summary['status']}")
            return summary

        def expect(name, summary, preconditioner, ratio=None, matrix=None):
            choice = summary.get("linear_solver_choice")
            used = summary["parameters"]["Linear Solver"]["Preconditioner Type"]
            stored = summary.get("newton_matrix")
            print(f"{name}: {choice}; solved with {used} on {stored}")
            if used != preconditioner:
                failures.append(f"{name}: solved with {used}, not {preconditioner}")
            if matrix is None:
                matrix = "lower blocks" if preconditioner == "Block Gauss-Seidel" else "point rows"
            if stored != matrix:
                failures.append(f"{name}: Newton's matrix is {stored}, not {matrix}")
            if used == "MueLu" and ratio is not None:
                # The default's list: plain aggregation (cg-muelu-unsmoothed.xml), for memory.
                muelu = summary["parameters"]["Linear Solver"]["Preconditioner Types"]["MueLu"]
                if muelu.get("multigrid algorithm") != "unsmoothed":
                    failures.append(f"{name}: MueLu's list is not plain aggregation: {muelu}")
            if ratio is None:
                if choice is not None:
                    failures.append(f"{name}: the scene names its solver, yet Hooke chose one")
                return
            if choice is None or choice["preconditioner"] != preconditioner:
                failures.append(f"{name}: the summary's choice is {choice}")
                return
            got = choice.get("step_over_explicit_limit", 0)
            if ratio == 0:
                if got:
                    failures.append(f"{name}: a step ratio was estimated ({got})")
            elif not abs(got - ratio) <= 1e-9 * ratio:
                failures.append(f"{name}: step ratio {got!r}, not {ratio!r}")

        limit = run("verlet", 30, 1e-6, 0, "Velocity Verlet")["stability_limit"]
        print(f"Velocity Verlet's stability limit: {limit!r}")
        if not 0 < limit < math.inf:
            sys.exit(f"no stability limit ({limit})")

        big = run("be-100x", 30, 100 * limit, 1)
        expect("be-100x", big, "MueLu", 100)
        if "preconditioner_builds" not in big["totals"]:
            failures.append("be-100x: no MueLu hierarchy was built")
        two = run("be-100x-np2", 30, 100 * limit, 0, ranks=2)
        expect("be-100x-np2", two, "MueLu", 100)
        a, b = (s["linear_solver_choice"]["step_over_explicit_limit"] for s in (big, two))
        if a != b:
            failures.append(f"the step ratio is {a!r} on 1 rank, {b!r} on 2")
        # The 30^3 lattice is 36.4 links across (its median link a face diagonal): with it,
        # 20 x makes a scale of 17.5, 1000 x one of 36.3.
        expect("be-20x", run("be-20x", 30, 20 * limit, 0), "Block Gauss-Seidel", 20)
        expect("be-1000x", run("be-1000x", 30, 1000 * limit, 0), "MueLu", 1000)
        expect("bdf2-30x", run("bdf2-30x", 30, 30 * limit, 0, "BDF2"), "Block Gauss-Seidel", 20)
        expect("bdf2-150x", run("bdf2-150x", 30, 150 * limit, 0, "BDF2"), "MueLu", 100)
        expect("small-1000x", run("small-1000x", 19, 1000 * limit, 0), "Block Gauss-Seidel", 0)
        key = ["--set", "Linear Solver/Preconditioner Type=Block Gauss-Seidel"]
        expect("key", run("key", 30, 100 * limit, 0, extra=key), "Block Gauss-Seidel")
        preset = ["--linear-solver", args.preset]
        expect("file", run("file", 30, 100 * limit, 0, extra=preset), "Block Gauss-Seidel")
        plain = key + ["--set", "Linear Solver/Preconditioner Types/Block Gauss-Seidel/"
                       "Eisenstat Trick=false"]
        expect("no-trick", run("no-trick", 30, 20 * limit, 0, extra=plain), "Block Gauss-Seidel",
               matrix="point rows")

    if failures:
        sys.exit("\n".join(failures))


if __name__ == "__main__":
    main()
