"""The task of a walking episode: when the robot has fallen, and what its walk scores (the cycle
rewards, the cost and the distance forward of section 5.3.3, `cost`).

It stands apart from the loop that runs it, as dm_control's Environment(physics, task) keeps the
task's reward and termination apart from the stepping: the episode (`episode.Episode`) and the
batch (`batch.EpisodeBatch`) only run the walker on a simulation, and ask the same task whether
the robot fell and what its walk scored, so both judge a walk by this one implementation.

The fall rule: with tilted gravity the ground is the plane z = 0, so "relative to the slope" is
relative to the world frame. Walking, the torso origin is ~0.30 m up and tilts < 0.3 rad; a
robot lying down has it below 0.12 m; kneeling or sitting it crosses 0.18 m or 1.0 rad (57°).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from f3l_cli.sim import cost
from f3l_cli.sim.episode_config import EpisodeConfig

MIN_TORSO_HEIGHT = 0.18  # m, torso origin (shoulder-axis midpoint) above the ground plane
MAX_TORSO_TILT = 1.0     # rad, angle between the torso's z axis and the ground normal


@dataclass(frozen=True)
class WalkScore:
    """What the task makes of a walk: the scored fields of `episode.EpisodeResult`."""

    rewards: np.ndarray  # R_i, one a reward cycle of the episode's duration
    fell: bool
    fall_time: float | None
    cost: float
    distance_forward: float  # m along the goal heading, summed over the control steps


class WalkTask:
    """The fall rule and the scoring of one episode's walk (its config sets the reward cycles)."""

    def __init__(self, config: EpisodeConfig):
        self.n_cycles = int(config.duration / cost.T_CYCLE)

    @staticmethod
    def fallen(torso_height: float, torso_tilt: float) -> bool:
        """True once the torso is below MIN_TORSO_HEIGHT or tilted beyond MAX_TORSO_TILT."""
        return torso_height < MIN_TORSO_HEIGHT or torso_tilt > MAX_TORSO_TILT

    def score(self, track: np.ndarray, goals: np.ndarray, fall_step: int | None) -> WalkScore:
        """The score of a walk from its torso ground track (n, 2) and goal headings (n,) at the
        control steps up to its end, and the step it fell at (None: it did not)."""
        n_cycles = self.n_cycles
        cycle_goals = goals[:: cost.CYCLE_STEPS][:n_cycles]
        cycle_goals = np.pad(cycle_goals, (0, n_cycles - len(cycle_goals)), mode="edge")
        directions = np.stack([np.cos(cycle_goals), np.sin(cycle_goals)], axis=1)
        rewards = cost.cycle_rewards(track, directions, fall_step, n_cycles)
        steps = np.diff(track, axis=0)
        intended = np.stack([np.cos(goals[:-1]), np.sin(goals[:-1])], axis=1)
        return WalkScore(
            rewards=rewards, fell=fall_step is not None,
            fall_time=None if fall_step is None else fall_step * cost.CONTROL_DT, cost=cost.episode_cost(rewards),
            distance_forward=float(np.sum(steps * intended)) if len(steps) else 0.0)
