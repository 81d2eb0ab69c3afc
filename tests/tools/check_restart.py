#!/usr/bin/env python3
"""Checkpoint and restart: a run stopped at the middle and continued with --restart ends
bit-identical to an uninterrupted run on the same rank count, and within 1e-12 relative on
another rank count; a truncated, corrupt, overlong or foreign checkpoint is refused with a
message."""
import argparse
import os
import sys
import tempfile

from hooke_tools import mpi_launcher, read_text, read_triples, run, write_file


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", required=True)
    p.add_argument("--mpiexec", required=True)
    p.add_argument("--scene", required=True, help="a scene with an even Number of Steps")
    p.add_argument("--other-scene", required=True, help="a scene with another network")
    p.add_argument("--steps", type=int, required=True)
    p.add_argument("--set", action="append", default=[], help="an override for every run")
    args = p.parse_args()
    quiet = ["--set", "Output/Progress Every=-1"]
    for spec in args.set:
        quiet += ["--set", spec]

    def hooke(ranks, out, *extra, check=True):
        cmd = mpi_launcher(ranks, args.mpiexec, flag="-n") + [
            args.hooke, args.scene, "--output-dir", out, *quiet, *extra]
        done = run(cmd)
        if check and done.returncode != 0:
            sys.exit(f"{' '.join(cmd)}: exit {done.returncode}\n{done.stderr}")
        return done

    def positions(out):
        return read_triples(os.path.join(out, "positions.txt"))

    failures = []
    half = args.steps // 2
    with tempfile.TemporaryDirectory(prefix="hooke-restart-") as tmp:
        def d(name):
            return os.path.join(tmp, name)

        for ranks in (1, 2):
            hooke(ranks, d(f"full{ranks}"))
            hooke(ranks, d(f"first{ranks}"), "--set", f"Time Integration/Number of Steps={half}",
                  "--set", f"Checkpoint/Every={half}")
        for ranks, source in ((1, 1), (2, 2), (2, 1), (1, 2)):
            hooke(ranks, d(f"rest{ranks}{source}"), "--restart", d(f"first{source}/checkpoint.hkp"))
            a, b = positions(d(f"rest{ranks}{source}")), positions(d(f"full{ranks}"))
            if ranks == source:
                if (read_text(d(f"rest{ranks}{source}/positions.txt"))
                        != read_text(d(f"full{ranks}/positions.txt"))):
                    failures.append(f"{ranks}-rank restart is not bit-identical")
            else:
                scale = max(abs(v) for r in b for v in r)
                worst = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb))
                if worst > 1e-12 * scale:
                    failures.append(f"restart on {ranks} ranks from {source}: {worst / scale:.2e}")
        with open(d("first1/checkpoint.hkp"), "rb") as f:
            good = f.read()
        bad = {"truncated": good[: len(good) // 2],
               "corrupt": good[:100] + bytes([good[100] ^ 0x40]) + good[101:],
               "trailing": good + bytes(8)}
        expect = {"truncated": "truncated", "corrupt": "checksum", "trailing": "trailing data",
                  "foreign": "another network"}
        for name, data in bad.items():
            write_file(d(f"{name}.hkp"), data, "wb")
        for name, text in expect.items():
            path = d("first1/checkpoint.hkp") if name == "foreign" else d(f"{name}.hkp")
            cmd = mpi_launcher(1, args.mpiexec, flag="-n") + [
                args.hooke, args.other_scene if name == "foreign" else args.scene,
                "--restart", path, "--output-dir", d(f"out-{name}")]
            done = run(cmd)
            out = d(f"out-{name}")
            written = os.listdir(out) if os.path.isdir(out) else []
            if done.returncode != 1 or text not in done.stderr or written:
                failures.append(f"{name} checkpoint: exit {done.returncode}, "
                                f"{done.stderr.strip()[:200]}")
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("restart bit-identical on 1 and 2 ranks, across rank counts within 1e-12; "
          "truncated, corrupt, overlong and foreign checkpoints refused")


if __name__ == "__main__":
    main()
