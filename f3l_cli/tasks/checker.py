"""Does a task keep the protocol? The checks behind ``f3l check-task`` (in the spirit of
Gymnasium's environment checker).

Each check gives one :class:`Check`: its name, whether it passed (None: not checked, because
an earlier check failed), and why. The cheap checks build the task but never call it: the
protocol's attributes, the options, pickling (workers rebuild the task from its options) and
the signature; ``f3l run`` runs them before it starts. The others call the task with its
default parameters on a few states across its ``state_space``: the cost is a finite number
> 0, the same rng seed gives the same cost (and, for a task that takes none, the same call
gives the same cost), for a task with a batch entry point (`summary_many`) the same cost for
each state in one batch as alone, and how long one rollout takes. Those calls run in a child process, as a
worker's would, each within a time limit: a task that ends its process (``os._exit``, a crash)
or hangs fails the check that called it instead of taking the checker with it.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import pickle  # only to check, in memory, that a task survives the process pool's transport; nothing stored or read
import signal
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from f3l_cli.errors import TaskError
from f3l_cli.tasks.protocol import build_task
from f3l_cli.tasks.registry import TaskRef, add_search_path, task_class
from f3l_cli.tasks.rollout import batch_entry_point, cost_error, entry_point, evaluate_many, exit_with, generator

CHECK_SEED = 12345  # root of the generators the checks hand the task
CALL_TIMEOUT = 120.0  # seconds one call may take by default (a full darwin_slopes episode takes ~25 s)


@dataclass(frozen=True)
class Check:
    name: str
    ok: bool | None  # None: not checked
    detail: str

    def line(self) -> str:
        mark = {True: "PASS", False: "FAIL", None: "SKIP"}[self.ok]
        return f"{mark} {self.name}: {self.detail}"


def check_task(performer: str, options: dict, search_path: tuple[str, ...] = (), *, call: bool = True,
               timeout: float = CALL_TIMEOUT) -> list[Check]:
    """Every check, in order; with ``call=False`` only those that do not run the task."""
    return list(run_checks(performer, options, search_path, call=call, timeout=timeout))


def run_checks(performer: str, options: dict, search_path: tuple[str, ...] = (), *, call: bool = True,
               timeout: float = CALL_TIMEOUT) -> Iterator[Check]:
    """The checks one at a time, each as soon as it is made (``f3l check-task`` prints it then)."""
    add_search_path(*search_path)
    try:
        cls = task_class(performer)
    except TaskError as exc:
        yield Check("protocol", False, str(exc))
        return
    has_summary = callable(getattr(cls, "summary", None))
    yield Check("protocol", True, f"{len(cls.state_space)} states, {len(cls.parameters)} parameters, "
                + ("summary() and cost()" if has_summary else "cost()"))
    try:
        task = build_task(cls, dict(options), performer)
    except TaskError as exc:
        yield Check("options", False, str(exc))
        return
    yield Check("options", True, f"built with {json.dumps(options, default=str) if options else 'no options'}")
    ref = TaskRef(performer, dict(options), tuple(search_path))
    yield _pickling(ref, task)
    method, takes_rng, _ = entry_point(task)
    name = f"{method.__name__}()"
    yield Check("rng", True, f"{name} takes rng: each rollout gets its own generator" if takes_rng else
                f"{name} takes no rng: it must give the same cost for the same call")
    if call:
        yield from _calls(ref, cls, takes_rng, timeout, batched=batch_entry_point(task) is not None)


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


def _calls(ref: TaskRef, cls: type, takes_rng: bool, timeout: float, batched: bool = False) -> list[Check]:
    params = np.array(list(cls.parameters.values()), dtype=float)
    states = probe_states(cls.state_space)
    seeds = [(CHECK_SEED, k) if takes_rng else None for k in range(len(states))]
    values, problems, seconds = [], [], []
    child = _Child(ref)
    try:
        for state, seed in zip(states, seeds):
            value, problem, wall = child.call(state, params, seed, timeout)
            values.append(value)
            seconds.append(wall)
            if problem:
                problems.append(f"at state {_fmt(state)}: {problem}")
            if child.gone:
                break
        if problems:
            return [Check("cost", False, "; ".join(problems)),
                    Check("reproducible", None, "not checked: the cost check failed"),
                    *([Check("batch", None, "not checked: the cost check failed")] if batched else []),
                    Check("time", None, "not measured: the cost check failed")]
        again, problem, wall = child.call(states[0], params, seeds[0], timeout)
        batch = _batch_check(child, states, params, seeds, values, timeout) if batched else None
    finally:
        child.close()
    checks = [Check("cost", True, f"finite and > 0 at {len(states)} states with the default parameters "
                    f"({min(values):.6g} to {max(values):.6g})")]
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
    if batch is not None:
        checks.append(batch)
    checks.append(Check("time", True, f"{1000 * float(np.mean(seconds)):.3g} ms per rollout "
                        f"(mean of {len(seconds)} calls)"))
    return checks


def _batch_check(child: "_Child", states, params, seeds, alone: list, timeout: float) -> Check:
    """The probe states as one batch (`summary_many`, as a worker handed them would call it):
    each rollout must cost what it cost alone with the same seed."""
    costs, problem = child.batch(states, params, seeds, timeout * len(states))
    if problem:
        return Check("batch", False, f"the batch of {len(states)} probe states: {problem}")
    for state, one, many in zip(states, alone, costs):
        if isinstance(many, str):
            return Check("batch", False, f"at state {_fmt(state)} the rollout alone cost {one!r}, in the batch it "
                         f"failed: {many}")
        if many != one:
            return Check("batch", False, (
                f"at state {_fmt(state)} the rollout alone cost {one!r}, in a batch {many!r}: summary_many must give "
                "each rollout the summary it has alone (its own generator; nothing shared between the batch's rollouts)"))
    return Check("batch", True, f"summary_many gave each of {len(states)} rollouts the cost it has alone")


class _Child:
    """The task built in a process of its own, answering one call at a time: a call that ends
    the process, or gets no answer within its time limit (the process is killed), is a problem
    of that call, and ``gone`` says no further call can be made."""

    def __init__(self, ref: TaskRef):
        context = multiprocessing.get_context("forkserver")  # as the worker pool starts its processes
        self.conn, theirs = context.Pipe()
        self.process = context.Process(target=_serve, args=(ref, theirs, os.getpid()), daemon=True)
        self.process.start()
        theirs.close()
        self.gone = False

    def call(self, state, params, seed, timeout: float) -> tuple[float | None, str | None, float]:
        start = time.perf_counter()
        answer = self._ask(("one", state, params, seed), timeout)
        return answer if isinstance(answer, tuple) else (None, answer, time.perf_counter() - start)

    def batch(self, states, params, seeds, timeout: float) -> tuple[list, str | None]:
        """Each rollout's cost in one batch (or the error it failed with), and a problem of the call."""
        answer = self._ask(("batch", states, params, seeds), timeout)
        return (answer, None) if isinstance(answer, list) else ([], answer)

    def _ask(self, message, timeout: float):
        """The child's answer, or what stopped it as a problem (str)."""
        try:
            self.conn.send(message)
            if not self.conn.poll(timeout):
                self.close()
                return f"no cost after {timeout:g} s (the time limit, --timeout); the call was stopped"
            return self.conn.recv()
        except (EOFError, OSError):  # the other end is gone: the process ended
            self.process.join(5)  # its exit status, not the kill's
            self.close()
            code = self.process.exitcode
            how = f"signal {signal.Signals(-code).name}" if code is not None and code < 0 else f"exit status {code}"
            return f"the task ended its process ({how}) instead of returning"

    def close(self) -> None:
        self.gone = True
        self.conn.close()
        if self.process.is_alive():
            self.process.kill()
        self.process.join()


def _serve(ref: TaskRef, conn, parent: int) -> None:
    """The child's side: build the task, then answer each call as :func:`_call` judges it."""
    threading.Thread(target=exit_with, args=(parent,), daemon=True).start()
    task = ref.build()
    while True:
        try:
            kind, state, params, seed = conn.recv()
        except EOFError:
            return
        if kind == "batch":  # states and seeds, one of each per rollout
            jobs = [(tuple(s), tuple(params)) for s in state]
            conn.send([o.error if o.cost is None else o.cost for o in evaluate_many(task, jobs, seed)])
        else:
            conn.send(_call(task, state, params, seed))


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
