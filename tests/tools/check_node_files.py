#!/usr/bin/env python3
"""The effects' files of node records (anchors, point loads, targets and their positions) reach
the owners of their nodes, read by rank 0 a chunk at a time (io::OwnedRecords), and so do beam
files, each rank first given a block of their records (io::readRecordBlock): two scenes whose
node numbers are shuffled, so that a partition by coordinates gives every rank nodes from all
over each file, run on 1, 2 and 3 ranks. Every run must end where the 1-rank run ends (to the
Newton tolerance), and rank 0 must give the 1-rank run's warnings, word for word and in order:
targets repeated in one file (IBAMR keeps a node's first), targets a structure's Target File
gives nodes the effect's File gave already, a Target Positions File's positions, one a kept
target, beams of zero rigidity and beam lines with values beyond those read. A target, pin,
load or beam dealt to the wrong rank would move the nodes or lose a warning."""
import argparse
import os
import shlex
import subprocess
import sys
import tempfile

from hooke_tools import mpi_launcher, need, scene_xml, vector_lines, write_counted, write_file

np = need("numpy")


def lattice(n, seed, shift):
    """A jittered n x n x n lattice (spacing 0.05) with axis links, its node numbers shuffled:
    positions, links and the permutation (lattice node k is file node perm[k])."""
    rng = np.random.default_rng(seed)
    idx = np.arange(n ** 3).reshape(n, n, n)  # [z, y, x]
    z, y, x = np.meshgrid(*(np.arange(n),) * 3, indexing="ij")
    pos = 0.05 * np.stack([x, y, z], -1).reshape(-1, 3) + rng.uniform(-0.004, 0.004, (n ** 3, 3))
    pos[:, 2] += shift
    links = []
    for axis in range(3):
        lo = tuple(slice(0, -1) if a == axis else slice(None) for a in range(3))
        hi = tuple(slice(1, None) if a == axis else slice(None) for a in range(3))
        links.append(np.stack([idx[lo].ravel(), idx[hi].ravel()], 1))
    return pos, np.concatenate(links), rng.permutation(n ** 3), idx


def write_structure(folder, name, net):
    pos, links, perm, _ = net
    placed = np.empty_like(pos)
    placed[perm] = pos
    rest = 0.97 * np.linalg.norm(pos[links[:, 0]] - pos[links[:, 1]], axis=1)
    write_counted(os.path.join(folder, name + ".vertex"), vector_lines(placed))
    write_counted(os.path.join(folder, name + ".spring"),
                  [f"{perm[i]} {perm[j]} 200 {r!r}" for (i, j), r in zip(links, rest)])


def beam_lines(net, offset=0):
    """A beam along each x row of the lattice, every seventh of zero rigidity, one line with a
    value beyond those read; node numbers as the file's, plus `offset`."""
    _, _, perm, idx = net
    rows = np.stack([idx[:, :, :-2].ravel(), idx[:, :, 1:-1].ravel(), idx[:, :, 2:].ravel()], 1)
    lines = []
    for b, (p, c, n) in enumerate(perm[rows] + offset):
        rigidity = 0 if b % 7 == 3 else 0.002
        lines.append(f"{p} {c} {n} {rigidity}" + (" 0 0 0 5" if b == 4 else ""))
    return lines


def effects(targets, pins, loads, beams):
    return f"""<Parameter name="Node Mass" type="double" value="0.01"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Beams">{beams}</ParameterList>
      <ParameterList name="Pinned Nodes">{pins}</ParameterList>
      <ParameterList name="Point Loads">{loads}</ParameterList>
      <ParameterList name="Target Points">{targets}</ParameterList>
    </ParameterList>"""


def param(key, value):
    return f'<Parameter name="{key}" type="string" value="{value}"/>'


SOLVER = """
  <ParameterList name="Nonlinear Solver">
    <Parameter name="Relative Tolerance" type="double" value="1e-10"/>
  </ParameterList>"""


