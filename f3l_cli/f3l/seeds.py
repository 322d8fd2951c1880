"""The seed tree: where every random draw of a run comes from, so that no draw depends on the
order rollouts run in, the executor or the number of workers. Each draw's generator is
``SeedSequence(root seed, spawn_key=(step, stream, index...))``."""

from __future__ import annotations

import hashlib

import numpy as np

# Streams of the seed tree under each step: states, units, the task's generator per rollout,
# the task's generator per test-grid point; under the pseudo-step "evaluate", grid cells; the
# search's candidates; where the search's rechecks walk; the confirmation's states and the
# task's generator per confirmation walk.
(ROLLOUT_STREAM, UNIT_STREAM, TASK_STREAM, TEST_STREAM, EVALUATION_STREAM, SEARCH_STREAM, RECHECK_STREAM,
 CONFIRM_STREAM, CONFIRM_TASK_STREAM) = range(9)


def step_key(step_id: str) -> int:
    """A stable integer for a step id, for SeedSequence spawn keys."""
    return int.from_bytes(hashlib.sha256(step_id.encode()).digest()[:4], "little")


def seed_sequence(root: int, step_id: str, stream: int, index: int) -> np.random.SeedSequence:
    return np.random.SeedSequence(root, spawn_key=(step_key(step_id), stream, index))


def task_seed(root: int, step_id: str, stream: int, *index: int) -> tuple[int, ...]:
    """A task generator's place in the seed tree as plain integers, (root, *spawn key): the
    executor builds ``SeedSequence(root, spawn_key=...)`` from it where the rollout runs."""
    return (root, step_key(step_id), stream, *index)
