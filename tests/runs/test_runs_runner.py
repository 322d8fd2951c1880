"""The DAG runner in this process, with fake executors: no worker processes, no CLI. Steps that
run side by side finish their batches in an order the runner does not choose; a run stopped
between batches, or cut off (as by kill -9) after its last checkpoint, is finished by a new
runner bit for bit. (The same through real `f3l` processes and signals: test_runs_resume.py.)"""

import random
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from f3l_cli.errors import Interrupted
from f3l_cli.execution.executor import finished
from f3l_cli.f3l.compiler import compile_file
from f3l_cli.f3l.plan_file import plan_to_data
from f3l_cli.recording.mcap_io import read_messages
from f3l_cli.runs.results import fingerprints
from f3l_cli.runs.run_log import ROLLOUT, STEP, RunRecorder, recorded
from f3l_cli.runs.rundir import RunDir
from f3l_cli.runs.runner import Runner, keep_for_resume
from f3l_cli.runs.signals import StopSignals
from f3l_cli.tasks.registry import TaskRef
from f3l_cli.tasks.rollout import evaluate

STRUCTURE = Path(__file__).parent / "structure_small.yaml"
QUICK = ["defaults.samplesToStop=40", "steps.6.settings.samplesToStop=20", "defaults.checkpointEvery=20"]


class Immediate:
    """Each rollout evaluated in this thread as it is submitted; counts what it evaluated."""

    workers = 1

    def __init__(self, plan):
        self.task = TaskRef(plan.performer, plan.task_options, plan.search_path).build()
        self.evaluated = 0
        self.lock = threading.Lock()

    def _evaluate(self, job, seed):
        with self.lock:
            self.evaluated += 1
        return evaluate(self.task, *job, seed)

    def submit(self, jobs, seeds, timeout=None):
        return [finished(self._evaluate(job, seed)) for job, seed in zip(jobs, seeds)]

    def close(self):
        pass


class Shuffled(Immediate):
    """Rollouts finish on four threads after random delays: a batch of one step may wait while
    the step beside it goes through several of its own."""

    def __init__(self, plan, seed):
        super().__init__(plan)
        self.rng = random.Random(seed)
        self.pool = ThreadPoolExecutor(4)

    def _late(self, job, seed, delay):
        time.sleep(delay)
        return self._evaluate(job, seed)

    def submit(self, jobs, seeds, timeout=None):
        delay = self.rng.choice([0.0, 0.0, 0.02])  # per batch: most go at once, some lag
        return [self.pool.submit(self._late, job, seed, delay * self.rng.random()) for job, seed in zip(jobs, seeds)]

    def close(self):
        self.pool.shutdown()


class CutOff(Immediate):
    """Raises (a stand-in for kill -9) when the run has sent `after` rollouts: the batches told so
    far are in the recording, the steps' last checkpoints are older."""

    def __init__(self, plan, after):
        super().__init__(plan)
        self.after = after

    def submit(self, jobs, seeds, timeout=None):
        if self.evaluated + len(jobs) > self.after:
            raise SystemExit("cut off")
        return super().submit(jobs, seeds, timeout)


def new_run(folder: Path):
    plan = compile_file(STRUCTURE, QUICK)
    rd = RunDir.create(plan.name, run_dir=folder)
    rd.start(STRUCTURE.read_text(), str(STRUCTURE), plan.resolved(), plan_to_data(plan), QUICK, ["test"], 1)
    return plan, rd, RunRecorder.create(rd.recording)


def run_to_end(folder: Path, executor=None, stop=None):
    plan, rd, recorder = new_run(folder)
    executor = executor or Immediate(plan)
    try:
        Runner(plan, rd, executor, recorder, stop=stop).run()
    finally:
        executor.close()
        recorder.close()
        rd.unlock()
    return plan, rd, executor


