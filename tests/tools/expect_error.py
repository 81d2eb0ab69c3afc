#!/usr/bin/env python3
"""Runs a command that must fail: checks its exit code, that its error output contains every
--contains text (file, line, offending value...), and that it left no output files behind --
or, with --failed-run, that it left the last good state and a summary saying why it stopped."""
import argparse
import os
import subprocess
import sys
import tempfile

from hooke_tools import read_summary


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--exit", type=int, required=True, help="expected exit code")
    p.add_argument("--contains", action="append", default=[])
    p.add_argument("--keep-output-dir", action="store_true",
                   help="the command names its own output folder (do not add --output-dir)")
    p.add_argument("--failed-run", action="store_true",
                   help="a solver failure: the last good state (positions, velocities, a "
                        "checkpoint) and a 'failed' summary expected")
    p.add_argument("cmd", nargs=argparse.REMAINDER)
    args = p.parse_args()
    cmd = args.cmd[1:] if args.cmd and args.cmd[0] == "--" else args.cmd
    with tempfile.TemporaryDirectory(prefix="hooke-bad-") as out:
        outdir = os.path.join(out, "out")
        extra = [] if args.keep_output_dir else ["--output-dir", outdir]
        run = subprocess.run(cmd + extra, capture_output=True, text=True)
        written = []
        if os.path.isdir(outdir):
            written = os.listdir(outdir)
        status = None
        if args.failed_run and "summary.json" in written:
            status = read_summary(outdir)["status"]
    message = run.stderr + run.stdout
    failures = []
    if run.returncode != args.exit:
        failures.append(f"exit code {run.returncode}, expected {args.exit}")
    failures += [f"message lacks {text!r}" for text in args.contains if text not in message]
    if args.failed_run:
        missing = ({"positions.txt", "velocities.txt", "summary.json", "checkpoint.hkp"}
                   - set(written))
        if missing or status != "failed":
            failures.append(f"missing {sorted(missing)} or summary status {status!r}")
    elif written:
        failures.append(f"left output files: {written}")
    print(message.strip())
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))


if __name__ == "__main__":
    main()
