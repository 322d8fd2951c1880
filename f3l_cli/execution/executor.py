"""Evaluating rollouts: one rollout, serial execution, and how to choose an executor.

A rollout is independent of every other given the policy, so an executor only maps
``(state, parameters, seed)`` to an outcome. Results come back in submission order and the
step trains on them in that order, which is why the worker count never changes a result. A
task that raises or returns anything but a finite number ≥ 0 gives a failed outcome, never an
exception (a zero cost is a valid evaluation, though no unit can learn from it); when it raised,
the outcome keeps the traceback, which the recording stores with the rollout.

The seed is the rollout's place in the run's seed tree (``f3l_cli.f3l.step.task_seed``). A
task whose ``cost`` (or ``summary``) takes a keyword ``rng`` is given
``numpy.random.default_rng(SeedSequence(seed[0], spawn_key=seed[1:]))``, built where the
rollout runs, so its draws belong to the rollout and not to the process, the worker or the
order of execution. A task without the keyword is called as before.

Pools of workers (local processes: :mod:`f3l_cli.execution.pool`; Ray actors:
:mod:`f3l_cli.execution.ray_pool`) add retries on a dead worker and rollout time-outs.
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers
import os
import signal
import threading
import time
import traceback
from concurrent.futures import Future
from dataclasses import dataclass
from typing import Callable

import numpy as np

from f3l_cli.tasks.protocol import build_task
from f3l_cli.tasks.registry import add_search_path, task_class

Seed = tuple[int, ...]  # (root seed, *spawn key): plain integers, so it crosses any process boundary
EXECUTORS = ("local", "ray")
MAX_TRACEBACK = 8000  # characters of a task's traceback kept with its failed rollout (the end of it)


@dataclass(frozen=True)
class TaskRef:
    """How a worker rebuilds the task: plain strings and JSON-like options."""

    performer: str
    options: dict
    search_path: tuple[str, ...] = ()

    def build(self):
        add_search_path(*self.search_path)
        return build_task(task_class(self.performer), dict(self.options), self.performer)


@dataclass(frozen=True)
class Outcome:
    cost: float | None  # None when the rollout failed
    error: str | None
    wall_s: float
    info: dict | None = None  # the task's `summary` beyond the cost (e.g. fell, thesis_cost)
    traceback: str | None = None  # where the task raised, when it did


def generator(seed: Seed) -> np.random.Generator:
    """The generator a task receives for the rollout with this seed."""
    return np.random.default_rng(np.random.SeedSequence(seed[0], spawn_key=tuple(seed[1:])))


def entry_point(task) -> tuple[Callable, bool, bool]:
    """The method a rollout calls, whether it takes the keyword ``rng``, and whether it is
    ``summary`` (preferred when the task has one; it returns a dict) rather than ``cost``."""
    summary = getattr(task, "summary", None)
    method = summary if callable(summary) else task.cost
    return method, _takes_rng(getattr(method, "__func__", method)), callable(summary)


@functools.lru_cache(maxsize=None)
def _takes_rng(function) -> bool:
    """Looked at once per function: does it accept ``rng=`` by keyword?"""
    try:
        parameter = inspect.signature(function).parameters.get("rng")
    except (TypeError, ValueError):  # no signature to read (a builtin): call it without
        return False
    return parameter is not None and parameter.kind in (parameter.POSITIONAL_OR_KEYWORD, parameter.KEYWORD_ONLY)


def cost_error(value) -> str | None:
    """Why a task's return value is not a cost (None when it is one): a real number (or a 0-d
    numeric array), finite and not negative. Text that looks like a number is refused."""
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        shown = type(value).__name__ + (f" {value!r}" if isinstance(value, (str, bytes, np.ndarray)) else "")
        return f"task returned {shown}, not a number"
    cost = float(value)
    if not math.isfinite(cost):
        return f"task returned a non-finite cost ({cost})"
    if cost < 0:
        return f"task returned a negative cost ({cost}); costs must be > 0 to learn from"
    return None


def evaluate(task, state: tuple[float, ...], params: tuple[float, ...], seed: Seed | None = None) -> Outcome:
    """One rollout, with the task's faults turned into a failed outcome. A task with a
    ``summary(state, params) -> dict`` is asked that instead of ``cost``: its "cost" entry is
    the cost, the rest (JSON values) travels as ``info`` into the recording and the reports.
    With a seed, a method that takes ``rng`` gets the rollout's generator."""
    start = time.perf_counter()
    info = None
    try:
        s, p = np.array(state, dtype=float), np.array(params, dtype=float)
        method, takes_rng, is_summary = entry_point(task)
        value = method(s, p, rng=generator(seed)) if takes_rng and seed is not None else method(s, p)
        if is_summary:
            info = dict(value)
            value = info.pop("cost")
    except Exception as exc:  # user code: record it (with where it raised) and go on
        return Outcome(None, f"task raised {type(exc).__name__}: {exc}"[:500], time.perf_counter() - start,
                       traceback=traceback.format_exc()[-MAX_TRACEBACK:])
    wall = time.perf_counter() - start
    error = cost_error(value)
    if error:
        return Outcome(None, error, wall, info)
    return Outcome(float(value), None, wall, info)  # a cost of 0 is valid here; learning refuses it (StepRun.tell)


def _done(outcome: Outcome) -> Future:
    f: Future = Future()
    f.set_result(outcome)
    return f


class SerialExecutor:
    """Rollouts in this process, one after another (it cannot stop one that runs too long)."""

    workers = 1

    def __init__(self, ref: TaskRef):
        self.task = ref.build()

    def submit(self, jobs: list[tuple[tuple, tuple]], seeds: list[Seed] | None = None,
               timeout: float | None = None) -> list[Future]:
        if timeout is not None:
            raise ValueError("rollouts in this process cannot be stopped; use a pool for time-outs")
        seeds = seeds if seeds is not None else [None] * len(jobs)
        return [_done(evaluate(self.task, state, params, seed)) for (state, params), seed in zip(jobs, seeds)]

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


# -- the worker side of the local pool (kept here: pools started by earlier versions call them) --
_WORKER_TASK = None


def _init_worker(ref: TaskRef, parent: int) -> None:
    # Ctrl-C is the parent's to handle: it checkpoints and tells the workers to stop.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    threading.Thread(target=_exit_with, args=(parent,), daemon=True).start()
    global _WORKER_TASK
    _WORKER_TASK = ref.build()


def _exit_with(parent: int) -> None:
    """A parent killed with -9 cannot stop its workers; they notice and stop themselves."""
    while True:
        time.sleep(0.5)
        try:
            os.kill(parent, 0)
        except ProcessLookupError:
            os._exit(0)
        except PermissionError:  # the pid was reused by someone else's process
            os._exit(0)


def _run(state, params, seed: Seed | None = None) -> Outcome:
    return evaluate(_WORKER_TASK, state, params, seed)


def _ready() -> int:
    """A fresh worker's first call: it has started and built its task."""
    return os.getpid()