def resume(plan, folder: Path):
    """What `f3l resume` does around the runner: replay the recording, keep what checkpoints hold."""
    rd = RunDir.open(folder)
    replay = recorded(rd.recording)
    recorder = RunRecorder.reopen(rd.recording, keep_for_resume(rd))
    executor = Immediate(plan)
    runner = Runner(plan, rd, executor, recorder, replay)
    try:
        runner.run()
    finally:
        recorder.close()
        rd.unlock()
    return rd, runner, executor


def rollouts(rd):
    return [(m["step"], m["index"], m["cost"], tuple(m["parameters"].values()))
            for _, _, m in read_messages(rd.recording, [ROLLOUT])]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    plan, rd, executor = run_to_end(tmp_path_factory.mktemp("reference") / "run")
    return plan, executor.evaluated, fingerprints(plan, rd), rollouts(rd)


def test_the_order_batches_finish_in_never_changes_a_result(reference, tmp_path):
    plan, _, prints, told = reference
    plan, rd, _ = run_to_end(tmp_path / "run", Shuffled(plan, seed=5))
    assert fingerprints(plan, rd) == prints and len(prints) == 3
    got = rollouts(rd)
    assert sorted(got) == sorted(told)  # every rollout ran with the same parameters, to the same cost
    # ... although the steps that ran side by side (1 and 2) took turns differently
    assert [r[0] for r in got] != [r[0] for r in told]


def test_a_step_starts_only_when_the_steps_it_comes_after_are_complete(reference, tmp_path):
    plan, rd, _ = run_to_end(tmp_path / "run", Shuffled(reference[0], seed=11))
    seen = [(m["step"], m["event"]) for _, _, m in read_messages(rd.recording, [STEP])]
    for step in plan.steps:
        begun = seen.index((step.id, "started")) if (step.id, "started") in seen else seen.index((step.id, "completed"))
        for before in step.after:
            assert seen.index((before, "completed")) < begun, (step.id, before, seen)


def test_a_runner_stopped_between_batches_checkpoints_and_a_new_one_finishes_bit_for_bit(reference, tmp_path):
    plan, _, prints, told = reference

    class StopLater(Immediate):  # the SIGTERM arrives while step 3 runs
        def submit(self, jobs, seeds, timeout=None):
            if self.evaluated > len(told) // 2:
                stop.reason = "SIGTERM"
            return super().submit(jobs, seeds, timeout)

    stop = StopSignals()
    with pytest.raises(Interrupted, match=r"stopped by SIGTERM after checkpointing step \d at rollout \d+"):
        run_to_end(tmp_path / "run", StopLater(plan), stop)
    rd, runner, _ = resume(plan, tmp_path / "run")
    assert fingerprints(plan, rd) == prints
    assert sorted(rollouts(rd)) == sorted(told)  # each rollout once, the stopped ones not twice
    assert runner.replayed == 0  # everything told was checkpointed when it stopped


def test_rollouts_recorded_after_the_last_checkpoint_are_replayed_not_run_again(reference, tmp_path):
    plan, evaluated, prints, told = reference
    cut = CutOff(plan, after=61)  # steps 1 and 2 at 26 rollouts each, checkpointed at 20
    with pytest.raises(SystemExit):
        run_to_end(tmp_path / "run", cut)
    on_disk, tests = recorded(tmp_path / "run" / "recording.mcap")
    beyond = {}
    for step, index in on_disk:
        ck = RunDir(tmp_path / "run").load_checkpoint(step)
        beyond[step] = beyond.get(step, 0) + (index >= (ck.rollouts if ck else 0))
    rd, runner, executor = resume(plan, tmp_path / "run")
    assert fingerprints(plan, rd) == prints
    assert sorted(rollouts(rd)) == sorted(told)
    assert runner.replayed == sum(beyond.values()) > 0
    # the resumed runner evaluated exactly what the recording lacked (a batch in flight at the cut included)
    assert executor.evaluated == evaluated - len(on_disk) - sum(len(t["costs"]) for t in tests.values())
