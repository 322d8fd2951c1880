"""One walking episode (section 5.3.2): gait on flat ground, a linear fade of the slopes and
parameters to their targets over fade_s, a hold for hold_s, stopped early by a fall. Its
settings and their checks are `EpisodeConfig`'s (episode_config); the walker turns readings into
servo commands, the simulation facade runs the engine and the task (`WalkTask`) judges the fall
and scores the walk, so this is the loop between them.

Control runs every 8 ms (the cost's time step); physics runs `physics_hz` (500 Hz by default:
240 Hz made the open-loop gait U-turn in the feasibility trial).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from f3l_cli.sim import cost as cost_mod
from f3l_cli.sim import simulation
from f3l_cli.sim.episode_config import EpisodeConfig, HeadingGoal, Noise
from f3l_cli.sim.feedback import PadForces
from f3l_cli.sim.simulation import Simulation
from f3l_cli.sim.walk_task import WalkTask
from f3l_cli.sim.walker import ADAPT_STEPS, START_S, UPPER_BODY_POSTURE, Walker, faced_slopes

__all__ = ["ADAPT_STEPS", "CONTROL_DT", "START_S", "UPPER_BODY_POSTURE", "Episode", "EpisodeConfig",
           "EpisodeResult", "Noise", "StepSample", "around_pivot", "constant_heading", "faced_slopes",
           "heading_schedule", "recorded_result", "walk"]

CONTROL_DT = cost_mod.CONTROL_DT


def constant_heading(deg: float) -> HeadingGoal:
    goal = math.radians(deg)
    return lambda t, pos: goal


def heading_schedule(points: Sequence[tuple[float, float]]) -> HeadingGoal:
    """Piecewise-constant θ_goal: (start time s, heading deg) pairs, as in Fig. 5.7."""
    pts = sorted(points)
    if not pts or pts[0][0] > 0:
        pts = [(0.0, 0.0), *pts]

    def goal(t: float, pos: np.ndarray) -> float:
        current = pts[0][1]
        for start, deg in pts:
            if t >= start:
                current = deg
        return math.radians(current)
    return goal


def around_pivot(pivot: Sequence[float]) -> HeadingGoal:
    """θ_goal perpendicular to the vector to the pivot, keeping it on the left (Fig. 5.18)."""
    px, py = map(float, pivot)

    def goal(t: float, pos: np.ndarray) -> float:
        return math.atan2(py - pos[1], px - pos[0]) - math.pi / 2
    return goal


@dataclass(frozen=True)
class StepSample:
    """What the episode saw at one control step (for telemetry)."""

    t: float
    joint_names: tuple[str, ...]
    joint_angles: np.ndarray
    torso_pos: np.ndarray
    torso_orn: np.ndarray
    pads: PadForces
    heading: float
    heading_goal: float
    a_turn: float
    frames: list  # Robot.link_transforms(): (parent, child, translation, quaternion)
    feet: np.ndarray  # (2, 3) world positions of the left and right foot link frames


@dataclass
class EpisodeResult:
    times: np.ndarray
    track: np.ndarray       # (n, 2) torso ground position
    heights: np.ndarray     # (n,) torso height
    headings: np.ndarray    # (n,) rad
    goals: np.ndarray       # (n,) rad
    a_turn: np.ndarray      # (n,) deg
    joint_names: tuple[str, ...]
    joint_angles: np.ndarray  # (n, joints) rad
    rewards: np.ndarray
    fell: bool
    fall_time: float | None
    cost: float
    distance_forward: float
    sim_seconds: float
    wall_seconds: float
    profile: dict[str, float]  # wall seconds in physics, sensing, controller

    @property
    def final_heading_error_deg(self) -> float:
        return math.degrees(math.remainder(self.headings[-1] - self.goals[-1], 2 * math.pi))

    def scored(self, *, normalized: bool = False, fall_cost: float | None = None,
               fall_penalty: float = 0.0) -> float:
        """The episode's cost with the deviations of `cost.episode_cost` (none: ``self.cost``)."""
        return cost_mod.episode_cost(self.rewards, normalized=normalized, fell=self.fell, fall_cost=fall_cost,
                                     fall_penalty=fall_penalty)

    def summary(self) -> dict:
        return {"fell": self.fell, "fall_time": self.fall_time,
                "distance_forward": self.distance_forward,
                "final_heading_error_deg": self.final_heading_error_deg,
                "final_heading_deg": math.degrees(self.headings[-1]),
                "cost": self.cost, "sim_seconds": self.sim_seconds,
                "wall_seconds": self.wall_seconds,
                "speed_factor": self.sim_seconds / self.wall_seconds if self.wall_seconds else None,
                "profile_seconds": dict(self.profile)}


