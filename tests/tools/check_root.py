#!/usr/bin/env python3
"""Judges a Hooke solve by its true distance to the root of the step it solved.

Runs `hooke scene.xml` for one backward-Euler step from the scene's initial state (with
--steps N: N - 1 steps first, then one step of a copy of the scene that starts from that run's
positions.txt / velocities.txt, so that step N is the one checked), rebuilds in numpy, from the
input files and the scene's parameters alone, the step's residual and its exact Newton matrix

    r(X) = M (X - Z) - h^2 F(X),   J(X) = M + h^2 K(X),   K = -dF/dX,   Z = X^n + dt U^n, h = dt,

at Hooke's answer X, and measures the exact Newton correction delta = -J^{-1} r there:

    distance = max over free nodes k and coordinates a of
               max(0, |delta_ka| - 2 ulp(X_ka)) / L_k

(the two ulps are the round-off floor of a written coordinate: no answer in floating point can
be nearer than half an ulp; the raw max |delta| / L is printed too). Near a regular root this is
the distance to it up to second order. L_k is the length scale: the bounding-box diagonal of the
initial positions, or what the case says (root.json: "length_scale", "length_scale_nodes":
[first, end) of the nodes whose box sets it, "per_component": each linked component judged
against its own box). Pinned nodes are not unknowns: their rows and columns are dropped and they
are held at the initial positions of the scene that ran.

Effects modelled (the formulas of src/effects/*.cpp): Springs (spring_law.hpp, with its R0 = 0
and R = 0 cases), Gravity (F = M g), Pinned Nodes, Target Points (F = kappa (T - X) - eta U,
U = (X - X^n) / dt; K = (kappa + eta / dt) I), Ground (p = c - n.X, F = k p n and K = k n n^T
where p > 0), Point Loads (ramped by min(t / Ramp Time, 1), t = dt: the end of the step that
ran), Dashpots (F_k = D ((U_j - U_k).e) e, its exact unsymmetric tangent). Backward Euler only
(BDF2's first step is backward Euler); adaptive steps and generated networks are refused.

The case folder's root.json, if any, gives the defaults of the options (max_distance,
length_scale, length_scale_nodes, per_component, steps, compare_ranks, rank_tol, compare_with,
compare_nodes, compare_tol, allow_substeps); the command line overrides them. Fails (exit 1)
when hooke exits non-zero, a step was sub-stepped (not solved at the dt asked for, unless
allow_substeps), the distance exceeds --max-distance, or a comparison exceeds its tolerance;
prints every measured number either way. --self-test instead checks the checker: it perturbs
Hooke's answer by 1e-6 L and requires the measure to see it.
"""
import argparse
import os
import shlex
import shutil
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

import hooke_tools
from hooke_tools import (mpi_launcher, need, read_json, read_rows, read_summary, vector_lines,
                         write_counted, write_json)

np = need("numpy")

KNOWN_EFFECTS = {"Springs", "Gravity", "Pinned Nodes", "Target Points", "Ground", "Point Loads",
                 "Dashpots"}
FILE_KEYS = {"Vertex File", "Spring File", "Mass File", "Velocity File", "File",
             "Target Positions File"}


class CheckError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# IBAMR-format files, read as src/io/network_files.cpp reads them: '#' starts a comment, blank
# lines are skipped, the first data line is the count.

