#!/usr/bin/env python3
"""What each robustness mechanism buys on the hard-case suite (tests/hard): every case run with
the defaults and with one mechanism switched off at a time, on 1 and 2 ranks. Writes the table
into docs/robustness.md between the 'robustness table' markers and prints it.

    python3 bench/robustness.py [--hooke build/bin/hooke] [--ranks 1 2]
"""
import argparse
import json
import os
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CASES = ["stiffness_ratio", "mass_ratio", "large_dt", "all_compressed", "near_coincident",
         "zero_rest_length", "long_run"]
VARIANTS = {
    "defaults": [],
    "Tangent = Exact": ["--set", "Nonlinear Solver/Tangent=Exact"],
    "Tangent = Projected": ["--set", "Nonlinear Solver/Tangent=Projected"],
    "Line Search = Full Step": ["--set", "Nonlinear Solver/Line Search=Full Step"],
    "no step control": ["--set", "Time Integration/Maximum Step Halvings=0"],
}


def run(hooke, ranks, case, extra, out):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = ["mpirun", "--oversubscribe", "-np", str(ranks), hooke,
           os.path.join(ROOT, "tests", "hard", case, "scene.xml"), "--output-dir", out] + extra
    code = subprocess.run(cmd, capture_output=True, env=env).returncode
    summary = json.load(open(os.path.join(out, "summary.json")))
    steps = summary["steps"]
    done = sum(1 for s in steps if s["converged"])
    newton = [s["newton_iterations"] for s in steps]
    return {
        "ok": code == 0,
        "steps": f"{done}/{len(steps) if code == 0 else '…'}",
        "newton": f"{sum(newton) / max(1, len(newton)):.2f} / {max(newton) if newton else 0}",
        "retries": sum(s["projected_tangent_retries"] for s in steps),
        "backtracks": sum(s["line_search_backtracks"] for s in steps),
        "rejected": sum(s["rejected_solves"] for s in steps),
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
             "projected retries | backtracks | rejected solves | wall s |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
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
                                 f"{r['retries']} | {r['backtracks']} | {r['rejected']} | "
                                 f"{r['wall']:.2f} |")
                    print(lines[-1], flush=True)
    table = "\n".join(lines)
    if args.no_docs:
        return
    docs = os.path.join(ROOT, "docs", "robustness.md")
    text = open(docs).read()
    start, end = "<!-- robustness table start -->", "<!-- robustness table end -->"
    a, b = text.index(start) + len(start), text.index(end)
    open(docs, "w").write(text[:a] + "\n" + table + "\n" + text[b:])


if __name__ == "__main__":
    main()
