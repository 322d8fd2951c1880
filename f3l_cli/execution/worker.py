"""The worker side of the local process pool: what each worker process runs.

A worker builds its task once (``_init_worker``), answers ``_ready`` when it has, evaluates the
rollouts of one ``_run_many`` call (one, or a chunk of a submission when the task has a batch
entry point), and stops itself when its parent is gone. Kept apart from
:mod:`f3l_cli.execution.executor` so that the pool (which hands these functions to its
processes) does not import the module that chooses it.
"""

from __future__ import annotations

import os
import signal
import threading

from f3l_cli.tasks.registry import TaskRef
from f3l_cli.tasks.rollout import Outcome, Seed, evaluate_many, exit_with

_WORKER_TASK = None


def _init_worker(ref: TaskRef, parent: int) -> None:
    # Ctrl-C is the parent's to handle: it checkpoints and tells the workers to stop.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    threading.Thread(target=exit_with, args=(parent,), daemon=True).start()
    global _WORKER_TASK
    _WORKER_TASK = ref.build()


def _run_many(jobs: list[tuple[tuple, tuple]], seeds: list[Seed | None]) -> list[Outcome]:
    return evaluate_many(_WORKER_TASK, jobs, seeds)


def _ready() -> int:
    """A fresh worker's first call: it has started and built its task."""
    return os.getpid()
