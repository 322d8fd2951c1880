"""Executing rollouts: serial execution, and how to choose an executor.

A rollout is independent of every other given the policy, so an executor only maps
``(state, parameters, seed)`` to an outcome (:mod:`f3l_cli.tasks.rollout`: one rollout, with
the task's faults turned into a failed outcome and its generator built from the seed; or a
batch of them in one call of a task's batch entry point, each with the outcome it has alone). Results
come back in submission order and the step trains on them in that order, which is why the worker
count never changes a result.

Pools of workers (local processes: :mod:`f3l_cli.execution.pool`; Ray actors:
:mod:`f3l_cli.execution.ray_pool`) add retries on a dead worker and rollout time-outs; what a
local worker process runs is in :mod:`f3l_cli.execution.worker`. Imports inside the subpackage
point one way: this module chooses a pool (imports it when asked for one), ``ray_pool`` builds on
``pool``, ``pool`` on ``worker``, and none of them imports this module.
"""

from __future__ import annotations

from concurrent.futures import Future

from f3l_cli.tasks.registry import TaskRef
from f3l_cli.tasks.rollout import Outcome, Seed, evaluate_many

EXECUTORS = ("local", "ray")


def finished(outcome: Outcome) -> Future:
    """A future that already holds its outcome: a rollout evaluated in this process, or replayed."""
    f: Future = Future()
    f.set_result(outcome)
    return f


class SerialExecutor:
    """Rollouts in this process, one after another or a submission as one batch when the task
    has a batch entry point (it cannot stop one that runs too long)."""

    workers = 1

    def __init__(self, ref: TaskRef):
        self.task = ref.build()

    def submit(self, jobs: list[tuple[tuple, tuple]], seeds: list[Seed] | None = None,
               timeout: float | None = None) -> list[Future]:
        if timeout is not None:
            raise ValueError("rollouts in this process cannot be stopped; use a pool for time-outs")
        return [finished(outcome) for outcome in evaluate_many(self.task, jobs, seeds)]

    def close(self) -> None:
        pass


def make_executor(ref: TaskRef, workers: int | None = None, kind: str = "local", *, address: str | None = None,
                  stoppable: bool = False):
    """The executor for ``--executor KIND --workers N [--address A]``. ``stoppable``: some step
    has a ``rolloutTimeout``, so even one local worker runs in its own process."""
    if kind not in EXECUTORS:
        raise ValueError(f"unknown executor {kind!r}; choose one of {', '.join(EXECUTORS)}")
    if workers is not None and workers < 1:
        raise ValueError("workers must be at least 1")
    if kind == "ray":
        from f3l_cli.execution.ray_pool import RayExecutor
        return RayExecutor(ref, workers, address)
    if address is not None:
        raise ValueError("--address is for --executor ray")
    workers = workers or 1
    if workers == 1 and not stoppable:
        return SerialExecutor(ref)
    from f3l_cli.execution.pool import ProcessExecutor
    return ProcessExecutor(ref, workers, prefetch=not stoppable)
