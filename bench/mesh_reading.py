#!/usr/bin/env python3
"""What reading a mesh costs each rank: a jittered grid of n^3 points cut into six tetrahedra a
cube, as a legacy VTK file and as a Gmsh 4.1 file, read with lumped masses (Mesh Density) on 1,
2 and 4 ranks (oversubscribed past 2). The run stops once the network is read, at a beam file
Hooke refuses (beams are read after the network), so that the peak resident memory of every
rank (/usr/bin/time around each) is the reading's, not the solver's. Runs go round robin,
--repeats rounds; the seconds are medians. Writes docs/performance/mesh-reading.json and the
table between the 'mesh reading' markers of docs/performance.md, and prints it.

    python3 bench/mesh_reading.py [--hooke build/bin/hooke] [--size 70] [--repeats 3]
    python3 bench/mesh_reading.py --quick   # tiny, into a scratch folder (the tests run it)
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "tools"))
from hooke_tools import mpi_env, mpi_launcher, need, read_text, splice_file, write_json  # noqa: E402

np = need("numpy")

# A beam of negative rigidity: refused with this message once the network has been read.
BAD_BEAM = "1\n0 1 2 -1\n"
REFUSAL = "rigidity is negative"


def grid(n):
    """Points of the jittered n^3 grid and its tetrahedra (Kuhn's six around each cube's
    diagonal)."""
    i, j, k = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    x = np.stack([i, j, k], -1).reshape(-1, 3) + 0.1 * np.random.default_rng(1).uniform(
        -1, 1, (n**3, 3))
    c = [v.ravel() for v in np.meshgrid(*(3 * [np.arange(n - 1)]), indexing="ij")]

    def at(a, b, d):
        return (a * n + b) * n + d

    tets = [np.stack([at(c[0] + (q & 1), c[1] + ((q >> 1) & 1), c[2] + (q >> 2)) for q in t], -1)
            for t in [(0, 1, 3, 7), (0, 1, 5, 7), (0, 2, 3, 7), (0, 2, 6, 7), (0, 4, 5, 7),
                      (0, 4, 6, 7)]]
    return x, np.stack(tets, 1).reshape(-1, 4)


def write_meshes(folder, n):
    x, tets = grid(n)
    with open(os.path.join(folder, "grid.vtk"), "w") as f:
        f.write("# vtk DataFile Version 3.0\ngrid\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                f"POINTS {len(x)} double\n")
        np.savetxt(f, x, fmt="%.17g")
        f.write(f"CELLS {len(tets)} {5 * len(tets)}\n")
        np.savetxt(f, np.hstack([np.full((len(tets), 1), 4), tets]), fmt="%d")
        f.write(f"CELL_TYPES {len(tets)}\n")
        np.savetxt(f, np.full(len(tets), 10), fmt="%d")
    with open(os.path.join(folder, "grid.msh"), "w") as f:
        f.write(f"$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 {len(x)} 1 {len(x)}\n"
                f"3 1 0 {len(x)}\n")
        np.savetxt(f, np.arange(1, len(x) + 1), fmt="%d")
        np.savetxt(f, x, fmt="%.17g")
        f.write(f"$EndNodes\n$Elements\n1 {len(tets)} 1 {len(tets)}\n3 1 4 {len(tets)}\n")
        np.savetxt(f, np.hstack([np.arange(1, len(tets) + 1)[:, None], tets + 1]), fmt="%d")
        f.write("$EndElements\n")
    with open(os.path.join(folder, "bad.beam"), "w") as f:
        f.write(BAD_BEAM)
    for fmt in ("vtk", "msh"):
        with open(os.path.join(folder, f"read-{fmt}.xml"), "w") as f:
            f.write(f"""<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Mesh File" type="string" value="grid.{fmt}"/>
    <Parameter name="Uniform Spring Stiffness" type="double" value="100"/>
    <Parameter name="Mesh Density" type="double" value="1000"/>
    <ParameterList name="Effects">
      <ParameterList name="Beams"><Parameter name="File" type="string" value="bad.beam"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
