#!/usr/bin/env python3
"""Runs a reference case (tests/reference/<case>) with hooke and compares the final state with
the independent solver's, within the case's stated tolerances (see README-cases.md):
max |X - X_expected| / length_scale <= positions_tol_rel, and likewise for velocities.
With --expect-mismatch it is its own must-fail twin: a run changed by --extra must fail the
comparison."""
import argparse
import os
import sys
import tempfile

from hooke_tools import read_json, read_summary, read_triples, run_or_exit


def max_diff(a, b):
    if len(a) != len(b):
        sys.exit(f"node count differs: {len(a)} written, {len(b)} expected")
    return max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", required=True)
    p.add_argument("--case", required=True, help="folder with scene.xml and scene.json")
    p.add_argument("--launcher", default="", help="e.g. 'mpiexec -np 2 --oversubscribe'")
    p.add_argument("--extra", action="append", default=[], help="extra hooke arguments")
    p.add_argument("--expect-mismatch", action="store_true",
                   help="the check's must-fail twin: succeed only when the run completes and "
                        "its answer is outside the tolerances (the --extra arguments change it)")
    args = p.parse_args()

    meta = read_json(os.path.join(args.case, "scene.json"))
    compare = meta["compare"]
    with tempfile.TemporaryDirectory(prefix="hooke-case-") as out:
        cmd = args.launcher.split() + [args.hooke, os.path.join(args.case, "scene.xml"),
                                       "--output-dir", out] + args.extra
        run_or_exit(cmd)
        x = read_triples(os.path.join(out, "positions.txt"))
        u = read_triples(os.path.join(out, "velocities.txt"))
        summary = read_summary(out)

    ex = read_triples(os.path.join(args.case, meta["expected"]["positions"]))
    eu = read_triples(os.path.join(args.case, meta["expected"]["velocities"]))
    ep = max_diff(x, ex) / compare["length_scale"]
    ev = max_diff(u, eu) / compare["velocity_scale"]
    print(f"{meta['name']}: positions {ep:.3e} (tol {compare['positions_tol_rel']:.3e}), "
          f"velocities {ev:.3e} (tol {compare['velocities_tol_rel']:.3e}), "
          f"{summary['totals']['newton_iterations']} Newton its over "
          f"{summary['totals']['steps']} steps on {summary['ranks']} rank(s)")
    ok = ep <= compare["positions_tol_rel"] and ev <= compare["velocities_tol_rel"]
    if summary["status"] != "completed" or summary["totals"]["steps"] != meta["steps"]:
        ok = False
        print(f"summary: status {summary['status']}, {summary['totals']['steps']} steps")
    if args.expect_mismatch:
        completed = summary["status"] == "completed"
        print("mismatch found, as expected" if completed and not ok else
              "no mismatch: the check would not have failed")
        sys.exit(0 if completed and not ok else 1)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
