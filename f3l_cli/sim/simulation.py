"""The simulation facade: the only door to a physics engine (PyBullet or MuJoCo).

An episode talks to the robot through five verbs and never imports an engine:

- `reset(physics_hz=, solver_iterations=, rigid_upper=, gui=)`: a fresh world with the robot
  loaded (nothing carries over from an earlier rollout); then `joint_names` and `joint_limits`
  describe its servoed joints;
- `place(posture)`: the joints at the posture (radians by name) and the robot standing with its
  right sole flat just above the ground;
- `set_slopes(s_frontal, s_lateral)`: gravity tilted for the slopes (`terrain.gravity`);
- `step(velocities, max_torque)`: velocity targets (rad/s, `joint_names` order) reached with at
  most `max_torque` N·m, then one 8 ms control step of physics;
- `sense()`: what the robot's sensors and the fall rule read, as a `Sensed` record.

`link_transforms()` and `link_position(link)` serve telemetry and tests. Each episode holds its
own simulation (`acquire` / `release`, or one `create`d for it), so episodes that take turns in
one process never share a world. The records it reads (`Sensed`, `Imu`) and `SimulationError`
are defined in `readings`, which the engines import instead of this module (imports inside `sim`
point one way); they are importable from here too.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Protocol

import numpy as np

from f3l_cli.errors import InputError
from f3l_cli.sim.readings import Imu as Imu  # re-exported (`as`): their home is readings
from f3l_cli.sim.readings import Sensed as Sensed
from f3l_cli.sim.readings import SimulationError as SimulationError

ENGINES = ("pybullet", "mujoco")


class Simulation(Protocol):
    engine: str
    joint_names: tuple[str, ...]
    joint_limits: Mapping[str, tuple[float, float]]

    def reset(self, *, physics_hz: float, solver_iterations: int, rigid_upper: bool,
              gui: bool = False) -> None: ...

    def place(self, posture: Mapping[str, float]) -> None: ...

    def set_slopes(self, s_frontal: float, s_lateral: float) -> None: ...

    def step(self, velocities: Sequence[float], max_torque: float) -> None: ...

    def sense(self) -> Sensed: ...

    def link_transforms(self) -> list[tuple[str, str, tuple, tuple]]: ...

    def link_position(self, link: str) -> np.ndarray: ...


def check_engine(engine: str) -> str:
    if engine not in ENGINES:
        raise InputError(f"unknown physics engine {engine!r}; known: {', '.join(ENGINES)}")
    return engine


def create(engine: str) -> Simulation:
    """A new simulation of `engine`, owned by its caller (its own PyBullet client, its own copy of
    the compiled MuJoCo model), importing the engine only then."""
    if check_engine(engine) == "pybullet":
        from f3l_cli.sim.pybullet_sim import PyBulletSimulation as cls
    else:
        from f3l_cli.sim.mujoco_sim import MujocoSimulation as cls
    return cls()


_idle: dict[str, list[Simulation]] = {}


def acquire(engine: str) -> Simulation:
    """A simulation of `engine` that no running episode holds: one released earlier in this
    process (a PyBullet client costs milliseconds to connect, and every episode resets its world
    anyway), else a new one. Two episodes that take turns each hold their own."""
    idle = _idle.setdefault(check_engine(engine), [])
    return idle.pop() if idle else create(engine)


def release(sim: Simulation) -> None:
    """Give back a simulation `acquire` gave, for a later episode to reset and reuse."""
    _idle.setdefault(sim.engine, []).append(sim)
