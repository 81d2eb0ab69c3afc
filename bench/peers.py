#!/usr/bin/env python3
"""Hooke against PETSc and Eigen on their own lattice: runs ../shared/peers/compare.sh for each
lattice size and time step (a multiple of the explicit limit), then writes the section "Against
PETSc and Eigen" of docs/performance.md, its data (docs/performance/peers.json) and a plot of
seconds per step against dt / dt_explicit for every program (docs/performance/peers.png).

Every figure is from one compare.sh run, in which all programs ran one after another on the
same lattice: compare ratios within a run, not seconds across runs (a shared machine).

    python3 bench/peers.py                                  # 30^3 and 50^3 at 10x, 100x, 1000x
    python3 bench/peers.py --sizes 30 --factors 10 100     # a part of it
    python3 bench/peers.py --sizes 50 --keep               # a part, the data's other runs kept
    python3 bench/peers.py --from-json docs/performance/peers.json   # re-render only
Needs the peers' build dependencies (petsc-dev, libeigen3-dev, libsuitesparse-dev; see
../shared/peers/README.md) and a built hooke (build/bin/hooke).
"""
import argparse
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(REPO, "tests", "tools"))
from hooke_tools import (read_json, read_rows, read_summary, read_text, splice,  # noqa: E402
                         write_file, write_json)

PEERS = os.path.join(os.path.dirname(REPO), "shared", "peers")
DOC = os.path.join(REPO, "docs", "performance.md")
BEGIN, END = "<!-- peers: begin (bench/peers.py) -->", "<!-- peers: end -->"
TARGET = 0.8  # Hooke's default at most this times the fastest peer's s/step
DEFAULT = "hooke-np{}-sgs"  # compare.sh's label of Hooke run without a --linear-solver file
STEPS = {30: 3, 50: 2}


def read_xyz(path):
    """positions.txt's coordinates, flat."""
    return [float(v) for row in read_rows(path) for v in row[:3]]


def read_run(run_dir):
    """Rows of one compare.sh run: label, ranks, program, s/step, Newton, CG/Newton, RSS, dx."""
    rows = []
    with open(os.path.join(run_dir, "runs.tsv")) as f:
        for line in f:
            label, ranks, program, d, rc = line.rstrip("\n").split("\t")
            rows.append(dict(label=label, ranks=int(ranks), program=program, rc=int(rc),
                             dir=os.path.join(run_dir, d)))
    ref = read_xyz(os.path.join(run_dir, "out", DEFAULT.format(1), "positions.txt"))
    size = math.sqrt(sum((max(ref[a::3]) - min(ref[a::3])) ** 2 for a in range(3)))
    implicit_steps = None
    out = []
    for r in rows:
        wall, rss = (float(v) for v in read_text(os.path.join(r["dir"], "time.txt")).split()[-2:])
        row = dict(label=r["label"], ranks=r["ranks"], program=r["program"], ok=r["rc"] == 0,
                   rss_mib=rss / 1024, wall=wall)
        try:
            s = read_summary(r["dir"])
        except (OSError, ValueError):
            row["ok"] = False
            out.append(row)
            continue
        if r["program"] == "hooke":
            t = s["totals"]
            implicit_steps = implicit_steps or t["steps"]
            row.update(step_s=t["wall_seconds"]["steps"] / t["steps"],
                       newton=t["newton_iterations"] / t["steps"],
                       cg=t["linear_iterations"] / max(1, t["newton_iterations"]),
                       setup_s=s["setup_seconds"])
            row["ok"] = row["ok"] and s.get("status") == "completed"
        elif "explicit" in s.get("solver", ""):
            row.update(step_s=s["step_seconds"] / (implicit_steps or 1), explicit=True)
        else:
            n = len(s["steps"])
            row.update(step_s=s["step_seconds"] / n, newton=s["newton_iterations"] / n,
                       cg=s["linear_iterations"] / max(1, s["newton_iterations"]),
                       setup_s=s["setup_seconds"])
        try:
            x = read_xyz(os.path.join(r["dir"], "positions.txt"))
            row["dx"] = max(abs(a - b) for a, b in zip(x, ref)) / size
        except (OSError, ValueError):
            pass
        out.append(row)
    return out


