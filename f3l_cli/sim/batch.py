"""Batched episodes (issue 25): n MuJoCo episodes stepped in lockstep in one process, the walker
and the records computed as arrays over the robots, so that the Python of a control step is
paid once per batch instead of once per robot; each robot's task (`WalkTask`, the episode's)
judges its fall and scores its walk.

Each robot runs its own `EpisodeConfig` (slopes, parameters, feedbacks, servo, noise and its
seed, fade, hold, duration, heading goal, adapting policy); one that falls or finishes drops out
while the others go on. A robot's result is what `episode.walk` gives for its config on MuJoCo,
to the bit, whatever the batch's size and its place in it (tests/sim/test_sim_batch.py); only
its wall time and profile are the batch's.
"""

from __future__ import annotations

import time
from collections.abc import Sequence

import numpy as np

from f3l_cli.errors import InputError
from f3l_cli.sim.batch_walker import WalkerBatch
from f3l_cli.sim.cost import CONTROL_DT
from f3l_cli.sim.episode import EpisodeResult, constant_heading, recorded_result
from f3l_cli.sim.episode_config import EpisodeConfig
from f3l_cli.sim.mujoco_batch import MujocoBatch
from f3l_cli.sim.readings import SimulationError
from f3l_cli.sim.walk_task import WalkTask


def _physics(config: EpisodeConfig) -> tuple[float, int, bool]:
    """The settings a batch's robots share: they step one compiled model."""
    return config.physics_hz, config.solver_iterations, config.rigid_upper


def walk_batch(configs: Sequence[EpisodeConfig]) -> list[EpisodeResult | SimulationError]:
    """Each config's episode on MuJoCo, in their order; those that share physics settings
    (`_physics`) run as one batch. A robot whose state diverged gets, in place of its result,
    the SimulationError that `episode.walk` raises for it."""
    configs = list(configs)
    groups: dict[tuple, list[int]] = {}
    for i, config in enumerate(configs):
        if not isinstance(config, EpisodeConfig):
            raise InputError(f"a batch runs episode configs, got {type(config).__name__}")
        groups.setdefault(_physics(config), []).append(i)
    results: dict[int, EpisodeResult | SimulationError] = {}
    for rows in groups.values():
        results.update(zip(rows, EpisodeBatch([configs[i] for i in rows]).results()))
    return [results[i] for i in range(len(configs))]


