#!/usr/bin/env python3
"""The same scene in XML and in YAML gives the same run: runs hooke on both (with the same extra
arguments, under the same launcher; each with its own --linear-solver file when given) and
requires bit-identical positions, velocities and final vertex files, and the same resolved
parameters in summary.json (but for the output folder)."""
import argparse
import filecmp
import json
import os
import shlex
import sys
import tempfile

from hooke_tools import read_summary, run_printed


def run(launcher, hooke, scene, extra, out):
    cmd = shlex.split(launcher) + [hooke, scene, "--output-dir", out] + extra
    done = run_printed(cmd)
    if done.returncode != 0:
        sys.exit(f"{scene}: exit code {done.returncode}")
    parameters = read_summary(out)["parameters"]
    parameters["Output"].pop("Directory")
    return parameters


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", required=True)
    p.add_argument("--launcher", default="")
    p.add_argument("--xml", required=True)
    p.add_argument("--yaml", required=True)
    p.add_argument("--xml-solver", help="a --linear-solver file for the XML run")
    p.add_argument("--yaml-solver", help="the same in YAML, for the YAML run")
    p.add_argument("extra", nargs=argparse.REMAINDER)
    args = p.parse_args()
    extra = args.extra[1:] if args.extra[:1] == ["--"] else args.extra
    with tempfile.TemporaryDirectory(prefix="hooke-yaml-") as tmp:
        outs = [os.path.join(tmp, name) for name in ("xml", "yaml")]
        solvers = [["--linear-solver", f] if f else []
                   for f in (args.xml_solver, args.yaml_solver)]
        lists = [run(args.launcher, args.hooke, scene, solver + extra, out)
                 for scene, solver, out in zip((args.xml, args.yaml), solvers, outs)]
        failed = []
        if lists[0] != lists[1]:
            failed.append("the resolved parameters differ:\n" + json.dumps(lists, indent=1))
        for name in ("positions.txt", "velocities.txt", "final.vertex"):
            if not filecmp.cmp(*(os.path.join(out, name) for out in outs), shallow=False):
                failed.append(f"{name} differs")
        if failed:
            sys.exit("\n".join(failed))
    print("XML and YAML: the same parameters and bit-identical results")


if __name__ == "__main__":
    main()
