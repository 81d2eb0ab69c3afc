#!/usr/bin/env python3
"""What accuracy costs in time: a work-precision study on three scenes, one command.

    python3 bench/accuracy.py [--hooke build/bin/hooke] [--repeats 3] [--quick]

Scenes: two nodes and a spring (one normal mode, exact solution), a hanging chain swinging
under gravity, and a stiff jittered 3-D lattice. Sweeps: backward Euler and BDF2 over six
time steps; Velocity Verlet (explicit) at four fractions of its stability limit; adaptive BE
and BDF2 over four tolerances; Newton relative tolerance 1e-4 ... 1e-12;
CG tolerance 1e-2 ... 1e-10; the preconditioners. Every run's error is measured against the
exact solution or a reference run (BDF2 at the finest swept dt / 16, tolerances 1e-12); its
cost is the median wall time of the time steps over the repeats (setup excluded), with Newton
and CG iterations. Writes docs/accuracy/accuracy.csv, the PNG plots in docs/accuracy/ and
docs/accuracy.md (tables and the conclusions the numbers support). --quick: a smoke run that
exercises every sweep on short runs and writes to a scratch folder instead.
"""
import argparse
import csv
import math
import os
import re
import statistics
import sys
import tempfile

from plotting import plt, save, style

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "tools"))
from hooke_tools import (mpi_env, need, read_summary, read_text, run,  # noqa: E402
                         write_file)

np = need("numpy")
PRESETS = os.path.join(ROOT, "xml-params", "linear-solver")

# The two-node mode: stretch y(t) = Y0 cos(w t) + (V0 / w) sin(w t), w^2 = 2 S / m.
MASS, STIFF, REST, Y0, V0 = 0.5, 20.0, 1.0, 0.1, 0.4
OMEGA = math.sqrt(2 * STIFF / MASS)

SCENES = {
    "two-node": dict(
        title="two nodes, one spring (exact)", T=1.0, dt0=0.01,
        files={"two.vertex": f"2\n0 0 0\n{REST + Y0!r} 0 0\n",
               "two.spring": f"1\n0 1 {STIFF!r} {REST!r}\n",
               "two.velocity": f"2\n{-V0 / 2!r} 0 0\n{V0 / 2!r} 0 0\n"},
        scene="""<Parameter name="Vertex File" type="string" value="two.vertex"/>
    <Parameter name="Spring File" type="string" value="two.spring"/>
    <Parameter name="Velocity File" type="string" value="two.velocity"/>
    <Parameter name="Node Mass" type="double" value="0.5"/>"""),
    "chain": dict(
        title="hanging chain under gravity (20 nodes)", T=0.5, dt0=0.004, files={},
        scene="""<ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Chain"/>
      <Parameter name="Nodes X" type="int" value="20"/>
      <Parameter name="Spacing" type="double" value="0.05"/>
      <Parameter name="Stiffness" type="double" value="5000"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.02"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Pinned Nodes">
        <Parameter name="Nodes" type="Array(int)" value="{0}"/>
      </ParameterList>
    </ParameterList>"""),
    "lattice": dict(
        title="stiff jittered 3-D lattice (6x6x6, diagonals)", T=0.005, dt0=1.25e-4, files={},
        scene="""<ParameterList name="Generator">
      <Parameter name="Nodes X" type="int" value="6"/>
      <Parameter name="Nodes Y" type="int" value="6"/>
      <Parameter name="Nodes Z" type="int" value="6"/>
      <Parameter name="Spacing" type="double" value="0.02"/>
      <Parameter name="Stiffness" type="double" value="3000"/>
      <Parameter name="Diagonal Stiffness" type="double" value="1500"/>
      <Parameter name="Position Jitter" type="double" value="0.05"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.001"/>"""),
}
DT_FACTORS = [4, 2, 1, 0.5, 0.25, 0.125]
ADAPTIVE_TOLS = [1e-2, 1e-3, 1e-4, 1e-5]
NEWTON_TOLS = [1e-4, 1e-6, 1e-8, 1e-10, 1e-12]
CG_TOLS = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10]
PRECONDITIONERS = ["block-sgs", "jacobi", "chebyshev", "sgs", "riluk", "muelu"]
FORCING = ["Eisenstat-Walker", "Constant"]  # Nonlinear Solver/Forcing Term
METHODS = {"BE": "Backward Euler", "BDF2": "BDF2"}
# The explicit method, swept at fractions of the stability limit Hooke estimates and reports
# (a Time Step above it is refused): the price of accuracy where no solve is needed.
EXPLICIT = {"VV": "Velocity Verlet"}
LIMIT_FRACTIONS = [0.9, 0.45, 0.225, 0.1125]


