"""The DAG runner: runs a plan's steps into a run directory, resumably.

Steps whose ``after`` steps are complete run side by side: each asks for a batch, the executor
evaluates it, the step is told the costs. A step's randomness is its own (seeded from the root
seed, its id and the rollout index), and it sees only its ancestors' results, so how steps and
rollouts interleave never changes a result. After each batch the rollouts are flushed to the
recording; every ``checkpointEvery`` rollouts the step's state goes to its checkpoint file. On
resume, rollouts found in the recording after the last checkpoint are replayed (checked against
what the step asks for again, bit for bit) instead of re-run: the robot's time is not wasted.
"""

from __future__ import annotations

import bisect
import logging
import time
from collections import deque
from concurrent.futures import FIRST_COMPLETED, Future, wait
from dataclasses import dataclass, field

from f3l_cli.errors import Interrupted
from f3l_cli.execution.executor import finished
from f3l_cli.f3l.batch import Batch, RolloutRecord
from f3l_cli.f3l.frame import TaskFrame
from f3l_cli.f3l.operations import branch, merge
from f3l_cli.f3l.plan import BranchStep, LearnStep, Manipulation, Plan
from f3l_cli.f3l.step import RolloutLoop
from f3l_cli.runs.progress import rollouts_left
from f3l_cli.runs.records import StepResult
from f3l_cli.runs.run_log import ROLLOUT, TEST, RunRecorder
from f3l_cli.runs.rundir import RunDir, utc_now
from f3l_cli.runs.signals import StopSignals
from f3l_cli.tasks.rollout import Outcome

log = logging.getLogger(__name__)


MAX_LOGGED_TRACEBACKS = 5  # per session; every one is in the recording anyway
GLOBAL_RNG_WARNING = ("warning: the task draws from numpy's global random state (np.random.*), which no seed "
                      "of this run controls: the run will not repeat, nor a resume continue it the same way; "
                      "give cost() a keyword rng and draw from it (f3l check-task shows the difference)")


@dataclass
class _Active:
    loop: RolloutLoop
    batch: Batch | None = None
    futures: list[Future] = field(default_factory=list)
    last_checkpoint: int = 0
    started: float = field(default_factory=time.perf_counter)
    recent: deque = field(default_factory=lambda: deque(maxlen=50))  # costs, for the progress bar


