#!/usr/bin/env python3
"""Runs every example and renders its final state to docs/gallery/<example>.png with VTK, as
ParaView would draw the last frame of hooke.pvd: the links as tubes coloured by tension (a solid
block by its surface links), a colour bar in newtons, axes in metres, the ground plane where the
scene has one.

    python3 scripts/render_gallery.py [--hooke build/bin/hooke] [example ...]

VTK renders through an X display: without one the script runs itself again under xvfb-run
(Debian's xvfb package).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from python_needs import need  # noqa: E402

np = need("numpy")
vtk = need("vtk")
numpy_support = need("vtk.util.numpy_support")
colormaps = need("matplotlib").colormaps
vtk_to_numpy = numpy_support.vtk_to_numpy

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


def lines_of(points, ids, tension):
    grid = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=True))
    grid.SetPoints(pts)
    cells = vtk.vtkCellArray()
    offsets = numpy_support.numpy_to_vtkIdTypeArray(np.arange(0, 2 * len(ids) + 1, 2), deep=True)
    conn = numpy_support.numpy_to_vtkIdTypeArray(np.ascontiguousarray(ids.ravel()), deep=True)
    cells.SetData(offsets, conn)
    grid.SetLines(cells)
    values = numpy_support.numpy_to_vtk(np.ascontiguousarray(tension, dtype=float), deep=True)
    values.SetName("tension")
    grid.GetCellData().SetScalars(values)
    return grid


def lookup_table(limit):
    """RdYlBu reversed: compressed blue, zero yellow (which shows on white), stretched red."""
    table = vtk.vtkLookupTable()
    table.SetNumberOfTableValues(256)
    cmap = colormaps["RdYlBu_r"]
    for i in range(256):
        table.SetTableValue(i, *cmap(i / 255.0))
    table.SetRange(-limit, limit)
    table.SetBelowRangeColor(*cmap(0.0))
    table.SetAboveRangeColor(*cmap(1.0))
    table.UseBelowRangeColorOn()
    table.UseAboveRangeColorOn()
    table.Build()
    return table


def ground_actor(ground, lo, hi):
    """The plane n . x = c of the Ground effect, a square under the network's bounding box."""
    n = np.array([float(v) for v in ground["Normal"].strip("{}").split(",")])
    n /= np.linalg.norm(n)
    c = float(ground["Offset"])
    centre = (lo + hi) / 2
    centre = centre - (centre @ n - c) * n  # projected onto the plane
    half = 0.45 * np.linalg.norm(hi - lo) or 1.0
    u = np.cross(n, [1, 0, 0] if abs(n[0]) < 0.9 else [0, 1, 0])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    plane = vtk.vtkPlaneSource()
    plane.SetOrigin(*(centre - half * u - half * v))
    plane.SetPoint1(*(centre + half * u - half * v))
    plane.SetPoint2(*(centre - half * u + half * v))
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(plane.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.82, 0.71, 0.55)
    actor.GetProperty().SetOpacity(0.55)
    return actor