class Runner:
    def __init__(self, hooke, work, repeats):
        self.hooke, self.work, self.repeats = hooke, work, repeats
        self.count = 0
        self.env = mpi_env()

    def scene_file(self, name):
        folder = os.path.join(self.work, name)
        path = os.path.join(folder, "scene.xml")
        if not os.path.exists(path):
            os.makedirs(folder, exist_ok=True)
            for f, text in SCENES[name]["files"].items():
                write_file(os.path.join(folder, f), text)
            write_file(path, f"""<ParameterList name="Hooke">
  <ParameterList name="Scene">
    {SCENES[name]["scene"]}
  </ParameterList>
</ParameterList>
""")
        return path

    def solver_file(self, preconditioner, cg_tol):
        path = os.path.join(self.work, f"{preconditioner}-{cg_tol:g}.xml")
        if not os.path.exists(path):
            text = read_text(os.path.join(PRESETS, f"cg-{preconditioner}.xml"))
            text = re.sub(r'(name="Convergence Tolerance" type="double" value=")[^"]*"',
                          rf'\g<1>{cg_tol!r}"', text)
            write_file(path, text)
        return path

    def run(self, name, method, dt, steps, newton_tol=1e-10, cg_tol=1e-10,
            preconditioner="block-sgs", adaptive=None, repeats=None, forcing=None):
        """Median stepping seconds over the repeats, with the first repeat's results."""
        out = os.path.join(self.work, "out")
        sets = {"Time Integration/Method": {**METHODS, **EXPLICIT}[method],
                "Time Integration/Time Step": repr(dt),
                "Time Integration/Number of Steps": str(steps),
                "Nonlinear Solver/Relative Tolerance": repr(newton_tol),
                "Output/Progress Every": "-1", "Output/VTK Every": "0"}
        if adaptive:
            sets["Time Integration/Adaptive/Tolerance"] = repr(adaptive)
        if forcing:
            sets["Nonlinear Solver/Forcing Term"] = forcing
        cmd = [self.hooke, self.scene_file(name), "--output-dir", out,
               "--linear-solver", self.solver_file(preconditioner, cg_tol)]
        for k, v in sets.items():
            cmd += ["--set", f"{k}={v}"]
        seconds, result = [], None
        for _ in range(repeats or self.repeats):
            done = run(cmd, env=self.env)
            self.count += 1
            if done.returncode != 0:
                raise SystemExit(f"{' '.join(cmd)}: exit {done.returncode}\n{done.stderr}")
            summary = read_summary(out)
            seconds.append(summary["totals"]["wall_seconds"]["steps"])
            if result is None:
                x = np.loadtxt(os.path.join(out, "positions.txt")).reshape(-1, 3)
                result = dict(x=x, summary=summary)
        result["seconds"] = statistics.median(seconds)
        return result


def energies(summary):
    def total(inv):
        return inv["kinetic_energy"] + inv["potential_energy"]

    steps = summary["steps"]
    kinetic = [summary["initial"]["kinetic_energy"]] + [s["invariants"]["kinetic_energy"]
                                                        for s in steps]
    return total(summary["initial"]), [total(s["invariants"]) for s in steps], max(kinetic)


def exact_two_node(x0, T):
    y = Y0 * math.cos(OMEGA * T) + V0 / OMEGA * math.sin(OMEGA * T)
    c = 0.5 * (x0[0, 0] + x0[1, 0])
    x = np.zeros_like(x0)
    x[0, 0], x[1, 0] = c - (REST + y) / 2, c + (REST + y) / 2
    return x


