#!/usr/bin/env python3
"""Meshes as networks, checked against the mesh file itself (read here independently, with
numpy): a run's first VTK frame has one point per mesh point, one link per distinct edge of the
cells, each node's mass its share of the cells' volume (tetrahedra, .vtk) or area (triangles,
.obj) times the density, and the pinned nodes those in the Box or the mesh group; in free fall
(--fall) the momentum is the lumped mass times g t at every step, exactly as backward Euler has
it."""
import argparse
import os
import shlex
import sys
import tempfile
import xml.etree.ElementTree as ET

from hooke_tools import need, read_summary, read_text, run_printed

np = need("numpy")
vtk = need("vtk")
vtk_to_numpy = need("vtk.util.numpy_support").vtk_to_numpy


def read_mesh(path):
    """Points, cells (the highest dimension's) and distinct edges of a .vtk or .obj mesh."""
    points, cells, groups = [], [], {}
    if path.endswith(".obj"):
        group = []
        for line in read_text(path).splitlines():
            w = line.split("#")[0].split()
            if w and w[0] == "v":
                points.append([float(v) for v in w[1:4]])
            elif w and w[0] in "fl":
                nodes = [int(v.split("/")[0]) - 1 for v in w[1:]]
                if w[0] == "f":
                    cells.append(nodes)
                for name in group:
                    groups.setdefault(name, set()).update(nodes)
            elif w and w[0] == "g":
                group = w[1:]
    else:
        words = read_text(path).split()
        at = words.index("POINTS")
        n = int(words[at + 1])
        points = np.array(words[at + 3:at + 3 + 3 * n], float).reshape(n, 3).tolist()
        at = words.index("CELLS")
        i = at + 3
        for _ in range(int(words[at + 1])):
            k = int(words[i])
            cells.append([int(v) for v in words[i + 1:i + 1 + k]])
            i += k + 1
        cells = [c for c in cells if len(c) == 4]  # the tetrahedra
    edges = set()
    for c in cells:
        pairs = ([(a, b) for a in range(4) for b in range(a + 1, 4)] if len(c) == 4 and
                 not path.endswith(".obj") else [(a, (a + 1) % len(c)) for a in range(len(c))])
        edges |= {tuple(sorted((c[a], c[b]))) for a, b in pairs}
    for line in read_text(path).splitlines() if path.endswith(".obj") else []:
        w = line.split("#")[0].split()
        if w and w[0] == "l":
            nodes = [int(v) - 1 for v in w[1:]]
            edges |= {tuple(sorted(p)) for p in zip(nodes, nodes[1:])}
    return np.array(points), cells, edges, groups


def lumped(points, cells, obj):
    share = np.zeros(len(points))
    for c in cells:
        p = points[c]
        if obj:
            measure = 0.5 * np.linalg.norm(sum(np.cross(p[k] - p[0], p[k + 1] - p[0])
                                               for k in range(1, len(c) - 1)))
        else:
            measure = abs(np.linalg.det(p[1:] - p[0])) / 6
        share[c] += measure / len(c)
    return share


def frame(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    return (grid.GetNumberOfPoints(), grid.GetNumberOfCells(),
            vtk_to_numpy(data.GetArray("mass")), vtk_to_numpy(data.GetArray("pinned")),
            vtk_to_numpy(grid.GetPoints().GetData()))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", required=True)
    p.add_argument("--launcher", default="")
    p.add_argument("--scene", required=True)
    p.add_argument("--mesh", required=True)
    p.add_argument("--density", type=float, required=True)
    p.add_argument("--box", type=float, nargs=6, help="the Pinned Nodes Box")
    p.add_argument("--group", help="the mesh group (OBJ g) Pinned Nodes/Mesh Groups names")
    p.add_argument("--fall", action="store_true", help="free fall: check the momentum")
    args = p.parse_args()
    failures = []
    points, cells, edges, groups = read_mesh(args.mesh)
    masses = args.density * lumped(points, cells, args.mesh.endswith(".obj"))
    with tempfile.TemporaryDirectory(prefix="hooke-mesh-") as out:
        cmd = shlex.split(args.launcher) + [args.hooke, args.scene, "--output-dir", out]
        done = run_printed(cmd)
        if done.returncode != 0:
            sys.exit(f"exit code {done.returncode}")
        series = ET.parse(os.path.join(out, "hooke.pvd")).getroot().find("Collection")
        first = os.path.join(out, list(series)[0].get("file"))
        nodes, links, mass, pinned, x = frame(first)
        if nodes != len(points) or links != len(edges):
            failures.append(f"{nodes} nodes and {links} links, the mesh has {len(points)} "
                            f"points and {len(edges)} distinct edges")
        error = np.max(np.abs(mass - masses) / masses)
        print(f"lumped masses: max relative difference {error:.1e}, total {mass.sum():.6g}")
        if error > 1e-12:
            failures.append(f"lumped masses differ by {error:.1e} (relative)")
        if args.box:
            lo, hi = np.array(args.box[:3]), np.array(args.box[3:])
            inside = np.all((points >= lo) & (points <= hi), axis=1)
            if not np.array_equal(pinned.astype(bool), inside) or not inside.any():
                failures.append(f"pinned {int(pinned.sum())} nodes, the box holds "
                                f"{int(inside.sum())}")
        if args.group:
            inside = np.zeros(len(points), bool)
            inside[sorted(groups.get(args.group, ()))] = True
            if not np.array_equal(pinned.astype(bool), inside) or not inside.any():
                failures.append(f"pinned {int(pinned.sum())} nodes, the group holds "
                                f"{int(inside.sum())}")
        if args.fall:
            summary = read_summary(out)
            g = 9.81
            for step in summary["steps"]:
                expected = -mass.sum() * g * step["time"]
                pz = step["invariants"]["momentum"][2]
                if abs(pz - expected) > 1e-12 * abs(expected):
                    failures.append(f"step {step['step']}: momentum {pz!r}, M g t = {expected!r}")
    if failures:
        sys.exit("\n".join(failures))
    print("the network is the mesh's")


if __name__ == "__main__":
    main()