def verdicts(rows):
    """Per rank count: Hooke's default against the fastest implicit peer, and PETSc's memory."""
    result = []
    for ranks in sorted({r["ranks"] for r in rows}):
        mine = next((r for r in rows if r["label"] == DEFAULT.format(ranks)), None)
        peers = [r for r in rows if r["ranks"] == ranks and r["program"] != "hooke"
                 and not r.get("explicit") and r.get("ok") and "step_s" in r]
        petsc = [r for r in peers if r["program"] == "petsc"]
        if not mine or not peers or "step_s" not in mine:
            continue
        best = min(peers, key=lambda r: r["step_s"])
        result.append(dict(ranks=ranks, hooke_s=mine["step_s"], best=best["label"],
                           best_s=best["step_s"], ratio=mine["step_s"] / best["step_s"],
                           met=mine["step_s"] <= TARGET * best["step_s"],
                           hooke_rss=mine["rss_mib"],
                           petsc_rss=min(r["rss_mib"] for r in petsc) if petsc else None,
                           dx=mine.get("dx")))
    return result


def run(sizes, factors, run_root):
    env = dict(os.environ, EXTRA="1", NP2="1", EXPLICIT="0.9",
               HOOKE=os.path.join(REPO, "build", "bin", "hooke"))
    results = []
    for n in sizes:
        for f in factors:
            run_dir = os.path.join(run_root, "n%d-dt%gx" % (n, f))
            print("peers: %d^3 at %gx" % (n, f), file=sys.stderr, flush=True)
            subprocess.run(["bash", os.path.join(PEERS, "compare.sh"), str(n), "%gx" % f,
                            str(STEPS.get(n, 2))], cwd=REPO, check=True,
                           env=dict(env, RUN_DIR=run_dir), stdout=subprocess.DEVNULL)
            load = read_text(os.path.join(run_dir, "load-before.txt")).strip()
            results.append(dict(size=n, factor=f, load=re.sub(r".*load", "load", load),
                                rows=read_run(run_dir)))
    return results


def table(results):
    lines = ["| lattice | dt / dt_explicit | ranks | Hooke default s/step | fastest peer "
             "| its s/step | ratio | ≤ %.1f? | Hooke RSS MiB | PETSc RSS MiB (least) |" % TARGET,
             "|---|---|---|---|---|---|---|---|---|---|"]
    for res in results:
        for v in verdicts(res["rows"]):
            lines.append("| %d³ | %g | %d | %.3f | %s | %.3f | %.2f | %s | %.0f | %s |" % (
                res["size"], res["factor"], v["ranks"], v["hooke_s"], v["best"], v["best_s"],
                v["ratio"], "yes" if v["met"] else "**no**", v["hooke_rss"],
                "%.0f" % v["petsc_rss"] if v["petsc_rss"] else ""))
    return "\n".join(lines)


def detail(res):
    lines = ["| run | ranks | s/step | Newton/step | CG/Newton | max dx / size | RSS MiB |",
             "|---|---|---|---|---|---|---|"]
    for r in res["rows"]:
        f = lambda k, fmt: fmt % r[k] if k in r else ""  # noqa: E731
        lines.append("| %s | %d | %s | %s | %s | %s | %.0f |" % (
            r["label"], r["ranks"], f("step_s", "%.3f") if r["ok"] else "failed",
            f("newton", "%.2f"), f("cg", "%.1f"), f("dx", "%.1e"), r["rss_mib"]))
    return "\n".join(lines)