def study(runner, quick):
    rows = []
    energy_decay = []
    for name, sc in SCENES.items():
        T = sc["T"] * (0.2 if quick else 1.0)
        dt0 = sc["dt0"]
        factors = DT_FACTORS[1:4] if quick else DT_FACTORS
        x0 = runner.run(name, "BE", dt0, 0, repeats=1)["x"]
        size = float(np.linalg.norm(x0.max(axis=0) - x0.min(axis=0)))
        finest = dt0 * min(factors)
        if name == "two-node":
            reference, kmax = exact_two_node(x0, T), Y0 ** 2 * STIFF / 2 + MASS * V0 ** 2 / 4
        else:
            dt_ref = finest / 16
            ref = runner.run(name, "BDF2", dt_ref, round(T / dt_ref), newton_tol=1e-12,
                             cg_tol=1e-12, repeats=1)
            reference, kmax = ref["x"], energies(ref["summary"])[2]
        print(f"{name}: size {size:.3g}, reference ready ({runner.count} runs so far)", flush=True)

        def record(sweep, method, dt, result, **extra):
            s = result["summary"]
            e0, e, _ = energies(s)
            steps = s["steps"]
            newton = sum(st["newton_iterations"] for st in steps)
            cg = sum(sum(st["linear_iterations"]) for st in steps)
            wall = s["totals"]["wall_seconds"]
            row = dict(scene=name, sweep=sweep, method=method, dt=dt,
                       adaptive_tol=extra.get("adaptive", ""),
                       newton_tol=extra.get("newton_tol", 1e-10),
                       cg_tol=extra.get("cg_tol", 1e-10),
                       preconditioner=extra.get("preconditioner", "block-sgs"),
                       forcing=extra.get("forcing", "Eisenstat-Walker"),
                       steps=len(steps),
                       error=float(np.max(np.linalg.norm(result["x"] - reference, axis=1))) / size,
                       energy_error=abs(e[-1] - e0) / kmax if steps else 0.0,
                       max_error_estimate=max((st["error_estimate"] for st in steps), default=0),
                       rejected=sum(st["error_rejections"] for st in steps),
                       seconds=result["seconds"],
                       assembly_share=wall["assembly"] / wall["steps"],
                       linear_share=wall["linear_solve"] / wall["steps"],
                       newton_per_step=newton / max(1, len(steps)),
                       cg_per_newton=cg / max(1, newton))
            rows.append(row)
            if name == "two-node" and sweep == "dt" and steps:
                energy_decay.append(dict(method=method, omega_dt=OMEGA * dt,
                                         per_step=(e[-1] / e0) ** (1 / len(steps)),
                                         first=e[0] / e0))
            return row

        for method in METHODS:
            for f in factors:
                dt = dt0 * f
                record("dt", method, dt, runner.run(name, method, dt, round(T / dt)))
            for tol in ADAPTIVE_TOLS[:2] if quick else ADAPTIVE_TOLS:
                record("adaptive", method, dt0,
                       runner.run(name, method, dt0, round(T / dt0), adaptive=tol), adaptive=tol)
        # The probe takes no step: it only asks Hooke for Velocity Verlet's stability limit.
        limit = runner.run(name, "VV", 1e-12, 0, repeats=1)["summary"]["stability_limit"]
        for fraction in LIMIT_FRACTIONS[:2] if quick else LIMIT_FRACTIONS:
            steps = math.ceil(T / (fraction * limit))  # whole steps that land on T
            row = record("explicit", "VV", T / steps, runner.run(name, "VV", T / steps, steps))
            row["stability_limit"] = limit
            row["dt_over_limit"] = T / steps / limit
        steps0 = round(T / dt0)
        for tol in NEWTON_TOLS[::2] if quick else NEWTON_TOLS:
            record("newton", "BDF2", dt0, runner.run(name, "BDF2", dt0, steps0, newton_tol=tol,
                                                     cg_tol=min(1e-10, tol)), newton_tol=tol,
                   cg_tol=min(1e-10, tol))
        for tol in CG_TOLS[::2] if quick else CG_TOLS:
            record("cg", "BDF2", dt0, runner.run(name, "BDF2", dt0, steps0, cg_tol=tol),
                   cg_tol=tol)
        for pc in PRECONDITIONERS:
            record("preconditioner", "BDF2", dt0,
                   runner.run(name, "BDF2", dt0, steps0, preconditioner=pc), preconditioner=pc)
        answers = {}
        for forcing in FORCING:
            result = runner.run(name, "BDF2", dt0, steps0, forcing=forcing)
            answers[forcing] = result["x"]
            row = record("forcing", "BDF2", dt0, result, forcing=forcing)
            row["vs_constant"] = None
        for row in select(rows, scene=name, sweep="forcing"):
            row["vs_constant"] = float(np.max(np.linalg.norm(
                answers[row["forcing"]] - answers["Constant"], axis=1))) / size
        print(f"{name}: done ({runner.count} runs so far)", flush=True)
    return rows, energy_decay


