"""Rollouts on Ray: one actor per worker, each building its task once (one PyBullet client).

``--executor ray`` starts a local Ray with ``--workers`` CPUs, or joins the cluster at
``--address`` (then ``--workers`` actors, by default one per CPU of the cluster). Actors take
one CPU each and one call at a time from the pool's queue (:class:`WorkerPool`: one rollout,
or a chunk of a submission when the task has a batch entry point), so results and fingerprints
are those of the local pool. An actor that dies (its process killed, its node
lost) is replaced and its call retried; one that runs past its time-out is killed
and replaced. Ray's own restarts are off: this pool decides what a lost rollout costs.

Ray is an optional extra: ``pip install -e '.[ray]'``.
"""

from __future__ import annotations

import logging
import os
import socket
from concurrent.futures import Future

from f3l_cli.errors import F3lError
from f3l_cli.execution.pool import Attempt, WorkerLost, WorkerPool
from f3l_cli.tasks.registry import TaskRef
from f3l_cli.tasks.rollout import Outcome, Seed, batch_entry_point, evaluate_many

log = logging.getLogger(__name__)

READY_TIMEOUT_S = 300  # for the actors to start and build their task
LOCAL_OBJECT_STORE = 256 * 2**20  # bytes; rollouts move a few numbers


class RolloutActor:
    """One worker: builds the task once, then evaluates one call's rollouts at a time."""

    def __init__(self, ref: TaskRef):
        self.task = ref.build()

    def pid(self) -> int:
        """Its process id; answering at all says it has built its task."""
        return os.getpid()

    def run_many(self, jobs: list[tuple[tuple, tuple]], seeds: list[Seed | None]) -> list[Outcome]:
        return evaluate_many(self.task, jobs, seeds)


def require_ray():
    """The ray module, or a one-line error saying how to install it."""
    try:
        import ray
    except ImportError:
        raise F3lError("--executor ray needs Ray, an optional extra: pip install -e '.[ray]'") from None
    return ray


def check_address(address: str) -> None:
    """Refuse a HOST:PORT where nothing listens, at once (Ray itself retries for minutes)."""
    host, sep, port = address.rpartition(":")
    if address == "auto" or "://" in address or not sep:
        return  # Ray resolves these itself
    try:
        socket.create_connection((host, int(port)), timeout=3).close()
    except (OSError, ValueError) as exc:
        raise F3lError(f"--address {address}: no Ray cluster answers there ({exc}); start one with "
                       "`ray start --head`, or leave --address out for a local Ray") from None


class RayExecutor(WorkerPool):
    def __init__(self, ref: TaskRef, workers: int | None, address: str | None):
        self._ray = ray = require_ray()
        task = ref.build()  # fail here, with a clear message, rather than in every actor
        self._owns_ray = not ray.is_initialized()
        if self._owns_ray:
            try:
                if address is None:
                    ray.init(address="local", num_cpus=workers or 1, include_dashboard=False,
                             log_to_driver=False, object_store_memory=LOCAL_OBJECT_STORE)
                else:
                    ray.init(address=address, log_to_driver=False)
            except Exception as exc:  # Ray raises plain Exceptions too (a node that timed out starting)
                ray.shutdown()  # whatever it started
                where = f"the Ray cluster at {address!r}" if address else "a local Ray"
                raise F3lError(f"cannot start or reach {where}: {_first_line(exc)}") from None
        if workers is None:
            workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
        super().__init__(workers, batch_entry_point(task) is not None)
        self.ref = ref
        self._actor_class = ray.remote(num_cpus=1, max_restarts=0)(RolloutActor)
        self._actors = [self._actor_class.remote(ref) for _ in range(workers)]
        try:
            ray.get([a.pid.remote() for a in self._actors], timeout=READY_TIMEOUT_S)
        except ray.exceptions.GetTimeoutError:
            self._shutdown()
            raise F3lError(f"{workers} Ray actors did not start within {READY_TIMEOUT_S} s: does the cluster "
                           f"have {workers} free CPUs? (--workers sets the number of actors)") from None
        except ray.exceptions.RayActorError as exc:
            self._shutdown()
            raise F3lError(f"a Ray actor could not build the task: {_first_line(exc)}") from None
        self._idle = list(self._actors)
        where = address or "a local Ray"
        log.info("executor: %d Ray actors on %s", workers, where)
        self._start_dispatcher()

    def _replace(self, actor) -> None:
        """Kill an actor and start a fresh one, which takes rollouts once it has built its task."""
        self._actors.remove(actor)
        try:
            self._ray.kill(actor)
        except Exception:  # already gone
            pass
        fresh = self._actor_class.remote(self.ref)
        self._actors.append(fresh)
        fresh.pid.remote().future().add_done_callback(lambda f: self._post(lambda: self._started(fresh, f)))

    def _started(self, actor, ready: Future) -> None:
        if actor not in self._actors:
            return
        try:
            ready.result()
        except Exception as exc:
            self._start_failed(exc)
            self._replace(actor)
            return
        self._failed_starts = 0
        self._idle.append(actor)

    def _free(self) -> bool:
        return bool(self._idle)

    def _launch(self, attempt: Attempt) -> None:
        actor = self._idle.pop()
        attempt.worker = actor
        inner = actor.run_many.remote(attempt.jobs, attempt.seeds).future()
        inner.add_done_callback(lambda f, a=attempt: self._finished(a, f))

    def _result(self, attempt: Attempt, inner: Future) -> list[Outcome]:
        actor = attempt.worker
        try:
            outcomes = inner.result()
        except self._ray.exceptions.RayActorError as exc:
            self._replace(actor)
            raise WorkerLost(False, _first_line(exc)) from None
        except Exception as exc:  # Ray could not run the call (not the task: evaluate catches that)
            outcomes = [Outcome(None, f"worker failed: {type(exc).__name__}: {_first_line(exc)}"[:500], 0.0)
                        ] * len(attempt.jobs)
        self._idle.append(actor)
        return outcomes

    def _stop(self, attempt: Attempt) -> None:
        self._replace(attempt.worker)

    def _shutdown(self) -> None:
        for actor in getattr(self, "_actors", []):
            try:
                self._ray.kill(actor)
            except Exception:
                pass
        if self._owns_ray:
            self._ray.shutdown()


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__
