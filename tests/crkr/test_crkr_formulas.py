"""CrKR and CrKR++ against direct computations of the formulas in shared/spec/crkr.md."""

import numpy as np
import pytest

from f3l_cli.crkr import Baseline, CrKR, CrKRPlusPlus, UnitSettings


def gauss(A, B, sd, M=1.0):
    d2 = ((A[:, None, :] - B[None, :, :]) ** 2).sum(-1)
    return M * np.exp(-d2 / (2 * sd**2))


def regression(S, G, c, lam, sd, M=1.0):
    """(K(S) + λ diag(c))⁻¹ Γ by a dense solve: the independent reference."""
    return np.linalg.solve(gauss(S, S, sd, M) + lam * np.diag(c), G)


def star_variance(Q, S, c, lam, sd, M=1.0):
    Kq = gauss(S, Q, sd, M)
    return M - np.einsum("ij,ij->j", Kq, np.linalg.solve(gauss(S, S, sd, M) + lam * np.diag(c), Kq))


@pytest.fixture
def data():
    rng = np.random.default_rng(7)
    n = 45
    return rng.uniform(-1, 1, (n, 2)), rng.normal(size=(n, 3)), rng.uniform(0.05, 3.0, n), rng.uniform(-1.2, 1.2, (9, 2))


def settings(**kw):
    base = dict(numberStateVariables=2, numberMetaParameters=3, kernelStdDev=0.35, kernelMultiplier=1.3)
    base.update(kw)
    return UnitSettings(**{"lambda": 0.7, **base})


@pytest.mark.parametrize("naive", [False, True])
def test_exact_crkr_matches_direct_formulas(data, naive):
    S, G, c, Q = data
    unit = CrKR(settings(), seed=0, naive=naive)
    for s, g, ci in zip(S, G, c):
        unit.train(s, g, ci)
    ref_mean = gauss(Q, S, 0.35, 1.3) @ regression(S, G, c, 0.7, 0.35, 1.3)
    np.testing.assert_allclose(unit.mean(Q), ref_mean, rtol=0, atol=1e-10)
    np.testing.assert_allclose(unit.variance(Q), star_variance(Q, S, c, 0.7, 0.35, 1.3), rtol=0, atol=1e-10)
    assert unit.n_samples == len(S) == unit.n_rollouts


def test_exact_crkr_grows_past_its_initial_capacity():
    rng = np.random.default_rng(3)
    S, G, c = rng.uniform(-3, 3, (150, 1)), rng.normal(size=(150, 1)), rng.uniform(0.1, 1, 150)
    unit = CrKR(UnitSettings(kernelStdDev=0.5), seed=0)
    for s, g, ci in zip(S, G, c):
        unit.train(s, g, ci)
    Q = np.linspace(-3, 3, 7)[:, None]
    np.testing.assert_allclose(unit.mean(Q), gauss(Q, S, 0.5) @ regression(S, G, c, 1.0, 0.5), atol=1e-9)


def test_incremental_and_naive_draw_the_same(data):
    S, _, c, _ = data
    fast, slow = CrKR(settings(), seed=5), CrKR(settings(), seed=5, naive=True)
    for s, ci in zip(S, c):
        a, b = fast.sample(s), slow.sample(s)
        np.testing.assert_allclose(a, b, atol=1e-10)
        fast.train(s, a, ci)
        slow.train(s, a, ci)


def test_crkrpp_without_split_equals_crkr(data):
    S, G, c, Q = data
    exact, plus = CrKR(settings(), seed=1), CrKRPlusPlus(settings(rolloutsPerRun=1000), seed=1)
    for s, g, ci in zip(S, G, c):
        np.testing.assert_allclose(exact.sample(s), plus.sample(s), atol=1e-12)
        exact.train(s, g, ci)
        plus.train(s, g, ci)
    np.testing.assert_allclose(plus.mean(Q), exact.mean(Q), atol=1e-12)
    np.testing.assert_allclose(plus.variance(Q), exact.variance(Q), atol=1e-12)
    np.testing.assert_array_equal(plus.accumulated_mean(Q), 0.0)


