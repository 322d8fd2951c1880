"""A MuJoCo walk's physics ceiling: the walk's servo commands recorded, then replayed open-loop
through ``mj_step`` alone (or with the episode's sensing), so that a speed benchmark can tell the
physics from the Python around it (``benchmarks/sim_ceiling.py``, ``sim_batch_speed.py``). MuJoCo
is deterministic: a replay from the same placement is the walk's own motion, bit for bit."""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from typing import Any, cast

import mujoco
import numpy as np

from f3l_cli.sim.cost import physics_substeps
from f3l_cli.sim.episode_config import EpisodeConfig
from f3l_cli.sim.mujoco_sim import MujocoSimulation
from f3l_cli.sim.walker import Walker


class RecordingMujoco(MujocoSimulation):
    """The MuJoCo simulation keeping the velocity commands of its walk since the robot was placed,
    with a solver setting the episode does not set applied at each reset: MuJoCo's line-search
    iterations, and contacts on the foot pads only."""

    def __init__(self, ls_iterations: int | None = None, feet_only: bool = False) -> None:
        super().__init__()
        self.ls_iterations, self.feet_only = ls_iterations, feet_only
        self.commands: list[list[float]] = []

    def reset(self, *, physics_hz: float, solver_iterations: int, rigid_upper: bool, gui: bool = False) -> None:
        super().reset(physics_hz=physics_hz, solver_iterations=solver_iterations, rigid_upper=rigid_upper, gui=gui)
        m = cast(Any, self.model)  # set by the reset
        if self.ls_iterations is not None:
            m.opt.ls_iterations = self.ls_iterations
        if self.feet_only:
            pads = {g for g in range(m.ngeom) if m.geom_bodyid[g] in self._pad_bodies}
            for g in range(m.ngeom):
                if m.geom_contype[g] and g not in pads:
                    m.geom_contype[g] = 0

    def place(self, posture: Mapping[str, float]) -> None:
        super().place(posture)
        self.commands = []

    def step(self, velocities: Sequence[float], max_torque: float) -> None:
        self.commands.append(list(velocities))
        super().step(velocities, max_torque)


def replay(config: EpisodeConfig, commands: Sequence[Sequence[float]], *, ls_iterations: int | None = None,
           feet_only: bool = False, sensing: bool = False) -> tuple[float, np.ndarray]:
    """CPU seconds to step a flat-ground walk's recorded ``commands`` through ``mj_step`` alone (with
    the episode's sensing each control step if ``sensing``) on a fresh robot placed as the walk's
    was, and the torso's final position. Flat ground only: the reset's level gravity stays."""
    sim = RecordingMujoco(ls_iterations, feet_only)
    sim.reset(physics_hz=config.physics_hz, solver_iterations=config.solver_iterations, rigid_upper=config.rigid_upper)
    sim.place(Walker(config, sim.joint_names, sim.joint_limits).posture)
    m, d, n = cast(Any, sim.model), cast(Any, sim.data), physics_substeps(config.physics_hz)  # set by the reset
    c0 = time.process_time()
    for command in commands:
        if sensing:
            sim.sense()
        d.ctrl[:] = command
        mujoco.mj_step(m, d, nstep=n)
    return time.process_time() - c0, d.qpos[0:3].copy()
