"""What a learning step asks the executor for (a batch of rollouts) and what became of each
rollout once told: its status and every learning unit's verdict, as the recording keeps them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from f3l_cli.tasks.rollout import Outcome


@dataclass(frozen=True)
class UnitVerdict:
    """What one learning unit made of a rollout: kept as a sample, or refused and why."""

    accepted: bool
    reason: str | None
    standardized: float | None  # č, where the standardization pool applied

    def to_json(self) -> dict:
        return {"accepted": self.accepted, "reason": self.reason, "standardized": self.standardized}


@dataclass(frozen=True)
class RolloutRecord:
    """A told rollout: its cost, what became of it (accepted, rejected, failed), each unit's verdict."""

    index: int
    cost: float | None
    error: str | None
    status: str
    units: dict[str, UnitVerdict]


@dataclass(frozen=True)
class Batch:
    """Rollouts asked for together: their indices, states and what each unit drew."""

    indices: tuple[int, ...]
    states: np.ndarray  # (b, len(plan.states))
    residuals: tuple[np.ndarray, ...]  # per learning unit, (b, g_u)
    offsets: np.ndarray  # (b, len(plan.parameters)): the combined mix
    jobs: tuple[tuple[tuple, tuple], ...]  # (task-order state, task-order absolute parameters)
    seeds: tuple[tuple[int, ...], ...]  # per job, the task's generator (seeds.task_seed)
    test: bool = False
    search: tuple[int, ...] = ()  # the search's candidate per rollout, for a batch of the search
    confirm: tuple[int, ...] = ()  # the confirmation's walk per rollout, for a batch of it
    repeats: int = 1  # consecutive rollouts that walk one sample (sampleRepeats)


def verdict(outcome: Outcome) -> tuple[str | None, bool]:
    """A rollout's error message, and whether its cost can be learned from (a cost > 0)."""
    if outcome.cost == 0.0:
        return "task returned a cost of 0; CrKR learns only from costs > 0", False
    return outcome.error, outcome.cost is not None