def render(name, scene, hooke, target):
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([hooke, os.path.join(ROOT, scene), "--output-dir", out], check=True,
                       capture_output=True)
        time, points, ids, tension, strain = frame(out)
        start = frame(out, last=False)[1]
        with open(os.path.join(out, "summary.json")) as f:
            effects = json.load(f)["parameters"]["Scene"]["Effects"]
    # The colour range covers 95 % of the links (the few beyond it, near pins, saturate; the
    # bar's end colours say so), and never shrinks below 1e-6 k R0: tensions at round-off are
    # zero, not data, and a network at rest is drawn in the colour of zero.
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
    lo, hi = points.min(axis=0), points.max(axis=0)
    size = float(np.linalg.norm(hi - lo)) or 1.0
    length = np.median(np.linalg.norm(points[ids[:, 1]] - points[ids[:, 0]], axis=1))
    tubes = vtk.vtkTubeFilter()
    tubes.SetInputData(lines_of(points, ids, tension))
    thinnest = 0.0008 if len(ids) > 2000 else 0.003  # a filament stays visible
    tubes.SetRadius(float(np.clip(0.06 * length, thinnest * size, 0.006 * size)))
    tubes.SetNumberOfSides(8)
    tubes.CappingOn()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(tubes.GetOutputPort())
    table = lookup_table(limit)
    mapper.SetLookupTable(table)
    mapper.SetScalarModeToUseCellData()
    mapper.UseLookupTableScalarRangeOn()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    renderer.AddActor(actor)
    if "Ground" in effects:
        renderer.AddActor(ground_actor(effects["Ground"], lo, hi))
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(table)
    bar.SetTitle("tension [N]\n(blue: compressed)")
    bar.SetNumberOfLabels(5)
    bar.SetLabelFormat("%-#8.3g")
    bar.SetPosition(0.05, 0.12)
    bar.SetWidth(0.8)
    bar.SetHeight(0.72)
    for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        text.SetColor(0.1, 0.1, 0.1)
        text.ItalicOff()
        text.ShadowOff()
        text.SetFontSize(13)
    bar.UnconstrainedFontSizeOn()
    # The bar has a viewport of its own, so that the network never runs under it.
    legend = vtk.vtkRenderer()
    legend.SetBackground(1, 1, 1)
    legend.SetViewport(0.84, 0, 1, 1)
    legend.AddActor2D(bar)
    title = vtk.vtkTextActor()
    title.SetInput(f"{name}, t = {time:.3g} s")
    title.GetTextProperty().SetColor(0.1, 0.1, 0.1)
    title.GetTextProperty().SetFontSize(18)
    title.SetPosition(12, 12)
    renderer.AddActor2D(title)

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(880, 700)
    window.SetMultiSamples(8)
    window.AddRenderer(renderer)
    window.AddRenderer(legend)
    renderer.SetViewport(0, 0, 0.84, 1)
    camera = renderer.GetActiveCamera()
    centre = (lo + hi) / 2
    camera.SetFocalPoint(*centre)
    # From the side of a flat network (a filament, a sheet), obliquely at a solid one.
    flat = [a for a in range(3) if hi[a] - lo[a] < 0.02 * size]
    view = np.array([1.3, -1.9, 1.1])
    if flat:
        view = 0.35 * view / np.linalg.norm(view)
        view[flat[0]] = 1.0
    up = [0, 0, 1] if abs(view[2]) < 0.9 * np.linalg.norm(view) else [0, 1, 0]
    camera.SetPosition(*(centre + size * view))
    camera.SetViewUp(*up)
    renderer.ResetCamera()
    camera.Zoom(0.8 if flat else 1.05)  # room for the axes' labels
    axes = vtk.vtkCubeAxesActor()
    bounds = [v for pair in zip(lo, hi) for v in pair]
    for a in range(3):  # a flat network still gets a readable axis
        if bounds[2 * a + 1] - bounds[2 * a] < 1e-3 * size:
            bounds[2 * a] -= 0.15 * size
            bounds[2 * a + 1] += 0.15 * size
    axes.SetBounds(bounds)
    axes.SetCamera(camera)
    axes.SetXTitle("x [m]")
    axes.SetYTitle("y [m]")
    axes.SetZTitle("z [m]")
    axes.SetFlyModeToOuterEdges()
    axes.SetScreenSize(7.0)
    axes.SetLabelOffset(12)
    axes.SetTitleOffset(18)
    for a, fmt in enumerate(("%-#.2g", "%-#.2g", "%-#.2g")):
        getattr(axes, "Set" + "XYZ"[a] + "LabelFormat")(fmt)
    axes.SetGridLineLocation(axes.VTK_GRID_LINES_FURTHEST)
    axes.DrawXGridlinesOn()
    axes.DrawYGridlinesOn()
    axes.DrawZGridlinesOn()
    for a in range(3):
        axes.GetTitleTextProperty(a).SetColor(0.15, 0.15, 0.15)
        axes.GetLabelTextProperty(a).SetColor(0.15, 0.15, 0.15)
    for prop in (axes.GetXAxesLinesProperty(), axes.GetYAxesLinesProperty(),
                 axes.GetZAxesLinesProperty()):
        prop.SetColor(0.3, 0.3, 0.3)
    for prop in (axes.GetXAxesGridlinesProperty(), axes.GetYAxesGridlinesProperty(),
                 axes.GetZAxesGridlinesProperty()):
        prop.SetColor(0.85, 0.85, 0.85)
    renderer.AddActor(axes)
    window.Render()
    image = vtk.vtkWindowToImageFilter()
    image.SetInput(window)
    image.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(target)
    writer.SetInputConnection(image.GetOutputPort())
    writer.Write()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", default=os.path.join(ROOT, "build", "bin", "hooke"))
    p.add_argument("examples", nargs="*", help="the examples to render (default: all): " +
                   ", ".join(EXAMPLES))
    args = p.parse_args()
    if not os.environ.get("DISPLAY") and not os.environ.get("HOOKE_GALLERY_UNDER_XVFB"):
        if not shutil.which("xvfb-run"):
            sys.exit("render_gallery.py: VTK needs an X display to render; none is set and "
                     "xvfb-run is missing (apt-get install xvfb)")
        env = dict(os.environ, HOOKE_GALLERY_UNDER_XVFB="1")
        sys.exit(subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24",
                                 sys.executable] + sys.argv, env=env).returncode)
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
