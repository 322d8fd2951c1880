"""The simulation facade on PyBullet: a client of its own (`world`) and the URDF robot behind
named accessors (`robot`)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from f3l_cli.sim import cost, terrain, world
from f3l_cli.sim.readings import Sensed, SimulationError
from f3l_cli.sim.robot import Robot
from f3l_cli.sim.world import pybullet as p


class PyBulletSimulation:
    engine = "pybullet"

    def __init__(self) -> None:
        self.robot: Robot | None = None
        self._substeps = 0
        self._cid: int | None = None
        self._gui = False

    def reset(self, *, physics_hz: float, solver_iterations: int, rigid_upper: bool, gui: bool = False) -> None:
        self._substeps = cost.physics_substeps(physics_hz)
        if self._cid is not None and gui != self._gui:
            p.disconnect(physicsClientId=self._cid)  # the other kind of client is asked for
            self._cid = None
        self._cid = world.fresh(self._cid, physics_hz=physics_hz, solver_iterations=solver_iterations,
                                gravity=terrain.gravity(0.0, 0.0), gui=gui)
        self._gui = gui
        self.robot = Robot(self._cid, rigid_upper=rigid_upper)
        self.joint_names = self.robot.joint_names
        self.joint_limits = self.robot.joint_limits

    def place(self, posture: Mapping[str, float]) -> None:
        self.robot.place({n: a for n, a in posture.items() if n in self.robot.joint_index})

    def set_slopes(self, s_frontal: float, s_lateral: float) -> None:
        p.setGravity(*terrain.gravity(s_frontal, s_lateral), physicsClientId=self.robot.cid)

    def step(self, velocities: Sequence[float], max_torque: float) -> None:
        self.robot.command_velocities(velocities, max_torque)
        for _ in range(self._substeps):
            p.stepSimulation(physicsClientId=self.robot.cid)

    def sense(self) -> Sensed:
        robot = self.robot
        angles = robot.joint_angles()
        pos, orn = robot.torso_pose()
        if not all(map(math.isfinite, (*pos, *orn))):
            raise SimulationError(f"PyBullet's state diverged: torso at {pos.tolist()}")
        return Sensed(angles, pos, orn, robot.imu(orn), robot.pad_forces(), robot.tilt(orn))

    def link_transforms(self) -> list[tuple[str, str, tuple, tuple]]:
        return self.robot.link_transforms()

    def link_position(self, link: str) -> np.ndarray:
        return self.robot.link_position(link)
