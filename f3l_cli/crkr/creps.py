"""C-REPS: contextual relative entropy policy search, model-free and episodic.

Kupcsik et al., "Model-based contextual policy search for data-efficient generalization of robot
skills" (AIJ 2017), its model-free episodic form; Peters, Mülling and Altün, "Relative entropy
policy search" (AAAI 2010) for REPS. Written from the papers.

Every ``updateEvery`` samples, over the last ``windowSize`` samples (s_i, θ_i, R_i = −c_i):

1. the new sample distribution p maximises E_p[R] subject to KL(p ‖ q) ≤ ε (q: the samples as
   drawn) and to matching the observed mean context features, E_p[ψ(s)] = ψ̂. Its solution is
   p_i ∝ exp((R_i − vᵀψ(s_i)) / η), where (η, v) minimise the dual

       g(η, v) = η ε + vᵀψ̂ + η log (1/N) Σ_i exp((R_i − vᵀψ(s_i)) / η),

   minimised with L-BFGS-B and the analytic gradient (:func:`dual`), η > 0;
2. the policy N(Wᵀφ(s), Σ) is refitted by weighted maximum likelihood with weights p:
   W by weighted (ridge) least squares, Σ = Σ_i p_i e_i e_iᵀ / (1 − Σ_i p_i²), e_i the
   residuals, the unbiased weighted covariance.

Rewards are standardised before the dual: the weights do not change (a shift cancels in the
normalisation, a scale is absorbed by η), the optimiser's conditioning does. If every reward in
the window is equal the weights are uniform.
"""

from __future__ import annotations

import math
import warnings
from typing import Any

import numpy as np
from pydantic import Field

from f3l_cli.crkr.linear_gaussian import LinearGaussianUnit, PeerSettings, weighted_ridge

ETA_MIN = 1e-10  # η's lower bound: p stays a softmax with a finite temperature
GTOL = 1e-9  # the dual's gradient at the solution: KL and context-feature errors of this order
RANK_TOL = 1e-10  # feature directions with a smaller singular value (relative) are constant
JITTER = 1e-12  # relative diagonal jitter if a fitted Σ is not numerically positive definite


class CRepsSettings(PeerSettings):
    """C-REPS settings; the shared ones (features, initialStdDev, ridge) are in PeerSettings."""

    epsilon: float = Field(0.5, gt=0, allow_inf_nan=False, description="ε, the bound on KL(p ‖ q) per "
                           "update: larger moves the policy faster and shrinks Σ sooner.")
    window_size: int = Field(2000, alias="windowSize", ge=2, description="N: the update uses the last N samples "
                             "(a policy with many features needs many: 500 lost to 2000 on every benchmark).")
    update_every: int = Field(100, alias="updateEvery", ge=1, description="K: an update every K samples.")


def dual(x: np.ndarray, R: np.ndarray, Psi: np.ndarray, epsilon: float) -> tuple[float, np.ndarray]:
    """The REPS dual g(η, v) and its gradient at x = (η, v), stable for small η (log-sum-exp)."""
    eta, v = x[0], x[1:]
    delta = (R - Psi @ v) / eta
    top = delta.max()
    z = np.exp(delta - top)
    total = z.sum()
    p = z / total
    log_mean = top + math.log(total / len(R))
    g = eta * epsilon + v @ Psi.mean(axis=0) + eta * log_mean
    grad_eta = epsilon + log_mean - p @ delta
    grad_v = Psi.mean(axis=0) - p @ Psi
    return g, np.concatenate([[grad_eta], grad_v])


def whitened(Psi: np.ndarray) -> np.ndarray:
    """Centred features with orthonormal columns (√N U of the SVD), null directions dropped.

    Matching E_p[Aψ + b] is matching E_p[ψ] for any invertible A, so the dual's weights are the
    same; at the start (p uniform, η = 1) the v-block of its Hessian, Cov_p(ψ)/η, is then the
    identity: L-BFGS needs tens of iterations instead of hundreds on correlated RBF features.
    """
    U, sv, _ = np.linalg.svd(Psi - Psi.mean(axis=0), full_matrices=False)
    keep = sv > RANK_TOL * sv[0] if sv.size and sv[0] > 0 else np.zeros(sv.shape, bool)
    return U[:, keep] * math.sqrt(Psi.shape[0])


