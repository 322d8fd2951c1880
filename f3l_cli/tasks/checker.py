"""Does a task keep the protocol? The checks behind ``f3l check-task`` (in the spirit of
Gymnasium's environment checker).

Each check gives one :class:`Check`: its name, whether it passed (None: not checked, because
an earlier check failed), and why. The cheap checks build the task but never call it: the
protocol's attributes, the options, pickling (workers rebuild the task from its options) and
the signature; ``f3l run`` runs them before it starts. The others call the task with its
default parameters on a few states across its ``state_space``: the cost is a finite number
> 0, the same rng seed gives the same cost (and, for a task that takes none, the same call
gives the same cost), and how long one rollout takes.
"""

from __future__ import annotations

import json
import pickle
import time
from dataclasses import dataclass

import numpy as np

from f3l_cli.errors import TaskError
from f3l_cli.tasks.protocol import build_task
from f3l_cli.tasks.registry import TaskRef, add_search_path, task_class
from f3l_cli.tasks.rollout import cost_error, entry_point, generator

CHECK_SEED = 12345  # root of the generators the checks hand the task


@dataclass(frozen=True)
class Check:
    name: str
    ok: bool | None  # None: not checked
    detail: str

    def line(self) -> str:
        mark = {True: "PASS", False: "FAIL", None: "SKIP"}[self.ok]
        return f"{mark} {self.name}: {self.detail}"


def check_task(performer: str, options: dict, search_path: tuple[str, ...] = (), *, call: bool = True) -> list[Check]:
    """Every check, in order; with ``call=False`` only those that do not run the task."""
    add_search_path(*search_path)
    try:
        cls = task_class(performer)
    except TaskError as exc:
        return [Check("protocol", False, str(exc))]
    has_summary = callable(getattr(cls, "summary", None))
    checks = [Check("protocol", True, f"{len(cls.state_space)} states, {len(cls.parameters)} parameters, "
                    + ("summary() and cost()" if has_summary else "cost()"))]
    try:
        task = build_task(cls, dict(options), performer)
    except TaskError as exc:
        return checks + [Check("options", False, str(exc))]
    checks.append(Check("options", True, f"built with {json.dumps(options, default=str) if options else 'no options'}"))
    checks.append(_pickling(TaskRef(performer, dict(options), tuple(search_path)), task))
    method, takes_rng, _ = entry_point(task)
    name = f"{method.__name__}()"
    checks.append(Check("rng", True, f"{name} takes rng: each rollout gets its own generator" if takes_rng else
                        f"{name} takes no rng: it must give the same cost for the same call"))
    if call:
        checks += _calls(task, takes_rng)
    return checks


def _pickling(ref: TaskRef, task) -> Check:
    # pickle only as the process pool's transport does, in memory: nothing is stored or read back
    for what, obj in (("its options", ref), ("the task", task)):
        try:
            pickle.loads(pickle.dumps(obj))
        except Exception as exc:
            return Check("picklable", False, f"{what} cannot be pickled for worker processes: "
                         f"{type(exc).__name__}: {exc}")
    return Check("picklable", True, "the task and its options pickle")


def probe_states(space: dict) -> np.ndarray:
    """The middle of the state space, its low and high corners, and one point off the diagonal."""
    low = np.array([lo for lo, _ in space.values()], dtype=float)
    high = np.array([hi for _, hi in space.values()], dtype=float)
    skew = np.where(np.arange(len(low)) % 2 == 0, 0.25, 0.75)
    return np.array([(low + high) / 2, low, high, low + skew * (high - low)])


def _calls(task, takes_rng: bool) -> list[Check]:
    params = np.array(list(type(task).parameters.values()), dtype=float)
    states = probe_states(type(task).state_space)
    values, problems, seconds = [], [], []
    for k, state in enumerate(states):
        value, problem, wall = _call(task, state, params, (CHECK_SEED, k) if takes_rng else None)
        values.append(value)
        seconds.append(wall)
        if problem:
            problems.append(f"at state {_fmt(state)}: {problem}")
    if problems:
        return [Check("cost", False, "; ".join(problems)),
                Check("reproducible", None, "not checked: the cost check failed"),
                Check("time", None, "not measured: the cost check failed")]
    checks = [Check("cost", True, f"finite and > 0 at {len(states)} states with the default parameters "
                    f"({min(values):.6g} to {max(values):.6g})")]
    again, problem, wall = _call(task, states[0], params, (CHECK_SEED, 0) if takes_rng else None)
    seconds.append(wall)
    if problem:
        checks.append(Check("reproducible", False, f"the second call at state {_fmt(states[0])}: {problem}"))
    elif again != values[0]:
        checks.append(Check("reproducible", False, (
            f"the same rng seed gave {values[0]!r} and then {again!r}: the task draws from a stream other "
            "than the rng it is given (a global numpy or random state?); draw from rng" if takes_rng else
            f"the same call gave {values[0]!r} and then {again!r}: the task draws randomness it is not given; "
            "accept a keyword rng and draw from it")))
    else:
        checks.append(Check("reproducible", True, "the same rng seed gave the same cost" if takes_rng else
                            "the same call gave the same cost"))
    checks.append(Check("time", True, f"{1000 * float(np.mean(seconds)):.3g} ms per rollout "
                        f"(mean of {len(seconds)} calls)"))
    return checks


def _call(task, state, params, seed) -> tuple[float | None, str | None, float]:
    """One call as the executor makes it, judged more strictly: (cost, problem, seconds)."""
    method, _, is_summary = entry_point(task)
    start = time.perf_counter()
    try:
        value = method(state.copy(), params.copy(), rng=generator(seed)) if seed else method(state.copy(), params.copy())
    except Exception as exc:
        return None, f"raised {type(exc).__name__}: {exc}", time.perf_counter() - start
    wall = time.perf_counter() - start
    if is_summary:
        if not isinstance(value, dict) or "cost" not in value:
            return None, f"summary() returned {type(value).__name__}, not a dict with a 'cost'", wall
        try:
            json.dumps({k: v for k, v in value.items() if k != "cost"}, allow_nan=True)
        except (TypeError, ValueError) as exc:
            return None, f"summary() returned values that are not JSON: {exc}", wall
        value = value["cost"]
    problem = cost_error(value)
    if problem is None and float(value) == 0:
        problem = "task returned a cost of 0; CrKR learns only from costs > 0"
    return (None if problem else float(value)), problem, wall


def _fmt(state) -> str:
    return "(" + ", ".join(f"{v:.4g}" for v in state) + ")"
