"""Pools of workers: one call per worker at a time, time-outs and retries; the local pool.

A :class:`WorkerPool` keeps the rollouts it is given in a queue, in submission order, and hands
each free worker one call at a time: one rollout, or, when the task has a batch entry point
(:func:`f3l_cli.tasks.rollout.batch_entry_point`), a chunk of a submission (at most ``workers``
contiguous chunks of it), which the worker runs as one batch. A worker is free once it has
started and built its task, so a call's clock starts when a ready worker takes it. One thread
does all the bookkeeping: it settles finished calls, stops those that ran past their time-out
(the rollout time-out times the call's rollouts; each is recorded as failed, with the reason;
the worker is replaced) and retries those whose worker died (twice, then each of its rollouts
is recorded as failed). Subclasses say how a call is launched, how a dead worker shows, and how
a worker is stopped: the local process pool below, and Ray actors in
:mod:`f3l_cli.execution.ray_pool`. Futures are the rollouts', one per job in submission order,
and a rollout's outcome is the same whichever chunk it ran in.
"""

from __future__ import annotations

import multiprocessing
import os
import threading
import time
from collections import deque
from concurrent.futures import CancelledError, Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Callable

from f3l_cli.errors import F3lError
from f3l_cli.execution.worker import _init_worker, _ready, _run_many
from f3l_cli.tasks.registry import TaskRef
from f3l_cli.tasks.rollout import Outcome, Seed, batch_entry_point

RETRIES_AFTER_CRASH = 2


class PoolFailed(F3lError):
    """The pool cannot evaluate rollouts any more (its workers cannot be started or reached)."""


class WorkerLost(Exception):
    """The worker running a call is gone; ``ours`` when the pool stopped it on purpose (a
    time-out of another call), which costs the call no retry."""

    def __init__(self, ours: bool, why: str = ""):
        super().__init__(why)
        self.ours = ours


@dataclass(eq=False)
class Attempt:
    """The rollouts of one worker call (one, or a chunk), in a pool's care until their
    ``results`` futures are settled."""

    jobs: list[tuple[tuple, tuple]]  # (state, parameters) per rollout
    seeds: list[Seed | None]
    timeout: float | None  # the rollout time-out
    results: list[Future]
    retries: int = RETRIES_AFTER_CRASH
    started: float = 0.0  # time.monotonic() when a worker took it
    worker: object = None  # what runs it (a process pool, an actor): the subclass's business

    @property
    def limit(self) -> float | None:
        """How long the call may run: the rollout time-out for each of its rollouts."""
        return None if self.timeout is None else self.timeout * len(self.jobs)