""")
    return len(x), len(tets)


def read_run(hooke, ranks, scene, out):
    """Seconds to the refusal and the peak resident memory (bytes) of every rank."""
    os.makedirs(out, exist_ok=True)
    record = os.path.join(out, "rss")
    timed = f"/usr/bin/time -f %M -o {record}.${{OMPI_COMM_WORLD_RANK:-0}} {hooke} {scene} " \
            f"--output-dir {out}; exit 0"
    cmd = (mpi_launcher(ranks) if ranks > 1 else []) + ["sh", "-c", timed]
    start = time.perf_counter()
    done = subprocess.run(cmd, env=mpi_env(), capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if REFUSAL not in done.stderr:
        sys.exit(f"{' '.join(cmd)} did not read the mesh:\n{done.stderr}")
    rss = [int(read_text(f"{record}.{r}").split()[-1]) * 1024 for r in range(ranks)]
    return {"seconds": seconds, "rss": rss}


def table(rows, points, cells, baseline):
    lines = [f"A grid of {points} points and {cells} tetrahedra, lumped masses, read and then "
             "stopped; peak resident memory of each rank, MiB, and seconds to the end of the "
             f"reading (medians). A run of a 2^3 grid peaks at {baseline / 2**20:.0f} MiB "
             "(the libraries).", "",
             "| file | ranks | rank 0 | the others (largest) | smallest | less the libraries, "
             "largest | seconds |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        others = f"{max(r['rss'][1:]) / 2**20:.0f}" if r["ranks"] > 1 else "–"
        lines.append(f"| {r['file']} | {r['ranks']} | {r['rss'][0] / 2**20:.0f} | {others} | "
                     f"{min(r['rss']) / 2**20:.0f} | {(max(r['rss']) - baseline) / 2**20:.0f} | "
                     f"{r['seconds']:.2f} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--hooke", default=os.path.join(ROOT, "build", "bin", "hooke"))
    ap.add_argument("--size", type=int, default=70)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", help="folder for the runs and the JSON (default: a scratch folder)")
    args = ap.parse_args()
    if args.quick:
        args.size, args.repeats = 6, 1
    ranks_list = [1, 2] if args.quick else [1, 2, 4]
    with tempfile.TemporaryDirectory() as tmp:
        out = args.out or tmp
        os.makedirs(out, exist_ok=True)
        points, cells = write_meshes(out, args.size)
        samples = {}
        for _ in range(args.repeats):
            for ranks in ranks_list:
                for fmt in ("vtk", "msh"):
                    r = read_run(args.hooke, ranks, os.path.join(out, f"read-{fmt}.xml"),
                                 os.path.join(out, f"run-{fmt}-{ranks}"))
                    samples.setdefault((fmt, ranks), []).append(r)
        rows = [{"file": f"grid.{fmt}", "ranks": ranks,
                 "seconds": statistics.median(r["seconds"] for r in runs),
                 "rss": [max(r["rss"][k] for r in runs) for k in range(ranks)]}
                for (fmt, ranks), runs in sorted(samples.items())]
        tiny = os.path.join(out, "tiny")
        os.makedirs(tiny, exist_ok=True)
        write_meshes(tiny, 2)
        baseline = max(read_run(args.hooke, 1, os.path.join(tiny, "read-vtk.xml"),
                                os.path.join(tiny, "run"))["rss"])
        text = table(rows, points, cells, baseline)
        print(text)
        if args.quick:
            return
        write_json(os.path.join(ROOT, "docs", "performance", "mesh-reading.json"),
                   {"size": args.size, "repeats": args.repeats, "points": points, "cells": cells,
                    "rows": rows, "baseline_rss": baseline}, indent=1)
        splice_file(os.path.join(ROOT, "docs", "performance.md"),
                    "<!-- mesh reading start -->", "<!-- mesh reading end -->", text)


if __name__ == "__main__":
    main()
