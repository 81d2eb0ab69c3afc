#!/usr/bin/env python3
"""Writes the distance-to-root cases of the hard suite (tests/hard/README.md, "Converged must
mean converged"; issue 13), committed; rerun only to change a case (deterministic: seeded).

Each case folder gets net.vertex / net.spring (IBAMR formats), the optional net.mass,
net.velocity, net.target and net.targetpos, scene.xml, and root.json: what
tests/tools/check_root.py must measure there (the exact-Newton distance of Hooke's answer to the
root of the checked step, and the comparisons). `ibamr_filament` is copied byte for byte from
../shared/cases/ibamr_filament when that folder exists (CI runs on a clean clone without it, so
the copy is committed)."""
import json
import math
import os
import random
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED_FILAMENT = os.path.normpath(os.path.join(HERE, "../../../shared/cases/ibamr_filament"))


def lattice(nx, ny, nz, h, jitter, rng, origin=(0.0, 0.0, 0.0)):
    """nx * ny * nz nodes, axis and face-diagonal links (as make_cases.py builds them); jitter
    moves every coordinate by up to jitter * h. Returns positions and links (i, j)."""
    idx = lambda x, y, z: x + nx * (y + ny * z)
    pos = [[origin[0] + x * h + jitter * h * rng.uniform(-1, 1),
            origin[1] + y * h + jitter * h * rng.uniform(-1, 1),
            origin[2] + z * h + jitter * h * rng.uniform(-1, 1)]
           for z in range(nz) for y in range(ny) for x in range(nx)]
    links = []
    for z in range(nz):
        for y in range(ny):
            for x in range(nx):
                k = idx(x, y, z)
                for dx, dy, dz in [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, -1, 0),
                                   (1, 0, 1), (1, 0, -1), (0, 1, 1), (0, 1, -1)]:
                    X, Y, Z = x + dx, y + dy, z + dz
                    if 0 <= X < nx and 0 <= Y < ny and 0 <= Z < nz:
                        links.append((k, idx(X, Y, Z)))
    return pos, links


def sheet(n, h):
    """An n x n sheet in the plane z = 0: axis links and both diagonals of every square."""
    idx = lambda x, y: x + n * y
    pos = [[x * h, y * h, 0.0] for y in range(n) for x in range(n)]
    links = []
    for y in range(n):
        for x in range(n):
            for dx, dy in [(1, 0), (0, 1), (1, 1), (1, -1)]:
                X, Y = x + dx, y + dy
                if 0 <= X < n and 0 <= Y < n:
                    links.append((idx(x, y), idx(X, Y)))
    return pos, links


def dist(a, b):
    return math.sqrt(sum((p - q) ** 2 for p, q in zip(a, b)))


def bbox_diagonal(pos):
    return math.sqrt(sum((max(p[a] for p in pos) - min(p[a] for p in pos)) ** 2 for a in range(3)))


def unit_vector(rng):
    while True:
        v = [rng.gauss(0, 1) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in v))
        if n > 1e-3:
            return [c / n for c in v]


def random_velocities(n, rng, scale):
    return [[scale * rng.uniform(-1, 1) for _ in range(3)] for _ in range(n)]


def omega_max(pos, springs, masses):
    """Largest natural frequency of the network linearised at its initial state."""
    import numpy as np
    x = np.array(pos)
    n = len(x)
    K = np.zeros((3 * n, 3 * n))
    for i, j, S, R0 in springs:
        d = x[j] - x[i]
        R = np.linalg.norm(d)
        e = d / R
        P = np.outer(e, e)
        B = S * P + S * (R - R0) / R * (np.eye(3) - P)
        for a, b, s in ((i, i, 1), (j, j, 1), (i, j, -1), (j, i, -1)):
            K[3 * a:3 * a + 3, 3 * b:3 * b + 3] += s * B
    m = np.repeat(np.array(masses), 3)
    return math.sqrt(max(np.linalg.eigvalsh(K / np.sqrt(np.outer(m, m)))))


