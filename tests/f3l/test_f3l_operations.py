"""Each F3L operation's effect on data (section 4.2)."""

import numpy as np

from f3l_cli.crkr import CrKRPlusPlus, UnitSettings
from f3l_cli.f3l.compiler import compile_source
from f3l_cli.f3l.frame import TaskFrame
from f3l_cli.f3l.mix import combine_outputs, oplus
from f3l_cli.f3l.operations import branch, merge, new_unit
from f3l_cli.f3l.plan import Learned
from f3l_cli.f3l.primitive import Primitive
from f3l_cli.f3l.step import RolloutLoop
from f3l_cli.f3l.yaml_source import load_text
from f3l_cli.tasks.rollout import evaluate
from f3l_cli.tasks.synthetic_robot import SyntheticRobot

STATES = ("s_frontal", "s_lateral")


def _trained(states, params, seed, n=120, d=None):
    d = len(states) if d is None else d
    s = UnitSettings(numberStateVariables=d, numberMetaParameters=len(params), lambda_=1.0, kernelStdDev=0.08,
                     rolloutsPerRun=40, varianceMultiplier=1.0)
    u = CrKRPlusPlus(s, seed=seed)
    rng = np.random.default_rng(seed + 100)
    for _ in range(n):
        x = rng.uniform(-0.2, 0.2, d)
        r = u.sample(x)
        u.train(x, r, 0.1 + float(np.sum((u.accumulated_mean(x)[0] + r - 1.0) ** 2)))
    return Primitive("p", tuple(states), tuple(params), u.baseline())


def _grid():
    g = np.linspace(-0.2, 0.2, 7)
    return np.array([[a, b] for a in g for b in g])