def select(rows, **match):
    return [r for r in rows if all(r[k] == v for k, v in match.items())]


def slope(points):
    """Least-squares slope of log(error) against log(dt)."""
    xs = np.log([p["dt"] for p in points])
    ys = np.log([p["error"] for p in points])
    return float(np.polyfit(xs, ys, 1)[0])


def cost_at(points, target, key="seconds"):
    """Interpolated in log-log along a sweep ordered by error: (cost, dt) reaching `target`,
    or None when the sweep does not reach it."""
    pts = sorted(points, key=lambda p: -p["error"])
    for a, b in zip(pts, pts[1:]):
        if a["error"] >= target >= b["error"]:
            w = ((math.log(target) - math.log(a["error"]))
                 / (math.log(b["error"]) - math.log(a["error"])))

            def lerp(u, v):
                return math.exp(math.log(u) + w * (math.log(v) - math.log(u)))

            return lerp(a[key], b[key]), lerp(a["dt"], b["dt"])
    if pts and pts[-1]["error"] <= target and pts[0]["error"] <= target:
        return pts[0][key], pts[0]["dt"]
    return None


def plots(rows, decay, folder):
    names = list(SCENES)
    styles = {"BE": ("tab:blue", "o"), "BDF2": ("tab:red", "s")}

    fig, axes = plt.subplots(1, len(names), figsize=(5 * len(names), 4))
    for ax, name in zip(axes, names):
        for m, (c, mk) in styles.items():
            pts = select(rows, scene=name, sweep="dt", method=m)
            ax.loglog([p["seconds"] for p in pts], [p["error"] for p in pts], "-" + mk, color=c,
                      label=f"{m}, fixed dt")
            pts = select(rows, scene=name, sweep="adaptive", method=m)
            ax.loglog([p["seconds"] for p in pts], [p["error"] for p in pts], "--" + mk, color=c,
                      mfc="none", label=f"{m}, adaptive")
        pts = select(rows, scene=name, sweep="explicit")
        ax.loglog([p["seconds"] for p in pts], [p["error"] for p in pts], "-^", color="tab:green",
                  label="Velocity Verlet (explicit)")
        ax.set_title(SCENES[name]["title"], fontsize=9)
        style(ax, "wall time of the steps [s]", "error / network size", 7)
    save(fig, folder, "error-vs-time.png")

    fig, axes = plt.subplots(1, len(names), figsize=(5 * len(names), 4))
    for ax, name in zip(axes, names):
        for m, (c, mk) in styles.items():
            pts = select(rows, scene=name, sweep="dt", method=m)
            ax.loglog([p["dt"] for p in pts], [p["error"] for p in pts], "-" + mk, color=c,
                      label=f"{m} (slope {slope(pts):.2f})")
        pts = select(rows, scene=name, sweep="explicit")
        ax.loglog([p["dt"] for p in pts], [p["error"] for p in pts], "-^", color="tab:green",
                  label=f"Velocity Verlet (slope {slope(pts):.2f})")
        ax.axvline(pts[0]["stability_limit"], color="tab:green", ls=":", lw=1,
                   label="explicit stability limit")
        pts = select(rows, scene=name, sweep="dt", method="BE")
        dts = np.array([p["dt"] for p in pts])
        anchor = min(pts, key=lambda p: p["dt"])
        for order, ls in ((1, ":"), (2, "-.")):
            guide = anchor["error"] * (dts / anchor["dt"]) ** order * (0.5 if order == 2 else 2)
            ax.loglog(dts, guide, ls, color="gray", label=f"order {order}")
        ax.set_title(SCENES[name]["title"], fontsize=9)
        style(ax, "dt [s]", "error / network size", 7)
    save(fig, folder, "error-vs-dt.png")

    fig, ax = plt.subplots(figsize=(5.5, 4))
    wdt = np.logspace(math.log10(min(d["omega_dt"] for d in decay)) - 0.2,
                      math.log10(max(d["omega_dt"] for d in decay)) + 0.2, 100)
    ax.loglog(wdt, 1 - 1 / (1 + wdt ** 2), "k-", label="backward Euler, analytic 1 - 1/(1 + w²dt²)")
    for m, (c, mk) in styles.items():
        pts = [d for d in decay if d["method"] == m]
        ax.loglog([d["omega_dt"] for d in pts], [max(1e-16, 1 - d["per_step"]) for d in pts], mk,
                  color=c, label=f"{m}, measured (mean per step)")
    ax.set_xlabel("w dt")
    ax.set_ylabel("energy lost per step (fraction)")
    ax.set_title("two-node mode: numerical damping", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    save(fig, folder, "energy-decay.png")

    fig, axes = plt.subplots(2, len(names), figsize=(5 * len(names), 7))
    sweeps = (("newton", "newton_tol", "Newton relative tolerance"),
              ("cg", "cg_tol", "CG tolerance"))
    for row, (sweep, key, label) in enumerate(sweeps):
        for ax, name in zip(axes[row], names):
            pts = select(rows, scene=name, sweep=sweep)
            per = [p["seconds"] / p["steps"] * 1e3 for p in pts]
            a = [s * p["assembly_share"] for s, p in zip(per, pts)]
            lin = [s * p["linear_share"] for s, p in zip(per, pts)]
            rest = [s - u - v for s, u, v in zip(per, a, lin)]
            xs = np.arange(len(pts))
            ax.bar(xs, a, color="tab:green", label="assembly")
            ax.bar(xs, lin, bottom=a, color="tab:orange", label="linear solve")
            ax.bar(xs, rest, bottom=[u + v for u, v in zip(a, lin)], color="tab:gray", label="rest")
            for x, s, p in zip(xs, per, pts):
                ax.text(x, s, f"err {p['error']:.1e}\n{p['newton_per_step']:.1f} N/step",
                        ha="center", va="bottom", fontsize=7.5)
            ax.set_xticks(xs, [f"{p[key]:.0e}" for p in pts])
            ax.set_xlabel(label)
            ax.set_ylabel("ms per step")
            ax.set_ylim(0, max(per) * 1.45)
            ax.set_title(SCENES[name]["title"] + " (BDF2)", fontsize=10)
    # One legend for the six panels, above them.
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=3, fontsize=9, frameon=False)
    save(fig, folder, "cost-by-tolerance.png", top=0.94)