def write_case(name, pos, springs, root, mass=None, masses=None, velocities=None, dt=0.01,
               steps=1, effects="", targets=None, target_positions=None, solver=""):
    d = os.path.join(HERE, name)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "net.vertex"), "w") as f:
        f.write(f"{len(pos)}\n" + "".join("%.17g %.17g %.17g\n" % tuple(p) for p in pos))
    with open(os.path.join(d, "net.spring"), "w") as f:
        f.write(f"{len(springs)}\n" + "".join("%d %d %.17g %.17g\n" % s for s in springs))
    files = ['<Parameter name="Vertex File" type="string" value="net.vertex"/>',
             '<Parameter name="Spring File" type="string" value="net.spring"/>']
    if masses is not None:
        with open(os.path.join(d, "net.mass"), "w") as f:
            f.write(f"{len(masses)}\n" + "".join("%.17g\n" % m for m in masses))
        files.append('<Parameter name="Mass File" type="string" value="net.mass"/>')
    else:
        files.append(f'<Parameter name="Node Mass" type="double" value="{mass!r}"/>')
    if velocities is not None:
        with open(os.path.join(d, "net.velocity"), "w") as f:
            f.write(f"{len(velocities)}\n" +
                    "".join("%.17g %.17g %.17g\n" % tuple(v) for v in velocities))
        files.append('<Parameter name="Velocity File" type="string" value="net.velocity"/>')
    if targets is not None:
        with open(os.path.join(d, "net.target"), "w") as f:
            f.write(f"{len(targets)}\n" + "".join(
                ("%d %.17g\n" % t) if len(t) == 2 else ("%d %.17g %.17g\n" % t) for t in targets))
        with open(os.path.join(d, "net.targetpos"), "w") as f:
            f.write(f"{len(target_positions)}\n" +
                    "".join("%.17g %.17g %.17g\n" % tuple(p) for p in target_positions))
        effects += """
      <ParameterList name="Target Points">
        <Parameter name="File" type="string" value="net.target"/>
        <Parameter name="Target Positions File" type="string" value="net.targetpos"/>
      </ParameterList>"""
    body = "\n    ".join(files)
    if effects:
        body += f"""
    <ParameterList name="Effects">{effects}
    </ParameterList>"""
    with open(os.path.join(d, "scene.xml"), "w") as f:
        f.write(f"""<!-- Root case '{name}' (tests/hard/README.md); generated by make_root_cases.py. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    {body}
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="{dt!r}"/>
    <Parameter name="Number of Steps" type="int" value="{steps}"/>
  </ParameterList>{solver}
  <ParameterList name="Output">
    <Parameter name="Progress Every" type="int" value="-1"/>
  </ParameterList>
</ParameterList>
""")
    meta = {"max_distance": 1e-8, "steps": steps, "compare_ranks": True, "rank_tol": 1e-9}
    meta.update(root)
    with open(os.path.join(d, "root.json"), "w") as f:
        json.dump(meta, f, indent=1)
        f.write("\n")


def prestressed(pos, links, S, factor):
    return [(i, j, S, factor * dist(pos[i], pos[j])) for i, j in links]