def test_splits_accumulate_per_round_regressions_and_variance_follows_last_round(data):
    S, G, c, Q = data
    r, V, a, floor = 20, 2.5, 0.01, 1e-4
    unit = CrKRPlusPlus(settings(rolloutsPerRun=r, varianceMultiplier=V, agingFactor=a, minimumVariance=floor), seed=0)
    for s, g, ci in zip(S, G, c):
        unit.train(s, g, ci)
    # two rounds closed (0..19, 20..39), five samples in the open round
    acc = sum(gauss(Q, S[i:i + r], 0.35, 1.3) @ regression(S[i:i + r], G[i:i + r], c[i:i + r], 0.7, 0.35, 1.3)
              for i in (0, r))
    np.testing.assert_allclose(unit.accumulated_mean(Q), acc, atol=1e-10)
    open_round = gauss(Q, S[2 * r:], 0.35, 1.3) @ regression(S[2 * r:], G[2 * r:], c[2 * r:], 0.7, 0.35, 1.3)
    np.testing.assert_allclose(unit.round_mean(Q), open_round, atol=1e-10)
    np.testing.assert_allclose(unit.mean(Q), acc + open_round, atol=1e-10)
    star = star_variance(Q, S[r:2 * r], c[r:2 * r], 0.7, 0.35, 1.3)  # the last finished round
    expected = np.maximum(floor, V * star * np.exp(-a * len(S) * (1.3 - star)))
    np.testing.assert_allclose(unit.variance(Q), expected, atol=1e-10)


def test_first_round_variance_uses_raw_costs_when_standardizing():
    """With standardization the mean learns from c_mean, the first-round variance from c_abs."""
    rng = np.random.default_rng(11)
    st = UnitSettings(kernelStdDev=0.5, rolloutsPerRun=500, standardizePoolSize=10,
                      numberTryoutsConsideredWhenStandardizing=4, lambdaForStandardizedCosts=3.0)
    unit = CrKRPlusPlus(st, seed=0)
    S, G, c = rng.uniform(-1, 1, (40, 1)), rng.normal(size=(40, 1)), rng.uniform(0.5, 2.0, 40)
    c_mean = []
    for s, g, ci in zip(S, G, c):
        c_mean.append(unit.train(s, g, ci).cost_used)
    c_mean = np.array(c_mean)
    assert not np.allclose(c_mean, c)  # standardization did act
    Q = np.linspace(-1, 1, 5)[:, None]
    np.testing.assert_allclose(unit.mean(Q), gauss(Q, S, 0.5) @ regression(S, G, c_mean, 1.0, 0.5), atol=1e-10)
    np.testing.assert_allclose(unit.variance(Q), star_variance(Q, S, c, 1.0, 0.5), atol=1e-10)


def test_baseline_continues_its_primitive_and_last_round():
    rng = np.random.default_rng(2)
    st = UnitSettings(kernelStdDev=0.4, rolloutsPerRun=10)
    first = CrKRPlusPlus(st, seed=0)
    for s in rng.uniform(-1, 1, (25, 1)):
        first.train(s, rng.normal(size=1), rng.uniform(0.1, 1))
    b = first.baseline()  # closes the 5-sample open round
    Q = np.linspace(-1, 1, 9)[:, None]
    wider = UnitSettings(kernelStdDev=0.6, rolloutsPerRun=10)
    second = CrKRPlusPlus(wider, seed=1, baseline=b)
    np.testing.assert_allclose(second.mean(Q), b.mean(Q), atol=1e-12)
    np.testing.assert_allclose(second.mean(Q), first.mean(Q), atol=1e-12)
    assert second.n_samples == 25
    # the variance comes from the baseline's last round, refactorised with the new kernel
    star = star_variance(Q, b.last_states, b.last_costs, 1.0, 0.6)
    np.testing.assert_allclose(second.variance(Q), star, atol=1e-10)
    merged = Baseline(b.expansions + b.expansions)
    np.testing.assert_allclose(merged.mean(Q), 2 * b.mean(Q), atol=1e-12)
