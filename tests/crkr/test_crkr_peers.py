"""C-REPS and C-CMA-ES against independent computations: the REPS dual and its gradient, the
weighted maximum-likelihood updates, CMA-ES's update equations, features, saved state."""

import numpy as np
import pytest
from scipy.optimize import approx_fprime, minimize

from f3l_cli.crkr import CCmaEs, CCmaEsSettings, CReps, CRepsSettings, unit_from_state_dict
from f3l_cli.crkr.ccmaes import Strategy
from f3l_cli.crkr.creps import dual, reps_weights
from f3l_cli.crkr.features import feature_map
from f3l_cli.crkr.linear_gaussian import weighted_ridge
from f3l_cli.errors import InputError, SettingsError


def _problem(rng, n=40, k=3):
    S = rng.uniform(-1, 1, (n, 2))
    Psi = np.column_stack([np.ones(n), S, S[:, :1] ** 2][:k + 1])[:, :k]
    R = -np.sum((S - 0.3) ** 2, axis=1) + 0.1 * rng.standard_normal(n)
    return S, Psi, R


def test_dual_gradient_matches_finite_differences():
    rng = np.random.default_rng(0)
    _, Psi, R = _problem(rng)
    for x in ([0.7, 0.1, -0.3, 0.2], [0.05, 1.0, 0.5, -2.0], [5.0, 0.0, 0.0, 0.0]):
        x = np.array(x)
        g, grad = dual(x, R, Psi, 0.5)
        numeric = approx_fprime(x, lambda y: dual(y, R, Psi, 0.5)[0], 1e-7)
        np.testing.assert_allclose(grad, numeric, rtol=1e-4, atol=1e-6)


def test_reps_weights_solve_the_primal_found_by_brute_force():
    """max Σ p R s.t. KL(p‖uniform) ≤ ε, Σ p ψ = ψ̂, solved over the simplex (p = softmax(a)) by SLSQP."""
    rng = np.random.default_rng(1)
    _, Psi, R = _problem(rng, n=25)
    eps = 0.4
    p = reps_weights(R, Psi, eps)
    n = len(R)

    def q(a):
        e = np.exp(a - a.max())
        return e / e.sum()

    cons = [{"type": "eq", "fun": lambda a: q(a) @ Psi - Psi.mean(axis=0)},
            {"type": "ineq", "fun": lambda a: eps - np.sum(q(a) * np.log(n * q(a)))}]
    a = minimize(lambda a: -q(a) @ R, np.zeros(n), constraints=cons, method="SLSQP",
                 options={"ftol": 1e-14, "maxiter": 1000}).x
    brute = q(a)
    np.testing.assert_allclose(p, brute, atol=2e-4)
    assert np.sum(p * np.log(n * p)) == pytest.approx(eps, abs=1e-4)  # the bound is active
    np.testing.assert_allclose(p @ Psi, Psi.mean(axis=0), atol=1e-6)  # contexts as observed


def test_reps_weights_ignore_affine_reward_changes_and_equal_rewards():
    rng = np.random.default_rng(2)
    _, Psi, R = _problem(rng)
    np.testing.assert_allclose(reps_weights(R, Psi, 0.5), reps_weights(3.0 * R - 7.0, Psi, 0.5), atol=1e-6)
    np.testing.assert_array_equal(reps_weights(np.full(10, 2.0), Psi[:10], 0.5), np.full(10, 0.1))


def test_weighted_ridge_is_the_closed_form():
    rng = np.random.default_rng(3)
    Phi, Y, w = rng.standard_normal((30, 4)), rng.standard_normal((30, 2)), rng.uniform(0, 1, 30)
    prior = rng.standard_normal((4, 2))
    wn = w / w.sum()
    for ridge, pr in ((0.0, None), (0.1, None), (0.1, prior)):
        A = Phi.T @ (wn[:, None] * Phi) + ridge * np.eye(4)
        b = Phi.T @ (wn[:, None] * Y) + (0 if pr is None else ridge * pr)
        np.testing.assert_allclose(weighted_ridge(Phi, Y, w, ridge, pr), np.linalg.solve(A, b), rtol=1e-9, atol=1e-12)


def test_features_span_what_they_claim():
    basis, C = feature_map("quadratic", 2, [0, -1], [4, 1])
    X = np.array([[2.0, 0.0], [4.0, 1.0], [0.0, -0.5]])
    Z = np.column_stack([(X[:, 0] - 2) / 2, X[:, 1]])
    expected = np.column_stack([np.ones(3), Z[:, 0], Z[:, 1], Z[:, 0] ** 2, Z[:, 0] * Z[:, 1], Z[:, 1] ** 2])
    np.testing.assert_allclose(basis.gram(X, C), expected)
    rbf, R = feature_map("rbf", 2, [0, 5], [1, 5], rbf_centres=5)  # second state pinned: no centres of its own
    F = rbf.gram(np.array([[0.25, 5.0], [0.6, 5.0], [1e3, 5.0]]), R)
    assert F.shape == (3, 5)
    np.testing.assert_allclose(F.sum(axis=1), 1.0)
    assert F[0].argmax() == 1 and F[2].argmax() == 4  # far away: the nearest centre, no NaN
    with pytest.raises(SettingsError, match="box"):
        feature_map("rbf", 1, None, None)


