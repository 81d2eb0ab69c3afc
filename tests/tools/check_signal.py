#!/usr/bin/env python3
"""A running job is signalled and must stop cleanly: it finishes its step, writes a valid
checkpoint (though the scene switches checkpoints off) and complete outputs (positions,
velocities, a summary saying which signal stopped it, the VTK series so far), prints the command
that resumes it and exits non-zero; that command, run as printed, ends bit-identical to an
uninterrupted run on the same rank count.

Cases:
  mpiexec-sigterm  2 ranks; SIGTERM to mpiexec, which forwards it (exit 1: mpiexec's own)
  rank-sigterm     2 ranks; SIGTERM to one rank only, the other must stop at the same step
                   (exit 143, which mpiexec passes on)
  sigint           1 rank without mpiexec; SIGINT, as Ctrl-C sends it (exit 130)
"""
import argparse
import math
import os
import re
import shlex
import signal
import struct
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

from hooke_tools import mpi_launcher, read_summary, read_text, read_triples

TOTAL_STEPS = 100000  # far more than the job can do before it is signalled
MORE_STEPS = 6  # the resumed run goes this far past the interruption
VTK_EVERY = 5
CASES = {  # ranks, through mpiexec, signal, whom to signal, expected exit code
    "mpiexec-sigterm": (2, True, signal.SIGTERM, "mpiexec", 1),
    "rank-sigterm": (2, True, signal.SIGTERM, "one rank", 128 + signal.SIGTERM),
    "sigint": (1, False, signal.SIGINT, "hooke", 128 + signal.SIGINT),
}


def fnv1a(data):
    h = 14695981039346656037
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def read_checkpoint(path):
    """docs/reliability.md's format, version 2; raises ValueError if it is not valid."""
    with open(path, "rb") as f:
        data = f.read()
    header = struct.Struct("<8sIQqdqIdd")
    if len(data) < header.size + 8:
        raise ValueError(f"{len(data)} bytes")
    magic, version, _, step, time, nodes, count, _, _ = header.unpack_from(data)
    if magic != b"HOOKECKP" or version != 2:
        raise ValueError(f"magic {magic!r}, version {version}")
    size = header.size + count * 3 * nodes * 8
    if len(data) != size + 8:
        raise ValueError(f"{len(data)} bytes, the header announces {size + 8}")
    if struct.unpack_from("<Q", data, size)[0] != fnv1a(data[:size]):
        raise ValueError("checksum mismatch")
    vectors = [struct.unpack_from(f"<{3 * nodes}d", data, header.size + v * 3 * nodes * 8)
               for v in range(count)]
    return step, time, nodes, vectors