def one_structure(folder, n):
    """One structure, read in blocks; its targets repeat nodes, and their positions are given."""
    net = lattice(n, 3, 0.0)
    pos, _, perm, idx = net
    write_structure(folder, "one", net)
    top = perm[idx[-1].ravel()]
    # Every top node a target, some twice (the repeats far from their first lines), each kept
    # target's position lifted a little.
    again = top[::5]
    write_counted(os.path.join(folder, "one.target"),
                  [f"{k} 30 0.1" for k in top] + [f"{k} 99" for k in again])
    placed = np.empty_like(pos)
    placed[perm] = pos
    write_counted(os.path.join(folder, "one.targetpos"),
                  vector_lines(placed[top] + [0.0, 0.0, 0.01]))
    bottom = perm[idx[0].ravel()]
    write_counted(os.path.join(folder, "one.anchor"), [str(k) for k in bottom[::3]] +
                  [str(bottom[0])])
    middle = perm[idx[n // 2, 0, :]]
    write_counted(os.path.join(folder, "one.loads"),
                  [f"{k} 0.01 0 0.002" for k in middle] + [f"{middle[0]} 0 0.01 0"])
    write_counted(os.path.join(folder, "one.beam"), beam_lines(net))
    return write_file(os.path.join(folder, "one.xml"), scene_xml(
        param("Vertex File", "one.vertex") + param("Spring File", "one.spring") +
        effects(param("File", "one.target") + param("Target Positions File", "one.targetpos"),
                param("File", "one.anchor"), param("File", "one.loads"),
                param("File", "one.beam")),
        0.004, 3, SOLVER))


def two_structures(folder, n):
    """Two structures, read on rank 0: the effect's File numbers both structures' nodes, and
    the upper one's Target File gives some of them targets again."""
    a, b = lattice(n, 5, 0.0), lattice(n, 7, 0.05 * n)
    write_structure(folder, "a", a)
    write_structure(folder, "b", b)
    size = n ** 3
    a_top, b_bottom = a[2][a[3][-1].ravel()], b[2][b[3][0].ravel()]
    write_counted(os.path.join(folder, "b.xspring"),
                  [f"{i} {size + j} 100 0.05" for i, j in zip(a_top, b_bottom)])
    b_top = b[2][b[3][-1].ravel()]
    write_counted(os.path.join(folder, "all.target"),
                  [f"{size + k} 25" for k in b_top[::2]] + [f"{k} 5" for k in a_top[::7]] +
                  [f"{size + b_top[0]} 1"])
    write_counted(os.path.join(folder, "b.target"),
                  [f"{k} 40 0.2" for k in b_top] + [f"{b_top[1]} 7"])
    a_bottom = a[2][a[3][0].ravel()]
    write_counted(os.path.join(folder, "a.anchor"), [str(k) for k in a_bottom[::2]])
    write_counted(os.path.join(folder, "all.loads"),
                  [f"{size + k} 0.005 0 0" for k in b_top[::3]])
    write_counted(os.path.join(folder, "all.beam"), beam_lines(a))
    write_counted(os.path.join(folder, "b.beam"), beam_lines(b)[::2])

    def structure(name, extra=""):
        return (f'<ParameterList name="{name}">' + param("Vertex File", name + ".vertex") +
                param("Spring File", name + ".spring") + extra + "</ParameterList>")

    return write_file(os.path.join(folder, "two.xml"), scene_xml(
        '<ParameterList name="Structures">' + structure("a", param("Anchor File", "a.anchor")) +
        structure("b", param("Target File", "b.target") + param("Beam File", "b.beam") +
                  param("Cross Spring File", "b.xspring")) + "</ParameterList>" +
        effects(param("File", "all.target"), "", param("File", "all.loads"),
                param("File", "all.beam")),
        0.004, 3, SOLVER))


def run(args, scene, ranks, out):
    cmd = (mpi_launcher(ranks, args.mpiexec) if ranks > 1 else []) + \
        [args.hooke, scene, "--output-dir", out, "--set", "Distribution/Partition=Coordinates"]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        sys.exit(f"FAIL: {shlex.join(cmd)} exited {proc.returncode}:\n{proc.stderr[-3000:]}")
    warnings = [line for line in proc.stderr.splitlines() if line.startswith("hooke: warning:")]
    return np.loadtxt(os.path.join(out, "positions.txt")), warnings


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--hooke", required=True)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--size", type=int, default=8, help="lattice nodes per side")
    args = ap.parse_args()
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, make, expected in (
                ("one structure", one_structure,
                 ["has a target on line", "zero rigidity", "only the first 7"]),
                ("two structures", two_structures,
                 ["has a target on line", "has a target in", "zero rigidity"])):
            scene = make(tmp, args.size)
            ref, warnings = run(args, scene, 1, os.path.join(tmp, "ref"))
            print(f"{name}, 1 rank: {len(warnings)} warnings")
            for w in warnings:
                print("  " + w)
            for words in expected:
                if not any(words in w for w in warnings):
                    failures.append(f"{name}: no warning says '{words}': a weak test")
            size = np.linalg.norm(ref.max(0) - ref.min(0))
            for ranks in (2, 3):
                x, theirs = run(args, scene, ranks, os.path.join(tmp, f"out{ranks}"))
                d = np.abs(x - ref).max() / size
                print(f"{name}, {ranks} ranks: |x - x_1| = {d:.2e} of the size, "
                      f"warnings {'the same' if theirs == warnings else 'DIFFERENT'}")
                if d > 1e-8:
                    failures.append(f"{name} on {ranks} ranks ends {d:.2e} of the size from "
                                    f"the 1-rank run")
                if theirs != warnings:
                    failures.append(f"{name} on {ranks} ranks: rank 0 warns\n  " +
                                    "\n  ".join(theirs) + "\nnot\n  " + "\n  ".join(warnings))
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
