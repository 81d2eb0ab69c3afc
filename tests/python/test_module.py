#!/usr/bin/env python3
"""The Python module (import hooke), checked against the command line and against mechanics:
a network built from numpy arrays runs to the same bits as the same network written as IBAMR
files and run by `hooke`; integers are taken where numbers belong; bad input raises InputError
with the command line's message; step() advances and reports, positions() and velocities() are
every node's, in order, on every rank. Under mpirun it checks its ranks against 1 rank's
positions (--save on 1 rank, --reference on more).

    PYTHONPATH=build/python python3 tests/python/test_module.py --hooke build/bin/hooke
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

import hooke

failures = []


def check(condition, what):
    """Records a failed check; prints every check on rank 0, a failure on any rank."""
    if not condition:
        failures.append(what)
    if hooke.rank() == 0 or not condition:
        print(("ok   " if condition else f"FAIL (rank {hooke.rank()}) ") + what, flush=True)


def chain(n=12):
    """A chain along x, pinned at node 0, with one off-axis kink so that it swings in 3-D."""
    x = np.zeros((n, 3))
    x[:, 0] = 0.1 * np.arange(n)
    x[n // 2, 1] = 0.02
    links = np.array([[k, k + 1] for k in range(n - 1)])
    stiffness = np.full(n - 1, 500.0)
    rest = np.full(n - 1, 0.1)
    masses = np.linspace(0.01, 0.02, n)
    return x, links, stiffness, rest, masses


PARAMETERS = {
    "Scene": {"Effects": {"Gravity": {}, "Pinned Nodes": {"Nodes": [0]}}},
    # 5 is an int where the key wants a double
    "Time Integration": {"Time Step": 0.005, "Number of Steps": 5},
    "Output": {"Progress Every": -1},
}


def write_ibamr(folder, x, links, stiffness, rest, masses):
    with open(os.path.join(folder, "c.vertex"), "w") as f:
        f.write(f"{len(x)}\n" + "".join("%r %r %r\n" % tuple(p) for p in x))
    with open(os.path.join(folder, "c.spring"), "w") as f:
        f.write(f"{len(links)}\n" + "".join(
            "%d %d %r %r\n" % (i, j, k, r) for (i, j), k, r in zip(links, stiffness, rest)))
    with open(os.path.join(folder, "c.masses"), "w") as f:
        f.write(f"{len(masses)}\n" + "".join("%r\n" % m for m in masses))
    scene = os.path.join(folder, "scene.yaml")
    with open(scene, "w") as f:
        f.write("""Hooke:
  Scene:
    Vertex File: c.vertex
    Spring File: c.spring
    Mass File: c.masses
    Effects:
      Gravity: {}
      Pinned Nodes: {Nodes: [0]}
  Time Integration: {Time Step: 0.005, Number of Steps: 5}
