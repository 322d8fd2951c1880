"""CrKR++ behaviour: standardization, rejection, hints, determinism, state, bad input."""

import math
import pickle

import numpy as np
import pytest

from f3l_cli.crkr import CrKR, CrKRPlusPlus, UnitSettings
from f3l_cli.crkr.settings import UNKNOWN_SETTING
from f3l_cli.crkr.standardization import standardized_cost
from f3l_cli.errors import InputError, SettingsError, StoredFileError

C_A = [9.3, 10.3, 9.7, 10.9, 9.8]
C_B = [10.001, 9.9997, 10.0035, 10.004, 9.998]


def test_thesis_standardization_example():
    assert standardized_cost(9.99, np.array(C_A)) == pytest.approx(0.98391, abs=5e-6)
    assert standardized_cost(9.99, np.array(C_B)) == pytest.approx(0.01181, abs=5e-6)


@pytest.mark.parametrize("pool_costs, expected", [(C_A, 0.98391), (C_B, 0.01181)])
def test_unit_standardizes_against_its_pool(pool_costs, expected):
    st = UnitSettings(**{"lambda": 2.0}, lambdaForStandardizedCosts=5.0, standardizePoolSize=5,
                      numberTryoutsConsideredWhenStandardizing=5)
    unit = CrKRPlusPlus(st, seed=0)
    for x, c in zip(np.linspace(0, 0.4, 5), pool_costs):
        assert not unit.train([x], [0.0], c).standardized  # pool not yet full: raw costs
    result = unit.train([0.2], [0.0], 9.99)
    assert result.standardized and result.accepted
    assert result.cost_used * 2.0 / 5.0 == pytest.approx(expected, abs=5e-6)  # λ·c_mean = λ_std·č


def test_no_standardization_when_neighbours_are_far_or_constant():
    st = UnitSettings(standardizePoolSize=3, numberTryoutsConsideredWhenStandardizing=3,
                      maxAdmissibleDistanceToUseStandardizePool=0.5)
    unit = CrKRPlusPlus(st, seed=0)
    for x in (0.0, 0.1, 0.2):
        unit.train([x], [0.0], 1.0)
    assert not unit.train([5.0], [0.0], 2.0).standardized  # neighbours too far
    assert standardized_cost(2.0, np.array([1.0, 1.0, 1.0])) is None  # zero spread: no division by zero


def test_standardized_exponent_does_not_overflow():
    assert math.isfinite(standardized_cost(1e6, np.array([1.0, 1.0 + 1e-12, 1.0])))


def test_rejection_by_cost_and_by_standardized_cost():
    st = UnitSettings(maximumCost=5.0, maximumCostStandardized=2.0, standardizePoolSize=3,
                      numberTryoutsConsideredWhenStandardizing=3)
    unit = CrKRPlusPlus(st, seed=0)
    r = unit.train([0.0], [1.0], 6.0)
    assert (r.accepted, r.reason) == (False, "maximumCost")
    assert unit.n_rollouts == 1 and unit.n_samples == 0 and unit.pool.count == 0
    np.testing.assert_array_equal(unit.mean([[0.0]]), 0.0)
    for x, c in ((0.0, 1.0), (0.1, 1.2), (0.2, 0.8)):
        unit.train([x], [0.0], c)
    r = unit.train([0.1], [3.0], 4.0)  # z = 15: č = e^15 > 2
    assert (r.accepted, r.reason, r.standardized) == (False, "maximumCostStandardized", True)
    assert unit.n_rollouts == 5 and unit.n_samples == 3 and unit.pool.count == 3


def test_hints_pull_the_policy_toward_them():
    unit = CrKRPlusPlus(UnitSettings(kernelStdDev=0.3, **{"lambda": 1.0}), seed=0)
    unit.train_hints([[0.0], [1.0]], [[2.0], [-1.0]], [1e-3, 1e-3])
    np.testing.assert_allclose(unit.mean([[0.0], [1.0]])[:, 0], [2.0, -1.0], atol=0.01)
    assert abs(unit.mean([[5.0]])[0, 0]) < 1e-6  # far from the hints: unchanged
    assert unit.n_samples == 2 and unit.n_rollouts == 0
    weak = CrKRPlusPlus(UnitSettings(kernelStdDev=0.3), seed=0)
    weak.train_hints([[0.0]], [[2.0]], [100.0])  # a high cost is a weak hint
    assert 0 < weak.mean([[0.0]])[0, 0] < 0.1


