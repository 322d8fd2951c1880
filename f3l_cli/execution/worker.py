"""The worker side of the local process pool: what each worker process runs.

A worker builds its task once (``_init_worker``), answers ``_ready`` when it has, evaluates one
rollout per ``_run`` call, and stops itself when its parent is gone. Kept apart from
:mod:`f3l_cli.execution.executor` so that the pool (which hands these functions to its
processes) does not import the module that chooses it.
"""

from __future__ import annotations

import os
import signal
import threading

from f3l_cli.tasks.registry import TaskRef
from f3l_cli.tasks.rollout import Outcome, Seed, evaluate, exit_with

_WORKER_TASK = None


def _init_worker(ref: TaskRef, parent: int) -> None:
    # Ctrl-C is the parent's to handle: it checkpoints and tells the workers to stop.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    threading.Thread(target=exit_with, args=(parent,), daemon=True).start()
    global _WORKER_TASK
    _WORKER_TASK = ref.build()


def _run(state, params, seed: Seed | None = None) -> Outcome:
    return evaluate(_WORKER_TASK, state, params, seed)


def _ready() -> int:
    """A fresh worker's first call: it has started and built its task."""
    return os.getpid()
