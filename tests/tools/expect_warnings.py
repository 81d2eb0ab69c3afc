#!/usr/bin/env python3
"""Runs hooke (the command after --) into a temporary output folder and checks that it exits 0
and reports each --contains text both on a 'hooke: warning:' line and in summary.json's
'warnings', and that the final line counts the warnings."""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--contains", action="append", default=[])
    p.add_argument("command", nargs=argparse.REMAINDER)
    args = p.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    with tempfile.TemporaryDirectory(prefix="hooke-warnings-") as out:
        run = subprocess.run(command + ["--output-dir", out], capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"exit {run.returncode}\n{run.stdout}\n{run.stderr}")
        warnings = json.load(open(os.path.join(out, "summary.json")))["warnings"]
    lines = run.stdout.strip().splitlines()
    printed = [line for line in lines if line.startswith("hooke: warning: ")]
    failures = []
    count = re.search(r"; (\d+) warning\(s\), listed above", lines[-1])
    if not count or int(count.group(1)) != len(warnings) or len(printed) != len(warnings):
        failures.append(f"final line does not count the {len(warnings)} warnings: {lines[-1]}")
    for text in args.contains:
        if not any(text in w for w in warnings):
            failures.append(f"summary.json warnings lack '{text}': {warnings}")
        if not any(text in line for line in printed):
            failures.append(f"no 'hooke: warning:' line says '{text}'")
    if failures:
        sys.exit("\n".join(failures))
    print(f"{len(warnings)} warnings, as expected: {warnings}")


if __name__ == "__main__":
    main()