class Runner:
    def __init__(self, plan: Plan, rundir: RunDir, executor, recorder: RunRecorder,
                 replay: tuple[dict, dict] = ({}, {}), progress=None, stop: StopSignals | None = None, log=None):
        self.plan, self.rundir, self.executor, self.recorder = plan, rundir, executor, recorder
        self.replay_rollouts, self.replay_tests = replay
        self.progress = progress
        self.stop = stop or StopSignals()
        self.log = log  # the run's console log: a failing task's traceback is kept there
        self.frame = TaskFrame(plan)
        self.replayed = 0
        # per step, the indices of the recorded rollouts it may still replay (the ETA leaves them
        # out), until one is not what the step asks for: from there on the step walks anew
        self._recorded: dict[str, list[int]] = {}
        for sid, index in sorted(self.replay_rollouts):
            self._recorded.setdefault(sid, []).append(index)
        self._diverged: set[str] = set()
        self.evaluated = 0  # rollouts sent to the executor in this session (for the ETA)
        self.tracebacks = 0  # failing rollouts whose traceback went to the console log
        self.warned_global_rng = False  # said once a session, at the first rollout that drew from it

    # -- the loop ----------------------------------------------------------------------------
    def run(self) -> None:
        completed = set(self.rundir.completed_steps())
        active: dict[str, _Active] = {}
        # On an error the checkpoints on disk stand: each was written between two batches.
        while True:
            if self.stop.reason:
                self._interrupt(active)
            self._start_ready(completed, active)
            if not active:
                return
            # Only the pending futures: a done one would return the wait at once, and the loop
            # would spin while the rest of a batch runs (31 % of a core, measured).
            pending = [f for a in active.values() for f in a.futures if not f.done()]
            if pending:
                wait(pending, timeout=0.5, return_when=FIRST_COMPLETED)
            for sid, a in list(active.items()):
                if all(f.done() for f in a.futures) and self._advance(a):
                    del active[sid]
                    completed.add(sid)
            if self.progress:
                loops = {s: a.loop for s, a in active.items()}
                left = rollouts_left(self.plan, completed, loops) - self._replayable_left(completed, loops)
                self.progress.overall(self.evaluated, max(left, 0.0))

    def _replayable_left(self, completed: set, loops: dict) -> int:
        """Recorded rollouts the unfinished steps have yet to reach, as if each asked for them all
        (a step stops counting at its first recorded rollout that it asks for otherwise)."""
        return sum(len(indices) - bisect.bisect_left(indices, loops[sid].rollouts if sid in loops else 0)
                   for sid, indices in self._recorded.items() if sid not in completed and sid not in self._diverged)

    def _start_ready(self, completed: set, active: dict) -> None:
        changed = True
        while changed:
            changed = False
            for step in self.plan.steps:
                # every step it comes after, near or far (a resumed run may be redoing one of them)
                if step.id in completed or step.id in active or not step.ancestors <= completed:
                    continue
                if isinstance(step, LearnStep):
                    active[step.id] = self._start(step)
                else:
                    self._manipulate(step)
                    completed.add(step.id)
                    changed = True

    def _start(self, step: LearnStep) -> _Active:
        inputs = {name: self.rundir.primitive(version, name) for name, version in step.mix if version}
        restore = self.rundir.load_checkpoint(step.id)
        loop = RolloutLoop(self.plan, step, inputs, self.frame, restore)
        a = _Active(loop, last_checkpoint=loop.rollouts)
        self.recorder.event(step.id, "resumed" if restore else "started", loop.rollouts)
        if self.progress:
            self.progress.add(step, loop)
        self._schedule(a)
        return a

    def _schedule(self, a: _Active) -> None:
        loop = a.loop
        if loop.test_due:
            a.batch = loop.test_batch()
            if self.progress and not loop.curve:
                self.progress.first_test(loop.step.id, len(loop.test_states), loop.settings.testRepeats)
        elif not loop.done:
            a.batch = loop.ask()
        else:
            a.batch, a.futures = None, []
            return
        a.futures = self._submit(loop.step.id, a.batch, loop.rollouts)

    def _advance(self, a: _Active) -> bool:
        """Tell a finished batch, record and checkpoint; True when the step is complete."""
        loop, batch = a.loop, a.batch
        if batch is not None:
            outcomes = [f.result() for f in a.futures]
            if not self.warned_global_rng and any(o.global_rng for o in outcomes):
                self.warned_global_rng = True
                (self.log.say if self.log is not None else log.warning)(GLOBAL_RNG_WARNING)
            if batch.test:
                loop.tell_test(outcomes)
                self.recorder.write(TEST, {"step": loop.step.id, "rollouts": loop.rollouts,
                                           "mean_cost": loop.curve[-1].cost, "failed": loop.curve[-1].failed,
                                           "costs": [o.cost for o in outcomes]})
            else:
                records = loop.tell(batch, outcomes)
                self._record(loop, batch, records, outcomes)
                loop.check_failures(records)
                a.recent.extend(o.cost for o in outcomes)
                every = loop.settings.checkpointEvery
                if loop.rollouts // every > a.last_checkpoint // every:
                    self.recorder.flush()
                    self._checkpoint(a)
            self.recorder.flush()
            if self.progress:
                self.progress.update(loop, a)
        self._schedule(a)
        if a.batch is None:
            self._finish(a)
            return True
        return False

    # -- rollouts, replayed or evaluated --------------------------------------------------------
    def _submit(self, step_id: str, batch: Batch, rollouts: int) -> list[Future]:
        futures: list[Future | None] = [None] * len(batch.jobs)
        if batch.test:
            seen = self.replay_tests.get((step_id, rollouts))
            if seen is not None and len(seen["costs"]) == len(batch.jobs):
                for j, cost in enumerate(seen["costs"]):
                    futures[j] = finished(Outcome(cost, None if cost is not None else "replayed failure", 0.0))
        else:
            absolute = self.frame.absolute(batch.offsets)
            for j, index in enumerate(batch.indices):
                seen = self.replay_rollouts.get((step_id, index))
                if seen is None:
                    continue
                if seen["state"] == self._named(self.plan.states, batch.states[j]) \
                        and seen["parameters"] == self._named(self.plan.parameters, absolute[j]):
                    futures[j] = finished(Outcome(seen["cost"], seen["error"], seen["wall_s"], seen.get("info"),
                                               seen.get("traceback")))
                    self.replayed += 1
                else:
                    self._diverged.add(step_id)
        todo = [j for j, f in enumerate(futures) if f is None]
        self.evaluated += len(todo)
        if todo:
            submitted = self.executor.submit([batch.jobs[j] for j in todo], [batch.seeds[j] for j in todo],
                                             self.plan.step(step_id).settings.rolloutTimeout)
            for j, f in zip(todo, submitted):
                futures[j] = f
        return futures

    @staticmethod
    def _named(names, values) -> dict:
        return {n: float(v) for n, v in zip(names, values)}

    def _record(self, loop: RolloutLoop, batch: Batch, records: list[RolloutRecord], outcomes: list[Outcome]) -> None:
        absolute = self.frame.absolute(batch.offsets)
        names = [u.primitive for u in loop.step.learn]
        for j, (record, outcome) in enumerate(zip(records, outcomes)):
            self.recorder.write(ROLLOUT, {
                "step": loop.step.id, "index": record.index,
                "state": self._named(self.plan.states, batch.states[j]),
                "parameters": self._named(self.plan.parameters, absolute[j]),
                "residuals": {n: [float(v) for v in r[j]] for n, r in zip(names, batch.residuals)},
                "cost": record.cost, "status": record.status,
                "units": {name: verdict.to_json() for name, verdict in record.units.items()},
                "error": record.error, "wall_s": outcome.wall_s,
                **({"info": outcome.info} if outcome.info is not None else {}),
                **({"traceback": outcome.traceback} if outcome.traceback else {})})
            if outcome.traceback and self.log is not None and self.tracebacks < MAX_LOGGED_TRACEBACKS:
                self.tracebacks += 1
                self.log.keep(f"step {loop.step.id} rollout {record.index} failed: {outcome.error}\n"
                              f"{outcome.traceback.rstrip()}")

    # -- checkpoints, results, interruption ----------------------------------------------------
    def _checkpoint(self, a: _Active) -> None:
        arrays, meta = a.loop.state_dict()
        self.rundir.save_checkpoint(a.loop.step.id, arrays, meta)
        a.last_checkpoint = a.loop.rollouts

    def _finish(self, a: _Active) -> None:
        loop = a.loop
        self._checkpoint(a)  # the final state, before rounds are closed
        primitives = loop.finish()
        self.rundir.write_result(loop.step.id, primitives, StepResult(
            step=loop.step.id, kind="learn", completed=utc_now(), rollouts=loop.rollouts, failed=loop.failed,
            rejected=loop.rejected, samples=loop.new_samples, curve=loop.curve,
            wall_s_last_session=time.perf_counter() - a.started))
        self.recorder.primitives(loop.step.id, primitives, self.rundir.result_dir(loop.step.id))
        self.recorder.event(loop.step.id, "completed", loop.rollouts)
        if self.progress:
            self.progress.finish(loop)

    def _manipulate(self, step: Manipulation) -> None:
        inputs = [self.rundir.primitive(version, name) for name, version in step.inputs]

        def names(sig):
            return tuple(self.plan.parameters[i] for i in sig.parameters)

        if isinstance(step, BranchStep):
            result = branch(inputs[0], step.columns, {n: names(self.plan.primitives[n]) for n in step.outputs})
        else:
            (into,) = step.outputs
            sig = self.plan.primitives[into]
            result = {into: merge(inputs, into, tuple(self.plan.states[i] for i in sig.states), names(sig),
                                  step.combine)}
        self.rundir.write_result(step.id, result, StepResult(step=step.id, kind=step.kind, completed=utc_now(),
                                                             inputs={n: v for n, v in step.inputs}))
        self.recorder.primitives(step.id, result, self.rundir.result_dir(step.id))
        self.recorder.event(step.id, "completed", 0)

    def _interrupt(self, active: dict) -> None:
        for a in active.values():
            self._checkpoint(a)
        self.recorder.flush()
        raise Interrupted(f"stopped by {self.stop.reason} after checkpointing "
                          f"{', '.join(f'step {s} at rollout {a.loop.rollouts}' for s, a in active.items()) or 'nothing'}")


def keep_for_resume(rundir: RunDir):
    """The recording's messages a resume keeps: all of completed steps, and of the others only
    what their checkpoint already contains (the rest is replayed and written again)."""
    completed = set(rundir.completed_steps())
    cut: dict[str, tuple[int, set]] = {}

    def limits(step_id):
        if step_id not in cut:
            ck = rundir.load_checkpoint(step_id)
            cut[step_id] = (0, set()) if ck is None else (ck.rollouts, {c.rollouts for c in ck.curve})
        return cut[step_id]

    def keep(topic, _t, m):
        if topic not in (ROLLOUT, TEST) or m.get("step") in completed:
            return True
        rollouts, tests = limits(m["step"])
        return m["index"] < rollouts if topic == ROLLOUT else m["rollouts"] in tests

    return keep