class EpisodeBatch:
    """n episodes from fresh worlds, advanced a control step at a time together (`step`);
    `results` is the whole of it. The robots share physics settings (`_physics`) and run on
    MuJoCo."""

    def __init__(self, configs: Sequence[EpisodeConfig]):
        self._wall0 = time.perf_counter()
        self.configs = list(configs)
        if not self.configs:
            raise InputError("a batch needs at least one episode")
        if any(c.engine != "mujoco" for c in self.configs):
            raise InputError("batched episodes run on MuJoCo (engine: mujoco)")
        physics_hz, solver_iterations, rigid_upper = _physics(self.configs[0])
        if any(_physics(c) != _physics(self.configs[0]) for c in self.configs):
            raise InputError("a batch's episodes share their physics rate, solver iterations and rigid_upper "
                             "(walk_batch groups them)")
        n = len(self.configs)
        self.physics = MujocoBatch(n, physics_hz=physics_hz, solver_iterations=solver_iterations,
                                   rigid_upper=rigid_upper)
        self.joint_names = self.physics.joint_names
        self.walker = WalkerBatch(self.configs, self.joint_names, self.physics.joint_limits)
        self.physics.place(self.walker.posture)
        self._heading_goals = [c.heading_goal or constant_heading(0.0) for c in self.configs]
        self._tasks = [WalkTask(c) for c in self.configs]
        self._n_steps = [int(round(c.duration / CONTROL_DT)) for c in self.configs]
        self._rows = np.arange(n)  # the robots still walking, in the walker's order
        self.step_index = 0
        self._results: dict[int, EpisodeResult | SimulationError] = {}
        length = max(self._n_steps) + 1
        self._track, self._heights = np.empty((n, length, 2)), np.empty((n, length))
        self._headings, self._goals, self._a_turn = np.empty((n, length)), np.empty((n, length)), np.empty((n, length))
        self._angles = np.empty((n, length, len(self.joint_names)))
        self.profile = {"physics": 0.0, "sensing": 0.0, "controller": 0.0}

    def step(self) -> bool:
        """Sense, record, check for falls and ends, control and simulate one control step of
        every robot still walking; False once none is (a robot's last step only senses)."""
        rows, step, prof = self._rows, self.step_index, self.profile
        if not len(rows):
            return False
        t = step * CONTROL_DT
        t0 = time.perf_counter()
        sensed = self.physics.sense(rows)
        t1 = time.perf_counter()
        prof["sensing"] += t1 - t0
        ids = rows.tolist()
        goals = np.array([self._heading_goals[r](t, pos) for r, pos in zip(ids, sensed.torso_pos[:, :2])], float)
        self._track[rows, step] = sensed.torso_pos[:, :2]
        self._heights[rows, step] = sensed.torso_pos[:, 2]
        self._headings[rows, step], self._goals[rows, step] = sensed.heading, goals
        self._a_turn[rows, step], self._angles[rows, step] = self.walker.a_turn, sensed.joint_angles
        fell = [self._tasks[r].fallen(h, tilt)
                for r, h, tilt in zip(ids, sensed.torso_pos[:, 2].tolist(), sensed.tilt.tolist())]
        walking = np.array([not f and step < self._n_steps[r] for r, f in zip(ids, fell)], bool)
        for r, f, going in zip(ids, fell, walking):
            if not going:
                self._finish(r, step, step if f else None)
        if not walking.all():
            rows, sensed, goals = rows[walking], sensed.rows(walking), goals[walking]
            self.walker.keep(walking)
        if len(rows):
            fractions = [self.configs[r].fade_fraction(t) for r in rows]
            velocities = self.walker.control(t, np.array(fractions), sensed, goals)
            t2 = time.perf_counter()
            prof["controller"] += t2 - t1
            for r, fraction in zip(rows.tolist(), fractions):
                if step == 0 or fraction < 1.0:
                    c = self.configs[r]
                    self.physics.set_slopes(r, fraction * c.s_frontal, fraction * c.s_lateral)
            diverged = self.physics.step(rows, velocities)
            prof["physics"] += time.perf_counter() - t2
            for r in rows[diverged].tolist():
                self._results[r] = SimulationError(f"MuJoCo's state diverged in the control step from t = {t:.3f} s "
                                                   "(it reset the robot)")
            if diverged.any():
                rows = rows[~diverged]
                self.walker.keep(~diverged)
        self._rows = rows
        self.step_index += 1
        return bool(len(rows))

    def _finish(self, r: int, last_step: int, fall_step: int | None) -> None:
        """Robot r's episode is over after sensing at `last_step`: its result."""
        k = last_step + 1
        self._results[r] = recorded_result(
            self._tasks[r], times=np.arange(k) * CONTROL_DT, track=self._track[r, :k].copy(),
            heights=self._heights[r, :k].copy(), headings=self._headings[r, :k].copy(),
            goals=self._goals[r, :k].copy(), a_turn=self._a_turn[r, :k].copy(), joint_names=self.joint_names,
            joint_angles=self._angles[r, :k].copy(), fall_step=fall_step,
            wall_seconds=time.perf_counter() - self._wall0, profile=dict(self.profile))

    def results(self) -> list[EpisodeResult | SimulationError]:
        """Each robot's result, in the configs' order (runs what is left of the batch first)."""
        while self.step():
            pass
        return [self._results[r] for r in range(len(self.configs))]