class Episode:
    """One episode from a fresh world, advanced a control step at a time (`step`), so that two
    episodes can take turns in one process; `walk` is the whole of it. It runs on the simulation
    it is given, else on one it acquires for itself and releases when it is over."""

    def __init__(self, config: EpisodeConfig, on_step: Callable[[StepSample], None] | None = None,
                 sim: Simulation | None = None):
        self._wall0 = time.perf_counter()
        self.config, self.on_step = config, on_step
        self._goal = config.heading_goal or constant_heading(0.0)
        if sim is not None and sim.engine != config.engine:
            raise ValueError(f"the episode runs on {config.engine}, the simulation given is {sim.engine}'s")
        self._acquired = sim is None
        self.sim = simulation.acquire(config.engine) if sim is None else sim
        self.sim.reset(physics_hz=config.physics_hz, solver_iterations=config.solver_iterations,
                       rigid_upper=config.rigid_upper, gui=config.gui)
        self.joint_names = self.sim.joint_names
        self.walker = Walker(config, self.joint_names, self.sim.joint_limits)
        self.task = WalkTask(config)
        self.sim.place(self.walker.posture)
        self.n_steps = int(round(config.duration / CONTROL_DT))
        self.step_index = 0
        self.done = False
        self.fall_step: int | None = None
        self._times: list[float] = []
        self._track: list[np.ndarray] = []
        self._heights: list[float] = []
        self._headings: list[float] = []
        self._goals: list[float] = []
        self._a_turn: list[float] = []
        self._angles: list[np.ndarray] = []
        self.profile = {"physics": 0.0, "sensing": 0.0, "controller": 0.0}

    def step(self) -> bool:
        """Sense, log, check for a fall, control and simulate one control step; False once the
        episode is over (the last step only senses)."""
        if self.done:
            return False
        try:
            more = self._step()
        except BaseException:
            self._finish()
            raise
        if not more:
            self._finish()
        return more

    def _finish(self) -> None:
        """The episode is over: a simulation it acquired goes back for the next one."""
        self.done = True
        if self._acquired:
            self._acquired = False
            simulation.release(self.sim)

    def _step(self) -> bool:
        c, sim, prof = self.config, self.sim, self.profile
        step = self.step_index
        t = step * CONTROL_DT
        t0 = time.perf_counter()
        sensed = sim.sense()
        t1 = time.perf_counter()
        prof["sensing"] += t1 - t0
        pos = sensed.torso_pos
        goal = self._goal(t, pos[:2])
        self._times.append(t)
        self._track.append(pos[:2])
        self._heights.append(pos[2])
        self._headings.append(sensed.imu.heading)
        self._goals.append(goal)
        self._a_turn.append(self.walker.a_turn)
        self._angles.append(sensed.joint_angles)
        if self.on_step is not None:
            self.on_step(StepSample(t, sim.joint_names, sensed.joint_angles, pos, sensed.torso_orn, sensed.pads,
                                    sensed.imu.heading, goal, self.walker.a_turn, sim.link_transforms(),
                                    np.array([sim.link_position("l_foot"), sim.link_position("r_foot")])))
        if self.task.fallen(pos[2], sensed.tilt):
            self.fall_step, self.done = step, True
            return False
        if step == self.n_steps:
            self.done = True
            return False
        fraction = c.fade_fraction(t)
        velocities = self.walker.control(t, fraction, sensed, goal)
        t2 = time.perf_counter()
        prof["controller"] += t2 - t1
        if step == 0 or fraction < 1.0:
            sim.set_slopes(fraction * c.s_frontal, fraction * c.s_lateral)
        sim.step(velocities, c.servo.max_torque)
        prof["physics"] += time.perf_counter() - t2
        self.step_index += 1
        return True

    def result(self) -> EpisodeResult:
        """The finished episode's trajectory, fall and cost (runs what is left of it first)."""
        while self.step():
            pass
        return recorded_result(
            self.task, times=np.array(self._times), track=np.array(self._track), heights=np.array(self._heights),
            headings=np.array(self._headings), goals=np.array(self._goals), a_turn=np.array(self._a_turn),
            joint_names=self.joint_names, joint_angles=np.array(self._angles), fall_step=self.fall_step,
            wall_seconds=time.perf_counter() - self._wall0, profile=dict(self.profile))


def recorded_result(task: WalkTask, *, times: np.ndarray, track: np.ndarray, heights: np.ndarray,
                    headings: np.ndarray, goals: np.ndarray, a_turn: np.ndarray, joint_names: tuple[str, ...],
                    joint_angles: np.ndarray, fall_step: int | None, wall_seconds: float,
                    profile: dict[str, float]) -> EpisodeResult:
    """An episode's result from what it sensed at each control step up to its end (one row a
    step), scored by its task: one record wherever the episode ran (one at a time or in a
    batch, `batch`)."""
    score = task.score(track, goals, fall_step)
    return EpisodeResult(
        times=times, track=track, heights=heights, headings=np.unwrap(headings), goals=goals, a_turn=a_turn,
        joint_names=joint_names, joint_angles=joint_angles, rewards=score.rewards, fell=score.fell,
        fall_time=score.fall_time, cost=score.cost, distance_forward=score.distance_forward,
        sim_seconds=float(times[-1]), wall_seconds=wall_seconds, profile=profile)


def walk(config: EpisodeConfig, on_step: Callable[[StepSample], None] | None = None,
         sim: Simulation | None = None) -> EpisodeResult:
    """Simulate one episode from a fresh world (on `sim`, else on a simulation of its own);
    nothing carries over from an earlier one."""
    return Episode(config, on_step, sim).result()
