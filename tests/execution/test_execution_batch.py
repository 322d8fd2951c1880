"""Rollouts in batches: a task with a batch entry point (`summary_many`) gets a chunk of a
submission per worker call, and every rollout's outcome is the one it has alone, whatever the
chunking: on the robot task on MuJoCo (servo and IMU noise, 2 s episodes), on the pools, in a
run's digests. A fault of one job fails that job only; a chunk has the time-out of its rollouts
together, and a dead worker's chunk runs again."""

from pathlib import Path

import numpy as np

from f3l_cli.execution.executor import SerialExecutor
from f3l_cli.execution.pool import ProcessExecutor, WorkerPool
from f3l_cli.f3l.seeds import TASK_STREAM, task_seed
from f3l_cli.tasks.darwin_slopes import DarwinSlopes
from f3l_cli.tasks.registry import TaskRef
from f3l_cli.tasks.rollout import batch_entry_point, evaluate, evaluate_many

HERE = str(Path(__file__).parent)
ROBOT = TaskRef("darwin_slopes", {"engine": "mujoco", "fade_s": 1.0, "hold_s": 1.0, "servo_noise": 0.03,
                                  "imu_noise": 0.01})
REACH = [((s,), (0.5, -0.2 + s)) for s in np.linspace(-0.9, 0.9, 5).tolist()]
SEEDS = [task_seed(3, "1", TASK_STREAM, i) for i in range(5)]


def _seen(outcomes, drop=()):
    """What a rollout's outcome says, but for its wall time (and the info keys ``drop``)."""
    return [(o.cost, o.error, o.info and {k: v for k, v in o.info.items() if k not in drop}, o.global_rng)
            for o in outcomes]


def _pooled(ref, workers, jobs, seeds, timeout=None):
    pool = ProcessExecutor(ref, workers)
    try:
        return [f.result(timeout=120) for f in pool.submit(jobs, seeds, timeout)]
    finally:
        pool.close()


def test_robot_rollouts_in_a_batch_are_those_walked_one_at_a_time():
    task = ROBOT.build()
    defaults = np.array(list(DarwinSlopes.parameters.values()))
    jobs = [((0.0, 0.0), tuple(defaults)), ((0.0, 0.0), tuple(defaults)), ((0.1, -0.05), tuple(defaults + 2)),
            ((0.0, 0.6), tuple(defaults)), ((0.0, 0.0), (1.0, 2.0))]  # a steep side slope; a refused job
    alone = [evaluate(task, state, params, seed) for (state, params), seed in zip(jobs, SEEDS)]
    assert alone[0].cost != alone[1].cost  # the same walk, another rollout: other noise
    assert [o.info["fell"] for o in alone[:4]] == [False, False, False, True]
    assert "params must be 12 numbers" in alone[4].error
    batched = evaluate_many(task, jobs, SEEDS)
    reversed_ = evaluate_many(task, jobs[::-1], SEEDS[::-1])[::-1]
    pooled = _pooled(ROBOT, 2, jobs, SEEDS)  # chunks of 2 and 3 robots, one per worker
    for outcomes in (batched, reversed_, pooled):
        assert _seen(outcomes) == _seen(alone)
    assert batch_entry_point(DarwinSlopes()) is None  # PyBullet: one rollout at a time, as before


def test_the_pool_splits_a_submission_into_one_chunk_per_worker():
    assert WorkerPool(2, batches=True)._chunks(5) == [(0, 2), (2, 5)]
    assert WorkerPool(4, batches=True)._chunks(2) == [(0, 1), (1, 2)]
    assert WorkerPool(2)._chunks(3) == [(0, 1), (1, 2), (2, 3)]  # a task without a batch entry point
    assert WorkerPool(2, batches=True)._chunks(0) == []


def test_chunking_changes_no_outcome_and_a_jobs_fault_is_its_own():
    ref = TaskRef("noisy_task:BatchedNoisyReach", {"fail_above": 0.8}, (HERE,))
    runs = {"serial": SerialExecutor(ref).submit(REACH, SEEDS), "w1": _pooled(ref, 1, REACH, SEEDS),
            "w2": _pooled(ref, 2, REACH, SEEDS)}
    runs["serial"] = [f.result() for f in runs["serial"]]
    assert [o.info and o.info["chunk"] for o in runs["w2"]] == [2, 2, 3, 3, None]
    assert [o.info and o.info["chunk"] for o in runs["w1"]] == [5, 5, 5, 5, None]
    assert _seen(runs["serial"]) == _seen(runs["w1"])
    assert _seen(runs["w1"], drop="chunk") == _seen(runs["w2"], drop="chunk")
    # each rollout is the one the task without a batch entry point gives; the last job alone failed
    plain = TaskRef("noisy_task:NoisyReach", {}, (HERE,)).build()
    alone = [evaluate(plain, state, params, seed) for (state, params), seed in zip(REACH, SEEDS)]
    assert _seen(runs["w2"][:4], drop="chunk") == _seen(alone[:4])
    last = runs["w2"][4]
    assert last.cost is None and last.error == "task raised ValueError: cannot reach at s = 0.900"


class Miscounts:
    state_space, parameters = {"s": (-1.0, 1.0)}, {"a": 0.0}

    def summary_many(self, states, params, rngs):
        return [{"cost": 1.0}]