def main():
    # A 20 x 20 sheet (spacing 0.05, node mass 1e-3, S = 100, axis and diagonal links, at rest)
    # whose every 7th node is tied, with stiffness 1e12, to a target 0.5 away in a random
    # direction: h^2 kappa |T - X| dwarfs every other residual entry.
    rng = random.Random(1301)
    pos, links = sheet(20, 0.05)
    springs = prestressed(pos, links, 100.0, 1.0)
    tied = list(range(0, len(pos), 7))
    where = []
    for k in tied:
        v = unit_vector(rng)
        where.append([pos[k][a] + 0.5 * v[a] for a in range(3)])
    note = ("every 7th node of a 20x20 sheet tied to a target 0.5 away, kappa 1e12")
    write_case("tied_sheet", pos, springs, {"note": note}, mass=1e-3, dt=0.005,
               targets=[(k, 1e12) for k in tied], target_positions=where)
    write_case("tied_sheet_damped", pos, springs, {"note": note + ", target damping eta 1e3"},
               mass=1e-3, dt=0.005, targets=[(k, 1e12, 1e3) for k in tied],
               target_positions=where)

    # Two prestressed 3x3x3 lattices 100 apart, moving, and 10 isolated nodes with masses
    # 1e-8 ... 1e8 (log-uniform steps), moving. Each lattice is judged against its own size,
    # the isolated nodes against the first lattice's.
    rng = random.Random(1302)
    a, la = lattice(3, 3, 3, 0.1, 0.1, rng)
    b, lb = lattice(3, 3, 3, 0.1, 0.1, rng, origin=(100.0, 0.0, 0.0))
    pos = a + b
    links = la + [(i + len(a), j + len(a)) for i, j in lb]
    springs = prestressed(pos, links, 100.0, 0.9)
    masses = [0.01] * len(pos)
    for k in range(10):
        pos.append([5.0 + 10.0 * k, rng.uniform(0, 1), rng.uniform(0, 1)])
        masses.append(10.0 ** (-8 + 16 * k / 9))
    write_case("disconnected", pos, springs,
               {"per_component": True, "length_scale_nodes": [0, 27],
                "note": "two lattices 100 apart + 10 isolated nodes, masses 1e-8 ... 1e8"},
               masses=masses, velocities=random_velocities(len(pos), rng, 0.5), dt=0.01)

    # A prestressed 4x4x4 lattice, moving, and one unlinked particle of mass 1e6 moving at 1
    # m/s (the last node); and the same lattice alone: the lattice's answer must not change.
    rng = random.Random(1303)
    lat, links = lattice(4, 4, 4, 0.1, 0.1, rng)
    springs = prestressed(lat, links, 200.0, 0.9)
    vel = random_velocities(len(lat), rng, 0.5)
    n = len(lat)
    write_case("heavy_particle_alone", lat, springs,
               {"note": "heavy_particle's lattice without the particle"},
               masses=[0.01] * n, velocities=vel, dt=0.01)
    write_case("heavy_particle", lat + [[1.0, 0.15, 0.15]], springs,
               {"per_component": True, "length_scale_nodes": [0, n],
                "compare_with": "heavy_particle_alone", "compare_nodes": n, "compare_tol": 1e-10,
                "note": "a prestressed lattice + one unlinked particle of mass 1e6, moving"},
               masses=[0.01] * n + [1e6], velocities=vel + [[1.0, 0.5, 0.0]], dt=0.01)

    # A stressed lattice 2 mm across (4x4x4) and one isolated marker node at x = 1e9, at rest:
    # an update test relative to the largest coordinate stops Newton for the whole network.
    rng = random.Random(1304)
    h = 2e-3 / 3
    lat, links = lattice(4, 4, 4, h, 0.1, rng)
    springs = prestressed(lat, links, 10.0, 0.9)
    n = len(lat)
    write_case("far_marker", lat + [[1e9, 0.0, 0.0]], springs,
               {"length_scale_nodes": [0, n],
                "note": "a 2 mm stressed lattice + an isolated marker at x = 1e9; L = the lattice's size"},
               mass=1e-6, velocities=random_velocities(n, rng, 0.05) + [[0.0, 0.0, 0.0]],
               dt=1e-3)

    # A small prestressed lattice, slowly moving, at dt = 1e4 x the explicit limit 2 / omega_max:
    # the inertia term M / h^2 is 1e-8 of the stiffness, the root is nearly the lattice's rest
    # shape placed (translated, rotated) as Z asks. An independent exact Newton needs some 40 to
    # 70 iterations from either guess (rotating a stiff lattice takes many small Newton steps),
    # so the scene allows 200; it must be solved at this dt, not halved.
    rng = random.Random(1305)
    lat, links = lattice(3, 3, 3, 0.1, 0.1, rng)
    springs = prestressed(lat, links, 500.0, 0.9)
    w = omega_max(lat, springs, [0.01] * len(lat))
    dt = float("%.6g" % (1e4 * 2 / w))
    write_case("huge_dt", lat, springs,
               {"explicit_limit_ratio": round(dt * w / 2, 1),
                "note": "dt = 1e4 x the explicit limit 2/omega_max of the initial state"},
               mass=0.01, velocities=random_velocities(len(lat), rng, 5e-4), dt=dt,
               solver="""
  <ParameterList name="Nonlinear Solver">
    <Parameter name="Maximum Iterations" type="int" value="200"/>
  </ParameterList>""")

    # A 4x4x4 lattice (spacing 0.02) falling at 50 m/s onto the ground (penalty 1e10, gravity):
    # step 2, the one checked, would take its two lowest layers through z = 0 (to -0.03 and
    # -0.01) without the ground.
    rng = random.Random(1306)
    lat, links = lattice(4, 4, 4, 0.02, 0.05, rng, origin=(0.0, 0.0, 0.05))
    springs = prestressed(lat, links, 1000.0, 1.0)
    vel = [[v[0], v[1], -50.0 + v[2]] for v in random_velocities(len(lat), rng, 1.0)]
    ground = """
      <ParameterList name="Gravity"/>
      <ParameterList name="Ground">
        <Parameter name="Stiffness" type="double" value="1e10"/>
      </ParameterList>"""
    write_case("ground_impact", lat, springs,
               {"note": "a lattice hitting the ground at 50 m/s, penalty 1e10; step 2 is the impact"},
               mass=1e-3, velocities=vel, dt=8e-4, steps=2, effects=ground)

    # IBAMR's ex3 filament (../shared/cases/ibamr_filament/README.md), byte for byte.
    d = os.path.join(HERE, "ibamr_filament")
    if os.path.isdir(SHARED_FILAMENT):
        os.makedirs(d, exist_ok=True)
        for name in sorted(os.listdir(SHARED_FILAMENT)):
            shutil.copyfile(os.path.join(SHARED_FILAMENT, name), os.path.join(d, name))
    with open(os.path.join(d, "root.json"), "w") as f:
        json.dump({"max_distance": 1e-8, "steps": 1, "compare_ranks": True, "rank_tol": 1e-9,
                   "note": "IBAMR ex3 filament: exact tangent indefinite at step 1, r0 at round-off"},
                  f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
