"""sampleRepeats: each sample a step draws after its search is walked K times, each walk a
rollout with its own generator, and the units learn from the walks' mean cost. Checked against
units trained by hand on the same draws, on the synthetic task."""

import numpy as np
import pytest

from f3l_cli.crkr import CrKRPlusPlus
from f3l_cli.f3l.compiler import compile_source
from f3l_cli.f3l.frame import TaskFrame
from f3l_cli.f3l.seeds import ROLLOUT_STREAM, TASK_STREAM, UNIT_STREAM, seed_sequence, task_seed
from f3l_cli.f3l.step import RolloutLoop
from f3l_cli.f3l.yaml_source import load_text
from f3l_cli.tasks.rollout import Outcome
from f3l_cli.tasks.synthetic_robot import SyntheticRobot

STRUCTURE = """
name: repeats
seed: 5
task: {performer: synthetic_robot}
parameters: [O_hPitch, O_kPitch, O_aPitch, O_aRoll]
defaults: {lambda: 20, kernelStdDev: 0.08, varianceMultiplier: 4, minimumVariance: 0.01, maximumCost: 100,
           rolloutsPerRun: 10, standardizePoolSize: 0, agingFactor: 0, testEvery: 0, batchSize: 2,
           sampleRepeats: 3}
primitives:
  frontal: {states: [s_frontal], parameters: [O_hPitch, O_kPitch, O_aPitch]}
  lateral: {states: [s_lateral], parameters: [O_aRoll]}
steps:
  "1":
    learn: [frontal, lateral]
    ranges: {s_frontal: [-0.15, 0.15], s_lateral: [-0.1, 0.1]}
    settings: {samplesToStop: 24}
"""


def _loop(text=STRUCTURE):
    plan = compile_source(load_text(text, "repeats.yaml"))
    return plan, RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan))


def _walk_cost(task, job, index):
    """The synthetic task's cost plus a spread that differs between a sample's walks."""
    state, params = job
    return task.cost(np.array(state), np.array(params)) + 0.3 * (index % 3)


def test_each_sample_is_walked_k_times_and_the_units_learn_from_the_mean_cost():
    plan, loop = _loop()
    step = plan.step("1")
    # by hand: the same units, the same draws, each trained once per sample on its walks' mean
    reference = [CrKRPlusPlus(u.settings, rng=np.random.default_rng(seed_sequence(5, "1", UNIT_STREAM, i)))
                 for i, u in enumerate(step.learn)]
    cols = [[0], [1]]
    lows, highs = np.array([-0.15, -0.1]), np.array([0.15, 0.1])
    task = SyntheticRobot()
    assert loop.max_rollouts == 10 * 24 * 3
    while not loop.done:
        batch = loop.ask()
        assert batch.repeats == 3 and len(batch.jobs) == 6 and batch.indices[0] == loop.rollouts
        firsts = batch.indices[::3]
        states = np.array([lows + (highs - lows) * np.random.default_rng(
            seed_sequence(5, "1", ROLLOUT_STREAM, i)).random(2) for i in firsts])
        np.testing.assert_array_equal(batch.states, np.repeat(states, 3, axis=0))
        assert batch.seeds == tuple(task_seed(5, "1", TASK_STREAM, i) for i in batch.indices)
        for s in range(2):  # a sample's three walks run the same parameters
            assert batch.jobs[3 * s] == batch.jobs[3 * s + 1] == batch.jobs[3 * s + 2]
        drawn = [u.sample_many(states[:, c]) for u, c in zip(reference, cols)]
        for mine, theirs in zip(drawn, batch.residuals):
            np.testing.assert_array_equal(np.repeat(mine, 3, axis=0), theirs)
        costs = [_walk_cost(task, job, i) for job, i in zip(batch.jobs, batch.indices)]
        records = loop.tell(batch, [Outcome(c, None, 0.0) for c in costs])
        assert [r.cost for r in records] == costs  # each walk is recorded with its own cost
        for s in range(2):
            mean = float(np.mean(costs[3 * s:3 * s + 3]))
            for u, c, r in zip(reference, cols, drawn):
                u.train(states[s, c], r[s], mean)
            assert len({r.status for r in records[3 * s:3 * s + 3]}) == 1
    assert loop.new_samples == 24 and loop.rollouts == 72
    for unit, ref in zip(loop.units, reference):
        (arrays, meta), (ref_arrays, ref_meta) = unit.state_dict(), ref.state_dict()
        assert meta == ref_meta and arrays.keys() == ref_arrays.keys()
        for key in arrays:
            np.testing.assert_array_equal(arrays[key], ref_arrays[key], err_msg=key)


def test_a_sample_with_a_failed_walk_is_not_learned_and_its_other_walks_say_why():
    plan, loop = _loop()
    batch = loop.ask()
    task = SyntheticRobot()
    outcomes = [Outcome(_walk_cost(task, job, i), None, 0.0) for job, i in zip(batch.jobs, batch.indices)]
    outcomes[1] = Outcome(None, "the simulator diverged", 0.0)
    records = loop.tell(batch, outcomes)
    assert [r.status for r in records] == ["rejected", "failed", "rejected", "accepted", "accepted", "accepted"]
    assert loop.failed == 1 and loop.rejected == 2 and loop.rollouts == 6
    assert records[0].units["frontal"].reason == "1 of the sample's 3 walks failed"
    assert [u.n_samples for u in loop.units] == [1, 1]  # the second sample only


def test_one_walk_per_sample_is_the_thesis_loop():
    """sampleRepeats 1 (the default) asks one rollout per sample, with the state and generator of
    its own index, as before the setting existed."""
    _, one = _loop(STRUCTURE.replace("sampleRepeats: 3", "sampleRepeats: 1"))
    _, default = _loop(STRUCTURE.replace(",\n           sampleRepeats: 3", ""))
    a, b = one.ask(), default.ask()
    assert a.repeats == b.repeats == 1 and a.indices == b.indices == (0, 1)
    assert a.jobs == b.jobs and a.seeds == b.seeds
    assert one.max_rollouts == 10 * 24


@pytest.mark.parametrize("value", [0, 101, 1.5])
def test_sample_repeats_out_of_range_is_refused(value):
    from f3l_cli.errors import StructureError
    with pytest.raises(StructureError, match="sampleRepeats"):
        _loop(STRUCTURE.replace("sampleRepeats: 3", f"sampleRepeats: {value}"))
