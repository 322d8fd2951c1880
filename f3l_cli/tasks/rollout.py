"""One rollout of a task, or a batch of them, whatever runs it: the outcome, the task's
generator, and the call.

A task that raises or returns anything but a finite number >= 0 gives a failed outcome, never an
exception (a zero cost is a valid evaluation, though no unit can learn from it); when it raised,
the outcome keeps the traceback, which the recording stores with the rollout.

The seed is the rollout's place in the run's seed tree (``f3l_cli.f3l.seeds.task_seed``). A task
whose ``cost`` (or ``summary``) takes a keyword ``rng`` is given
``numpy.random.default_rng(SeedSequence(seed[0], spawn_key=seed[1:]))``, built where the rollout
runs, so its draws belong to the rollout and not to the process, the worker or the order of
execution. A task without the keyword is called as before. A task that draws from numpy's
global generator (``np.random.rand``) instead has its outcome flagged (``global_rng``: the
generator moved during the call), and a run warns once: no seed of the run controls those draws,
so the run does not repeat. Warned, not refused: a task may seed that generator itself each call.

A task may also run several rollouts in one call, its batch entry point ``summary_many``
(`evaluate_many`): the robot task on MuJoCo steps their robots in lockstep. Each rollout keeps
its own generator and its outcome is the one `evaluate` gives it, whichever batch it ran in.
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers
import os
import time
import traceback
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Callable, cast

import numpy as np

Seed = tuple[int, ...]  # (root seed, *spawn key): plain integers, so it crosses any process boundary
MAX_TRACEBACK = 8000  # characters of a task's traceback kept with its failed rollout (the end of it)


@dataclass(frozen=True)
class Outcome:
    cost: float | None  # None when the rollout failed
    error: str | None
    wall_s: float
    info: dict | None = None  # the task's `summary` beyond the cost (e.g. fell, thesis_cost)
    traceback: str | None = None  # where the task raised, when it did
    global_rng: bool = False  # the task drew from numpy's global generator, which no seed of the run controls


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


def exit_with(parent: int) -> None:
    """Run in a thread of a process that makes rollouts for ``parent``: a parent killed with -9
    cannot stop it, so it notices and stops itself (a task may be in a call that never ends)."""
    while True:
        time.sleep(0.5)
        try:
            os.kill(parent, 0)
        except ProcessLookupError:
            os._exit(0)
        except PermissionError:  # the pid was reused by someone else's process
            os._exit(0)


def _global_rng_position() -> tuple:
    """Where numpy's global generator (``np.random.rand`` and the like) stands; a draw moves it."""
    state = cast(dict, np.random.get_state(legacy=False))  # a dict with legacy=False; typed as either
    return state["state"]["key"].tobytes(), state["state"]["pos"], state["has_gauss"], state["gauss"]


def batch_entry_point(task) -> Callable | None:
    """The task's ``summary_many``, when it has one for its options (a task may set it to None:
    the robot task on PyBullet, which has no batched episodes)."""
    many = getattr(task, "summary_many", None)
    return many if callable(many) else None


def evaluate(task, state: tuple[float, ...], params: tuple[float, ...], seed: Seed | None = None) -> Outcome:
    """One rollout, with the task's faults turned into a failed outcome. A task with a
    ``summary(state, params) -> dict`` is asked that instead of ``cost``: its "cost" entry is
    the cost, the rest (JSON values) travels as ``info`` into the recording and the reports.
    With a seed, a method that takes ``rng`` gets the rollout's generator."""
    try:
        method, takes_rng, is_summary = entry_point(task)
    except Exception as exc:  # a task without a cost to call: its fault, a failed rollout as before
        return _judged(exc, False, 0.0, False)

    def call() -> list:
        s, p = np.array(state, dtype=float), np.array(params, dtype=float)
        return [method(s, p, rng=generator(seed)) if takes_rng and seed is not None else method(s, p)]

    return _outcomes(call, 1, is_summary)[0]


def evaluate_many(task, jobs: Sequence[tuple[tuple, tuple]], seeds: Sequence[Seed | None] | None = None
                  ) -> list[Outcome]:
    """The rollouts ``jobs`` (state, parameters) in their order. A task with a batch entry point
    ``summary_many(states, params, rngs) -> list`` (one ``summary`` dict, or the exception that
    job's rollout raised, per job) is called once for them all, each job with its own generator
    built from its own seed as `evaluate` builds it (None without a seed), so a rollout's outcome
    does not depend on the batch it ran in; any other task, and a single job, gets `evaluate`. A batch call
    that raises fails every job with its traceback; each rollout's ``wall_s`` is the batch's
    wall time over its size, and each is flagged when the batch drew from numpy's global
    generator."""
    per_job: list[Seed | None] = list(seeds) if seeds is not None else [None] * len(jobs)
    many = batch_entry_point(task)
    if many is None or len(jobs) < 2:  # one rollout alone runs as it always has
        return [evaluate(task, state, params, seed) for (state, params), seed in zip(jobs, per_job)]

    def call() -> list:
        answers = list(many([np.array(s, dtype=float) for s, _ in jobs], [np.array(p, dtype=float) for _, p in jobs],
                            [None if seed is None else generator(seed) for seed in per_job]))
        if len(answers) != len(jobs):
            raise ValueError(f"summary_many returned {len(answers)} results for {len(jobs)} rollouts")
        return answers

    return _outcomes(call, len(jobs), True)


def _outcomes(call: Callable[[], list], n: int, is_summary: bool) -> list[Outcome]:
    """The outcomes of the ``n`` rollouts that one call of the task answers (``call`` returns one
    answer per rollout: its cost, its summary, or the exception it raised)."""
    start = time.perf_counter()
    before = _global_rng_position()
    try:
        answers = call()
    except Exception as exc:  # user code: every rollout of the call failed with it
        answers = [exc] * n
    drew = _global_rng_position() != before
    wall = (time.perf_counter() - start) / n
    return [_judged(answer, is_summary, wall, drew) for answer in answers]


def _judged(value, is_summary: bool, wall: float, drew: bool) -> Outcome:
    """One rollout's outcome from the task's answer for it."""
    info = None
    if is_summary and not isinstance(value, Exception):
        try:
            info = dict(value)
            value = info.pop("cost")
        except Exception as exc:  # not a summary: the task's fault, as if it had raised
            info, value = None, exc
    if isinstance(value, Exception):  # user code: record it (with where it raised) and go on
        return Outcome(None, f"task raised {type(value).__name__}: {value}"[:500], wall,
                       traceback="".join(traceback.format_exception(value))[-MAX_TRACEBACK:])
    error = cost_error(value)
    if error:
        return Outcome(None, error, wall, info, global_rng=drew)
    # a cost of 0 is valid here; learning refuses it (RolloutLoop.tell)
    return Outcome(float(value), None, wall, info, global_rng=drew)
