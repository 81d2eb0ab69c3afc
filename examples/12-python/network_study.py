#!/usr/bin/env python3
"""Hooke from Python, notebook-style: a random fibre network built with numpy, stretched by
pulling its top layer up, stepped to rest at three stiffnesses, its reaction read back.

    PYTHONPATH=build/python python3 examples/12-python/network_study.py
    mpirun -np 2 env PYTHONPATH=build/python python3 examples/12-python/network_study.py
"""
import numpy as np

import hooke

# --- A network: 300 random points in a unit cube, each linked to its 5 nearest neighbours.
rng = np.random.default_rng(7)
x = rng.random((300, 3))
d = np.linalg.norm(x[:, None] - x[None], axis=2)
nearest = np.argsort(d, axis=1)[:, 1:6]
links = np.unique(np.sort([(i, j) for i in range(len(x)) for j in nearest[i]], axis=1), axis=0)
rest = np.linalg.norm(x[links[:, 0]] - x[links[:, 1]], axis=1)
masses = np.full(len(x), 1e-3)

# --- The bottom layer held, the top layer moved up by 10 % at once and held there: each run
# relaxes (damped) towards the stretched equilibrium.
bottom = np.flatnonzero(x[:, 2] < 0.1)
top = np.flatnonzero(x[:, 2] > 0.9)
stretched = x.copy()
stretched[top, 2] += 0.1

for stiffness in (10.0, 100.0, 1000.0):
    sim = hooke.from_arrays(stretched, links, np.full(len(links), stiffness), rest, masses,
                            parameters={
                                "Scene": {"Effects": {
                                    "Pinned Nodes": {"Nodes": np.r_[bottom, top].tolist()},
                                    "Dashpots": {"Damping": 0.05}}},
                                "Time Integration": {"Time Step": 0.01},
                                "Output": {"Directory": f"python-output/k{stiffness:g}",
                                           "Progress Every": -1}})
    for _ in range(30):
        record = sim.step()
    u = sim.positions() - stretched
    # The free nodes' mean upward displacement: how far the interior follows the pull.
    free = np.setdiff1d(np.arange(len(x)), np.r_[bottom, top])
    if hooke.rank() == 0:
        print(f"k = {stiffness:6g}: after {sim.steps} steps (t = {sim.time:.2f} s) the free nodes"
              f" moved {u[free, 2].mean():+.4f} m on average; last step "
              f"{record['newton_iterations']} Newton iterations, kinetic energy "
              f"{record['kinetic_energy']:.2e} J")
    sim.close()
