"""One rollout of a task, whatever runs it: the outcome, the task's generator, and the call.

A task that raises or returns anything but a finite number >= 0 gives a failed outcome, never an
exception (a zero cost is a valid evaluation, though no unit can learn from it); when it raised,
the outcome keeps the traceback, which the recording stores with the rollout.

The seed is the rollout's place in the run's seed tree (``f3l_cli.f3l.step.task_seed``). A task
whose ``cost`` (or ``summary``) takes a keyword ``rng`` is given
``numpy.random.default_rng(SeedSequence(seed[0], spawn_key=seed[1:]))``, built where the rollout
runs, so its draws belong to the rollout and not to the process, the worker or the order of
execution. A task without the keyword is called as before. A task that draws from numpy's
global generator (``np.random.rand``) instead has its outcome flagged (``global_rng``: the
generator moved during the call), and a run warns once: no seed of the run controls those draws,
so the run does not repeat. Warned, not refused: a task may seed that generator itself each call.
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers
import os
import time
import traceback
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


def evaluate(task, state: tuple[float, ...], params: tuple[float, ...], seed: Seed | None = None) -> Outcome:
    """One rollout, with the task's faults turned into a failed outcome. A task with a
    ``summary(state, params) -> dict`` is asked that instead of ``cost``: its "cost" entry is
    the cost, the rest (JSON values) travels as ``info`` into the recording and the reports.
    With a seed, a method that takes ``rng`` gets the rollout's generator."""
    start = time.perf_counter()
    info = None
    before = _global_rng_position()
    try:
        s, p = np.array(state, dtype=float), np.array(params, dtype=float)
        method, takes_rng, is_summary = entry_point(task)
        value = method(s, p, rng=generator(seed)) if takes_rng and seed is not None else method(s, p)
        drew = _global_rng_position() != before
        if is_summary:
            info = dict(value)
            value = info.pop("cost")
    except Exception as exc:  # user code: record it (with where it raised) and go on
        return Outcome(None, f"task raised {type(exc).__name__}: {exc}"[:500], time.perf_counter() - start,
                       traceback=traceback.format_exc()[-MAX_TRACEBACK:])
    wall = time.perf_counter() - start
    error = cost_error(value)
    if error:
        return Outcome(None, error, wall, info, global_rng=drew)
    # a cost of 0 is valid here; learning refuses it (RolloutLoop.tell)
    return Outcome(float(value), None, wall, info, global_rng=drew)