def explicit_finding(vv, bdf2):
    """Where Velocity Verlet stands against BDF2 on one scene, and from which dt implicit steps
    pay: the smallest BDF2 dt whose run is faster than the cheapest explicit one."""
    limit = vv[0]["stability_limit"]
    cheapest = max(vv, key=lambda p: p["dt"])
    text = (f"  Velocity Verlet (explicit): stability limit {limit:.3g} s (Hooke's estimate); "
            f"measured order {slope(vv):.2f}; at {cheapest['dt_over_limit']:.2f} of the limit it "
            f"reaches {cheapest['error']:.1e} in {cheapest['seconds']:.3g} s.")
    b = cost_at(bdf2, cheapest["error"])
    if b:
        faster = "Velocity Verlet" if cheapest["seconds"] < b[0] else "BDF2"
        ratio = max(b[0], cheapest["seconds"]) / min(b[0], cheapest["seconds"])
        text += (f" BDF2 reaches that error at dt ≈ {b[1]:.2g} in {b[0]:.3g} s: {faster} is "
                 f"{ratio:.1f}× as fast there.")
    else:
        text += " BDF2's fixed-dt sweep does not reach that error."
    paying = sorted((p for p in bdf2 if p["seconds"] < cheapest["seconds"]),
                    key=lambda p: p["dt"])
    if paying:
        p = paying[0]
        text += (f" Implicit steps pay from dt ≈ {p['dt']:.3g} = {p['dt'] / limit:.2g}× the "
                 f"explicit limit (BDF2 there: {p['seconds']:.3g} s, error {p['error']:.1e}), "
                 "for a user who can accept that error.")
    else:
        # Beyond the sweep: a step of BDF2 (its largest swept dt, the dearest per step) costs
        # so many explicit steps, so it pays from that many times the explicit step on.
        coarse = max(bdf2, key=lambda p: p["dt"])
        per_step = (coarse["seconds"] / coarse["steps"]) / (cheapest["seconds"] / cheapest["steps"])
        text += (f" No BDF2 run of the sweep is faster: a BDF2 step costs {per_step:.0f} "
                 f"Velocity Verlet steps here, so implicit steps pay only from dt ≈ "
                 f"{per_step * cheapest['dt']:.2g} ({per_step * cheapest['dt_over_limit']:.0f}× "
                 "the explicit limit) on, where the error there is acceptable.")
    return text


