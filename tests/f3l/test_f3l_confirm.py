"""A step's confirmation (`confirm:` in a step's settings): once the sampling has ended, the end
mix and the mix the sampling started from walk at the same training states with the same task
generators, and the step keeps the better. Checked on the synthetic task against the units' own
means copied here when the sampling began, in a loop restored from a checkpoint among the
confirmation's walks, and through `f3l run` and `f3l inspect`."""

import json
import subprocess

import numpy as np
import pytest
from f3l_process import F3L, f3l

from f3l_cli.crkr import unit_from_state_dict
from f3l_cli.f3l.compiler import compile_source
from f3l_cli.f3l.frame import TaskFrame
from f3l_cli.f3l.step import RolloutLoop
from f3l_cli.f3l.yaml_source import load_text
from f3l_cli.tasks.rollout import Outcome
from f3l_cli.tasks.synthetic_robot import SyntheticRobot

# one primitive maps both states to all four parameters: a mix's offsets are its unit's mean
STRUCTURE = """
name: confirm
seed: 5
task: {performer: synthetic_robot}
parameters: [O_hPitch, O_kPitch, O_aPitch, O_aRoll]
defaults: {lambda: 20, kernelStdDev: 0.08, varianceMultiplier: 4, minimumVariance: 0.01, maximumCost: 100,
           rolloutsPerRun: 20, standardizePoolSize: 0, agingFactor: 0, checkpointEvery: 7, testEvery: 0,
           batchSize: 3}
primitives:
  walk: {states: [s_frontal, s_lateral], parameters: [O_hPitch, O_kPitch, O_aPitch, O_aRoll]}
steps:
  "1":
    learn: [walk]
    ranges: {s_frontal: [-0.15, 0.15], s_lateral: 0.05}
    settings:
      samplesToStop: 30
      search: {rollouts: 18, states: 3, spread: 4.0, finalists: 1, recheck: 1, hintCost: 0.001}
      confirm: {states: 4, repeats: 2}
"""
NO_SEARCH = STRUCTURE.replace("      search: {rollouts: 18, states: 3, spread: 4.0, finalists: 1, recheck: 1, "
                              "hintCost: 0.001}\n", "")
WALKS = 2 * 4 * 2


def plan_of(text=STRUCTURE):
    return compile_source(load_text(text, "confirm.yaml"))


def copies(units):
    return [unit_from_state_dict(*u.state_dict()) for u in units]


def walk_step(text=STRUCTURE, penalised=None, restore_at=None):
    """The step walked to its end on the synthetic task; a confirmation walk costs 10 more where
    ``penalised(offsets, state)`` says so. With ``restore_at``, the loop is rebuilt from its
    checkpoint once that many confirmation walks are told. Returns the loop, the units copied
    when the sampling began and when it ended, and the confirmation's walks (state, offsets,
    seed, cost)."""
    plan = plan_of(text)
    loop = RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan))
    task, start, end, walks = SyntheticRobot(), None, None, []
    while not loop.done:
        if start is None and loop.search_over:
            start = copies(loop.units)
        if restore_at is not None and len(loop.confirm.costs) >= restore_at:
            arrays, meta = loop.state_dict()
            meta = json.loads(json.dumps(meta, default=lambda v: v.to_json() if hasattr(v, "to_json") else list(v)))
            loop, restore_at = RolloutLoop(plan, plan.step("1"), {}, TaskFrame(plan), restore=(arrays, meta)), None
        batch = loop.ask()
        costs = [task.cost(np.array(s), np.array(p)) for s, p in batch.jobs]
        if batch.confirm:
            if end is None:
                assert loop.new_samples >= 30  # the confirmation comes after the sampling
                end = copies(loop.units)
            costs = [c + 10.0 * bool(penalised and penalised(o, s)) for c, o, s in
                     zip(costs, batch.offsets, batch.states)]
            walks += [(batch.states[i].copy(), batch.offsets[i].copy(), batch.seeds[i], c) for i, c in enumerate(costs)]
        loop.tell(batch, [Outcome(c, None, 0.0) for c in costs])
    return loop, start, end, walks


def mean_of(units, states):
    return units[0].mean(states)


