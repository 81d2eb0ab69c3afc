#!/usr/bin/env python3
"""Partitions by the network's shape (Distribution): the same network, numbered in lattice order
and shuffled, with every effect (springs, gravity, pinned nodes, point loads, dashpots, target
points, ground, beams), run on 1 to 4 ranks. Every run must end where the ordered 1-rank run
ends (to the Newton tolerance: the partition changes the preconditioner's sweep order, not the
root), with the outputs in the input's own numbering; the summary must report a partition that
covers every node once. On 2 ranks the shuffled network must be cut by its coordinates with no
more than 1.25 times the links the ordered one's blocks cut, and the ordered one must keep its
blocks (and its results, bit for bit, against Partition = Blocks)."""
import argparse
import os
import shlex
import subprocess
import sys
import tempfile

from hooke_tools import (mpi_launcher, need, read_summary, scene_xml, vector_lines,
                         write_counted, write_file)

np = need("numpy")


def scene(pinned, steps):
    """The scene: every effect on the network of net.* (lattice() and write())."""
    return scene_xml(f"""<Parameter name="Vertex File" type="string" value="net.vertex"/>
    <Parameter name="Spring File" type="string" value="net.spring"/>
    <Parameter name="Node Mass" type="double" value="0.01"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Pinned Nodes">
        <Parameter name="Nodes" type="Array(int)" value="{{{pinned}}}"/>
      </ParameterList>
      <ParameterList name="Point Loads">
        <Parameter name="File" type="string" value="net.loads"/>
      </ParameterList>
      <ParameterList name="Dashpots">
        <Parameter name="Damping" type="double" value="0.5"/>
      </ParameterList>
      <ParameterList name="Target Points">
        <Parameter name="File" type="string" value="net.target"/>
      </ParameterList>
      <ParameterList name="Ground">
        <Parameter name="Offset" type="double" value="-0.02"/>
      </ParameterList>
      <ParameterList name="Beams">
        <Parameter name="File" type="string" value="net.beam"/>
      </ParameterList>
    </ParameterList>""", 0.004, steps, """
  <ParameterList name="Nonlinear Solver">
    <Parameter name="Relative Tolerance" type="double" value="1e-10"/>
  </ParameterList>""")


def lattice(n, seed):
    """A jittered n^3 lattice (spacing 0.05) with axis and face-diagonal links, a beam along each
    x row, targets on the top layer, loads on one corner column, the bottom corners pinned."""
    rng = np.random.default_rng(seed)
    idx = np.arange(n ** 3).reshape(n, n, n)  # [z, y, x]
    z, y, x = np.meshgrid(*(np.arange(n),) * 3, indexing="ij")
    pos = 0.05 * np.stack([x, y, z], -1).reshape(-1, 3) + rng.uniform(-0.005, 0.005, (n ** 3, 3))
    links = []
    lo, hi, every = slice(0, -1), slice(1, None), slice(None)
    for step in [(0, 0, 1), (0, 1, 0), (1, 0, 0), (0, 1, 1), (1, 0, 1), (1, 1, 0)]:
        a = tuple(lo if s else every for s in step)
        b = tuple(hi if s else every for s in step)
        links.append(np.stack([idx[a].ravel(), idx[b].ravel()], 1))
    links = np.concatenate(links)
    beams = np.stack([idx[:, :, :-2].ravel(), idx[:, :, 1:-1].ravel(), idx[:, :, 2:].ravel()], 1)
    targets = idx[-1].ravel()
    loads = idx[:, 0, 0].ravel()
    pinned = [idx[0, 0, 0], idx[0, 0, -1], idx[0, -1, 0], idx[0, -1, -1]]
    return pos, links, beams, targets, loads, pinned


def write_case(folder, perm, net, steps):
    """The network with node k renamed perm[k]."""
    pos, links, beams, targets, loads, pinned = net
    os.makedirs(folder, exist_ok=True)
    placed = np.empty_like(pos)
    placed[perm] = pos
    rest = np.linalg.norm(pos[links[:, 0]] - pos[links[:, 1]], axis=1)
    write_counted(os.path.join(folder, "net.vertex"), vector_lines(placed))
    write_counted(os.path.join(folder, "net.spring"),
                  [f"{perm[i]} {perm[j]} 300 {r!r}" for (i, j), r in zip(links, rest)])
    write_counted(os.path.join(folder, "net.beam"),
                  [f"{perm[a]} {perm[b]} {perm[c]} 0.05" for a, b, c in beams])
    write_counted(os.path.join(folder, "net.target"), [f"{perm[k]} 20" for k in targets])
    write_counted(os.path.join(folder, "net.loads"), [f"{perm[k]} 0.02 0.01 0" for k in loads])
    return write_file(os.path.join(folder, "scene.xml"),
                      scene(", ".join(str(perm[k]) for k in pinned), steps))


