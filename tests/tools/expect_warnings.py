#!/usr/bin/env python3
"""Runs hooke (the command after --) into a temporary output folder and checks that it exits 0
and reports each --contains text both on a 'hooke: warning:' line and in summary.json's
'warnings', and that the final line counts the warnings."""
import argparse
import re
import sys
import tempfile

from hooke_tools import read_summary, run


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--contains", action="append", default=[])
    p.add_argument("command", nargs=argparse.REMAINDER)
    args = p.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    with tempfile.TemporaryDirectory(prefix="hooke-warnings-") as out:
        done = run(command + ["--output-dir", out])
        if done.returncode != 0:
            sys.exit(f"exit {done.returncode}\n{done.stdout}\n{done.stderr}")
        warnings = read_summary(out)["warnings"]
    lines = done.stdout.strip().splitlines()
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
