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
one process never share a world.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import NamedTuple, Protocol

import numpy as np

from f3l_cli.errors import F3lError, InputError
from f3l_cli.sim.feedback import PadForces

ENGINES = ("pybullet", "mujoco")


class SimulationError(F3lError):
    """The physics state diverged (non-finite, or the engine gave up on it): no cost exists."""


class Imu(NamedTuple):
    """Torso orientation (roll, pitch, yaw; rad) and angular velocity (rad/s, world frame)."""

    rpy: np.ndarray
    angular_velocity: np.ndarray

    @property
    def heading(self) -> float:
        return float(self.rpy[2])

    @property
    def heading_rate(self) -> float:
        return float(self.angular_velocity[2])


class Sensed(NamedTuple):
    """One control step's reading of the robot (a named tuple: built every 8 ms)."""

    joint_angles: np.ndarray  # rad, `joint_names` order
    torso_pos: np.ndarray     # torso link origin (m), world frame
    torso_orn: np.ndarray     # its orientation, quaternion (x, y, z, w)
    imu: Imu
    pads: PadForces
    tilt: float               # rad between the torso's z axis and the ground normal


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