def _settings(cls, **kw):
    return cls(numberStateVariables=2, numberMetaParameters=3, minStateValues=[-1, -1], maxStateValues=[1, 1],
               features="linear", **kw)


def _drive(unit, n, rng):
    target = np.array([[0.5, -1.0, 0.2], [0.3, 0.0, -0.4]])
    for _ in range(n):
        s = rng.uniform(-1, 1, 2)
        r = unit.sample(s)
        unit.train(s, r, 1e-3 + float(np.sum((unit.accumulated_mean(s)[0] + r - s @ target - 0.1) ** 2)))
    return target


def test_creps_update_is_the_weighted_maximum_likelihood_fit():
    u = CReps(_settings(CRepsSettings, windowSize=30, updateEvery=30, epsilon=0.5, ridge=0.0), seed=0)
    _drive(u, 29, np.random.default_rng(0))
    S, T, C = u.window()
    s = np.array([0.1, 0.2])
    r = u.sample(s)
    assert u.train(s, r, 0.5).round_closed
    S, T, C = np.vstack([S, s]), np.vstack([T, r]), np.append(C, 0.5)
    Phi = np.column_stack([np.ones(30), S])
    p = reps_weights(-C, Phi, 0.5)
    W = np.linalg.solve(Phi.T @ (p[:, None] * Phi), Phi.T @ (p[:, None] * T))
    E = T - Phi @ W
    np.testing.assert_allclose(u.W, W, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(u.cov, sum(pi * np.outer(e, e) for pi, e in zip(p, E)) / (1 - p @ p), rtol=1e-8)


@pytest.mark.parametrize("cls,settings", [(CReps, CRepsSettings), (CCmaEs, CCmaEsSettings)])
def test_peers_learn_a_linear_contextual_optimum(cls, settings):
    unit = cls(_settings(settings), seed=1)
    target = _drive(unit, 2500, np.random.default_rng(1))
    S = np.random.default_rng(2).uniform(-1, 1, (20, 2))
    err = np.abs(unit.mean(S) - (S @ target + 0.1)).mean()
    assert err < 0.02, err


def test_ccmaes_generation_follows_the_cma_equations():
    st = _settings(CCmaEsSettings, populationSize=12, ridge=0.0)
    u = CCmaEs(st, seed=3)
    rng = np.random.default_rng(3)
    _drive(u, 12, rng)  # one generation: the start is W = 0, σ = 1, C = I, paths 0
    ref = CCmaEs(st, seed=3)
    S, T, costs = [], [], []
    rng = np.random.default_rng(3)
    target = np.array([[0.5, -1.0, 0.2], [0.3, 0.0, -0.4]])
    for _ in range(12):
        s = rng.uniform(-1, 1, 2)
        r = ref.sample(s)
        S.append(s), T.append(r), costs.append(1e-3 + float(np.sum((r - s @ target - 0.1) ** 2)))
    S, T, costs = map(np.array, (S, T, costs))
    Phi = np.column_stack([np.ones(12), S])
    beta = np.linalg.lstsq(Phi, costs, rcond=None)[0]
    order = np.argsort(costs - Phi @ beta)
    cma = Strategy.of(3, 12)
    w = np.zeros(12)
    w[order[:6]] = cma.weights
    W = np.linalg.solve(Phi.T @ (w[:, None] * Phi), Phi.T @ (w[:, None] * T))
    delta = Phi.mean(axis=0) @ W
    p_sigma = np.sqrt(cma.c_sigma * (2 - cma.c_sigma) * cma.mu_eff) * delta  # C = I: C^-1/2 Δ = Δ
    h = np.linalg.norm(p_sigma) / np.sqrt(1 - (1 - cma.c_sigma) ** 2) < (1.4 + 2 / 4) * cma.chi_n
    p_c = h * np.sqrt(cma.c_c * (2 - cma.c_c) * cma.mu_eff) * delta
    C = ((1 - cma.c_1 - cma.c_mu + (1 - h) * cma.c_1 * cma.c_c * (2 - cma.c_c)) * np.eye(3)
         + cma.c_1 * np.outer(p_c, p_c) + cma.c_mu * sum(wi * np.outer(t, t) for wi, t in zip(w, T)))
    np.testing.assert_allclose(u.W, W, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(u.p_sigma, p_sigma, rtol=1e-8)
    np.testing.assert_allclose(u.C, C, rtol=1e-8)
    assert u.sigma == pytest.approx(np.exp(cma.c_sigma / cma.d_sigma * (np.linalg.norm(p_sigma) / cma.chi_n - 1)))
    assert cma.weights.sum() == pytest.approx(1) and np.all(np.diff(cma.weights) < 0)


@pytest.mark.parametrize("cls,settings,kw", [(CReps, CRepsSettings, {"windowSize": 40, "updateEvery": 15}),
                                             (CCmaEs, CCmaEsSettings, {"populationSize": 14})])
def test_saved_peers_continue_bit_identically(tmp_path, cls, settings, kw):
    a = cls(_settings(settings, **kw), seed=5)
    _drive(a, 57, np.random.default_rng(5))  # mid-window / mid-generation, after several updates
    a.save(tmp_path / "u.npz")
    b = cls.load(tmp_path / "u.npz")
    c = unit_from_state_dict(*a.state_dict())
    rng_a, rng_b, rng_c = (np.random.default_rng(9) for _ in range(3))
    _drive(a, 40, rng_a), _drive(b, 40, rng_b), _drive(c, 40, rng_c)
    S = np.random.default_rng(1).uniform(-1, 1, (7, 2))
    assert a.n_updates > 3
    for got in (b, c):
        np.testing.assert_array_equal(got.mean(S), a.mean(S))
    draws = [u.sample_many(S) for u in (a, b, c)]
    np.testing.assert_array_equal(draws[1], draws[0])
    np.testing.assert_array_equal(draws[2], draws[0])


def test_learning_from_a_baseline_adds_a_correction_and_hands_the_rest_on():
    a = CReps(_settings(CRepsSettings, windowSize=40, updateEvery=20), seed=0)
    _drive(a, 60, np.random.default_rng(0))
    base = a.baseline()
    b = CCmaEs(_settings(CCmaEsSettings), seed=1, baseline=base)
    S = np.random.default_rng(4).uniform(-1, 1, (5, 2))
    np.testing.assert_array_equal(b.accumulated_mean(S), base.mean(S))
    np.testing.assert_array_equal(b.mean(S), base.mean(S))  # nothing learned yet: the start
    assert b.baseline().n_samples == 60 and len(b.baseline().expansions) == 1


def test_bad_input_and_settings_are_refused():
    u = CReps(_settings(CRepsSettings), seed=0)
    with pytest.raises(InputError, match="2 value"):
        u.sample([0.1, 0.2, 0.3])
    with pytest.raises(InputError, match="finite and positive"):
        u.train([0.0, 0.0], [0.0, 0.0, 0.0], float("nan"))
    with pytest.raises(InputError, match="NaN"):
        u.train([0.0, np.inf], [0.0, 0.0, 0.0], 1.0)
    with pytest.raises(SettingsError, match="epsilon"):
        CRepsSettings(epsilon=0)
    with pytest.raises(SettingsError, match="windowSize"):
        CRepsSettings(windowSize="10")
    with pytest.raises(SettingsError) as bad_keys:
        CRepsSettings(epsilom=0.5, windowSize=1, features="cubic")
    assert {key for key, _ in bad_keys.value.problems} == {"epsilom", "windowSize", "features"}
    with pytest.raises(SettingsError, match="rbf features need the state box"):
        CCmaEsSettings(features="rbf")
    with pytest.raises(InputError, match="ccmaes unit, not creps"):
        CReps.from_state_dict(*CCmaEs(_settings(CCmaEsSettings), seed=0).state_dict())


def test_creps_drives_a_small_contextual_sphere_to_a_tiny_regret():
    """θ ∈ R², s ∈ [1, 2]²: the sphere on θ₀ + θ + G s, linear optimum; regret ~1e-12 after 3000."""
    rng = np.random.default_rng(5)
    G, theta0 = rng.standard_normal((2, 2)), rng.standard_normal(2)
    st = CRepsSettings(numberStateVariables=2, numberMetaParameters=2, minStateValues=[1, 1], maxStateValues=[2, 2],
                       features="linear", valueFeatures="quadratic", windowSize=200, updateEvery=50, epsilon=0.5)
    u = CReps(st, seed=1)
    states = np.random.default_rng(0)
    for _ in range(3000):
        s = states.uniform(1, 2, 2)
        r = u.sample(s)
        u.train(s, r, float(np.sum((theta0 + r + G @ s) ** 2)))
    S = np.random.default_rng(3).uniform(1, 2, (50, 2))
    assert np.mean(np.sum((theta0 + u.mean(S) + S @ G.T) ** 2, axis=1)) < 1e-9