def test_hints_out_of_the_standardization_pool():
    """Hints at tiny costs in the pool make an honest rollout near them look bad: refused, unless
    hintsInStandardizePool is false; then the pool holds rollouts only and the hints still pull."""
    common = dict(kernelStdDev=0.3, maximumCostStandardized=10.0, standardizePoolSize=3,
                  numberTryoutsConsideredWhenStandardizing=3)
    hints = ([[0.0], [0.1], [0.2]], [[2.0], [2.0], [2.0]], [1e-3, 2e-3, 3e-3])
    inside = CrKRPlusPlus(UnitSettings(**common), seed=0)
    inside.train_hints(*hints)
    assert inside.pool.count == 3 and inside.n_samples == 3
    r = inside.train([0.1], [0.0], 0.5)  # z = (0.5 - 0.002) / 0.001: č = e^498 > 10
    assert (r.accepted, r.reason) == (False, "maximumCostStandardized")
    outside = CrKRPlusPlus(UnitSettings(**common, hintsInStandardizePool=False), seed=0)
    outside.train_hints(*hints)
    assert outside.pool.count == 0 and outside.n_samples == 3
    np.testing.assert_allclose(outside.mean([[0.1]]), inside.mean([[0.1]]))
    r = outside.train([0.1], [0.0], 0.5)
    assert (r.accepted, r.standardized) == (True, False) and outside.pool.count == 1
    with pytest.raises(SettingsError, match="hintsInStandardizePool"):
        UnitSettings(hintsInStandardizePool="no")


def test_zero_variance_multiplier_gives_a_deterministic_unit():
    st = UnitSettings(varianceMultiplier=0.0, kernelStdDev=0.5)
    a, b = CrKRPlusPlus(st, seed=1), CrKRPlusPlus(st, seed=2)
    for x in np.linspace(-1, 1, 15):
        ra, rb = a.sample([x]), b.sample([x])
        np.testing.assert_array_equal(ra, rb)
        np.testing.assert_array_equal(ra, a.round_mean([x])[0])
        a.train([x], ra + 0.3, 0.5)
        b.train([x], rb + 0.3, 0.5)
    np.testing.assert_array_equal(a.variance([[0.0]]), 0.0)


def test_sample_many_is_consecutive_samples():
    st = UnitSettings(numberStateVariables=2, numberMetaParameters=3)
    a, b = CrKRPlusPlus(st, seed=9), CrKRPlusPlus(st, seed=9)
    Q = np.random.default_rng(0).uniform(-1, 1, (4, 2))
    np.testing.assert_array_equal(a.sample_many(Q), np.stack([b.sample(q) for q in Q]))


def _drive(unit, rng, n):
    out = []
    for _ in range(n):
        s = rng.uniform(-1, 1, 3)
        res = unit.sample(s)
        out.append(res)
        cost = float(np.sum((unit.accumulated_mean(s)[0] + res - np.sin(3 * s[0])) ** 2)) + 1e-3
        unit.train(s, res, cost)
    return np.array(out)


@pytest.mark.parametrize("cls", [CrKRPlusPlus, CrKR])
def test_saved_unit_continues_bit_identically(tmp_path, cls):
    st = UnitSettings(numberStateVariables=3, numberMetaParameters=2, kernelStdDev=0.6, rolloutsPerRun=40,
                      standardizePoolSize=30, numberTryoutsConsideredWhenStandardizing=5, agingFactor=1e-3,
                      minimumVariance=1e-4, maximumCost=3.0)
    reference = cls(st, seed=3)
    rng_ref = np.random.default_rng(1)
    _drive(reference, rng_ref, 97)  # mid-round: 2 rounds closed, an open one, a full pool
    path = reference.save(tmp_path / "unit.npz")
    loaded = cls.load(path)
    rng_copy = np.random.Generator(np.random.PCG64())
    rng_copy.bit_generator.state = rng_ref.bit_generator.state
    np.testing.assert_array_equal(_drive(loaded, rng_copy, 60), _drive(reference, rng_ref, 60))
    Q = np.random.default_rng(5).uniform(-1, 1, (6, 3))
    np.testing.assert_array_equal(loaded.mean(Q), reference.mean(Q))
    np.testing.assert_array_equal(loaded.variance(Q), reference.variance(Q))
    assert (loaded.n_samples, loaded.n_rollouts) == (reference.n_samples, reference.n_rollouts)


def test_state_of_another_version_is_refused():
    arrays, meta = CrKRPlusPlus(UnitSettings(), seed=0).state_dict()
    meta["version"] = 99
    with pytest.raises(StoredFileError, match="version 99"):
        CrKRPlusPlus.from_state_dict(arrays, meta)


def test_settings_take_thesis_names_and_refuse_unknown_ones():
    st = UnitSettings(**{"lambda": 150, "agingFactor": "2.5e-5", "maximumCost": "inf"})
    assert st.lambda_ == 150 and st.aging_factor == 2.5e-5 and math.isinf(st.maximum_cost)
    assert UnitSettings(**st.camel()) == st
    with pytest.raises(SettingsError, match="kernelStdDeviation: unknown setting"):
        UnitSettings(kernelStdDeviation=1.0)
    with pytest.raises(SettingsError, match="lambda"):
        UnitSettings(**{"lambda": -1})
    with pytest.raises(SettingsError, match="rolloutsPerRun"):
        UnitSettings(rolloutsPerRun=0)