def test_a_batch_call_that_fails_fails_each_of_its_rollouts():
    broken = TaskRef("noisy_task:BatchedNoisyReach", {"batch_fails": True}, (HERE,)).build()
    outcomes = evaluate_many(broken, REACH, SEEDS)
    assert {o.error for o in outcomes} == {"task raised RuntimeError: the simulator could not start"}
    assert all("summary_many" in o.traceback for o in outcomes)
    short = evaluate_many(Miscounts(), REACH[:3], SEEDS[:3])
    assert {o.error for o in short} == {"task raised ValueError: summary_many returned 1 results for 3 rollouts"}


def test_a_task_without_a_cost_fails_its_rollouts_rather_than_the_run():
    class NoCost:
        pass

    for outcome in (evaluate(NoCost(), (0.0,), (0.0,)), *evaluate_many(NoCost(), REACH[:2], SEEDS[:2])):
        assert outcome.cost is None and outcome.error == "task raised AttributeError: 'NoCost' object has no attribute 'cost'"
        assert "entry_point" in outcome.traceback


def test_a_chunk_has_the_time_out_of_its_rollouts_together():
    ref = TaskRef("noisy_task:BatchedNoisyReach", {"hang_above": 0.5}, (HERE,))
    jobs = [REACH[0], REACH[1], REACH[2], REACH[4]]  # the last one hangs: its chunk is the second
    outcomes = _pooled(ref, 2, jobs, SEEDS[:4], timeout=0.5)
    assert [o.error for o in outcomes[:2]] == [None, None]
    assert [o.error for o in outcomes[2:]] == ["the chunk of 2 rollouts this one ran in exceeded 2 × "
                                               "rolloutTimeout=0.5 s and was stopped (its worker was replaced)"] * 2


def test_a_chunk_whose_worker_died_runs_again(tmp_path):
    marker = tmp_path / "died"
    ref = TaskRef("noisy_task:BatchedNoisyReach", {"die_once": str(marker)}, (HERE,))
    outcomes = _pooled(ref, 2, REACH, SEEDS)
    assert marker.exists()
    healthy = TaskRef("noisy_task:BatchedNoisyReach", {}, (HERE,)).build()
    assert _seen(outcomes, drop="chunk") == _seen(evaluate_many(healthy, REACH, SEEDS), drop="chunk")


def test_a_runs_digests_do_not_depend_on_workers_or_batches(tmp_path, tools):
    plain = tools.write_structure(tmp_path / "plain", samples=60)
    batched = tools.write_structure(tmp_path / "batched", samples=60)
    batched.write_text(batched.read_text().replace("NoisyReach", "BatchedNoisyReach"))
    runs = {"plain-w2": (plain, 2), "batched-w1": (batched, 1), "batched-w2": (batched, 2)}
    for name, (structure, workers) in runs.items():
        tools.f3l("run", structure, "--run-dir", tmp_path / name, "--workers", workers, "--set", "defaults.batchSize=4",
                  check=True)
    prints = [tools.fingerprints(tmp_path / name) for name in runs]
    assert prints[0] == prints[1] == prints[2]
    recorded = [tools.rollouts(tmp_path / name) for name in runs]
    costs = [{k: m["cost"] for k, m in r.items()} for r in recorded]
    assert costs[0] == costs[1] == costs[2]
    # one worker walks a whole submission at once, two take half of it each
    assert [max(m["info"]["chunk"] for m in r.values()) for r in recorded[1:]] == [4, 2]


ROBOT_RUN = """
name: darwin-batches
seed: 2
task: {performer: darwin_slopes, options: {engine: mujoco, fade_s: 1.0, hold_s: 1.0, servo_noise: 0.03,
                                           imu_noise: 0.01}}
parameters: [O_hPitch]
defaults: {lambda: 150, kernelStdDev: 0.05, rolloutsPerRun: 10, testEvery: 0, batchSize: 4}
primitives:
  frontal: {states: [s_frontal], parameters: [O_hPitch]}
steps:
  "1": {learn: [frontal], ranges: {s_frontal: [-0.1, 0.1], s_lateral: 0}, settings: {samplesToStop: 8, maxRollouts: 8}}
"""


def test_a_robot_runs_digests_do_not_depend_on_its_workers(tmp_path, tools):
    (tmp_path / "s.yaml").write_text(ROBOT_RUN)
    for workers in (1, 2):  # one batch of 4 robots, or two of 2
        tools.f3l("run", tmp_path / "s.yaml", "--run-dir", tmp_path / f"w{workers}", "--workers", workers,
                  check=True)
    assert tools.fingerprints(tmp_path / "w1") == tools.fingerprints(tmp_path / "w2")
    recorded = [tools.rollouts(tmp_path / f"w{w}") for w in (1, 2)]
    walks = [{k: (m["cost"], m["info"]) for k, m in r.items()} for r in recorded]
    assert len(walks[0]) == 8 and walks[0] == walks[1]
    # a batch's rollouts share its wall time: 2 batches of 4 robots, or 4 of 2
    assert [len({m["wall_s"] for m in r.values()}) for r in recorded] == [2, 4]
