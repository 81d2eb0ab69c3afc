"""Hooke from Python: implicit mass-spring networks on Trilinos.

    import numpy as np, hooke
    sim = hooke.load("examples/09-cloth-drape.yaml", set={"Time Integration/Number of Steps": 5})
    summary = sim.run()              # every step, and the outputs (ParaView, summary.json)
    x = sim.positions()              # (nodes, 3) numpy array, the scene's node order

    sim = hooke.from_arrays(positions, links, stiffness, rest_lengths, masses,
                            parameters={"Scene": {"Effects": {"Gravity": {}}},
                                        "Time Integration": {"Time Step": 1e-3}})
    record = sim.step()              # one step, nothing written; a dict of what it took

Parameters are the scene file's keys (hooke.valid_parameters(), docs/scene-format.md) as nested
dicts; an int is taken where a number belongs. Bad input raises hooke.InputError (a ValueError)
with the same message as the command line; a step that fails, hooke.SolverError.

Under mpirun every rank runs the same script; positions() gives every rank every node. If
mpi4py is imported first, Hooke uses the MPI it started.
"""
import atexit
import weakref

from . import _hooke
from ._hooke import InputError, OutputError, SolverError

__all__ = ["load", "from_arrays", "Simulation", "valid_parameters", "rank", "ranks",
           "InputError", "SolverError", "OutputError"]

_hooke.initialize()
_open = weakref.WeakSet()


class Simulation:
    """A scene and its simulation. Made by hooke.load or hooke.from_arrays."""

    def __init__(self, core):
        self._core = core
        _open.add(self)

    def run(self):
        """Runs every remaining step and writes the outputs; returns the run's summary."""
        return self._core.run()

    def step(self):
        """Advances one step (retried and halved as a run would) without writing outputs;
        returns its record: time, dt, Newton and linear iterations, invariants. Raises
        SolverError when the step cannot be solved (the state stays the step's start)."""
        return self._core.step()

    def positions(self):
        """Every node's position, an array of shape (nodes, 3) (a copy)."""
        return self._core.positions()

    def velocities(self):
        """Every node's velocity, an array of shape (nodes, 3) (a copy)."""
        return self._core.velocities()

    @property
    def time(self):
        return self._core.time()

    @property
    def steps(self):
        """Steps taken so far."""
        return self._core.step_count()

    def parameters(self):
        """The whole resolved parameter list, every default filled in, as nested dicts."""
        return self._core.parameters()

    def checkpoint(self):
        """Writes a checkpoint of the current state to Checkpoint/File."""
        self._core.checkpoint()

    def restart(self, path):
        """Continues from a checkpoint: state, step count, time and integrator history."""
        self._core.restart(path)

    def close(self):
        """Frees the simulation; it cannot be used after."""
        self._core.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _overrides(overrides):
    return [f"{key}={_text(value)}" for key, value in (overrides or {}).items()]


def _text(value):
    """A value as --set writes it: numpy arrays and scalars as their Python values."""
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "{" + ", ".join(_text(v) for v in value) + "}"
    return repr(value) if isinstance(value, float) else str(value)


def load(path, set=None, output_dir="", linear_solver=""):  # noqa: A002 (as --set)
    """The scene in the XML or YAML file `path`; `set` maps 'Sublist/Key' to a value, as
    --set does; output_dir and linear_solver as --output-dir and --linear-solver."""
    return Simulation(_hooke.load(str(path), _overrides(set), str(output_dir),
                                  str(linear_solver)))


def from_arrays(positions, links, stiffness, rest_lengths, masses, velocities=None,
                parameters=None):
    """A scene from arrays: positions (nodes, 3), links (links, 2) of 0-based node indices,
    stiffness, rest_lengths (links,), masses (nodes,), velocities (nodes, 3) or None (at
    rest); `parameters` nested dicts of the scene file's keys (Scene/Effects names the
    effects). Every rank passes the same arrays."""
    return Simulation(_hooke.from_arrays(positions, links, stiffness, rest_lengths, masses,
                                         velocities, parameters or {}))


def valid_parameters():
    """Every key with its default, as nested dicts (docs/scene-format.md documents them)."""
    return _hooke.valid_parameters()


def rank():
    return _hooke.rank()


def ranks():
    return _hooke.ranks()


@atexit.register
def _finalize():
    # Kokkos must outlive every view: close what is open, then finalise.
    for simulation in list(_open):
        simulation.close()
    _hooke.finalize()