def markdown(rows, decay, repeats, runs):
    out = ["# What accuracy costs in time", "",
           "Generated by `python3 bench/accuracy.py` (build first: `scripts/setup.sh test` or "
           "`cmake --build build`); do not edit by hand. One rank, Debian's Trilinos (Kokkos "
           f"Serial). Times are medians over {repeats} repeats of the wall time of the time steps "
           "(setup excluded), all measured in one run on a shared 2-core machine: compare them "
           f"with each other, not with other machines. {runs} runs in all.", "",
           "Error = the largest node position error at the end, divided by the network's size "
           "(bounding-box diagonal), against the exact solution (two-node) or a reference run "
           "(BDF2 at the finest swept dt / 16, Newton and CG tolerances 1e-12). Energy error = "
           "|E(T) − E(0)| / max K (the exact motion conserves energy). Defaults unless the sweep "
           "says otherwise: Newton relative tolerance 1e-10, CG (Belos Pseudo Block CG) "
           "tolerance 1e-10 as the floor of Eisenstat–Walker forcing terms, Hooke's block "
           "Gauss–Seidel.", "",
           "![error against wall time](accuracy/error-vs-time.png)", "",
           "![error against dt](accuracy/error-vs-dt.png)", "",
           "![numerical damping](accuracy/energy-decay.png)", "",
           "![cost per step by tolerance](accuracy/cost-by-tolerance.png)", "",
           "## What the numbers say", ""]
    findings = []
    for name, sc in SCENES.items():
        be = select(rows, scene=name, sweep="dt", method="BE")
        bdf2 = select(rows, scene=name, sweep="dt", method="BDF2")
        line = (f"- **{sc['title']}**: measured order {slope(be):.2f} for backward Euler and "
                f"{slope(bdf2):.2f} for BDF2 over dt = {min(p['dt'] for p in be):.3g} … "
                f"{max(p['dt'] for p in be):.3g}.")
        # The smallest error both fixed-dt sweeps reach.
        reached = [t for t in (1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5)
                   if cost_at(be, t) and cost_at(bdf2, t)]
        if reached:
            target = reached[-1]
            a, b = cost_at(be, target), cost_at(bdf2, target)
            line += (f" For an error of {target:.0e}, backward Euler needs dt ≈ {a[1]:.2g} and "
                     f"{a[0]:.3g} s, BDF2 dt ≈ {b[1]:.2g} and {b[0]:.3g} s "
                     f"(BDF2 {a[0] / b[0]:.1f}× as fast).")
        else:
            line += (" No error is reached by both: BE's smallest is "
                     f"{min(p['error'] for p in be):.1e}, BDF2's "
                     f"{min(p['error'] for p in bdf2):.1e}.")
        for m in METHODS:
            ad = select(rows, scene=name, sweep="adaptive", method=m)
            fixed = select(rows, scene=name, sweep="dt", method=m)
            ratios = [(p, cost_at(fixed, p["error"])) for p in ad]
            ratios = [(p, c[0] / p["seconds"]) for p, c in ratios if c]
            if ratios:
                best = max(ratios, key=lambda t: t[1])
                line += (f" Adaptive {m} at tolerance {best[0]['adaptive_tol']:.0e} reaches "
                         f"{best[0]['error']:.1e} in {best[0]['steps']} steps, "
                         f"{best[1]:.2f}× the speed of fixed-dt {m} at that error.")
        findings.append(line)
        findings.append(explicit_finding(select(rows, scene=name, sweep="explicit"), bdf2))
        nt = select(rows, scene=name, sweep="newton")
        tight = min(nt, key=lambda p: p["newton_tol"])
        enough = [p for p in nt if abs(p["error"] - tight["error"]) <= 0.01 * tight["error"]]
        if enough:
            loose = max(enough, key=lambda p: p["newton_tol"])
            loosest = max(nt, key=lambda p: p["newton_tol"])
            text = (f"  Newton tolerance {loose['newton_tol']:.0e} is the loosest that gives the "
                    "error of 1e-12 (within 1 %), and runs "
                    f"{tight['seconds'] / loose['seconds']:.2f}× as fast "
                    f"({loose['newton_per_step']:.1f} against {tight['newton_per_step']:.1f} "
                    "Newton iterations a step)")
            if loose is not loosest:
                text += (f"; looser, Newton's error shows in the result (1e-4: error "
                         f"{loosest['error']:.1e} against {tight['error']:.1e})")
            findings.append(text + ".")
        cg = select(rows, scene=name, sweep="cg")
        tight = min(cg, key=lambda p: p["cg_tol"])
        fastest = min(cg, key=lambda p: p["seconds"])
        findings.append(
            f"  CG tolerance: the fastest is {fastest['cg_tol']:.0e} "
            f"({tight['seconds'] / fastest['seconds']:.2f}× as fast as 1e-10, "
            f"{fastest['newton_per_step']:.1f} Newton iterations a step against "
            f"{tight['newton_per_step']:.1f}, error {fastest['error']:.2e} against "
            f"{tight['error']:.2e}): Newton's tolerance, not CG's, sets the accuracy.")
        pcs = select(rows, scene=name, sweep="preconditioner")
        best = min(pcs, key=lambda p: p["seconds"])
        findings.append(
            "  Preconditioners (time; CG iterations per Newton iteration): " +
            ", ".join(f"{p['preconditioner']} {p['seconds'] / best['seconds']:.2f}× "
                      f"({p['cg_per_newton']:.1f})" for p in pcs)
            + f"; {best['preconditioner']} is fastest.")
        fts = {p["forcing"]: p for p in select(rows, scene=name, sweep="forcing")}
        if len(fts) == 2:
            ew, const = fts["Eisenstat-Walker"], fts["Constant"]
            findings.append(
                f"  Forcing terms: Eisenstat–Walker (the default) runs "
                f"{const['seconds'] / ew['seconds']:.2f}× as fast as Constant "
                f"({ew['newton_per_step'] * ew['cg_per_newton']:.1f} against "
                f"{const['newton_per_step'] * const['cg_per_newton']:.1f} CG iterations a step, "
                f"{ew['newton_per_step']:.1f} against {const['newton_per_step']:.1f} Newton); "
                f"error {ew['error']:.2e} against {const['error']:.2e}, and the two answers "
                f"differ by {ew['vs_constant']:.1e} of the size: the answer does not change.")
    be = [d for d in decay if d["method"] == "BE"]
    if be:
        worst = max(abs(d["first"] - 1 / (1 + d["omega_dt"] ** 2)) for d in be)
        findings.append(
            "- **Numerical damping** (two-node mode): backward Euler loses exactly the analytic "
            f"fraction 1 − 1/(1 + ω²dt²) of the energy each step (largest deviation {worst:.1e}); "
            f"at ω dt = {max(d['omega_dt'] for d in be):.2f} that is "
            f"{100 * (1 - 1 / (1 + max(d['omega_dt'] for d in be) ** 2)):.1f} % a step. BDF2 loses "
            "far less (fourth order in ω dt), which is why it keeps undamped modes alive.")
    out += findings + [""]

    def table(title, header, keys, pts):
        lines = [f"### {title}", "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        for p in pts:
            lines.append("| " + " | ".join(fmt(p, k) for k in keys) + " |")
        return lines + [""]

    def fmt(p, k):
        if k == "ms_per_step":
            return f"{1e3 * p['seconds'] / max(1, p['steps']):.3g}"
        v = p[k]
        if k in ("steps", "rejected"):
            return str(v)
        if k in ("newton_per_step", "cg_per_newton"):
            return f"{v:.1f}"
        if k == "seconds":
            return f"{v:.3g}"
        return f"{v:.3g}" if isinstance(v, float) else str(v)

    for name, sc in SCENES.items():
        out += [f"## {sc['title']}", ""]
        base = ["steps", "error", "energy_error", "seconds", "ms_per_step", "newton_per_step",
                "cg_per_newton"]
        head = ["steps", "error", "energy error", "time [s]", "ms/step", "Newton/step", "CG/Newton"]
        out += table("Fixed dt", ["method", "dt"] + head, ["method", "dt"] + base,
                     select(rows, scene=name, sweep="dt"))
        out += table("Velocity Verlet (explicit)", ["dt", "dt / limit"] + head,
                     ["dt", "dt_over_limit"] + base, select(rows, scene=name, sweep="explicit"))
        out += table("Adaptive", ["method", "tolerance", "largest estimate", "rejected"] + head,
                     ["method", "adaptive_tol", "max_error_estimate", "rejected"] + base,
                     select(rows, scene=name, sweep="adaptive"))
        out += table("Newton tolerance (BDF2)", ["Newton tol", "CG tol"] + head,
                     ["newton_tol", "cg_tol"] + base, select(rows, scene=name, sweep="newton"))
        out += table("CG tolerance (BDF2)", ["CG tol"] + head, ["cg_tol"] + base,
                     select(rows, scene=name, sweep="cg"))
        out += table("Preconditioner (BDF2)", ["preconditioner"] + head, ["preconditioner"] + base,
                     select(rows, scene=name, sweep="preconditioner"))
        out += table("Forcing term (BDF2)", ["forcing term", "answer vs Constant"] + head,
                     ["forcing", "vs_constant"] + base, select(rows, scene=name, sweep="forcing"))
    return "\n".join(out)


def check(rows, decay):
    """What must hold whatever the machine: every sweep ran and converged, and backward Euler
    damps the two-node mode by exactly 1 / (1 + w^2 dt^2) a step."""
    for sweep in ("dt", "explicit", "adaptive", "newton", "cg", "preconditioner", "forcing"):
        for name in SCENES:
            if not select(rows, scene=name, sweep=sweep):
                raise SystemExit(f"accuracy: no '{sweep}' runs on {name}")
    for d in decay:
        if d["method"] == "BE" and abs(d["first"] - 1 / (1 + d["omega_dt"] ** 2)) > 1e-6:
            raise SystemExit(f"accuracy: BE energy ratio {d['first']} at w dt = {d['omega_dt']}")
    for r in select(rows, sweep="adaptive"):
        if r["max_error_estimate"] > r["adaptive_tol"]:
            raise SystemExit(f"accuracy: adaptive run above its tolerance: {r}")
    for r in select(rows, sweep="forcing"):
        if r["vs_constant"] > 1e-8:
            raise SystemExit(f"accuracy: forcing term {r['forcing']} changed the answer: {r}")


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--hooke", default=os.path.join(ROOT, "build", "bin", "hooke"))
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--quick", action="store_true", help="smoke run into a scratch folder")
    p.add_argument("--out", help="where the CSV, plots and markdown go (default: docs/)")
    args = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="hooke-accuracy-") as work:
        scratch = os.path.join(work, "docs")
        docs = args.out or (scratch if args.quick else os.path.join(ROOT, "docs"))
        folder = os.path.join(docs, "accuracy")
        os.makedirs(folder, exist_ok=True)
        runner = Runner(args.hooke, work, 1 if args.quick else args.repeats)
        rows, decay = study(runner, args.quick)
        with open(os.path.join(folder, "accuracy.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(dict.fromkeys(k for r in rows for k in r)))
            w.writeheader()
            w.writerows(rows)
        plots(rows, decay, folder)
        text = markdown(rows, decay, runner.repeats, runner.count)
        check(rows, decay)
        write_file(os.path.join(docs, "accuracy.md"), text + "\n")
        print(text.split("## What the numbers say")[1].split("\n## ")[0])
        print(f"wrote {os.path.join(docs, 'accuracy.md')} and {folder}/")


if __name__ == "__main__":
    main()
