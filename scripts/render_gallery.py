#!/usr/bin/env python3
"""Runs every example and renders its final state to docs/gallery/<example>.png: the links as
lines coloured by tension (matplotlib 3-D, read back from the last ParaView frame with VTK).

    python3 scripts/render_gallery.py [--hooke build/bin/hooke]
"""
import argparse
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
}


def last_frame(out):
    series = ET.parse(os.path.join(out, "hooke.pvd")).getroot().find("Collection")
    time, name = max((float(d.get("timestep")), d.get("file")) for d in series)
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(out, name))
    reader.Update()
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData())
    ids = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 2)
    tension = vtk_to_numpy(grid.GetCellData().GetArray("tension"))
    return time, points, ids, tension


def render(name, scene, hooke, target):
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([hooke, os.path.join(ROOT, scene), "--output-dir", out], check=True,
                       capture_output=True)
        time, points, ids, tension = last_frame(out)
    fig = plt.figure(figsize=(5, 4), dpi=100)
    ax = fig.add_subplot(projection="3d")
    limit = np.abs(tension).max() or 1.0
    lines = Line3DCollection(points[ids], cmap="coolwarm", linewidths=0.8)
    lines.set_array(tension)
    lines.set_clim(-limit, limit)
    ax.add_collection(lines)
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2 or 1.0
    for set_limit, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        set_limit(c - half, c + half)
    ax.set_title(f"{name}, t = {time:.3g} s")
    fig.colorbar(lines, ax=ax, shrink=0.6, label="link tension")
    fig.tight_layout()
    fig.savefig(target)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", default=os.path.join(ROOT, "build", "bin", "hooke"))
    args = p.parse_args()
    gallery = os.path.join(ROOT, "docs", "gallery")
    os.makedirs(gallery, exist_ok=True)
    for name, scene in EXAMPLES.items():
        render(name, scene, args.hooke, os.path.join(gallery, f"{name}.png"))
        print(f"docs/gallery/{name}.png")


if __name__ == "__main__":
    main()