def plot(results, path):
    from plotting import plt, save
    sizes = sorted({r["size"] for r in results})
    fig, axes = plt.subplots(len(sizes), 2, figsize=(11, 4 * len(sizes)), squeeze=False)
    for i, n in enumerate(sizes):
        for j, ranks in enumerate((1, 2)):
            ax = axes[i][j]
            series = {}
            for res in (r for r in results if r["size"] == n):
                for row in res["rows"]:
                    if row["ranks"] == ranks and row.get("ok") and "step_s" in row:
                        series.setdefault(row["label"], []).append((res["factor"], row["step_s"]))
            for label, pts in sorted(series.items()):
                pts.sort()
                # Line style by program, so that the colours may repeat.
                dash = {"hooke": "-", "petsc": "--", "eigen": ":"}[label.split("-")[0]]
                style = dict(lw=3, color="black") if label == DEFAULT.format(ranks) else dict(lw=1)
                ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o" + dash, label=label,
                          **style)
            ax.set_title("%d³ lattice, %d rank%s (Hooke's default: black)" % (
                n, ranks, "s" if ranks > 1 else ""))
            ax.set_xlabel("dt / dt_explicit")
            ax.set_ylabel("seconds per step")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    save(fig, os.path.dirname(path), os.path.basename(path))


def write_doc(results, doc, plots):
    """The section in `doc` (from docs/performance.md when `doc` does not exist yet), its plot in
    the folder `plots`."""
    os.makedirs(plots, exist_ok=True)
    plot(results, os.path.join(plots, "peers.png"))
    body = [BEGIN, "",
            "Measured by `python3 bench/peers.py` (data: `docs/performance/peers.json`).",
            "Each row is one `../shared/peers/compare.sh SIZE DT STEPS` run, every program one "
            "after another on the same lattice; the fastest peer is the fastest implicit "
            "configuration of that run on the same rank count (PETSc SNES + KSPCG with Jacobi, "
            "SOR, GAMG, ICC, Eisenstat–Walker; Eigen CG and CHOLMOD). Target: Hooke's default "
            "at most %.1f× its seconds per step." % TARGET, "", table(results), "",
            "![s/step against dt](performance/peers.png)", ""]
    for res in results:
        body += ["<details><summary>%d³ at %g× (%s)</summary>" % (res["size"], res["factor"],
                                                                  res["load"]), "",
                 detail(res), "", "</details>", ""]
    body.append(END)
    text = read_text(doc if os.path.exists(doc) else DOC)
    if BEGIN in text:
        text = splice(text, BEGIN, END, "\n".join(body[1:-1]))  # body holds the markers
    else:
        text = text.rstrip("\n") + "\n\n## Against PETSc and Eigen\n\n" + "\n".join(body) + "\n"
    write_file(doc, text)
    rows = sum(len(verdicts(r["rows"])) for r in results)
    if rows == 0 or text.count("| %d³ |" % results[0]["size"]) == 0:
        raise SystemExit("peers: no verdicts in the data")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[30, 50])
    parser.add_argument("--factors", type=float, nargs="+", default=[10, 100, 1000])
    parser.add_argument("--runs", default=os.path.join(REPO, "peer-runs", "bench"))
    parser.add_argument("--json", default=os.path.join(REPO, "docs", "performance", "peers.json"))
    parser.add_argument("--from-json", help="re-render the doc from this data, run nothing")
    parser.add_argument("--keep", action="store_true",
                        help="keep the data file's runs of the lattices and time steps not run "
                        "now (each is still one compare.sh run)")
    parser.add_argument("--out", help="write performance.md and performance/peers.png here "
                        "instead of into docs/ (the tests)")
    args = parser.parse_args()
    if args.from_json:
        results = read_json(args.from_json)
    else:
        results = run(args.sizes, args.factors, args.runs)
        if args.keep and os.path.exists(args.json):
            done = {(r["size"], r["factor"]) for r in results}
            results = sorted([r for r in read_json(args.json)
                              if (r["size"], r["factor"]) not in done] + results,
                             key=lambda r: (r["size"], r["factor"]))
        os.makedirs(os.path.dirname(args.json), exist_ok=True)
        write_json(args.json, results, indent=1)
    docs = args.out or os.path.join(REPO, "docs")
    write_doc(results, os.path.join(docs, "performance.md"), os.path.join(docs, "performance"))
    print(table(results))


if __name__ == "__main__":
    main()