class WorkerPool:
    """The queue and the dispatcher thread; subclasses provide the workers. ``batches``: the
    task has a batch entry point, so a submission goes out in chunks."""

    def __init__(self, workers: int, batches: bool = False):
        self.workers = workers
        self.batches = batches
        self._cond = threading.Condition()
        self._queue: deque[Attempt] = deque()
        self._events: deque[Callable[[], None]] = deque()
        self._running: list[Attempt] = []
        self._closed = False
        self._fatal: str | None = None
        self._failed_starts = 0  # fresh workers in a row that could not start
        self._thread = threading.Thread(target=self._dispatch, name=type(self).__name__, daemon=True)

    def _start_dispatcher(self) -> None:
        """Subclasses call this once their workers exist."""
        self._thread.start()

    # -- what the runner calls -----------------------------------------------------------------
    def submit(self, jobs: list[tuple[tuple, tuple]], seeds: list[Seed] | None = None,
               timeout: float | None = None) -> list[Future]:
        jobs = list(jobs)
        per_job: list[Seed | None] = list(seeds) if seeds is not None else [None] * len(jobs)
        attempts = [Attempt(jobs[a:b], per_job[a:b], timeout, [Future() for _ in range(a, b)])
                    for a, b in self._chunks(len(jobs))]
        with self._cond:
            if self._fatal:
                raise PoolFailed(self._fatal)
            self._queue.extend(attempts)
            self._cond.notify()
        return [f for a in attempts for f in a.results]

    def _chunks(self, n: int) -> list[tuple[int, int]]:
        """Where a submission of n rollouts splits into worker calls: at most ``workers``
        contiguous chunks, their sizes within one, when the task batches; else one each."""
        parts = min(self.workers, n) if self.batches else n
        return [(n * i // parts, n * (i + 1) // parts) for i in range(parts)]

    def close(self) -> None:
        with self._cond:
            self._closed = True
            self._cond.notify()
        if self._thread.is_alive():
            self._thread.join()
        for a in [*self._queue, *self._running]:
            for f in a.results:
                f.cancel()  # nobody waits for them any more
        self._shutdown()

    # -- for subclasses: callbacks (from any thread) and worker start-up ------------------------
    def _post(self, action: Callable[[], None]) -> None:
        """Run ``action`` on the dispatcher thread."""
        with self._cond:
            self._events.append(action)
            self._cond.notify()

    def _finished(self, attempt: Attempt, inner: Future) -> None:
        self._post(lambda: self._settle(attempt, inner))

    def _start_failed(self, exc: BaseException) -> None:
        """A fresh worker could not start; after a few in a row, the pool gives up."""
        self._failed_starts += 1
        if self._failed_starts > RETRIES_AFTER_CRASH:
            raise RuntimeError(f"{self._failed_starts} fresh workers in a row could not start: "
                               f"{type(exc).__name__}: {exc}")

    # -- the dispatcher thread ------------------------------------------------------------------
    def _dispatch(self) -> None:
        try:
            while True:
                with self._cond:
                    self._cond.wait_for(self._has_work, timeout=self._until_deadline())
                    if self._closed:
                        return
                    events, self._events = self._events, deque()
                for action in events:
                    action()
                self._expire()
                while True:
                    with self._cond:
                        if not (self._queue and self._free()):
                            break
                        attempt = self._queue.popleft()
                    attempt.started = time.monotonic()
                    self._running.append(attempt)
                    self._launch(attempt)
        except Exception as exc:  # a pool that cannot go on stops the run instead of hanging
            with self._cond:
                self._fatal = (f"the {type(self).__name__} failed: {type(exc).__name__}: {exc}; the rollouts in "
                               "flight were not recorded, and `f3l resume` runs them again")
                stranded, self._running = [*self._queue, *self._running], []
                self._queue.clear()
            for f in [f for a in stranded for f in a.results]:  # not a failure of the task: not recorded
                if f.set_running_or_notify_cancel():
                    f.set_exception(PoolFailed(self._fatal))

    def _has_work(self) -> bool:
        return self._closed or bool(self._events) or (bool(self._queue) and self._free())

    def _until_deadline(self) -> float:
        deadlines = [a.started + a.limit for a in self._running if a.limit is not None]
        return max(0.0, min(deadlines) - time.monotonic()) if deadlines else 1.0

    def _settle(self, attempt: Attempt, inner: Future) -> None:
        if attempt not in self._running:
            return  # stopped for its time-out and already settled
        self._running.remove(attempt)
        try:
            outcomes = self._result(attempt, inner)
        except WorkerLost as lost:
            if lost.ours or attempt.retries > 0:
                attempt.retries -= not lost.ours
                with self._cond:
                    self._queue.appendleft(attempt)
                return
            outcomes = [Outcome(None, f"the worker running this rollout died {RETRIES_AFTER_CRASH + 1} times"
                                + (f"; last: {lost}" if str(lost) else ""), 0.0)] * len(attempt.jobs)
        _resolve(attempt, outcomes)

    def _expire(self) -> None:
        now = time.monotonic()
        for a in [a for a in self._running if a.limit is not None and now - a.started > a.limit]:
            self._running.remove(a)
            n = len(a.jobs)
            what = (f"rollout exceeded rolloutTimeout={a.timeout:g} s" if n == 1 else
                    f"the chunk of {n} rollouts this one ran in exceeded {n} × rolloutTimeout={a.timeout:g} s")
            _resolve(a, [Outcome(None, f"{what} and was stopped (its worker was replaced)",
                                 (now - a.started) / n)] * n)
            self._stop(a)

    # -- what a subclass provides (called on the dispatcher thread) ------------------------------
    def _free(self) -> bool:
        """Can a worker take a call now?"""
        raise NotImplementedError

    def _launch(self, attempt: Attempt) -> None:
        """Start the call on a worker and arrange ``self._finished(attempt, future)``."""
        raise NotImplementedError

    def _result(self, attempt: Attempt, inner: Future) -> list[Outcome]:
        """The finished call's outcomes, one per rollout; raise WorkerLost when its worker died."""
        raise NotImplementedError

    def _stop(self, attempt: Attempt) -> None:
        """Stop the worker running a timed-out call and put a fresh one in its place."""
        raise NotImplementedError

    def _shutdown(self) -> None:
        raise NotImplementedError


def _resolve(attempt: Attempt, outcomes: list[Outcome]) -> None:
    for result, outcome in zip(attempt.results, outcomes):
        if result.set_running_or_notify_cancel():
            result.set_result(outcome)


class ProcessExecutor(WorkerPool):
    """Rollouts in N local processes (forkserver; one task instance per worker).

    Arguments and outcomes cross the process boundary by pickle, which concurrent.futures uses
    internally; only plain numbers and strings travel, and nothing pickled is ever stored.
    concurrent.futures cannot stop one call, and loses every worker when one dies; so a
    time-out kills the pool's processes, and the other rollouts that were running start again
    on the fresh pool, at no cost to their retries. Without time-outs (``prefetch``), one
    call more than there are workers is handed over, so that no worker waits for the next
    one's round trip.
    """

    def __init__(self, ref: TaskRef, workers: int, prefetch: bool = False):
        task = ref.build()  # fail here, with a clear message, rather than in every worker
        super().__init__(workers, batch_entry_point(task) is not None)
        self.ref = ref
        self._slots = workers + prefetch
        self._stopped: set[ProcessPoolExecutor] = set()  # pools killed for a time-out
        self._pool = self._new_pool()
        self._start_dispatcher()

    def _new_pool(self) -> ProcessPoolExecutor:
        """A pool whose N workers are started (one call each) before it takes rollouts."""
        context = multiprocessing.get_context("forkserver")
        pool = ProcessPoolExecutor(self.workers, mp_context=context, initializer=_init_worker,
                                   initargs=(self.ref, os.getpid()))
        self._warming = self.workers
        for _ in range(self.workers):
            pool.submit(_ready).add_done_callback(lambda f, p=pool: self._post(lambda: self._warmed(p, f)))
        return pool

    def _warmed(self, pool: ProcessPoolExecutor, ready: Future) -> None:
        if pool is not self._pool:
            return  # a pool already replaced
        if ready.cancelled() or ready.exception() is not None:
            self._start_failed(CancelledError() if ready.cancelled() else ready.exception())
            self._replace()
            return
        self._warming -= 1
        if not self._warming:
            self._failed_starts = 0

    def _replace(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)
        self._pool = self._new_pool()

    def _free(self) -> bool:
        return not self._warming and len(self._running) < self._slots

    def _launch(self, attempt: Attempt) -> None:
        try:
            inner = self._pool.submit(_run_many, attempt.jobs, attempt.seeds)
        except (BrokenProcessPool, RuntimeError):  # it broke between two rollouts: wait for a fresh one
            self._replace()
            self._running.remove(attempt)
            with self._cond:
                self._queue.appendleft(attempt)
            return
        attempt.worker = self._pool
        inner.add_done_callback(lambda f, a=attempt: self._finished(a, f))

    def _result(self, attempt: Attempt, inner: Future) -> list[Outcome]:
        try:
            return inner.result()
        except (BrokenProcessPool, CancelledError):
            pool = attempt.worker
            if pool is self._pool:
                self._replace()
            raise WorkerLost(pool in self._stopped) from None
        except Exception as exc:  # a worker that cannot even build the task
            return [Outcome(None, f"worker failed: {type(exc).__name__}: {exc}"[:500], 0.0)] * len(attempt.jobs)

    def _stop(self, attempt: Attempt) -> None:
        pool = attempt.worker
        self._stopped.add(pool)
        _kill_processes(pool)
        if pool is self._pool:
            self._replace()

    def _shutdown(self) -> None:
        if self._running:  # results nobody will read (after Ctrl-C): do not wait for them
            _kill_processes(self._pool)
        self._pool.shutdown(wait=True, cancel_futures=True)


def _kill_processes(pool: ProcessPoolExecutor) -> None:
    """SIGKILL a pool's workers; concurrent.futures then fails its calls with BrokenProcessPool."""
    for process in list((getattr(pool, "_processes", None) or {}).values()):
        process.kill()