def children(pid):
    """The processes pid started (mpiexec starts the ranks of this host itself)."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = read_text(f"/proc/{entry}/stat")
            except OSError:
                continue
            if int(stat[stat.rindex(")") + 2:].split()[1]) == pid:
                found.append(int(entry))
    return found


def frames(out):
    """The VTK frames the series lists, [] before the first is written."""
    try:
        return [d.get("file") for d in ET.parse(os.path.join(out, "hooke.pvd")).getroot()[0]]
    except (OSError, ET.ParseError):
        return []


def wait_until_stepping(proc, out, count):
    """Until the series lists `count` frames. Not the progress line: mpiexec stops forwarding
    output while it waits to pass a signal on, and a rank blocked writing to it cannot stop."""
    while len(frames(out)) < count:
        if proc.poll() is not None:
            sys.exit(f"the job ended early: exit {proc.returncode}")
        time.sleep(0.05)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", required=True)
    p.add_argument("--mpiexec", required=True)
    p.add_argument("--scene", required=True)
    p.add_argument("--case", required=True, choices=CASES)
    args = p.parse_args()
    ranks, through_mpiexec, sig, whom, expected_exit = CASES[args.case]
    name = signal.Signals(sig).name
    launcher = mpi_launcher(ranks, args.mpiexec, flag="-n") if through_mpiexec else []
    env = dict(os.environ)
    if whom == "mpiexec":
        # Open MPI 4's mpiexec passes SIGTERM on after this many seconds and sends SIGKILL as
        # many later (default 1); the ranks must finish a step and write in that time.
        env["OMPI_MCA_odls_base_sigkill_timeout"] = "3"
    failures = []

    with tempfile.TemporaryDirectory(prefix="hooke-signal-") as tmp:
        out = os.path.join(tmp, "interrupted")
        cmd = launcher + [args.hooke, args.scene, "--output-dir", out,
                          "--set", f"Time Integration/Number of Steps={TOTAL_STEPS}",
                          "--set", f"Output/VTK Every={VTK_EVERY}",
                          "--set", "Output/Progress Every=-1"]
        # A file, not a pipe: nothing reads while the job runs, and a full pipe would block it.
        messages = os.path.join(tmp, "stderr.txt")
        with open(messages, "w") as err:
            proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, env=env)
        wait_until_stepping(proc, out, 2)
        if whom == "one rank":
            targets = children(proc.pid)
            if len(targets) != ranks:
                sys.exit(f"expected {ranks} ranks under mpiexec, found {targets}")
            targets = targets[-1:]
        else:
            targets = [proc.pid]
        for pid in targets:
            os.kill(pid, sig)
        try:
            proc.wait(timeout=300)
        except subprocess.TimeoutExpired:
            proc.kill()
            sys.exit("the signalled job did not stop within 300 s")
        stderr = read_text(messages)

        if proc.returncode != expected_exit:
            failures.append(f"exit {proc.returncode}, expected {expected_exit}")
        if f"interrupted by {name} after step" not in stderr:
            failures.append(f"no 'interrupted by {name}' message")
        resume = re.search(r"^hooke: resume with: (.*)$", stderr, re.M)
        checkpoint = os.path.join(out, "checkpoint.hkp")
        if not resume or not resume.group(1).endswith(f"--restart {checkpoint}"):
            sys.exit(f"FAILED: no resume command naming {checkpoint}\n{stderr}")

        try:
            step, time, nodes, vectors = read_checkpoint(checkpoint)
        except (OSError, ValueError) as e:
            sys.exit(f"FAILED: the checkpoint is not valid: {e}")
        if not VTK_EVERY <= step < TOTAL_STEPS:
            failures.append(f"the checkpoint is of step {step}")
        summary = read_summary(out)
        if summary["status"] != "interrupted" or name not in summary.get("stop_reason", ""):
            failures.append(f"summary: status {summary['status']}, {summary.get('stop_reason')}")
        if len(summary["steps"]) != step or summary["steps"][-1]["step"] != step:
            failures.append(f"summary lists {len(summary['steps'])} steps, checkpoint {step}")
        for file, vector in (("positions.txt", vectors[0]), ("velocities.txt", vectors[1])):
            # Blank lines kept: the file must hold one node a line and nothing else.
            values = read_triples(os.path.join(out, file), skip_blank=False)
            flat = [v for t in values for v in t]
            if len(values) != nodes or any(len(t) != 3 for t in values):
                failures.append(f"{file}: {len(values)} lines for {nodes} nodes")
            elif flat != list(vector) or not all(math.isfinite(v) for v in flat):
                failures.append(f"{file} is not the checkpoint's state")
        listed = frames(out)
        wanted = [f"hooke_{s:06d}.vtu" for s in range(0, step + 1, VTK_EVERY)]
        if listed != wanted or not all(os.path.getsize(os.path.join(out, f)) for f in listed):
            failures.append(f"VTK series: {listed}, expected {wanted}")
        leftovers = [f for f in os.listdir(out) if ".tmp." in f]
        if leftovers:
            failures.append(f"temporary files left: {leftovers}")

        # The printed command, as printed (a later --set and --output-dir win), against a run
        # that was never stopped.
        until = ["--set", f"Time Integration/Number of Steps={step + MORE_STEPS}",
                 "--set", "Output/Progress Every=-1"]
        resumed = os.path.join(tmp, "resumed")
        words = shlex.split(resume.group(1))
        if words[0] == "mpirun":
            words = [args.mpiexec, "--oversubscribe"] + words[1:]
        run = subprocess.run(words + until + ["--output-dir", resumed], capture_output=True,
                             text=True)
        if run.returncode != 0:
            sys.exit(f"FAILED: the resume command: exit {run.returncode}\n{run.stderr}")
        whole = os.path.join(tmp, "whole")
        run = subprocess.run(launcher + [args.hooke, args.scene, *until, "--output-dir", whole],
                             capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"FAILED: the uninterrupted run: exit {run.returncode}\n{run.stderr}")
        for file in ("positions.txt", "velocities.txt"):
            if read_text(os.path.join(resumed, file)) != read_text(os.path.join(whole, file)):
                failures.append(f"resumed {file} differs from the uninterrupted run's")

    if failures:
        sys.exit(f"FAILED ({args.case}): " + "; ".join(failures) + f"\n{stderr}")
    print(f"{args.case}: {name} stopped the job after step {step} (exit {proc.returncode}); "
          f"checkpoint and outputs valid; resumed to step {step + MORE_STEPS} bit-identical")


if __name__ == "__main__":
    main()
