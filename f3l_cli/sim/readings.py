"""What the simulation facade reads from the robot, and the error it raises: the types that the
facade (`simulation`) and the engines behind it (`pybullet_sim`, `mujoco_sim`, `robot`) share.

They live apart from the facade so that imports inside `sim` point one way: the facade's factory
imports the engines, and the engines import only these records, never the facade.
"""

# No `from __future__ import annotations` here: the API reference (pdoc) reads a NamedTuple's
# field types from its generated __new__, which cannot resolve them as strings.
from typing import NamedTuple

import numpy as np

from f3l_cli.errors import F3lError
from f3l_cli.sim.feedback import PadForces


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


class SensedBatch(NamedTuple):
    """What a batch of robots reads (`mujoco_batch`), one row a robot: the `Sensed` fields that
    the walker and the fall rule use, each computed as `Sensed`'s."""

    joint_angles: np.ndarray  # (n, joints) rad
    torso_pos: np.ndarray     # (n, 3) m
    heading: np.ndarray       # (n,) rad, `Imu.heading`
    heading_rate: np.ndarray  # (n,) rad/s, `Imu.heading_rate`
    pads: np.ndarray          # (n, 2, 2, 2) N, `PadForces.values`
    tilt: np.ndarray          # (n,) rad

    def rows(self, keep: np.ndarray) -> "SensedBatch":
        """The readings of the robots `keep` (a mask or indices)."""
        return SensedBatch(*(field[keep] for field in self))