def run(args, scene, ranks, out, extra=()):
    cmd = (mpi_launcher(ranks, args.mpiexec) if ranks > 1 else []) + \
        [args.hooke, scene, "--output-dir", out, *extra]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if proc.returncode != 0:
        sys.exit(f"FAIL: {shlex.join(cmd)} exited {proc.returncode}:\n{proc.stdout[-3000:]}")
    summary = read_summary(out)
    return np.loadtxt(os.path.join(out, "positions.txt")), summary["partition"], summary


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--hooke", required=True)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--size", type=int, default=12, help="lattice nodes per side")
    ap.add_argument("--steps", type=int, default=3)
    ap.add_argument("--ranks", default="1,2,3,4")
    ap.add_argument("--renumber-size", type=int, default=22)
    args = ap.parse_args()
    net = lattice(args.size, seed=7)
    n = len(net[0])
    shuffle = np.random.default_rng(11).permutation(n)
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        ordered = write_case(os.path.join(tmp, "ordered"), np.arange(n), net, args.steps)
        shuffled = write_case(os.path.join(tmp, "shuffled"), shuffle, net, args.steps)
        ref, _, summary = run(args, ordered, 1, os.path.join(tmp, "ref"))
        size = np.linalg.norm(ref.max(0) - ref.min(0))
        # The Newton tolerance as a distance: rtol of the scene's size, with room for the
        # different sweep orders' different last iterates.
        tol = 1e-8 * size
        moved = np.abs(ref - net[0]).max() / size
        if moved < 1e-4:
            failures.append(f"the network barely moved ({moved:.1e} of its size): a weak test")
        for ranks in [int(r) for r in args.ranks.split(",")]:
            for name, scene, perm in (("ordered", ordered, np.arange(n)),
                                      ("shuffled", shuffled, shuffle)):
                x, part, _ = run(args, scene, ranks, os.path.join(tmp, f"{name}{ranks}"))
                d = np.abs(x[perm] - ref).max()
                print(f"{name:8s} {ranks} ranks: {part['method']:11s} "
                      f"renumbered={part['renumbered']!s:5s} cut {part['cut_links']:6d}  "
                      f"ghosts {[r['ghosts'] for r in part['ranks']]}  "
                      f"|x - x_ref| = {d / size:.2e} of the size")
                if d > tol:
                    failures.append(f"{name} on {ranks} ranks ends {d / size:.2e} of the size from "
                                    f"the ordered 1-rank run")
                if sum(r["nodes"] for r in part["ranks"]) != n or len(part["ranks"]) != ranks:
                    failures.append(f"{name} on {ranks} ranks: the partition {part['ranks']} does "
                                    f"not cover {n} nodes on {ranks} ranks")
                if ranks == 2:
                    if name == "ordered":
                        blocks_cut = part["cut_links"]
                        if part["method"] != "Blocks":
                            failures.append(f"the ordered network on 2 ranks left its blocks for "
                                            f"{part['method']}")
                        y, _, _ = run(args, scene, 2, os.path.join(tmp, "blocks2"),
                                      ["--set", "Distribution/Partition=Blocks"])
                        if not np.array_equal(x, y):
                            failures.append("Automatic on the ordered network differs from Blocks")
                    else:
                        if part["method"] != "Coordinates":
                            failures.append(f"the shuffled network on 2 ranks was cut by "
                                            f"{part['method']}, not by its coordinates")
                        if part["cut_links"] > 1.25 * blocks_cut:
                            failures.append(f"the shuffled network's cut ({part['cut_links']} "
                                            f"links) is over 1.25 x the ordered one's "
                                            f"({blocks_cut})")
                        for method in ("Graph",):
                            y, other, _ = run(args, scene, 2, os.path.join(tmp, method),
                                              ["--set", f"Distribution/Partition={method}",
                                               "--set", "Distribution/Renumber=Hilbert"])
                            d = np.abs(y[perm] - ref).max()
                            print(f"shuffled 2 ranks: {other['method']:11s} renumbered="
                                  f"{other['renumbered']!s:5s} cut {other['cut_links']:6d}  "
                                  f"|x - x_ref| = {d / size:.2e} of the size")
                            if d > tol or other["method"] != method or not other["renumbered"]:
                                failures.append(f"Partition = {method} with Hilbert: {other}, "
                                                f"{d / size:.2e} of the size off")
                            if other["cut_links"] > 1.25 * blocks_cut:
                                failures.append(f"{method}'s cut ({other['cut_links']}) is over "
                                                f"1.25 x the ordered blocks' ({blocks_cut})")
        # Renumbering pays (and Automatic takes it) only where a rank's nodes outgrow the
        # caches: a larger network, one rank, one step.
        big = lattice(args.renumber_size, seed=3)
        m = len(big[0])
        perm = np.random.default_rng(5).permutation(m)
        xs = {}
        for name, p in (("ordered", np.arange(m)), ("shuffled", perm)):
            scene = write_case(os.path.join(tmp, "big-" + name), p, big, 1)
            x, part, _ = run(args, scene, 1, os.path.join(tmp, "big-out-" + name))
            xs[name] = x[p]
            print(f"{name:8s} {args.renumber_size}^3, 1 rank: renumbered={part['renumbered']}")
            if part["renumbered"] != (name == "shuffled"):
                failures.append(f"{name} {args.renumber_size}^3 on 1 rank: renumbered = "
                                f"{part['renumbered']}")
        span = np.linalg.norm(xs["ordered"].max(0) - xs["ordered"].min(0))
        d = np.abs(xs["ordered"] - xs["shuffled"]).max() / span
        print(f"renumbered shuffled against ordered: {d:.2e} of the size")
        if d > 1e-8:
            failures.append(f"the renumbered shuffled network ends {d:.2e} of its size away")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
