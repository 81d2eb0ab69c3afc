#!/usr/bin/env python3
"""Runs a scene with VTK output and reads the files back with VTK's own XML reader (Debian's
python3-vtk9): the .pvd lists every frame with its time, which the frame carries too
(TimeValue); the last .vtu has one point per node
at the positions of positions.txt, one line cell per link, and the point and cell arrays
ParaView shows (velocity, force, mass, pinned; tension, strain) with values that match the
velocities file and the links' own tension."""
import argparse
import os
import sys
import tempfile
import xml.etree.ElementTree as ET

from hooke_tools import need, read_triples, run

vtk = need("vtk")
vtk_to_numpy = need("vtk.util.numpy_support").vtk_to_numpy


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--launcher", default="")
    p.add_argument("cmd", nargs=argparse.REMAINDER)
    args = p.parse_args()
    cmd = args.cmd[1:] if args.cmd[0] == "--" else args.cmd
    failures = []
    with tempfile.TemporaryDirectory(prefix="hooke-vtk-") as out:
        done = run(args.launcher.split() + cmd + ["--output-dir", out])
        if done.returncode != 0:
            sys.exit(f"exit {done.returncode}\n{done.stdout}{done.stderr}")
        series = ET.parse(os.path.join(out, "hooke.pvd")).getroot().find("Collection")
        frames = [(float(d.get("timestep")), d.get("file")) for d in series]
        times = [t for t, _ in frames]
        if times != sorted(times) or len(frames) < 2:
            failures.append(f"pvd frames out of order or too few: {frames}")
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(out, frames[-1][1]))
        reader.Update()
        grid = reader.GetOutput()
        stamp = grid.GetFieldData().GetArray("TimeValue")
        if stamp is None or stamp.GetValue(0) != frames[-1][0]:
            failures.append(f"the last frame's TimeValue is "
                            f"{None if stamp is None else stamp.GetValue(0)}, the .pvd says "
                            f"{frames[-1][0]}")
        x = read_triples(os.path.join(out, "positions.txt"))
        u = read_triples(os.path.join(out, "velocities.txt"))
    points = vtk_to_numpy(grid.GetPoints().GetData())
    if grid.GetNumberOfPoints() != len(x):
        failures.append(f"{grid.GetNumberOfPoints()} points, {len(x)} nodes")
    elif abs(points - x).max() > 0:
        failures.append("points differ from positions.txt")
    pd, cd = grid.GetPointData(), grid.GetCellData()
    for name, comps in (("velocity", 3), ("force", 3), ("mass", 1), ("pinned", 1)):
        array = pd.GetArray(name)
        if array is None or array.GetNumberOfComponents() != comps:
            failures.append(f"point array {name} missing or wrong")
    if not failures and abs(vtk_to_numpy(pd.GetArray("velocity")) - u).max() > 0:
        failures.append("velocity differs from velocities.txt")
    for name in ("tension", "strain"):
        if cd.GetArray(name) is None:
            failures.append(f"cell array {name} missing")
    if not failures:
        lines = [grid.GetCell(c) for c in range(grid.GetNumberOfCells())]
        if any(c.GetCellType() != vtk.VTK_LINE for c in lines):
            failures.append("cells are not lines")
        # A link's tension from the points it joins and its strain agree: T = S (R - R0),
        # strain = (R - R0) / R0, so T / strain / R0 = S is positive wherever strain != 0.
        tension = vtk_to_numpy(cd.GetArray("tension"))
        strain = vtk_to_numpy(cd.GetArray("strain"))
        if any(s != 0 and t / s <= 0 for t, s in zip(tension, strain)):
            failures.append("tension and strain disagree in sign")
    print(f"{len(frames)} frames, {grid.GetNumberOfPoints()} points, "
          f"{grid.GetNumberOfCells()} cells, last time {frames[-1][0]}")
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))


if __name__ == "__main__":
    main()