def test_oplus_merge_evaluates_to_the_sum():
    a = _trained(STATES, ("O_hPitch", "O_kPitch"), 1)
    b = _trained(STATES, ("O_kPitch", "O_aPitch"), 2)
    m = merge([a, b], "m", STATES, ("O_hPitch", "O_kPitch", "O_aPitch"), "oplus")
    assert m.learnable
    Q = _grid()
    A, B, M = a(Q, STATES), b(Q, STATES), m(Q, STATES)
    np.testing.assert_allclose(M[:, 0], A[:, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(M[:, 1], A[:, 1] + B[:, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(M[:, 2], B[:, 1], rtol=0, atol=1e-12)


def test_branch_then_merge_is_the_identity():
    p = _trained(STATES, ("O_hPitch", "O_kPitch", "O_aPitch"), 3)
    parts = branch(p, {"x": (0, 2), "y": (1,)}, {"x": ("O_hPitch", "O_aPitch"), "y": ("O_kPitch",)})
    back = merge([parts["x"], parts["y"]], "p", STATES, p.parameters, "oplus")
    Q = _grid()
    np.testing.assert_allclose(back(Q, STATES), p(Q, STATES), rtol=0, atol=1e-12)
    assert back.baseline.n_samples == 2 * p.baseline.n_samples  # each branch carries the count


def test_merge_across_state_sets_keeps_parts_and_sums():
    f = _trained(("s_frontal",), ("O_hPitch",), 4)
    o = _trained(STATES, ("O_hPitch",), 5)
    m = merge([f, o], "m", STATES, ("O_hPitch",), "oplus")
    assert not m.learnable
    Q = _grid()
    np.testing.assert_allclose(m(Q, STATES), f(Q, STATES) + o(Q, STATES), rtol=0, atol=1e-12)


def test_user_combining_function_sees_rows_and_mask(tmp_path, monkeypatch):
    (tmp_path / "mycombine.py").write_text(
        "import numpy as np\n"
        "def maxabs(outputs, mask):\n"
        "    return np.where(mask, outputs, 0).max(axis=0)\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    out = combine_outputs("mycombine:maxabs", [np.array([[1.0, 5.0]]), np.array([[3.0]])],
                          [("a", "b"), ("a",)], ("a", "b"))
    np.testing.assert_array_equal(out, [[3.0, 5.0]])
    placed = np.array([[1.0, 5.0], [3.0, 0.0]])
    np.testing.assert_array_equal(oplus(placed, placed != 0), [4.0, 5.0])


def test_learning_from_baseline_continues_where_the_primitive_stopped():
    p = _trained(STATES, ("O_hPitch", "O_kPitch"), 6)
    settings = UnitSettings(numberStateVariables=2, numberMetaParameters=2, lambda_=1.0, kernelStdDev=0.08,
                            rolloutsPerRun=40, varianceMultiplier=0.5)
    unit = new_unit(Learned("p", "1", settings, None), p, np.random.default_rng(0))
    Q = _grid()
    np.testing.assert_array_equal(unit.accumulated_mean(Q), p.baseline.mean(Q))
    assert unit.n_samples == p.baseline.n_samples
    np.testing.assert_array_equal(unit.pool.filled()[0], p.baseline.pool_states)
    fresh = new_unit(Learned("p", None, settings, None), None, np.random.default_rng(0))
    assert fresh.n_samples == 0 and not fresh.accumulated_mean(Q).any()


def test_hints_pull_the_unit_towards_the_given_outputs():
    settings = UnitSettings(numberStateVariables=1, numberMetaParameters=1, lambda_=1.0, kernelStdDev=0.1)
    hints = (np.array([[0.1]]), np.array([[2.0]]), np.array([0.01]))
    unit = new_unit(Learned("p", None, settings, hints), None, np.random.default_rng(0))
    assert unit.n_samples == 1
    assert abs(unit.mean([0.1])[0, 0] - 2.0) < 0.1


MIX = """
task: {performer: synthetic_robot}
defaults: {lambda: 150, kernelStdDev: 0.06, varianceMultiplier: 4, minimumVariance: 0.25,
           rolloutsPerRun: 30, samplesToStop: 60, testEvery: 0}
primitives:
  frontal: {states: [s_frontal], parameters: [O_hPitch, O_kPitch, O_aPitch, A_flexHip, A_flexKnee]}
  lateral: {states: [s_lateral], parameters: [C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch, O_aRoll, A_balancingLeft, A_balancingRight]}
  omni: {states: [s_frontal, s_lateral], parameters: [O_hPitch, O_kPitch, O_aPitch]}
steps:
  "1": {learn: [frontal]}
  "2": {learn: [lateral]}
  "3": {after: ["1", "2"], learn: [omni, lateral], fixed: [frontal]}
"""


def _run_step(plan, step_id, inputs):
    step = plan.step(step_id)
    run = RolloutLoop(plan, step, inputs, TaskFrame(plan))
    task = SyntheticRobot()
    seen = []
    while not run.done:
        batch = run.ask()
        outcomes = [evaluate(task, s, p) for s, p in batch.jobs]
        seen.append((batch, outcomes))
        run.tell(batch, outcomes)
    return run, seen


def test_partial_and_mutual_learning():
    plan = compile_source(load_text(MIX))
    r1, _ = _run_step(plan, "1", {})
    r2, _ = _run_step(plan, "2", {})
    frontal = r1.finish()["frontal"]
    lateral = r2.finish()["lateral"]
    before = frontal.fingerprint()
    run, seen = _run_step(plan, "3", {"frontal": frontal, "lateral": lateral})
    # partial learning: the fixed primitive is untouched, bit for bit
    assert frontal.fingerprint() == before
    # mutual learning: both units were trained on every rollout, with the same costs
    n = sum(len(b.indices) for b, _ in seen)
    assert all(u.n_rollouts == n for u in run.units)
    omni_unit, lateral_unit = run.units
    assert omni_unit.n_samples - run.start_samples[0] == lateral_unit.n_samples - run.start_samples[1]
    assert lateral_unit.n_samples > lateral.baseline.n_samples  # continued from baseline
    # the executed parameters are the mix: fixed frontal + omni (shared columns add) + lateral
    batch, _ = seen[0]
    Q = batch.states
    frontal_only = np.asarray(batch.offsets)[:, :5] - frontal(Q, plan.states)
    np.testing.assert_allclose(frontal_only[:, 3:], 0.0, atol=1e-12)  # omni does not map A_flex*
    assert np.abs(frontal_only[:, :3]).max() > 0  # omni explores O_*


def test_failed_rollouts_train_nobody():
    plan = compile_source(load_text(MIX))
    step = plan.step("1")
    run = RolloutLoop(plan, step, {}, TaskFrame(plan))
    batch = run.ask()
    from f3l_cli.tasks.rollout import Outcome
    before = run.units[0].state_dict()
    records = run.tell(batch, [Outcome(None, "task returned a non-finite cost (nan)", 0.0)])
    after = run.units[0].state_dict()
    assert records[0].status == "failed" and run.failed == 1
    assert after[1]["n_samples"] == before[1]["n_samples"] == 0
    assert all(np.array_equal(before[0][k], after[0][k]) for k in before[0])


def test_a_primitive_that_learned_nothing_answers_zero_offsets():
    settings = UnitSettings(numberStateVariables=2, numberMetaParameters=3)
    empty = Primitive("p", STATES, ("O_hPitch", "O_kPitch", "O_aPitch"), CrKRPlusPlus(settings, seed=0).baseline())
    np.testing.assert_array_equal(empty(_grid(), STATES), np.zeros((49, 3)))
