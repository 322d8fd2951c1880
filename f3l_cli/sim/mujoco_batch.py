"""n robots on one compiled MuJoCo model, one `MjData` each, stepped in turn every control step.

The robots share a model copy and its options (time step, solver iterations, which bodies are
welded); gravity, the one option that differs between episodes, is set on it before each robot's
step. Every robot starts from the state `MujocoSimulation.place` puts a fresh robot in (copied,
not recomputed: the posture is the same for all), and is read as `MujocoSimulation.sense` reads
it, through views of its `MjData` taken once, so the Python per robot and step is a handful of
calls around `mj_step`.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping
from typing import Any, cast

import mujoco
import numpy as np

from f3l_cli.sim import terrain
from f3l_cli.sim.cost import physics_substeps
from f3l_cli.sim.libm import elementwise
from f3l_cli.sim.mujoco_sim import BAD_STATE, MujocoSimulation
from f3l_cli.sim.readings import SensedBatch


class MujocoBatch:
    """The worlds of n robots: `joint_names` and `joint_limits` describe their servoed joints,
    `place` stands them all at a posture. `rows` below are robot indices (0..n−1) in any order,
    the readings and commands one row each in that order."""

    def __init__(self, n: int, *, physics_hz: float, solver_iterations: int, rigid_upper: bool):
        self._sim = sim = MujocoSimulation()
        sim.reset(physics_hz=physics_hz, solver_iterations=solver_iterations, rigid_upper=rigid_upper)
        self.model = cast(Any, sim.model)  # set by the reset
        self.n, self.joint_names, self.joint_limits = n, sim.joint_names, sim.joint_limits
        self._substeps = physics_substeps(physics_hz)
        self._gravity = np.tile(self.model.opt.gravity, (n, 1))
        self._model_gravity = self.model.opt.gravity  # a view: written before each robot's step

    def place(self, posture: Mapping[str, float]) -> None:
        """Every robot where `MujocoSimulation.place` puts one, at the posture (radians by name)."""
        sim = self._sim
        sim.place(posture)
        self._data: list[Any] = [copy.copy(sim.data) for _ in range(self.n)]
        self._qpos = [d.qpos for d in self._data]
        self._ctrl = [d.ctrl for d in self._data]
        self._rot = [d.xmat[sim.torso].reshape(3, 3) for d in self._data]
        self._omega = [d.qvel[3:6] for d in self._data]
        self._sensors = [d.sensordata for d in self._data]
        self._warnings = [d.warning.number for d in self._data]
        self._joint_adr, self._pad_adr = sim.qpos_adr, sim.pad_adr

    def set_slopes(self, row: int, s_frontal: float, s_lateral: float) -> None:
        """Robot `row`'s gravity tilted for the slopes (`terrain.gravity`)."""
        self._gravity[row] = terrain.gravity(s_frontal, s_lateral)

    def step(self, rows: np.ndarray, velocities: np.ndarray) -> np.ndarray:
        """Each robot's velocity targets (rad/s), then one control step of physics; True for the
        robots whose state MuJoCo found non-finite (it reset them: they have no result)."""
        m, gravity = self.model, self._model_gravity
        for row, command in zip(rows.tolist(), velocities):
            gravity[:] = self._gravity[row]
            self._ctrl[row][:] = command  # the actuators' force range is the servo's torque limit
            mujoco.mj_step(m, self._data[row], nstep=self._substeps)
        return np.asarray(np.stack([self._warnings[row] for row in rows])[:, BAD_STATE].any(axis=1))

    def sense(self, rows: np.ndarray) -> SensedBatch:
        """The robots' readings, computed as `MujocoSimulation.sense` computes them."""
        ids = rows.tolist()
        qpos = np.stack([self._qpos[row] for row in ids])
        w, x, y, z = qpos[:, 3], qpos[:, 4], qpos[:, 5], qpos[:, 6]
        heading = elementwise(math.atan2, 2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))  # `rpy`'s yaw
        rates = [(self._rot[row] @ self._omega[row])[2] for row in ids]  # the same product, row by row
        cos_tilt = np.array([self._rot[row][2, 2] for row in ids])
        pads = np.stack([self._sensors[row] for row in ids])[:, self._pad_adr].reshape(-1, 2, 2, 2)
        return SensedBatch(qpos[:, self._joint_adr], qpos[:, 0:3], heading, np.array(rates, float), pads,
                           elementwise(math.acos, np.minimum(np.maximum(cos_tilt, -1.0), 1.0)))
