#!/usr/bin/env python3
"""What a new user does first, checked as they would see it (issue 17):

  progress-pipe      stdout a pipe: one progress report a line, about ten, no carriage return
  progress-pty       stdout a terminal: one line updated in place (carriage return, then the
                     rest of the line cleared), closed before the final message starts
  progress-mpiexec   under mpiexec, whose ranks see a pseudo-terminal even when its own output
                     is a pipe: lines, as through a pipe
  continue-finished  a finished run continues from its final checkpoint to a later End Time and
                     ends bit-identical to a run that went there at once; its .pvd, steps.jsonl
                     and summary cover the whole history
  provenance         summary.json names the command line, the version and git revision, and
                     holds the whole parameter list, with the linear solver Hooke built
  set-array          --set gives an array parameter ({0, 0, -9.81}, {clamped}); a bad element is
                     named
  end-is-start       final.vertex, the run's end as an IBAMR .vertex file, starts another run
                     where the first ended
"""
import argparse
import json
import os
import pty
import re
import select
import subprocess
import sys
import tempfile

import hooke_tools
from hooke_tools import mpi_launcher, read_summary, read_text, read_triples

STEPS = 40  # the default scene's, 10 frames apart


def run(cmd, **kw):
    return hooke_tools.run(cmd, timeout=600, **kw)


def through_pty(cmd):
    """The bytes `cmd` writes to a terminal, and its exit code."""
    main, child = pty.openpty()
    proc = subprocess.Popen(cmd, stdout=child, stderr=child, stdin=subprocess.DEVNULL)
    os.close(child)
    out = b""
    while True:
        ready, _, _ = select.select([main], [], [], 600)
        if not ready:
            proc.kill()
            break
        try:
            chunk = os.read(main, 65536)
        except OSError:  # the child closed the terminal
            break
        if not chunk:
            break
        out += chunk
    os.close(main)
    return out.decode(errors="replace"), proc.wait(timeout=60)


def progress_lines(text):
    return [line for line in text.splitlines() if line.startswith("step ")]


def logged_lines(cmd):
    """Why `cmd`'s progress, read through a pipe, is not about ten whole lines; None if it is."""
    r = run(cmd)
    lines = progress_lines(r.stdout)
    if r.returncode != 0:
        return f"exit {r.returncode}"
    if "\r" in r.stdout or not 5 <= len(lines) <= 12:
        return f"{len(lines)} progress lines, carriage returns: {r.stdout.count(chr(13))}"
    return None


def check_progress_pipe(args, d):
    return logged_lines([args.hooke, "--output-dir", d])


def check_progress_pty(args, d):
    out, code = through_pty([args.hooke, "--output-dir", d])
    if code != 0:
        return f"exit {code}: {out[-300:]!r}"
    updates = out.count("\r")
    if updates < STEPS // 2 or "\x1b[K" not in out:
        return (f"{updates} in-place updates, line clearing "
                f"{'present' if chr(27) in out else 'absent'}")
    final = out.rfind("hooke: ")
    if final <= 0 or out[final - 1] != "\n":
        return f"the final message starts mid-line: {out[max(0, final - 80):final + 20]!r}"
    return None


def check_progress_mpiexec(args, d):
    return logged_lines(mpi_launcher(2, args.mpiexec, flag="-n") + [args.hooke, "--output-dir", d])


