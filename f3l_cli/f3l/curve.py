"""Learning-curve points, apart from the step loop that makes them, so that what only reads a
run's files (`f3l runs`) can read its curves without importing the learners or the tasks."""

from __future__ import annotations

from typing import NamedTuple


class CurvePoint(NamedTuple):
    """The mix's mean cost on the step's test grid after ``rollouts`` rollouts. Checkpoints and
    step results store it as the JSON list ``[rollouts, cost, failed]``."""

    rollouts: int
    cost: float  # NaN when every test rollout failed
    failed: int  # test rollouts that failed


def curve_points(stored: list[list]) -> list[CurvePoint]:
    """A curve from the JSON lists a checkpoint or step result holds."""
    return [CurvePoint(*c) for c in stored]
