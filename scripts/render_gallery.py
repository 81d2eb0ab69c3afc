#!/usr/bin/env python3
"""Runs every example and renders its final state to docs/gallery/<example>.png: the links as
lines coloured by tension (matplotlib 3-D, read back from the last ParaView frame with VTK; a
solid block by its surface links), axes in metres, the ground where the scene has one.

    python3 scripts/render_gallery.py [--hooke build/bin/hooke] [example ...]
"""
import argparse
import json
import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET

import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from python_needs import need  # noqa: E402

matplotlib = need("matplotlib")
matplotlib.use("Agg")
plt = need("matplotlib.pyplot")
np = need("numpy")
vtk = need("vtk")
Line3DCollection = need("mpl_toolkits.mplot3d.art3d").Line3DCollection
vtk_to_numpy = need("vtk.util.numpy_support").vtk_to_numpy

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = {
    "01-hanging-chain": "examples/01-hanging-chain.xml",
    "02-cloth-drape": "examples/02-cloth-drape.xml",
    "03-lattice-on-ground": "examples/03-lattice-on-ground.xml",
    "04-ibamr-wheel": "examples/04-ibamr-wheel/scene.xml",
    "05-compressed-lattice": "examples/05-compressed-lattice.xml",
    "07-ibamr-filament": "examples/07-ibamr-filament/scene.xml",
    "08-cross-linked-filaments": "examples/08-cross-linked-filaments/scene.xml",
    "10-mesh-ball": "examples/10-mesh-ball/scene.xml",
    "11-mesh-cloth": "examples/11-mesh-cloth/scene.xml",
}


def frame(out, last=True):
    series = ET.parse(os.path.join(out, "hooke.pvd")).getroot().find("Collection")
    pick = max if last else min
    time, name = pick((float(d.get("timestep")), d.get("file")) for d in series)
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(out, name))
    reader.Update()
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData())
    ids = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 2)
    cells = grid.GetCellData()
    return (time, points, ids, vtk_to_numpy(cells.GetArray("tension")),
            vtk_to_numpy(cells.GetArray("strain")))


def tension_scale(tension, strain):
    """The tension of a link stretched to twice its rest length, k R0 (median over the links):
    what a tension is small or large against."""
    moving = np.abs(strain) > 1e-12
    return float(np.median(np.abs(tension[moving] / strain[moving]))) if moving.any() else 1.0


def draw_ground(ax, ground, lo, hi):
    """The plane n . x = c of the Ground effect, under the network's bounding box."""
    n = np.array([float(v) for v in ground["Normal"].strip("{}").split(",")])
    n /= np.linalg.norm(n)
    c = float(ground["Offset"])
    axis = int(np.argmax(np.abs(n)))  # the plane as a graph over the other two axes
    u, v = [a for a in range(3) if a != axis]
    pad = 0.15 * (hi - lo).max()
    U, V = np.meshgrid(np.linspace(lo[u] - pad, hi[u] + pad, 2),
                       np.linspace(lo[v] - pad, hi[v] + pad, 2))
    W = (c - n[u] * U - n[v] * V) / n[axis]
    xyz = [None] * 3
    xyz[u], xyz[v], xyz[axis] = U, V, W
    ax.plot_surface(*xyz, color="tan", alpha=0.35, linewidth=0, shade=False)


def render(name, scene, hooke, target):
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([hooke, os.path.join(ROOT, scene), "--output-dir", out], check=True,
                       capture_output=True)
        time, points, ids, tension, strain = frame(out)
        start = frame(out, last=False)[1]
        with open(os.path.join(out, "summary.json")) as f:
            effects = json.load(f)["parameters"]["Scene"]["Effects"]
    fig = plt.figure(figsize=(5.5, 4.5), dpi=110)
    ax = fig.add_subplot(projection="3d")
    # The colour range covers 95 % of the links (the few beyond it, near pins, saturate; the
    # bar's arrows say so), and never shrinks below 1e-6 k R0: tensions at round-off are zero,
    # not data, and a network at rest is drawn in the colour of zero.
    scale = tension_scale(tension, strain)
    limit = max(np.percentile(np.abs(tension), 95), 1e-6 * scale)
    # A solid block of links is a cube of lines: show its surface, the links whose two ends
    # start on a face of the network's first bounding box.
    if len(ids) > 4000:
        spacing = np.median(np.linalg.norm(start[ids[:, 1]] - start[ids[:, 0]], axis=1))
        lo0, hi0 = start.min(axis=0), start.max(axis=0)
        face = ((start - lo0 < 0.3 * spacing) | (hi0 - start < 0.3 * spacing)).any(axis=1)
        keep = face[ids[:, 0]] & face[ids[:, 1]]
        ids, tension = ids[keep], tension[keep]
    width = float(np.clip(3000.0 / len(ids), 0.4, 1.5))
    # Zero is yellow, which shows on the grey panes and on white.
    lines = Line3DCollection(points[ids], cmap="RdYlBu_r", linewidths=width,
                             alpha=1.0 if len(ids) < 4000 else 0.6)
    lines.set_array(tension)
    lines.set_clim(-limit, limit)
    ax.add_collection(lines)
    lo, hi = points.min(axis=0), points.max(axis=0)
    if "Ground" in effects:
        draw_ground(ax, effects["Ground"], lo, hi)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2 or 1.0
    for set_limit, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        set_limit(c - half, c + half)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_pane_color((0.88, 0.88, 0.9, 1.0))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.tick_params(labelsize=7)
    ax.set_title(f"{name}, t = {time:.3g} s", fontsize=10)
    bar = fig.colorbar(lines, ax=ax, shrink=0.6, pad=0.12, extend="both")
    bar.set_label("link tension [N] (blue: compressed)", fontsize=8)
    bar.ax.tick_params(labelsize=7)
    fig.tight_layout()
    fig.savefig(target)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", default=os.path.join(ROOT, "build", "bin", "hooke"))
    p.add_argument("examples", nargs="*", help="the examples to render (default: all): " +
                   ", ".join(EXAMPLES))
    args = p.parse_args()
    for name in set(args.examples) - set(EXAMPLES):
        p.error(f"no example {name!r}; the examples are: {', '.join(EXAMPLES)}")
    gallery = os.path.join(ROOT, "docs", "gallery")
    os.makedirs(gallery, exist_ok=True)
    for name, scene in EXAMPLES.items():
        if args.examples and name not in args.examples:
            continue
        render(name, scene, args.hooke, os.path.join(gallery, f"{name}.png"))
        print(f"docs/gallery/{name}.png")


if __name__ == "__main__":
    main()