def reps_weights(R: np.ndarray, Psi: np.ndarray, epsilon: float) -> np.ndarray:
    """The sample weights p (summing to 1) of one C-REPS update."""
    spread = R.std()
    if not spread > 0:
        return np.full(len(R), 1.0 / len(R))
    Rs = (R - R.mean()) / spread
    Pw = whitened(Psi)
    x0 = np.concatenate([[1.0], np.zeros(Pw.shape[1])])
    bounds = [(ETA_MIN, None)] + [(None, None)] * Pw.shape[1]
    from scipy.optimize import minimize  # imported when a C-REPS unit first updates (~0.1 s)
    x = minimize(dual, x0, args=(Rs, Pw, epsilon), jac=True, method="L-BFGS-B", bounds=bounds,
                 options={"gtol": GTOL, "ftol": 0.0}).x
    delta = (Rs - Pw @ x[1:]) / x[0]
    p = np.exp(delta - delta.max())
    return p / p.sum()


class CReps(LinearGaussianUnit):
    """A C-REPS unit: ask it for a residual with ``sample``, tell it the cost with ``train``."""

    kind = "creps"
    settings_class = CRepsSettings

    def _start_policy(self) -> None:
        st, (d, g) = self.settings, self.dims
        n = st.window_size
        self.cov = st.initial_std_dev ** 2 * np.eye(g)
        self._S, self._T, self._C = np.zeros((n, d)), np.zeros((n, g)), np.zeros(n)
        self._count = self._head = 0  # samples held; next slot of the ring
        self._since = 0  # samples since the last update
        self._warned = False
        self._factorise()

    def window(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The samples held, oldest first: states, residuals, costs."""
        n = self.settings.window_size
        idx = np.arange(self._count) if self._count < n else (self._head + np.arange(n)) % n
        return self._S[idx], self._T[idx], self._C[idx]

    def _learn(self, s, residual, cost) -> bool:
        i = self._head
        self._S[i], self._T[i], self._C[i] = s, residual, cost
        self._head = (i + 1) % self.settings.window_size
        self._count = min(self._count + 1, self.settings.window_size)
        self._since += 1
        if self._since < self.settings.update_every:
            return False
        self._since = 0
        self._update()
        return True

    def _update(self) -> None:
        st = self.settings
        S, T, C = self.window()
        p = reps_weights(-C, self.value_basis.gram(S, self.value_centres), st.epsilon)
        Phi = self.features(S)
        self.W = weighted_ridge(Phi, T, p, st.ridge, self.W)
        E = T - Phi @ self.W
        self.cov = (E * p[:, None]).T @ E / max(1.0 - p @ p, np.finfo(float).eps)
        self._factorise()

    def _factorise(self) -> None:
        try:
            self.factor = np.linalg.cholesky(self.cov)
        except np.linalg.LinAlgError:
            if not self._warned:
                self._warned = True
                warnings.warn("C-REPS: the fitted covariance is not positive definite (too few effective "
                              f"samples); a jitter of {JITTER:g}·trace/g was added (reported once per unit)",
                              RuntimeWarning, stacklevel=4)
            g = self.dims[1]
            self.cov = self.cov + JITTER * max(np.trace(self.cov) / g, np.finfo(float).tiny) * np.eye(g)
            self.factor = np.linalg.cholesky(self.cov)

    def _extra_state(self) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        S, T, C = self.window()
        return ({"cov": self.cov.copy(), "window_states": S, "window_residuals": T, "window_costs": C},
                {"since_update": self._since, "warned": self._warned})

    def _restore_extra(self, arrays, meta) -> None:
        S = arrays["window_states"]
        m = S.shape[0]
        self._S[:m], self._T[:m], self._C[:m] = S, arrays["window_residuals"], arrays["window_costs"]
        self._count, self._head = m, m % self.settings.window_size
        self._since, self._warned = meta["since_update"], meta["warned"]
        self.cov = arrays["cov"].copy()
        self._factorise()
