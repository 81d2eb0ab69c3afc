#!/usr/bin/env python3
"""What each robustness mechanism buys on the hard-case suite (tests/hard): every case run with
the defaults and with one mechanism switched off at a time, on 1 and 2 ranks. Cases with a
root.json are run through tests/tools/check_root.py, which also measures the answer's distance
to the step's root (exact-Newton correction over L). Writes the table into docs/robustness.md
between the 'robustness table' markers and prints it.

    python3 bench/robustness.py [--hooke build/bin/hooke] [--ranks 1 2]
"""
import argparse
import glob
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "tools"))
import hooke_tools  # noqa: E402
from hooke_tools import mpi_env, mpi_launcher, read_json, read_summary, splice_file  # noqa: E402
CASES = ["stiffness_ratio", "mass_ratio", "large_dt", "all_compressed", "near_coincident",
         "zero_rest_length", "long_run", "tied_sheet", "tied_sheet_damped", "disconnected",
         "heavy_particle", "far_marker", "huge_dt", "compressed_column", "ibamr_filament",
         "ground_impact", "singular_block", "stiff_whip"]
VARIANTS = {
    "defaults": [],
    "Indefinite Solver = None": ["--set", "Nonlinear Solver/Indefinite Solver=None"],
    "Tangent = Exact": ["--set", "Nonlinear Solver/Tangent=Exact"],
    "Tangent = Projected": ["--set", "Nonlinear Solver/Tangent=Projected"],
    "Line Search = Energy": ["--set", "Nonlinear Solver/Line Search=Energy"],
    "Line Search = Full Step": ["--set", "Nonlinear Solver/Line Search=Full Step"],
    "no step control": ["--set", "Time Integration/Maximum Step Halvings=0"],
    "no trust region": ["--set", "Nonlinear Solver/Trust-Region Iterations=0"],
}


def run(hooke, ranks, case, extra, out):
    env = mpi_env()
    folder = os.path.join(ROOT, "tests", "hard", case)
    launcher = mpi_launcher(ranks)
    distance = None
    if os.path.exists(os.path.join(folder, "root.json")):
        record = os.path.join(out, "record.json")
        cmd = [sys.executable, os.path.join(ROOT, "tests", "tools", "check_root.py"), "--hooke",
               hooke, "--case", folder, "--launcher", " ".join(launcher), "--json", record,
               "--keep", os.path.join(out, "kept")] + [f"--extra={a}" for a in extra]
        hooke_tools.run(cmd, env=env)
        checked = read_json(record)
        runs = [v for v in checked.values() if isinstance(v, dict) and "exit" in v]
        code = runs[0]["exit"] if runs else 1
        distance = runs[0].get("distance") if runs else None
        summary = read_json(glob.glob(os.path.join(out, "kept", "**", "summary.json"),
                                      recursive=True)[-1])
    else:
        cmd = launcher + [hooke, os.path.join(folder, "scene.xml"), "--output-dir", out] + extra
        code = hooke_tools.run(cmd, env=env).returncode
        summary = read_summary(out)
    steps = summary["steps"]
    done = sum(1 for s in steps if s["converged"])
    newton = [s["newton_iterations"] for s in steps]
    return {
        "ok": code == 0,
        "steps": f"{done}/{len(steps) if code == 0 else '…'}",
        "newton": f"{sum(newton) / max(1, len(newton)):.2f} / {max(newton) if newton else 0}",
        "retries": sum(s["projected_tangent_retries"] for s in steps),
        "indefinite": sum(s.get("indefinite_solves", 0) for s in steps),
        "trust": sum(s.get("trust_region_retries", 0) for s in steps),
        "backtracks": sum(s["line_search_backtracks"] for s in steps),
        "rejected": sum(s["rejected_solves"] for s in steps),
        "cut": sum(1 for s in steps if s["substeps"] > 1),
        "saddles": sum(1 for s in steps if s.get("saddle")),
        "distance": "—" if distance is None else f"{distance:.1e}",
        "wall": summary["totals"]["wall_seconds"]["steps"],
        "failure": summary.get("failure", ""),
    }


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", default=os.path.join(ROOT, "build", "bin", "hooke"))
    p.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    p.add_argument("--no-docs", action="store_true")
    args = p.parse_args()
    lines = ["| case | ranks | settings | result | Newton its / step (mean / max) | "
             "projected retries | indefinite solves | trust-region solves | backtracks | "
             "rejected solves | steps cut | saddles | distance to root / L | wall s |",
             "|" + " --- |" * 14]
    with tempfile.TemporaryDirectory() as tmp:
        for case in CASES:
            for ranks in args.ranks:
                for name, extra in VARIANTS.items():
                    if ranks > 1 and name != "defaults":
                        continue
                    out = os.path.join(tmp, f"{case}-{ranks}-{len(lines)}")
                    r = run(args.hooke, ranks, case, extra, out)
                    result = "converged" if r["ok"] else "FAILED: " + r["failure"][:70]
                    lines.append(f"| {case} | {ranks} | {name} | {result} | {r['newton']} | "
                                 f"{r['retries']} | {r['indefinite']} | {r['trust']} | "
                                 f"{r['backtracks']} | "
                                 f"{r['rejected']} | {r['cut']} | {r['saddles']} | "
                                 f"{r['distance']} | {r['wall']:.2f} |")
                    print(lines[-1], flush=True)
    table = "\n".join(lines)
    if args.no_docs:
        return
    splice_file(os.path.join(ROOT, "docs", "robustness.md"), "<!-- robustness table start -->",
                "<!-- robustness table end -->", table)


if __name__ == "__main__":
    main()