""")
    return scene


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", required=True, help="the hooke executable, for the comparison")
    p.add_argument("--save", help="write the positions of the run from arrays here")
    p.add_argument("--reference", help="positions --save wrote on 1 rank, to compare with")
    args = p.parse_args()
    x, links, stiffness, rest, masses = chain()
    root = hooke.rank() == 0
    with tempfile.TemporaryDirectory(prefix="hooke-python-") as folder:
        out = os.path.join(folder, "py-out")
        params = dict(PARAMETERS, Output={"Progress Every": -1, "Directory": out})
        with hooke.from_arrays(x, links, stiffness, rest, masses, parameters=params) as sim:
            check(sim.parameters()["Time Integration"]["Time Step"] == 0.005,
                  "the resolved parameters hold what was given")
            first = sim.step()
            check(first["converged"] and first["step"] == 1 and first["newton_iterations"] > 0,
                  f"step() advances one step and reports it ({first['newton_iterations']} "
                  "Newton iterations)")
            check(abs(sim.time - 0.005) < 1e-15, "time after one step")
            summary = sim.run()
            check(summary["status"] == "completed" and summary["steps"] == 4 and sim.steps == 5,
                  "run() takes the remaining steps")
            positions, velocities = sim.positions(), sim.velocities()
        check(positions.shape == (12, 3) and velocities.shape == (12, 3), "(nodes, 3) arrays")
        check(np.all(positions[0] == x[0]), "the pinned node stays")
        if args.save and root:
            np.savetxt(args.save, positions, fmt="%.17g")
        if hooke.ranks() == 1:
            scene = write_ibamr(folder, x, links, stiffness, rest, masses)
            cli = os.path.join(folder, "cli-out")
            subprocess.run([args.hooke, scene, "--output-dir", cli], check=True,
                           capture_output=True)
            ref = np.loadtxt(os.path.join(cli, "positions.txt"))
            check(np.array_equal(ref, positions),
                  "the same network from arrays and from files: bit-identical positions")
            written = np.loadtxt(os.path.join(out, "positions.txt"))
            check(np.array_equal(written, positions), "positions() is what run() wrote")
        elif args.reference:
            # As the command line's runs: the same root to Newton's tolerance, not bit for bit
            # (the preconditioner is block Jacobi over the ranks).
            ref = np.loadtxt(args.reference)
            size = np.linalg.norm(ref.max(axis=0) - ref.min(axis=0))
            difference = np.abs(ref - positions).max() / size
            check(difference < 1e-9, f"{hooke.ranks()} ranks give the positions of 1 "
                  f"({difference:.1e} of the size apart)")

    # From a file, with --set's overrides as a dict.
    scene = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples",
                         "09-cloth-drape.yaml")
    with tempfile.TemporaryDirectory(prefix="hooke-python-") as folder:
        with hooke.load(scene, set={"Time Integration/Number of Steps": 2,
                                    "Output/Progress Every": -1}, output_dir=folder) as sim:
            summary = sim.run()
            check(summary["steps"] == 2 and summary["nodes"] == 900, "load() with set=")

    # numpy's scalars and arrays as parameters; a step that cannot be solved raises.
    with hooke.from_arrays(x, links, 1e9 * stiffness, rest, masses, parameters={
            "Scene": {"Effects": {"Gravity": {}, "Pinned Nodes": {"Nodes": np.array([0])}}},
            "Time Integration": {"Time Step": np.float32(1e3), "Number of Steps": np.int64(3),
                                 "Maximum Step Halvings": 0},
            "Nonlinear Solver": {"Maximum Iterations": 1},
            "Output": {"Progress Every": -1}}) as sim:
        try:
            sim.step()
            check(False, "a step that cannot be solved raises SolverError")
        except hooke.SolverError as e:
            check(sim.steps == 0, f"a step that cannot be solved raises SolverError: {e}")

    # Bad input: the command line's messages, as InputError (a ValueError); on every rank when
    # one rank's input is bad.
    bad_rank = hooke.ranks() - 1
    for what, make, message in [
            ("an unknown key", lambda: hooke.from_arrays(
                x, links, stiffness, rest, masses, parameters={"Output": {"VTK Evry": 3}}),
             "unknown key 'Output/VTK Evry'"),
            ("a node index out of range", lambda: hooke.from_arrays(
                x, links + 1, stiffness, rest, masses), "outside the valid range"),
            ("a zero mass", lambda: hooke.from_arrays(
                x, links, stiffness, rest, np.zeros(12)), "mass"),
            ("a wrong shape", lambda: hooke.from_arrays(
                x[:, :2], links, stiffness, rest, masses), "positions: expected"),
            ("a NaN", lambda: hooke.from_arrays(
                np.where(x == x.max(), np.nan, x), links, stiffness, rest, masses), "finite"),
            ("a missing file", lambda: hooke.load("no-such-scene.xml"), "no-such-scene.xml"),
            ("links given as reals", lambda: hooke.from_arrays(
                x, links + 0.5, stiffness, rest, masses), "links: expected an array of integers"),
            ("booleans as masses", lambda: hooke.from_arrays(
                x, links, stiffness, rest, masses > 0), "masses: expected an array of numbers"),
            ("true in a list of numbers", lambda: hooke.from_arrays(
                x, links, stiffness, rest, masses, parameters={"Scene": {"Effects": {
                    "Gravity": {"Acceleration": [0.0, True, 0.0]}}}}), "must be a list of numbers"),
            ("an int beyond int's range", lambda: hooke.from_arrays(
                x, links, stiffness, rest, masses,
                parameters={"Time Integration": {"Number of Steps": 2**31}}), "out of range"),
            ("a key that describes the network", lambda: hooke.from_arrays(
                x, links, stiffness, rest, masses, parameters={"Scene": {"Dimension": 2}}),
             "'Scene/Dimension' describes the network"),
            ("parameters that are not a dict", lambda: hooke.from_arrays(
                x, links, stiffness, rest, masses, parameters=[1, 2]), "expected a dict"),
            ("one rank's bad input, on every rank", lambda: hooke.from_arrays(
                x, links, stiffness, rest, -masses if hooke.rank() == bad_rank else masses),
             "mass")] + ([
            ("ranks passing different arrays", lambda: hooke.from_arrays(
                x, links, stiffness, rest, masses * (1 + hooke.rank())),
             "the ranks passed different networks"),
            # A pin one rank alone refuses used to leave the others waiting.
            ("ranks passing different parameters", lambda: hooke.from_arrays(
                x, links, stiffness, rest, masses, parameters={"Scene": {"Effects": {
                    "Pinned Nodes": {"Nodes": [0] if hooke.rank() else [0, 10**6]}}}}),
             "the ranks passed different parameters")] if hooke.ranks() > 1 else []):
        try:
            make()
            check(False, f"{what} is refused")
        except hooke.InputError as e:
            check(message in str(e) and isinstance(e, ValueError),
                  f"{what} is refused: {str(e)[:100]}")
    if failures:
        sys.exit(f"{len(failures)} check(s) failed on rank {hooke.rank()}")


if __name__ == "__main__":
    main()