@pytest.mark.parametrize("text", [STRUCTURE, NO_SEARCH], ids=["after a search", "from the step's start"])
def test_the_confirmation_walks_both_mixes_at_the_same_training_states_with_the_same_generators(text):
    loop, start, end, walks = walk_step(text)
    if text is NO_SEARCH:
        assert loop.search is None and np.all(mean_of(start, np.zeros((1, 2))) == 0)  # from zero: the defaults
    assert len(walks) == WALKS
    end_walks, start_walks = walks[:WALKS // 2], walks[WALKS // 2:]
    states = np.array([w[0] for w in end_walks])
    assert len({tuple(s) for s in states}) == 4  # 4 states, each walked twice, in the same order by both mixes
    np.testing.assert_array_equal(states, np.array([w[0] for w in start_walks]))
    assert np.all(np.abs(states[:, 0]) <= 0.15) and np.all(states[:, 1] == 0.05)  # in the ranges; pinned stays
    grid = set(np.round(np.linspace(-0.15, 0.15, 5), 12))
    assert not grid & set(np.round(states[:, 0], 12))  # drawn, not on a grid
    # each mix's offsets: the end units' and the sampling start's means, computed from the copies
    np.testing.assert_allclose([w[1] for w in end_walks], mean_of(end, states), rtol=0, atol=1e-12)
    np.testing.assert_allclose([w[1] for w in start_walks], mean_of(start, states), rtol=0, atol=1e-12)
    assert not np.allclose([w[1] for w in end_walks], [w[1] for w in start_walks])  # the sampling moved the mix
    # common random numbers: walk j of the end and of the start share a generator; no two others do
    assert [w[2] for w in end_walks] == [w[2] for w in start_walks]
    assert len({w[2] for w in end_walks}) == WALKS // 2


@pytest.mark.parametrize("penalise", ["end", "start", None])
def test_the_step_keeps_the_mix_with_the_lower_mean_cost(penalise):
    """A penalty on one mix's walks decides; without one, the lower mean computed here does. The
    kept primitive answers as the kept units' mean."""
    plan = plan_of()
    _, start, end, _ = walk_step()
    probe = np.array([[-0.1, 0.05], [0.0, 0.05], [0.12, 0.05]])

    def is_start(offsets, state):
        return np.allclose(offsets, mean_of(start, state[None])[0], rtol=0, atol=1e-12)
    rule = {"end": lambda o, s: not is_start(o, s), "start": is_start, None: None}[penalise]
    loop, _, _, walks = walk_step(penalised=rule)
    end_mean = np.mean([w[3] for w in walks[:WALKS // 2]])
    start_mean = np.mean([w[3] for w in walks[WALKS // 2:]])
    keeps_start = {"end": True, "start": False, None: start_mean < end_mean}[penalise]
    assert loop.confirm.keeps_start() == keeps_start
    kept = loop.finish()["walk"](probe, plan.states)
    np.testing.assert_allclose(kept, mean_of(start if keeps_start else end, probe), rtol=0, atol=1e-12)
    assert not np.allclose(mean_of(start, probe), mean_of(end, probe))


def test_a_checkpoint_among_the_confirmations_walks_ends_bit_identically():
    """Taken after 5 of its 16 walks, the unit copies of the sampling's start among them (they are
    not recomputable once the sampling has moved on)."""
    plain, _, _, walks = walk_step()
    restored, _, _, again = walk_step(restore_at=5)
    assert [w[3] for w in again] == [w[3] for w in walks]
    a, _ = plain.state_dict()
    b, _ = restored.state_dict()
    assert a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)
    assert restored.confirm.keeps_start() == plain.confirm.keeps_start()


def test_a_run_records_the_confirmation_and_inspect_tells_which_mix_it_kept(tmp_path):
    (tmp_path / "s.yaml").write_text(STRUCTURE)
    f3l("run", tmp_path / "s.yaml", "--run-dir", tmp_path / "run", check=True)
    from f3l_cli.recording.mcap_io import read_messages
    statuses = [m["status"] for _, _, m in read_messages(tmp_path / "run" / "recording.mcap", ["/f3l/rollout"])]
    assert statuses[-WALKS:] == ["confirmed"] * WALKS and "confirmed" not in statuses[:-WALKS]
    loop, _, _, walks = walk_step()  # the same step, in process
    shown = f3l("inspect", tmp_path / "run", check=True).stdout
    assert "a confirmation of 16 walks last" in shown
    kept = "start" if loop.confirm.keeps_start() else "end"
    assert (f"confirmed: kept the sampling's {kept} (mean cost {np.mean([w[3] for w in walks[:8]]):.4g} at the end, "
            f"{np.mean([w[3] for w in walks[8:]]):.4g} at the start)") in shown


@pytest.mark.parametrize("change, fragment", [
    ("confirm: {states: 0, repeats: 2}", "settings.confirm: states: "),
    ("confirm: {states: 4, repeats: 21}", "settings.confirm: repeats: "),
    ("confirm: {states: 4, repeat: 2}", "settings.confirm: repeat: unknown key"),
])
def test_a_confirmation_that_cannot_be_meant_is_refused_by_validate(one_error_line, tmp_path, change, fragment):
    text = STRUCTURE.replace("confirm: {states: 4, repeats: 2}", change)
    (tmp_path / "bad.yaml").write_text(text)
    done = subprocess.run([*F3L, "validate", tmp_path / "bad.yaml"], capture_output=True, text=True)
    one_error_line(done, fragment)
