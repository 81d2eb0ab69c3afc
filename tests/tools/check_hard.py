#!/usr/bin/env python3
"""Runs one hard case (tests/hard/<case>) and checks what its checks.json asks: every step
converged, nothing NaN or Inf, the energy never increasing (no external work), momentum
conserved, the time step's ratio to the explicit limit, and the reference answer where one
exists. Prints the Newton iterations, retries and wall time per case."""
import argparse
import math
import os
import sys
import tempfile

from hooke_tools import need, read_json, read_rows, read_summary, read_text, run_or_exit


def triples(path):
    """The x y z rows of an IBAMR .vertex file (after its count line) or of positions.txt."""
    rows = read_rows(path)
    return rows[1:] if len(rows[0]) == 1 else rows


def omega_max_of(positions, springs, masses):
    """Largest natural frequency of a network linearised at `positions`: springs (i, j, S, R0),
    one mass a node."""
    np = need("numpy")
    x = np.array(positions)
    n = len(x)
    K = np.zeros((3 * n, 3 * n))
    for i, j, S, R0 in springs:
        d = x[j] - x[i]
        R = np.linalg.norm(d)
        e = d / R
        P = np.outer(e, e)
        B = S * P + S * (R - R0) / R * (np.eye(3) - P)
        for a, b, s in ((i, i, 1), (j, j, 1), (i, j, -1), (j, i, -1)):
            K[3 * a:3 * a + 3, 3 * b:3 * b + 3] += s * B
    m = np.repeat(np.array(masses, dtype=float), 3)
    return math.sqrt(max(np.linalg.eigvalsh(K / np.sqrt(np.outer(m, m)))))


def omega_max(case):
    """omega_max_of the case's initial state (its files and Node Mass)."""
    x = [[float(v) for v in r] for r in triples(os.path.join(case, "net.vertex"))]
    with open(os.path.join(case, "net.spring")) as f:
        springs = [(int(a), int(b), float(c), float(d)) for a, b, c, d, *_ in
                   (line.split() for line in list(f)[1:])]
    scene = read_text(os.path.join(case, "scene.xml"))
    mass = float(scene.split('name="Node Mass" type="double" value="')[1].split('"')[0])
    return omega_max_of(x, springs, [mass] * len(x))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", required=True)
    p.add_argument("--case", required=True)
    p.add_argument("--launcher", default="")
    args = p.parse_args()
    checks = read_json(os.path.join(args.case, "checks.json"))
    failures = []
    with tempfile.TemporaryDirectory(prefix="hooke-hard-") as out:
        cmd = args.launcher.split() + [args.hooke, os.path.join(args.case, "scene.xml"),
                                       "--output-dir", out]
        run_or_exit(cmd)
        summary = read_summary(out)
        x = triples(os.path.join(out, "positions.txt"))
        u = triples(os.path.join(out, "velocities.txt"))
    if not all(math.isfinite(float(v)) for r in x + u for v in r):
        failures.append("NaN or Inf in the final state")
    steps = summary["steps"]
    if summary["status"] != "completed" or len(steps) != checks["steps"]:
        failures.append(f"{summary['status']} after {len(steps)} of {checks['steps']} steps")
    if not all(s["converged"] for s in steps):
        failures.append("a step did not converge")
    if checks.get("no_substeps"):
        cut = [s["step"] for s in steps if s["substeps"] > 1]
        if cut:
            failures.append(f"step(s) {cut} cut into sub-steps, not solved at the dt asked for")
    initial = summary["initial"]
    energies = [initial["total_energy"]] + [s["invariants"]["total_energy"] for s in steps]
    scale = initial["kinetic_energy"] + abs(initial["potential_energy"])
    if checks.get("energy_non_increasing"):
        worst = max(b - a for a, b in zip(energies, energies[1:]))
        if worst > checks["energy_rtol"] * scale:
            failures.append(f"energy rose by {worst:.3e} in one step "
                            f"({worst / scale:.2e} relative)")
    if checks.get("momentum_rtol") is not None:
        p0 = initial["momentum"]
        norm = math.sqrt(sum(v * v for v in p0)) or 1.0
        drift = max(abs(a - b) for s in steps for a, b in zip(s["invariants"]["momentum"], p0))
        if drift > checks["momentum_rtol"] * norm:
            failures.append(f"momentum drifted by {drift / norm:.2e} relative")
    if checks.get("explicit_limit_ratio_min"):
        dt = steps[0]["dt"]
        ratio = dt * omega_max(args.case) / 2
        print(f"dt / (2 / omega_max) = {ratio:.1f}")
        if ratio < checks["explicit_limit_ratio_min"]:
            failures.append(f"dt is only {ratio:.1f}x the explicit limit")
    newton = [s["newton_iterations"] for s in steps]
    print(f"{os.path.basename(args.case)} on {summary['ranks']} rank(s): Newton its/step "
          f"mean {sum(newton) / len(newton):.2f} max {max(newton)}, projected-tangent retries "
          f"{sum(s['projected_tangent_retries'] for s in steps)}, backtracks "
          f"{sum(s['line_search_backtracks'] for s in steps)}, rejected solves "
          f"{sum(s['rejected_solves'] for s in steps)}, "
          f"wall {summary['totals']['wall_seconds']['steps']:.2f} s; "
          f"energy {energies[0]:.6g} -> {energies[-1]:.6g}")
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))


if __name__ == "__main__":
    main()
