"""C-CMA-ES: contextual covariance matrix adaptation evolution strategies.

Abdolmaleki, Price, Lau, Reis and Neumann, "Contextual covariance matrix adaptation evolutionary
strategies" (IJCAI 2017), written from the paper. The policy is N(Wᵀφ(s), σ²C); CMA-ES's
updates, with the mean made contextual. After each generation of N samples (s_k, θ_k, c_k):

1. a baseline of the cost over the contexts, V(s) = βᵀψ(s), by (ridge) least squares; the
   advantage of a sample is c_k − V(s_k), so samples are ranked against what their own context
   allows, not against easier contexts;
2. rank weights w: ln((N + 1)/2) − ln(rank) for the best μ = ⌊N/2⌋, 0 for the rest, summing to 1;
3. the new mean W' by weighted least squares of θ on φ(s) with w;
4. the mean shift averaged over the generation's contexts, Δ = (W' − W)ᵀφ̄ / σ, feeds the
   evolution paths as CMA-ES's mean shift does: p_σ ← (1 − c_σ) p_σ + √(c_σ(2 − c_σ)μ_eff) C^(−½) Δ,
   p_c ← (1 − c_c) p_c + h_σ √(c_c(2 − c_c)μ_eff) Δ;
5. rank-one and rank-μ update of C, with y_k = (θ_k − Wᵀφ(s_k)) / σ measured from each sample's
   own context's old mean: C ← (1 − c₁ − c_μ + (1 − h_σ)c₁c_c(2 − c_c)) C + c₁ p_c p_cᵀ + c_μ Σ w_k y_k y_kᵀ;
6. cumulative step-size adaptation: σ ← σ exp((c_σ/d_σ)(|p_σ| / E|N(0, I)| − 1)).

The learning rates are CMA-ES's defaults (Hansen, "The CMA evolution strategy: a tutorial",
2016) for the g parameters. The default population is the paper's (4 + ⌊3 ln g⌋)(1 + 2 d_s) with
the context dimension d_s read as the number of non-constant features, so that the μ samples
that carry weight can determine the regression.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from pydantic import Field

from f3l_cli.crkr.linear_gaussian import LinearGaussianUnit, PeerSettings, weighted_ridge


class CCmaEsSettings(PeerSettings):
    """C-CMA-ES settings; the shared ones (features, initialStdDev, ridge) are in PeerSettings."""

    population_size: int = Field(0, alias="populationSize", ge=0, description="N, samples per generation; "
                                 "0: (4 + ⌊3 ln g⌋)(2k − 1) for k policy features (the paper's rule).")


@dataclass(frozen=True)
class Strategy:
    """CMA-ES's fixed strategy parameters for n parameters and N samples per generation."""

    n: int
    size: int
    weights: np.ndarray  # (μ,), best first
    mu_eff: float
    c_sigma: float
    d_sigma: float
    c_c: float
    c_1: float
    c_mu: float
    chi_n: float  # E|N(0, I)|

    @classmethod
    def of(cls, n: int, size: int) -> "Strategy":
        mu = size // 2
        w = math.log((size + 1) / 2) - np.log(np.arange(1, mu + 1))
        w /= w.sum()
        mu_eff = 1.0 / float(w @ w)
        c_sigma = (mu_eff + 2) / (n + mu_eff + 5)
        d_sigma = 1 + 2 * max(0.0, math.sqrt((mu_eff - 1) / (n + 1)) - 1) + c_sigma
        c_c = (4 + mu_eff / n) / (n + 4 + 2 * mu_eff / n)
        c_1 = 2 / ((n + 1.3) ** 2 + mu_eff)
        c_mu = min(1 - c_1, 2 * (mu_eff - 2 + 1 / mu_eff) / ((n + 2) ** 2 + mu_eff))
        chi_n = math.sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n))
        return cls(n, size, w, mu_eff, c_sigma, d_sigma, c_c, c_1, c_mu, chi_n)


def default_population(g: int, k: int) -> int:
    """(4 + ⌊3 ln g⌋)(1 + 2 (k − 1)) for g parameters and k policy features (constant included)."""
    return (4 + int(3 * math.log(g))) * (2 * k - 1)


