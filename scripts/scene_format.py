#!/usr/bin/env python3
"""Writes docs/scene-format.md from `hooke --print-valid-parameters`, so the reference of every
key, its type, default and meaning is the program's own. With --check, only compares and
exits non-zero when the document has drifted (a test runs that).

    python3 scripts/scene_format.py [--hooke build/bin/hooke] [--check]
"""
import argparse
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join(ROOT, "docs", "scene-format.md")
# Handed to Trilinos as they are: listed by their top level only.
OPAQUE = {"Linear Solver", "Nonlinear Solver/NOX"}

HEADER = """# Scene format

A scene is a Teuchos parameter list, in XML (`scene.xml`) or in YAML (`scene.yaml`, `.yml`),
with the same keys, defaults, validation and messages. This page is generated from
`hooke --print-valid-parameters` by `python3 scripts/scene_format.py` (a test fails when it
drifts). Every key has a default, a validator and a doc string; an unknown or mistyped key is an
error naming the file and line and listing the valid keys. Paths of data files are relative to
the scene file's folder. `Scene/Effects/<name>` sublists exist only when the scene names them;
`Scene/Generator` only when given.

`Linear Solver` is a Stratimikos list (validated by Stratimikos, Belos and Ifpack2 themselves;
the presets in `xml-params/linear-solver/` are the place to start) and `Nonlinear Solver/NOX` is
handed to NOX as it is. Hooke adds one key to Stratimikos's `Preconditioner Types/Ifpack2` list:
`Reuse Symbolic Setup` (bool, default `true`): when Newton hands over the same matrix with new
values, the Ifpack2 preconditioner is kept and only its numeric `compute()` is redone.

File formats (IBAMR's): `.vertex` first line N, then `x y z` a line (two values: z = 0);
`.spring` first line M, then `i j stiffness rest_length` (0-based, further columns ignored);
mass file: N, then one mass a line; velocity file: N, then `vx vy vz`; `.anchor`: M, then one
node index a line; point loads: M, then `i fx fy fz`; `.target`: M, then `i kappa [eta]`;
per-link values: M (the number of links), then one value a line. `#` starts a comment.
A mesh (`Mesh File`, in place of vertex and spring files): a legacy VTK file (`.vtk`, ASCII,
`UNSTRUCTURED_GRID` or `POLYDATA`, as VTK, ParaView and meshio write it), a Gmsh file (`.msh`,
ASCII, formats 2.2 and 4.1, first-order elements) or a Wavefront OBJ file (`.obj`); its points are the nodes, each distinct edge of its cells (lines, polygons,
tetrahedra, hexahedra, wedges, pyramids) one spring of the edge's length, stiffness `Uniform
Spring Stiffness`; with `Mesh Density` the nodes' masses are lumped from the lines', polygons' or
tetrahedra's length, area or volume. `Pinned Nodes/Box` picks a mesh's boundary by position,
`Pinned Nodes/Mesh Groups` by name (Gmsh's physical groups, named in `$PhysicalNames` before
the elements as Gmsh writes them, and OBJ's `g` groups). A file gives its points once (one
`POINTS`, one `$Nodes`).
A chain of three nodes, two springs of stiffness 100 and rest length 1:

```
# chain.vertex        # chain.spring
3                     2
0 0 0                 0 1 100 1.0
1 0 0                 1 2 100 1.0
2 0 0
```

In YAML (Teuchos's reader; `hooke --print-valid-parameters --yaml` prints every key with its
documentation as comments), one top-level key of any name holds the lists, indented with spaces;
`5` is an integer, `5.0` or `1e-3` a number (an integer is taken where a number belongs), `'5'`
text, `[0, 0, -9.81]` an array, `{}` an empty sublist; a key holding `: ` is quoted. A
mis-indented key, a tab or a key given twice is an error with its line. So is what Teuchos's
reader would silently misread: a `#` inside a plain value (quote it), an escape in double quotes
(write the character, or use single quotes), a folded text (`>`; `|` works), an empty array
(leave the key out), a `- item` list (write `[a, b]`), a tag or an anchor. In the Trilinos lists
an integer is taken for a number where Stratimikos, Belos or Ifpack2 know the key; elsewhere
write `1.0`.

```yaml
Hooke:
  Scene:
    Generator: {Type: Lattice}
    Effects:
      Gravity: {}
      "Pinned Nodes": {Nodes: [0, 1]}
  Time Integration:
    Time Step: 1e-3
```

Outputs open in ParaView: `Output/Directory/hooke.pvd` lists the `.vtu` frames with their
times (File > Open > hooke.pvd, then Apply; colour by `tension` or `velocity`).

| key | type | default | meaning |
| --- | --- | --- | --- |
"""  # noqa: E501  (the page's own text: its lines are the document's, not code)


def pretty(kind, value):
    """17-digit XML values as a person writes them: 1e-10, not 1.00000000000000004e-10."""
    def number(v):
        return "%.12g" % float(v)

    if kind == "double":
        return number(value)
    if kind == "Array(double)":
        items = [v for v in value.strip("{}").split(",") if v.strip()]
        return "{" + ", ".join(number(v) for v in items) + "}"
    return value


def rows(node, path):
    for child in node:
        name = child.get("name")
        key = f"{path}/{name}" if path else name
        if child.tag == "ParameterList":
            yield f"| **{key}** | sublist | | |"
            if key not in OPAQUE:
                yield from rows(child, key)
        elif child.tag == "Parameter":
            value = pretty(child.get("type"), child.get("value", ""))
            yield f"| {key} | {child.get('type')} | `{value}` | {child.get('docString', '')} |"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hooke", default=os.path.join(ROOT, "build", "bin", "hooke"))
    p.add_argument("--check", action="store_true")
    args = p.parse_args()
    xml = subprocess.run([args.hooke, "--print-valid-parameters"], check=True,
                         capture_output=True, text=True).stdout
    tree = ET.fromstring(xml)
    text = HEADER + "\n".join(r.replace("\n", " ") for r in rows(tree, "")) + "\n"
    if args.check:
        current = ""
        if os.path.exists(DOC):
            with open(DOC) as f:
                current = f.read()
        if current != text:
            sys.exit(f"{DOC} has drifted from hooke --print-valid-parameters; "
                     "run python3 scripts/scene_format.py")
        return
    with open(DOC, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