def test_a_settings_error_names_each_bad_key_in_its_problems():
    """The compiler places each problem by its key; it must not have to parse the message."""
    with pytest.raises(SettingsError) as bad_keys:
        UnitSettings(**{"lambda": -1}, kernelStd=0.3, rolloutsPerRun=0, hintsInStandardizePool="no")
    problems = dict(bad_keys.value.problems)
    assert set(problems) == {"lambda", "kernelStd", "rolloutsPerRun", "hintsInStandardizePool"}
    assert problems["kernelStd"] == UNKNOWN_SETTING
    assert problems["hintsInStandardizePool"] == "must be true or false, got 'no'"
    with pytest.raises(SettingsError) as whole:  # a problem of the settings as a whole: no key
        UnitSettings(standardizePoolSize=3)
    assert whole.value.problems == ((None, "standardizePoolSize (3) must be 0 or at least "
                                           "numberTryoutsConsideredWhenStandardizing (9)"),)
    assert str(whole.value).startswith("Value error, standardizePoolSize (3)")  # the message as it was
    assert pickle.loads(pickle.dumps(whole.value)).problems == whole.value.problems  # across processes


def test_typed_settings_refuse_what_the_keyword_constructor_coerces():
    """A structure file's values are typed by YAML: an int is a number, a string or a boolean is not."""
    given = {"lambda": 150, "maximumCost": "inf", "rolloutsPerRun": 20, "minStateValues": [0],
             "maxStateValues": [1]}
    assert UnitSettings.typed(**given) == UnitSettings(**given)
    assert type(UnitSettings.typed(**given)) is UnitSettings
    with pytest.raises(SettingsError) as wrong:
        UnitSettings.typed(**{"lambda": "150", "agingFactor": False, "rolloutsPerRun": 20.0})
    assert dict(wrong.value.problems) == {
        "lambda": "must be a number, got '150'",
        "agingFactor": "must be a number, got false: YAML reads yes/no/on/off/true/false as booleans; write a number",
        "rolloutsPerRun": "must be an integer, got 20.0"}


def test_a_round_that_cannot_be_held_in_memory_and_a_kernel_whose_square_underflows_are_refused():
    with pytest.raises(SettingsError, match=r"rolloutsPerRun: 1000000000000 rollouts .* do not fit in memory"):
        UnitSettings(rolloutsPerRun=10**12)  # a 7.3 TiB round, refused before it is allocated
    with pytest.raises(SettingsError, match="kernelStdDev: 1e-300 is so small that its square underflows"):
        UnitSettings(kernelStdDev=1e-300)  # its square is 0: the kernel divided by zero
    assert UnitSettings(rolloutsPerRun=10_000).rollouts_per_run == 10_000
    unit = CrKRPlusPlus(UnitSettings(kernelStdDev=1e-150), seed=0)
    unit.train([0.0], unit.sample([0.0]), 1.0)
    assert np.isfinite(unit.mean([[0.0], [1.0]])).all()


@pytest.mark.parametrize("state, residual, cost, message", [
    ([[0.0, 1.0]], [0.0], 1.0, "1 value"),
    ([0.0, 1.0], [0.0], 1.0, "train takes one state, got 2"),
    ([np.nan], [0.0], 1.0, "NaN"),
    ([0.0], [np.inf], 1.0, "residual contains NaN"),
    ([0.0], [0.0, 1.0], 1.0, "residual must have 1"),
    ([0.0], [0.0], float("nan"), "rollout 1 must be finite and positive"),
    ([0.0], [0.0], 0.0, "finite and positive"),
    ([0.0], [0.0], -2.0, "finite and positive"),
    ([0.0], [0.0], "cheap", "must be a number"),
])
def test_bad_input_is_refused_clearly(state, residual, cost, message):
    unit = CrKRPlusPlus(UnitSettings(), seed=0)
    with pytest.raises(InputError, match=message):
        unit.train(state, residual, cost)
    assert unit.n_rollouts == 0 and unit.n_samples == 0


def test_draw_state_stays_in_the_box():
    st = UnitSettings(numberStateVariables=2, minStateValues=(-1, 2), maxStateValues=(0, 3))
    draws = np.array([CrKRPlusPlus(st, seed=i).draw_state() for i in range(50)])
    assert (draws[:, 0] >= -1).all() and (draws[:, 0] <= 0).all() and (draws[:, 1] >= 2).all()
    with pytest.raises(SettingsError, match="2 values each"):
        UnitSettings(numberStateVariables=2, minStateValues=(0,), maxStateValues=(1,))


def test_repeated_states_with_tiny_costs_stay_finite():
    unit = CrKRPlusPlus(UnitSettings(**{"lambda": 1e-6}), seed=0)
    with pytest.warns(RuntimeWarning, match="pivot was raised"):
        for _ in range(10):
            unit.train([0.5], [1.0], 1e-9)
    assert np.isfinite(unit.mean([[0.5]])).all() and np.isfinite(unit.variance([[0.5]])).all()