class CCmaEs(LinearGaussianUnit):
    """A C-CMA-ES unit: ask it for a residual with ``sample``, tell it the cost with ``train``."""

    kind = "ccmaes"
    settings_class = CCmaEsSettings
    settings: CCmaEsSettings

    def _start_policy(self) -> None:
        st, (d, g) = self.settings, self.dims
        size = st.population_size or default_population(g, self.W.shape[0])
        self.strategy = Strategy.of(g, max(size, 2))
        self.sigma = st.initial_std_dev
        self.C = np.eye(g)
        self.p_sigma, self.p_c = np.zeros(g), np.zeros(g)
        self.generation = 0
        n = self.strategy.size
        self._S, self._T, self._costs = np.zeros((n, d)), np.zeros((n, g)), np.zeros(n)
        self._count = 0
        self._decompose()

    def _decompose(self) -> None:
        """C = B diag(D) Bᵀ; sampling factor σ B diag(√D); the clip keeps round-off from going negative."""
        D, self.B = np.linalg.eigh(self.C)
        self.D = np.maximum(D, np.finfo(float).tiny)
        self.factor = self.sigma * self.B * np.sqrt(self.D)

    def generation_samples(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The current, unfinished generation: states, residuals, costs."""
        m = self._count
        return self._S[:m], self._T[:m], self._costs[:m]

    def _learn(self, s, residual, cost) -> bool:
        m = self._count
        self._S[m], self._T[m], self._costs[m] = s, residual, cost
        self._count = m + 1
        if self._count < self.strategy.size:
            return False
        self._update()
        self._count = 0
        return True

    def rank_weights(self, S: np.ndarray, costs: np.ndarray) -> np.ndarray:
        """Rank weights of a generation by advantage against the fitted baseline V(s)."""
        Psi = self.value_basis.gram(S, self.value_centres)
        beta = weighted_ridge(Psi, costs[:, None], np.ones(len(costs)), self.settings.ridge)
        advantage = costs - (Psi @ beta)[:, 0]
        w = np.zeros(len(costs))
        w[np.argsort(advantage, kind="stable")[: len(self.strategy.weights)]] = self.strategy.weights
        return w

    def _update(self) -> None:
        st, cma = self.settings, self.strategy
        S, T, costs = self._S, self._T, self._costs
        w = self.rank_weights(S, costs)
        Phi = self.features(S)
        old = Phi @ self.W
        W_new = weighted_ridge(Phi, T, w, st.ridge, self.W)
        delta = Phi.mean(axis=0) @ (W_new - self.W) / self.sigma
        # 4. evolution paths; C^(-1/2) Δ through the eigenbasis, no inverse formed
        whitened = self.B @ ((self.B.T @ delta) / np.sqrt(self.D))
        self.p_sigma = (1 - cma.c_sigma) * self.p_sigma + math.sqrt(cma.c_sigma * (2 - cma.c_sigma) * cma.mu_eff) * whitened
        self.generation += 1
        norm = float(np.linalg.norm(self.p_sigma))
        h_sigma = norm / math.sqrt(1 - (1 - cma.c_sigma) ** (2 * self.generation)) < (1.4 + 2 / (cma.n + 1)) * cma.chi_n
        self.p_c = (1 - cma.c_c) * self.p_c + h_sigma * math.sqrt(cma.c_c * (2 - cma.c_c) * cma.mu_eff) * delta
        # 5. rank-one and rank-mu update, steps measured from each context's old mean
        Y = (T - old) / self.sigma
        keep = 1 - cma.c_1 - cma.c_mu + (1 - h_sigma) * cma.c_1 * cma.c_c * (2 - cma.c_c)
        C = keep * self.C + cma.c_1 * np.outer(self.p_c, self.p_c) + cma.c_mu * (Y * w[:, None]).T @ Y
        self.C = 0.5 * (C + C.T)
        # 6. cumulative step-size adaptation
        self.sigma *= math.exp(cma.c_sigma / cma.d_sigma * (norm / cma.chi_n - 1))
        self.W = W_new
        self._decompose()

    def _extra_state(self) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        S, T, c = self.generation_samples()
        return ({"C": self.C.copy(), "p_sigma": self.p_sigma.copy(), "p_c": self.p_c.copy(),
                 "generation_states": S.copy(), "generation_residuals": T.copy(), "generation_costs": c.copy()},
                {"sigma": self.sigma, "generation": self.generation})

    def _restore_extra(self, arrays, meta) -> None:
        m = arrays["generation_states"].shape[0]
        self._S[:m], self._T[:m], self._costs[:m] = (arrays["generation_states"], arrays["generation_residuals"],
                                                     arrays["generation_costs"])
        self._count = m
        self.C, self.p_sigma, self.p_c = arrays["C"].copy(), arrays["p_sigma"].copy(), arrays["p_c"].copy()
        self.sigma, self.generation = meta["sigma"], meta["generation"]
        self._decompose()