def check_continue_finished(args, d):
    dt = 0.005  # the default scene's Time Step
    half = os.path.join(d, "half")
    whole = os.path.join(d, "whole")
    end = f"Time Integration/End Time={STEPS * dt}"
    first = run([args.hooke, "--output-dir", half, "--set",
                 f"Time Integration/Number of Steps={STEPS // 2}"])
    if first.returncode != 0 or not os.path.exists(os.path.join(half, "checkpoint.hkp")):
        return f"first part: exit {first.returncode}, files {os.listdir(half)}"
    more = run([args.hooke, "--output-dir", half, "--restart",
                os.path.join(half, "checkpoint.hkp"), "--set", end])
    once = run([args.hooke, "--output-dir", whole, "--set", end])
    if more.returncode != 0 or once.returncode != 0:
        return f"continued: exit {more.returncode} {more.stderr[-200:]}; whole: {once.returncode}"
    a = read_triples(os.path.join(half, "positions.txt"))
    b = read_triples(os.path.join(whole, "positions.txt"))
    if a != b:
        return "the continued run does not end bit-identical to the whole run"
    summary = read_summary(half)
    steps = [s["step"] for s in summary["steps"]]
    records = [json.loads(line)["step"]
               for line in read_text(os.path.join(half, "steps.jsonl")).splitlines()]
    pvd = re.findall(r'file="([^"]+)"', read_text(os.path.join(half, "hooke.pvd")))
    if steps != list(range(1, STEPS + 1)) or records != steps:
        return f"summary steps {steps[:3]}...{steps[-3:]} ({len(steps)}), records {len(records)}"
    if (summary.get("restarted_from_step") != STEPS // 2
            or summary["totals"]["steps"] != STEPS // 2):
        return (f"restarted_from_step {summary.get('restarted_from_step')}, "
                f"totals {summary['totals']}")
    if len(pvd) != STEPS // 10 + 1 or not all(os.path.exists(os.path.join(half, f)) for f in pvd):
        return f"the .pvd lists {pvd}"
    return None


def check_provenance(args, d):
    r = run([args.hooke, "--output-dir", d, "--set", "Time Integration/Number of Steps=2"])
    if r.returncode != 0:
        return f"exit {r.returncode}"
    s = read_summary(d)
    version = run([args.hooke, "--version"]).stdout
    problems = []
    if "Number of Steps=2" not in s.get("command_line", ""):
        problems.append(f"command_line {s.get('command_line')!r}")
    if not s.get("git_revision") or s["git_revision"] not in version:
        problems.append(f"git_revision {s.get('git_revision')!r} against --version {version!r}")
    p = s.get("parameters", {})
    if p.get("Time Integration", {}).get("Number of Steps") != 2:
        problems.append("parameters lack the override")
    if p.get("Time Integration", {}).get("Maximum Step Halvings") != 6:
        problems.append("parameters lack the defaults")
    linear = p.get("Linear Solver", {})
    if (linear.get("Linear Solver Type") != "Belos"
            or linear.get("Preconditioner Type") != "Block Gauss-Seidel"):
        problems.append(f"Linear Solver {json.dumps(linear)[:200]}")
    return "; ".join(problems) or None


def check_set_array(args, d):
    good = run([args.hooke, "--output-dir", d, "--set", "Time Integration/Number of Steps=2",
                "--set", "Scene/Effects/Gravity/Acceleration={0, 0, -9.81}"])
    if good.returncode != 0:
        return f"an array by --set: exit {good.returncode}: {good.stderr[-200:]}"
    params = read_summary(d)["parameters"]
    if "-9.81" not in params["Scene"]["Effects"]["Gravity"]["Acceleration"]:
        return f"the array set is {params['Scene']['Effects']['Gravity']}"
    bad = run([args.hooke, "--output-dir", d, "--set",
               "Scene/Effects/Gravity/Acceleration={0, g, -9.81}"])
    if bad.returncode != 1 or "element 1 is not a number" not in bad.stderr:
        return f"a bad element: exit {bad.returncode}: {bad.stderr[-200:]}"
    # An array of names: the cloth's group named by --set is the one pinned, and a group the
    # mesh lacks is refused by name, so the array did reach the effect.
    cloth = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples",
                         "11-mesh-cloth", "scene.xml")
    names = run([args.hooke, cloth, "--output-dir", os.path.join(d, "names"),
                 "--set", "Time Integration/Number of Steps=1",
                 "--set", "Scene/Effects/Pinned Nodes/Mesh Groups={clamped}"])
    if names.returncode != 0:
        return f"an array of names by --set: exit {names.returncode}: {names.stderr[-200:]}"
    missing = run([args.hooke, cloth, "--output-dir", os.path.join(d, "missing"),
                   "--set", "Scene/Effects/Pinned Nodes/Mesh Groups={clamped, hem}"])
    if missing.returncode != 1 or "no group 'hem'" not in missing.stderr:
        return f"a missing group by --set: exit {missing.returncode}: {missing.stderr[-200:]}"
    return None


def check_end_is_start(args, d):
    wheel = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples",
                         "04-ibamr-wheel", "scene.xml")
    first = run([args.hooke, wheel, "--output-dir", os.path.join(d, "first"),
                 "--set", "Time Integration/Number of Steps=5"])
    final = os.path.join(d, "first", "final.vertex")
    if first.returncode != 0 or not os.path.exists(final):
        return f"first run: exit {first.returncode}"
    second = run([args.hooke, wheel, "--output-dir", os.path.join(d, "second"),
                  "--set", f"Scene/Vertex File={final}",
                  "--set", "Time Integration/Number of Steps=0"])
    if second.returncode != 0:
        return f"the run from final.vertex: exit {second.returncode}: {second.stderr[-200:]}"
    if read_triples(os.path.join(d, "second", "positions.txt")) != read_triples(
            os.path.join(d, "first", "positions.txt")):
        return "the run from final.vertex does not start where the first ended"
    return None


CHECKS = {
    "progress-pipe": check_progress_pipe,
    "progress-pty": check_progress_pty,
    "progress-mpiexec": check_progress_mpiexec,
    "continue-finished": check_continue_finished,
    "provenance": check_provenance,
    "set-array": check_set_array,
    "end-is-start": check_end_is_start,
}


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--hooke", required=True)
    p.add_argument("--mpiexec", default="mpiexec")
    p.add_argument("--case", action="append", choices=sorted(CHECKS))
    args = p.parse_args()
    failures = []
    for name in args.case or CHECKS:
        with tempfile.TemporaryDirectory(prefix=f"hooke-{name}-") as d:
            why = CHECKS[name](args, os.path.join(d, "out"))
        if why:
            failures.append(f"{name}: {why}")
    if failures:
        sys.exit("FAILED: " + "\n        ".join(failures))
    print("passed: " + ", ".join(args.case or CHECKS))


if __name__ == "__main__":
    main()