def data_lines(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                rows.append(line)
    if not rows:
        raise CheckError(f"{path}: no data")
    count = int(rows[0][0])
    if len(rows) - 1 != count:
        raise CheckError(f"{path}: count line says {count}, {len(rows) - 1} records follow")
    return rows[1:]


def read_vertices(path):
    rows = data_lines(path)
    return np.array([[float(r[0]), float(r[1]), float(r[2]) if len(r) > 2 else 0.0]
                     for r in rows], dtype=float).reshape(-1, 3)


# ---------------------------------------------------------------------------------------------
# Teuchos XML parameter lists.

def parse_list(element):
    out = {}
    for child in element:
        if child.tag == "ParameterList":
            out[child.get("name")] = parse_list(child)
        elif child.tag == "Parameter":
            out[child.get("name")] = (child.get("type"), child.get("value"))
    return out


def typed(entry):
    kind, value = entry
    if kind == "double":
        return float(value)
    if kind == "int":
        return int(value)
    if kind == "bool":
        return value.strip().lower() == "true"
    if kind.startswith("Array("):
        inner = value.strip().strip("{}").strip()
        items = [v.strip() for v in inner.split(",")] if inner else []
        return [float(v) if "double" in kind else int(v) for v in items]
    return value


def lookup(params, path, default=None):
    node = params
    parts = path.split("/")
    for part in parts[:-1]:
        node = node.get(part)
        if not isinstance(node, dict):
            return default
    entry = node.get(parts[-1])
    if entry is None or isinstance(entry, dict):
        return default
    return typed(entry)


def apply_set(params, spec):
    """A --set 'A/B/Key=value' as hooke applies it (the type of an existing entry is kept)."""
    path, _, value = spec.partition("=")
    parts = path.split("/")
    node = params
    for part in parts[:-1]:
        node = node.setdefault(part, {})
    old = node.get(parts[-1])
    kind = old[0] if isinstance(old, tuple) else guess_type(path, value)
    node[parts[-1]] = (kind, value)


def guess_type(path, value):
    if path.endswith(("Number of Steps", "Maximum Iterations", "Maximum Step Halvings")):
        return "int"
    if value.startswith("{"):
        return "Array(double)"
    try:
        float(value)
        return "double"
    except ValueError:
        return "string"


# ---------------------------------------------------------------------------------------------
# The step's model.

class Step:
    """One backward-Euler step of the scene `scene_path` (with `overrides`), from its initial
    state: everything needed to evaluate r and J at any X."""

    def __init__(self, scene_path, overrides):
        self.path = os.path.abspath(scene_path)
        self.folder = os.path.dirname(self.path)
        self.params = parse_list(ET.parse(self.path).getroot())
        for spec in overrides:
            apply_set(self.params, spec)
        p = self.params
        if isinstance(p.get("Scene", {}).get("Generator"), dict):
            raise CheckError("a Generator scene: the checker rebuilds the step from data files "
                             "only")
        if isinstance(p.get("Time Integration", {}).get("Adaptive"), dict):
            raise CheckError("adaptive time steps: the checker knows the step only at a fixed dt")
        self.method = lookup(p, "Time Integration/Method", "Backward Euler")
        self.dt = lookup(p, "Time Integration/Time Step", 0.01)
        vertex = self.file(lookup(p, "Scene/Vertex File", ""))
        if not vertex:
            raise CheckError("the scene has no Vertex File")
        self.x0 = read_vertices(vertex)
        n = self.n = len(self.x0)
        mass_file = self.file(lookup(p, "Scene/Mass File", ""))
        if mass_file:
            self.mass = np.array([float(r[0]) for r in data_lines(mass_file)])
        else:
            self.mass = np.full(n, lookup(p, "Scene/Node Mass", 1.0))
        velocity_file = self.file(lookup(p, "Scene/Velocity File", ""))
        self.u0 = read_vertices(velocity_file) if velocity_file else np.zeros((n, 3))
        spring_file = self.file(lookup(p, "Scene/Spring File", ""))
        if spring_file:
            rows = data_lines(spring_file)
            self.si = np.array([int(r[0]) for r in rows], dtype=int)
            self.sj = np.array([int(r[1]) for r in rows], dtype=int)
            self.S = np.array([float(r[2]) for r in rows])
            self.R0 = np.array([float(r[3]) for r in rows])
        else:
            self.si = self.sj = np.zeros(0, dtype=int)
            self.S = self.R0 = np.zeros(0)
        effects = p.get("Scene", {}).get("Effects", {})
        unknown = set(effects) - KNOWN_EFFECTS
        if unknown:
            raise CheckError(f"effects the checker does not model: {sorted(unknown)}")
        self.effects = sorted(effects)
        self.gravity = None
        if "Gravity" in effects:
            self.gravity = np.array(lookup(p, "Scene/Effects/Gravity/Acceleration", [0, 0, -9.81]))
        self.pinned = np.zeros(n, dtype=bool)
        if "Pinned Nodes" in effects:
            for k in lookup(p, "Scene/Effects/Pinned Nodes/Nodes", []):
                self.pinned[k] = True
            anchor = self.file(lookup(p, "Scene/Effects/Pinned Nodes/File", ""))
            if anchor:
                for r in data_lines(anchor):
                    self.pinned[int(r[0])] = True
        self.targets = None
        if "Target Points" in effects:
            rows = data_lines(self.file(lookup(p, "Scene/Effects/Target Points/File", "")))
            nodes = np.array([int(r[0]) for r in rows], dtype=int)
            kappa = np.array([float(r[1]) for r in rows])
            eta = np.array([float(r[2]) if len(r) > 2 else 0.0 for r in rows])
            where = self.file(lookup(p, "Scene/Effects/Target Points/Target Positions File", ""))
            T = read_vertices(where) if where else self.x0[nodes].copy()
            self.targets = (nodes, kappa, eta, T)
        self.ground = None
        if "Ground" in effects:
            normal = np.array(lookup(p, "Scene/Effects/Ground/Normal", [0, 0, 1]), dtype=float)
            self.ground = (normal / np.linalg.norm(normal),
                           lookup(p, "Scene/Effects/Ground/Offset", 0.0),
                           lookup(p, "Scene/Effects/Ground/Stiffness", 1e4))
        self.loads = None
        if "Point Loads" in effects:
            rows = data_lines(self.file(lookup(p, "Scene/Effects/Point Loads/File", "")))
            ramp = lookup(p, "Scene/Effects/Point Loads/Ramp Time", 0.0)
            scale = min(self.dt / ramp, 1.0) if ramp > 0 else 1.0
            self.loads = (np.array([int(r[0]) for r in rows], dtype=int),
                          scale * np.array([[float(v) for v in r[1:4]] for r in rows]))
        self.dashpots = None
        if "Dashpots" in effects:
            dfile = self.file(lookup(p, "Scene/Effects/Dashpots/File", ""))
            if dfile:
                D = np.array([float(r[0]) for r in data_lines(dfile)])
            else:
                D = np.full(len(self.S), lookup(p, "Scene/Effects/Dashpots/Damping", 0.0))
            self.dashpots = D
        # Backward Euler: Z = X^n + dt U^n, h^2 = dt^2, U = c (X - Y), Y = X^n, c = 1 / dt.
        self.xn = self.x0
        self.Z = self.x0 + self.dt * self.u0
        self.h2 = self.dt * self.dt
        self.c = 1.0 / self.dt

    def file(self, name):
        if not name:
            return ""
        return name if os.path.isabs(name) else os.path.join(self.folder, name)

    def energy(self, X):
        """The incremental potential E, dE/dX = r (all effects but Dashpots)."""
        X = np.where(self.pinned[:, None], self.x0, X)
        V = 0.0
        if len(self.S):
            R = np.linalg.norm(X[self.sj] - X[self.si], axis=1)
            V += float(np.sum(0.5 * self.S * (R - self.R0) ** 2))
        if self.gravity is not None:
            V -= float(np.sum(self.mass[:, None] * self.gravity[None, :] * X))
        if self.targets is not None:
            nodes, kappa, eta, T = self.targets
            V += float(np.sum(0.5 * kappa[:, None] * (X[nodes] - T) ** 2))
            V += float(np.sum(0.5 * eta[:, None] * self.c * (X[nodes] - self.xn[nodes]) ** 2))
        if self.ground is not None:
            normal, offset, k = self.ground
            p = np.maximum(offset - X @ normal, 0.0)
            V += float(np.sum(0.5 * k * p * p))
        if self.loads is not None:
            nodes, forces = self.loads
            V -= float(np.sum(forces * X[nodes]))
        free = ~self.pinned
        return float(np.sum(0.5 * self.mass[free, None] * (X[free] - self.Z[free]) ** 2)) + \
            self.h2 * V

    def free(self):
        return np.repeat(~self.pinned, 3)

    def evaluate(self, X, tangent=True):
        """r (n, 3) and the dense J (3n, 3n) at X (pinned nodes held at their initial place)."""
        X = np.where(self.pinned[:, None], self.x0, X)
        n = self.n
        F = np.zeros((n, 3))
        J = np.zeros((3 * n, 3 * n)) if tangent else None
        if tangent:
            J[np.arange(3 * n), np.arange(3 * n)] = np.repeat(self.mass, 3)
        h2 = self.h2

        def add_link_blocks(i, j, B):
            """J += h^2 K for a link force F_i = f(d), d = X_j - X_i, F_j = -F_i, with B = df/dd:
            K = -dF/dX has +B at (i,i) and (j,j), -B at (i,j) and (j,i) (B itself, not its
            transpose, at (j,i): F_j depends on X_i through -d)."""
            for (a, b, s) in ((i, i, 1.0), (j, j, 1.0), (i, j, -1.0), (j, i, -1.0)):
                rows = 3 * a[:, None, None] + np.arange(3)[None, :, None]
                cols = 3 * b[:, None, None] + np.arange(3)[None, None, :]
                np.add.at(J, (np.broadcast_to(rows, B.shape), np.broadcast_to(cols, B.shape)),
                          s * h2 * B)

        if len(self.S):
            i, j, S, R0 = self.si, self.sj, self.S, self.R0
            d = X[j] - X[i]
            R = np.linalg.norm(d, axis=1)
            zero_rest = R0 == 0.0
            inv = np.where(R > 0, 1.0 / np.where(R > 0, R, 1.0), 0.0)
            e = np.where((R > 0)[:, None], d * inv[:, None], np.array([1.0, 0.0, 0.0]))
            T = S * (R - R0)
            f = np.where(zero_rest[:, None], S[:, None] * d, T[:, None] * e)
            np.add.at(F, i, f)
            np.add.at(F, j, -f)
            if tangent:
                rot = S * (R - R0) * inv
                P = e[:, :, None] * e[:, None, :]
                B = (S - rot)[:, None, None] * P + rot[:, None, None] * np.eye(3)
                B = np.where(zero_rest[:, None, None], S[:, None, None] * np.eye(3), B)
                # For F_i = f(d): dF_i/dX_j = B, so K_ij = -B, K_ii = +B (and the same for j).
                add_link_blocks(i, j, B)
        if self.dashpots is not None and len(self.S):
            i, j, D, c = self.si, self.sj, self.dashpots, self.c
            d = X[j] - X[i]
            R = np.linalg.norm(d, axis=1)
            ok = R > 0
            inv = np.where(ok, 1.0 / np.where(ok, R, 1.0), 0.0)
            e = d * inv[:, None]
            w = c * (d - (self.xn[j] - self.xn[i]))
            s = np.einsum("ka,ka->k", w, e)
            v = w - s[:, None] * e
            f = np.where(ok[:, None], (D * s)[:, None] * e, 0.0)
            np.add.at(F, i, f)
            np.add.at(F, j, -f)
            if tangent:
                P = e[:, :, None] * e[:, None, :]
                G = D[:, None, None] * (c * P + (s[:, None, None] * (np.eye(3) - P)
                                                 + e[:, :, None] * v[:, None, :])
                                        * inv[:, None, None])
                G = np.where(ok[:, None, None], G, 0.0)
                add_link_blocks(i, j, G)
        if self.gravity is not None:
            F += self.mass[:, None] * self.gravity[None, :]
        if self.targets is not None:
            nodes, kappa, eta, T = self.targets
            u = self.c * (X[nodes] - self.xn[nodes])
            np.add.at(F, nodes, kappa[:, None] * (T - X[nodes]) - eta[:, None] * u)
            if tangent:
                for a in range(3):
                    np.add.at(J, (3 * nodes + a, 3 * nodes + a), h2 * (kappa + eta * self.c))
        if self.ground is not None:
            normal, offset, k = self.ground
            p = offset - X @ normal
            hit = np.nonzero(p > 0)[0]
            F[hit] += k * p[hit, None] * normal[None, :]
            if tangent:
                B = k * np.outer(normal, normal)
                for node in hit:
                    J[3 * node:3 * node + 3, 3 * node:3 * node + 3] += h2 * B
        if self.loads is not None:
            nodes, forces = self.loads
            np.add.at(F, nodes, forces)
        r = self.mass[:, None] * (X - self.Z) - h2 * F
        r[self.pinned] = 0.0
        return r, J


def newton_correction(step, X):
    """delta (n, 3) = -J^{-1} r over the free dofs, and the relative residual of that solve."""
    r, J = step.evaluate(X)
    free = step.free()
    Jf = J[np.ix_(free, free)]
    rf = r.reshape(-1)[free]
    # Symmetric diagonal scaling (masses and stiffnesses span many decades), then one step of
    # iterative refinement.
    dscale = 1.0 / np.sqrt(np.abs(np.diag(Jf)) + np.repeat(step.mass, 3)[free])
    A = Jf * dscale[:, None] * dscale[None, :]
    b = -rf * dscale
    try:
        y = np.linalg.solve(A, b)
        y += np.linalg.solve(A, b - A @ y)
    except np.linalg.LinAlgError as e:
        raise CheckError(f"the Newton matrix at Hooke's answer is singular: {e}")
    df = y * dscale
    quality = np.linalg.norm(Jf @ df + rf) / max(np.linalg.norm(rf), 1e-300)
    delta = np.zeros(3 * step.n)
    delta[free] = df
    return delta.reshape(-1, 3), np.abs(r), quality


def refine_root(step, X, iterations=30):
    """Plain Newton to convergence in numpy from X: the root, or None."""
    Y = X.copy()
    for _ in range(iterations):
        delta, _, _ = newton_correction(step, Y)
        Y = Y + delta
        if np.max(np.abs(delta)) <= 4 * np.finfo(float).eps * max(1.0, np.max(np.abs(Y))):
            return Y
    return None


def reference_root(step, start, scales, iterations=100):
    """An independent solve of the step at its dt, from `start`: first exact Newton with a dense
    direct solve, backtracking on |r| (it finds the nearest root, a saddle of the incremental
    potential included); if that fails, Newton on the tangent shifted until Cholesky succeeds,
    with Armijo backtracking on the incremental potential E (a minimum; conservative effects
    only). Returns (root or None, iterations, smallest eigenvalue of the diagonally scaled J at
    the root, which method found it)."""
    free = step.free()

    def scaled_system(X):
        r, J = step.evaluate(X)
        Jf = J[np.ix_(free, free)]
        rf = r.reshape(-1)[free]
        scale = np.sqrt(np.abs(np.diag(Jf)) + np.repeat(step.mass, 3)[free])
        return rf, Jf / scale[:, None] / scale[None, :], scale

    def expand(y, scale):
        d = np.zeros(3 * step.n)
        d[free] = y / scale
        return d.reshape(-1, 3)

    def converged(X, d):
        floor = 4 * np.spacing(np.abs(X))
        return bool(np.all(np.abs(d) <= np.maximum(1e-13 * scales[:, None], floor)))

    def finish(X, it, how):
        _, A, _ = scaled_system(X)
        lam = float(np.linalg.eigvalsh(0.5 * (A + A.T))[0]) if len(A) <= 4500 else float("nan")
        return X, it, lam, how

    def norm2(X):
        r, _ = step.evaluate(X, tangent=False)
        return float(np.sum(r.reshape(-1)[free] ** 2))

    X = np.where(step.pinned[:, None], step.x0, start).copy()
    for it in range(1, iterations + 1):
        rf, A, scale = scaled_system(X)
        try:
            d = expand(np.linalg.solve(A, -rf / scale), scale)
        except np.linalg.LinAlgError:
            break
        if converged(X, d):
            return finish(X + d, it, "exact Newton")
        f0, t = float(np.sum(rf * rf)), 1.0
        while t > 1e-12 and not norm2(X + t * d) <= (1 - 1e-4 * t) * f0:
            t *= 0.5
        if t <= 1e-12:
            break
        X = X + t * d
    if step.dashpots is not None:
        return None, iterations, float("nan"), ""
    X = np.where(step.pinned[:, None], step.x0, start).copy()
    for it in range(1, 4 * iterations + 1):
        rf, A, scale = scaled_system(X)
        A = 0.5 * (A + A.T)
        shift = 0.0
        while True:
            try:
                C = np.linalg.cholesky(A + shift * np.eye(len(A)))
                break
            except np.linalg.LinAlgError:
                if not np.all(np.isfinite(A)):
                    return None, it, float("nan"), ""
                shift = max(4 * shift, 1e-8)
        y = np.linalg.solve(C.T, np.linalg.solve(C, -rf / scale))
        d = expand(y, scale)
        if shift == 0.0 and converged(X, d):
            return finish(X + d, it, "shifted Newton + energy line search")
        e0, slope, t = step.energy(X), float(np.dot(rf, y / scale)), 1.0
        while t > 1e-12:
            e1 = step.energy(X + t * d)
            if e1 <= e0 + 1e-4 * t * slope:
                break
            if abs(e1 - e0) <= 1e-13 * abs(e0) and norm2(X + t * d) < float(np.sum(rf * rf)):
                break  # E at its round-off: |r| decides
            t *= 0.5
        X = X + t * d
    return None, 4 * iterations, float("nan"), ""


def components(n, i, j):
    parent = list(range(n))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in zip(i.tolist(), j.tolist()):
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
    return np.array([find(a) for a in range(n)])


def bbox_diagonal(x):
    return float(np.linalg.norm(x.max(axis=0) - x.min(axis=0))) if len(x) else 0.0


def node_scales(x0, step, opts):
    """L_k for every node: the case's length scale, or each linked component's own box."""
    if opts.length_scale:
        L = opts.length_scale
    elif opts.length_scale_nodes:
        a, b = opts.length_scale_nodes
        L = bbox_diagonal(x0[a:b])
    else:
        L = bbox_diagonal(x0)
    if not L > 0:
        raise CheckError("the length scale is zero (one node?): give --length-scale")
    scales = np.full(len(x0), L)
    if opts.per_component:
        comp = components(len(x0), step.si, step.sj)
        for c in np.unique(comp):
            members = np.nonzero(comp == c)[0]
            if len(members) > 1:
                scales[members] = bbox_diagonal(x0[members])
    return L, scales


def measure(step, X, scales):
    delta, _, quality = newton_correction(step, X)
    floor = 2 * np.spacing(np.abs(X))
    excess = np.maximum(np.abs(delta) - floor, 0.0)
    per_node = excess.max(axis=1) / scales
    raw = np.abs(delta).max(axis=1) / scales
    free = ~step.pinned
    worst = int(np.argmax(np.where(free, per_node, -1)))
    return {"distance": float(per_node[free].max()) if free.any() else 0.0,
            "raw_distance": float(raw[free].max()) if free.any() else 0.0,
            "worst_node": worst, "solve_quality": float(quality), "delta": delta}


# ---------------------------------------------------------------------------------------------
# Running hooke.

def check_precision(rows, path):
    """Every token as '%.17g' writes it: the answer round-trips exactly."""
    bad = [t for r in rows for t in r if "%.17g" % float(t) != t]
    if bad:
        raise CheckError(f"{path} is not written with full precision (e.g. '{bad[0]}'; "
                         f"{len(bad)} values): the next step would not start from Hooke's state")


def run_hooke(opts, launcher, scene, out, steps):
    cmd = shlex.split(launcher) + [opts.hooke, scene, "--output-dir", out] + opts.extra + [
        "--set", f"Time Integration/Number of Steps={steps}", "--set", "Output/Progress Every=-1",
        "--set", "Output/VTK Every=0", "--set", "Checkpoint/Every=0",
        "--set", "Checkpoint/Every Seconds=0"]
    start = time.monotonic()
    done = hooke_tools.run(cmd)
    wall = time.monotonic() - start
    summary = read_summary(out) if os.path.exists(os.path.join(out, "summary.json")) else None
    return done, wall, summary, cmd


def write_state_copy(opts, step0, prefix_out, folder):
    """A copy of the scene that starts from the prefix run's final state: data paths made
    absolute, Vertex / Velocity File the prefix run's outputs (with a count line), and the
    targets, which default to the initial positions, written out from the original scene."""
    xrows = read_rows(os.path.join(prefix_out, "positions.txt"))
    urows = read_rows(os.path.join(prefix_out, "velocities.txt"))
    check_precision(xrows, "positions.txt")
    check_precision(urows, "velocities.txt")
    os.makedirs(folder, exist_ok=True)
    for name, rows in (("state.vertex", xrows), ("state.velocity", urows)):
        write_counted(os.path.join(folder, name), [" ".join(r) for r in rows])
    tree = ET.parse(step0.path)
    root = tree.getroot()
    for element in root.iter("Parameter"):
        if element.get("name") in FILE_KEYS and element.get("value"):
            element.set("value", step0.file(element.get("value")))
    scene = root.find("ParameterList[@name='Scene']")
    for key, value in (("Vertex File", "state.vertex"), ("Velocity File", "state.velocity")):
        node = scene.find(f"Parameter[@name='{key}']")
        if node is None:
            node = ET.SubElement(scene, "Parameter", {"name": key, "type": "string"})
        node.set("value", os.path.join(folder, value))
    if step0.targets is not None:
        targets = scene.find("ParameterList[@name='Effects']/ParameterList[@name='Target Points']")
        if targets.find("Parameter[@name='Target Positions File']") is None:
            nodes, _, _, T = step0.targets
            path = os.path.join(folder, "targets.vertex")
            write_counted(path, vector_lines(T))
            ET.SubElement(targets, "Parameter", {"name": "Target Positions File", "type": "string",
                                                 "value": path})
    copy = os.path.join(folder, "scene.xml")
    tree.write(copy)
    return copy


def set_overrides(extra):
    return [extra[k + 1] for k in range(len(extra) - 1) if extra[k] == "--set"]


def solve_and_measure(opts, launcher, scene_checked, x0, scales, work, label):
    """Runs the checked step with `launcher` and measures it."""
    out = os.path.join(work, label)
    run, wall, summary, cmd = run_hooke(opts, launcher, scene_checked, out, 1)
    result = {"label": label, "exit": run.returncode, "wall": wall, "cmd": cmd}
    if summary and summary.get("steps"):
        s = summary["steps"][-1]
        norms = s.get("residual_norms") or [float("nan")]
        result.update(newton=s["newton_iterations"], rejected=s["rejected_solves"],
                      substeps=s["substeps"], converged=s["converged"],
                      projected=s.get("projected_tangent_retries", 0),
                      rel_residual=norms[-1] / norms[0] if norms[0] else 0.0,
                      ranks=summary["ranks"])
    if run.returncode != 0:
        result["message"] = (run.stdout + run.stderr).strip()[-2000:]
        return result, None
    X = np.array([[float(v) for v in r] for r in
                  read_rows(os.path.join(out, "positions.txt"))])
    result["X"] = X
    return result, out


def describe(res):
    parts = [f"exit {res['exit']}", f"{res['wall']:.2f} s"]
    if "newton" in res:
        parts += [f"Newton {res['newton']}", f"rejected solves {res['rejected']}",
                  f"substeps {res['substeps']}", f"projected retries {res['projected']}",
                  f"|r|/|r0| {res['rel_residual']:.2e}"]
    if "distance" in res:
        parts.insert(0, f"distance {res['distance']:.3e} (raw {res['raw_distance']:.3e}, "
                        f"worst node {res['worst_node']})")
    return ", ".join(parts)


def launcher_ranks(launcher):
    words = shlex.split(launcher)
    for flag in ("-np", "-n", "--np"):
        if flag in words and words.index(flag) + 1 < len(words):
            return int(words[words.index(flag) + 1])
    return 1


def default_rank_launcher(launcher):
    words = shlex.split(launcher)
    for flag in ("-np", "-n", "--np"):
        if flag in words and words.index(flag) + 1 < len(words):
            words[words.index(flag) + 1] = "2"
            return " ".join(shlex.quote(w) for w in words)
    return " ".join(mpi_launcher(2))


def load_case_options(path):
    folder = path if os.path.isdir(path) else os.path.dirname(os.path.abspath(path))
    scene = os.path.join(path, "scene.xml") if os.path.isdir(path) else path
    meta = {}
    if os.path.exists(os.path.join(folder, "root.json")):
        meta = read_json(os.path.join(folder, "root.json"))
    return folder, scene, meta


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--case", required=True, help="case folder (scene.xml [+ root.json]) or a scene")
    p.add_argument("--hooke", default=os.environ.get("HOOKE", "hooke"))
    p.add_argument("--launcher", default="", help="e.g. 'mpirun --oversubscribe -np 1'")
    p.add_argument("--rank-launcher", default=None,
                   help="the 2-rank launcher of --compare-ranks (default: --launcher with -np 2)")
    p.add_argument("--steps", type=int, default=None, help="check step N (default 1)")
    p.add_argument("--max-distance", type=float, default=None)
    p.add_argument("--length-scale", type=float, default=None)
    p.add_argument("--length-scale-nodes", type=int, nargs=2, default=None,
                   metavar=("FIRST", "END"))
    p.add_argument("--per-component", action="store_true", default=None)
    p.add_argument("--compare-ranks", action="store_true", default=None)
    p.add_argument("--rank-tol", type=float, default=None)
    p.add_argument("--compare-with", default=None,
                   help="another case whose answer the first --nodes nodes must match")
    p.add_argument("--nodes", type=int, default=None, help="nodes compared with --compare-with")
    p.add_argument("--compare-tol", type=float, default=None)
    p.add_argument("--allow-substeps", action="store_true", default=None)
    p.add_argument("--refine", action="store_true",
                   help="also run numpy Newton to convergence and print the distance to that root")
    p.add_argument("--reference", action="store_true",
                   help="also solve the step independently (numpy, exact Newton + line search on "
                        "the incremental potential, from X^n and from Z) and compare")
    p.add_argument("--self-test", action="store_true",
                   help="check the checker: perturb Hooke's answer by 1e-6 L, require detection")
    p.add_argument("--extra", action="append", default=[], help="an argument for hooke")
    p.add_argument("--json", default=None, help="write the measured numbers here")
    p.add_argument("--keep", default=None, help="keep the run folders here")
    opts = p.parse_args()

    folder, scene, meta = load_case_options(opts.case)
    defaults = {"steps": 1, "max_distance": 1e-8, "length_scale": None,
                "length_scale_nodes": None, "per_component": False, "compare_ranks": False,
                "rank_tol": 1e-9, "compare_with": None, "nodes": meta.get("compare_nodes"),
                "compare_tol": 1e-10, "allow_substeps": False}
    for key, value in defaults.items():
        if getattr(opts, key) is None:
            setattr(opts, key, meta.get(key, value))
    if opts.compare_with and not os.path.isabs(opts.compare_with) and not os.path.exists(
            opts.compare_with):
        opts.compare_with = os.path.join(os.path.dirname(folder), opts.compare_with)
    if opts.hooke and os.sep in opts.hooke:
        opts.hooke = os.path.abspath(opts.hooke)
    name = os.path.basename(os.path.normpath(folder))
    failures = []
    record = {"case": name}
    work = opts.keep or tempfile.mkdtemp(prefix="hooke-root-")
    os.makedirs(work, exist_ok=True)
    try:
        step0 = Step(scene, set_overrides(opts.extra))
        x0 = step0.x0
        L, scales = node_scales(x0, step0, opts)
        record.update(nodes=step0.n, length_scale=L, steps=opts.steps)
        effects = (["Springs"] if len(step0.S) else []) + step0.effects
        print(f"{name}: {step0.n} nodes, {len(step0.S)} links, effects {effects}, "
              f"dt {step0.dt:g}, L = {L:.6g}{' (per component)' if opts.per_component else ''}, "
              f"checking step {opts.steps}")
        if step0.method != "Backward Euler":
            print(f"  note: {step0.method}; the checked step is its first (backward-Euler) step")
        if opts.steps > 1:
            prefix = os.path.join(work, "prefix")
            run, wall, _, cmd = run_hooke(opts, opts.launcher, scene, prefix, opts.steps - 1)
            if run.returncode != 0:
                raise CheckError(f"the first {opts.steps - 1} steps failed: {' '.join(cmd)} "
                                 f"exited {run.returncode}\n{run.stdout}\n{run.stderr}")
            checked_scene = write_state_copy(opts, step0, prefix, os.path.join(work, "state"))
            print(f"  {opts.steps - 1} steps run first ({wall:.2f} s); step {opts.steps} is "
                  f"checked from their state")
        else:
            checked_scene = scene
        step = Step(checked_scene, set_overrides(opts.extra))
        if step.targets is not None and step0.targets is not None and not np.array_equal(
                step.targets[3], step0.targets[3]):
            raise CheckError("the copied scene's targets differ from the original's")

        runs = [(opts.launcher, f"np{launcher_ranks(opts.launcher)}")]
        if opts.compare_ranks:
            other = opts.rank_launcher or default_rank_launcher(opts.launcher)
            runs.append((other, f"np{launcher_ranks(other)}"))
            if runs[1][1] == runs[0][1]:
                runs[1] = (other, runs[1][1] + "b")
        answers = {}
        for launcher, label in runs:
            res, out = solve_and_measure(opts, launcher, checked_scene, x0, scales, work, label)
            if out is None:
                failures.append(f"{label}: hooke exited {res['exit']}: "
                                f"{res.get('message', '')[-600:]}")
            else:
                X = res.pop("X")
                answers[label] = X
                if len(X) != step.n:
                    raise CheckError(f"{label}: positions.txt has {len(X)} nodes, not {step.n}")
                moved = (np.abs(X[step.pinned] - step.x0[step.pinned]).max()
                         if step.pinned.any() else 0)
                if moved > 0:
                    failures.append(f"{label}: a pinned node moved by {moved:.3e}")
                m = measure(step, X, scales)
                res.update({k: v for k, v in m.items() if k != "delta"})
                if m["solve_quality"] > 1e-6:
                    print(f"  warning: the checker's own linear solve has relative residual "
                          f"{m['solve_quality']:.1e}")
                if opts.refine:
                    root = refine_root(step, X)
                    if root is None:
                        print(f"  {label}: numpy Newton did not converge from Hooke's answer")
                    else:
                        res["refined_distance"] = float(
                            (np.abs(root - X).max(axis=1) / scales).max())
                        print(f"  {label}: distance to numpy's converged root "
                              f"{res['refined_distance']:.3e}")
                if opts.reference:
                    for guess, start in (("X^n", step.xn), ("Z", step.Z)):
                        root, its, lam, how = reference_root(step, start, scales)
                        if root is None:
                            print(f"  {label}: reference solve from {guess}: no convergence in "
                                  f"{its} iterations")
                            continue
                        gap = float((np.abs(root - X).max(axis=1) / scales).max())
                        res.setdefault("reference", {})[guess] = {
                            "iterations": its, "min_eigenvalue": lam, "hooke_gap": gap,
                            "method": how}
                        print(f"  {label}: reference solve from {guess}: root in {its} "
                              f"iterations ({how}), smallest eigenvalue of scaled J {lam:.2e}, "
                              f"|Hooke - root| / L = {gap:.3e}")
                judged = [] if opts.self_test else failures
                if m["distance"] > opts.max_distance:
                    judged.append(f"{label}: distance to the root {m['distance']:.3e} > "
                                  f"{opts.max_distance:g} (node {m['worst_node']})")
                if res.get("substeps", 1) > 1 and not opts.allow_substeps:
                    judged.append(f"{label}: the step was solved as {res['substeps']} substeps, "
                                  f"not at the dt asked for")
                if opts.self_test:
                    self_test(step, X, scales, m, res, failures)
            print(f"  {label}: {describe(res)}")
            record[label] = {k: v for k, v in res.items() if k not in ("cmd", "message")}
        if opts.compare_ranks and len(answers) == 2:
            (la, A), (lb, B) = answers.items()
            diff = float((np.abs(A - B).max(axis=1) / scales).max())
            record["rank_difference"] = diff
            print(f"  {la} vs {lb}: max node difference / L = {diff:.3e} (tol {opts.rank_tol:g})")
            if diff > opts.rank_tol:
                failures.append(f"1 and 2 ranks differ by {diff:.3e} L > {opts.rank_tol:g}")
        if opts.compare_with:
            other_folder, other_scene, _ = load_case_options(opts.compare_with)
            other = Step(other_scene, set_overrides(opts.extra))
            nodes = opts.nodes or other.n
            Lother = bbox_diagonal(other.x0[:nodes])
            res, out = solve_and_measure(opts, opts.launcher, other_scene, other.x0,
                                         np.full(other.n, Lother), work, "other")
            oname = os.path.basename(os.path.normpath(other_folder))
            if out is None:
                failures.append(f"{oname}: hooke exited {res['exit']}")
            elif answers:
                Y = res.pop("X")
                m = measure(other, Y, np.full(other.n, Lother))
                first = next(iter(answers.values()))
                diff = float(np.abs(first[:nodes] - Y[:nodes]).max() / Lother)
                record["compare_with"] = {"case": oname, "nodes": nodes, "difference": diff,
                                          "distance": m["distance"]}
                print(f"  {oname} (first {nodes} nodes, L = {Lother:.6g}): its own distance "
                      f"{m['distance']:.3e}; the answers differ by {diff:.3e} L "
                      f"(tol {opts.compare_tol:g})")
                if m["distance"] > opts.max_distance:
                    failures.append(f"{oname}: distance to the root {m['distance']:.3e} > "
                                    f"{opts.max_distance:g}")
                if diff > opts.compare_tol:
                    failures.append(f"the first {nodes} nodes differ from {oname}'s answer by "
                                    f"{diff:.3e} L > {opts.compare_tol:g}")
    except CheckError as e:
        failures.append(str(e))
    finally:
        if not opts.keep:
            shutil.rmtree(work, ignore_errors=True)
    record["failures"] = failures
    if opts.json:
        write_json(opts.json, record, indent=1, default=float)
    if failures:
        print(f"FAILED {name}:\n  " + "\n  ".join(failures))
        sys.exit(1)
    print(f"OK {name}")


def self_test(step, X, scales, base, res, failures):
    """Hooke's answer moved by p (every free coordinate uniform in [-1, 1] x 1e-6 L_k, one of
    them exactly 1e-6 L_k): to first order the correction becomes delta - p, so the measure must
    read 1e-6 within the unperturbed distance (+ 10 % for the second order)."""
    rng = np.random.default_rng(13)
    p = rng.uniform(-1, 1, X.shape)
    free = np.nonzero(~step.pinned)[0]
    p[step.pinned] = 0
    k = free[len(free) // 2]
    p[k, 0] = 1.0
    p *= 1e-6 * scales[:, None]
    m = measure(step, X + p, scales)
    expected = 1e-6
    ok = abs(m["distance"] - expected) <= base["distance"] + 0.1 * expected
    res["self_test_distance"] = m["distance"]
    print(f"  self-test: answer perturbed by 1e-6 L measures {m['distance']:.3e} "
          f"(unperturbed {base['distance']:.3e}): {'detected' if ok else 'NOT as expected'}")
    if not ok:
        failures.append(f"self-test: a 1e-6 L perturbation measured {m['distance']:.3e}")


if __name__ == "__main__":
    main()
