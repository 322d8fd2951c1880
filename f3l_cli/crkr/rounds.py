"""The regression systems of CrKR++'s rounds: the current round, the last finished one, and the
block of accumulated rounds.

The current round (:class:`Round`) holds at most r samples and their factors: it answers the
round's mean and, in the first round, the variance. The last finished round
(:class:`LastRound`) answers the variance after that. Finished rounds are folded into the
accumulated mean k(s,T)ᵀA (:class:`Block`), so a query costs a triangular solve plus
O(n·(d+g)), flat in the number of rounds. With ``naive=True`` the systems are refactorised from
scratch at every query (:func:`~f3l_cli.crkr.factor.dense_factor`).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.linalg import cho_solve

from f3l_cli.crkr.factor import PackedFactor, dense_factor
from f3l_cli.crkr.kernels import Kernel


class Round:
    """Samples of the current round and their regression systems.

    ``mean`` factors K(S) + λ diag(c_mean) (what the policy learns), ``abs`` factors
    K(S) + λ diag(c_abs) (the variance's system, raw costs); they are one object while
    standardization is off, since then c_mean = c_abs.
    """

    def __init__(self, kernel: Kernel, capacity: int, d: int, g: int, two_systems: bool, naive: bool):
        self.kernel, self.naive = kernel, naive
        self.states = np.zeros((capacity, d))
        self.gammas = np.zeros((capacity, g))
        self.diag_mean = np.zeros(capacity)  # k(s,s) + λ c_mean
        self.diag_abs = np.zeros(capacity)  # k(s,s) + λ c_abs
        self.c_mean = np.zeros(capacity)
        self.c_abs = np.zeros(capacity)
        self.m = 0
        self.f_mean = PackedFactor(capacity)
        self.f_abs = PackedFactor(capacity) if two_systems else self.f_mean
        self.Z = np.zeros((capacity, g))  # L_mean⁻¹ Γ
        self._naive_cache: tuple[int, Any, Any] | None = None

    @property
    def capacity(self) -> int:
        return self.states.shape[0]

    def _grow(self) -> None:
        cap = 2 * self.capacity
        for name in ("states", "gammas", "diag_mean", "diag_abs", "c_mean", "c_abs", "Z"):
            old = getattr(self, name)
            new = np.zeros((cap, *old.shape[1:]))
            new[: self.m] = old[: self.m]
            setattr(self, name, new)
        self.f_mean.grow(cap)
        if self.f_abs is not self.f_mean:
            self.f_abs.grow(cap)

    def kernel_columns(self, Q: np.ndarray) -> np.ndarray:
        """k(S, Q) for the samples held, (m, q)."""
        return self.kernel.gram(self.states[: self.m], Q)

    def add(self, s: np.ndarray, gamma: np.ndarray, lam: float, c_mean: float, c_abs: float, floor: float) -> None:
        if self.m == self.capacity:
            self._grow()
        m = self.m
        kss = float(self.kernel.diag(s[None])[0])
        self.states[m], self.gammas[m] = s, gamma
        self.c_mean[m], self.c_abs[m] = c_mean, c_abs
        self.diag_mean[m], self.diag_abs[m] = kss + lam * c_mean, kss + lam * c_abs
        if not self.naive:
            k_col = self.kernel_columns(s[None])[:, 0]
            row, pivot = self.f_mean.add(k_col, self.diag_mean[m], floor)
            self.Z[m] = (gamma - row @ self.Z[:m]) / pivot
            if self.f_abs is not self.f_mean:
                self.f_abs.add(k_col, self.diag_abs[m], floor)
        self.m = m + 1

    # -- queries: V = L⁻¹ k(S, Q); round mean = Vᵀ Z; σ*² = k(s,s) - |W|², W from the abs system

    def _naive_factors(self):
        """Refactorise both systems from scratch (the thesis-style O(m³) per query)."""
        if self._naive_cache is None or self._naive_cache[0] != self.m:
            m = self.m
            K = self.kernel.gram(self.states[:m], self.states[:m])
            fm = dense_factor(K, self.diag_mean[:m])
            fa = fm if self.f_abs is self.f_mean else dense_factor(K, self.diag_abs[:m])
            self._naive_cache = (m, fm, fa)
        return self._naive_cache[1], self._naive_cache[2]

    def mean_and_star_variance(self, Q: np.ndarray, kss: np.ndarray, first_round: bool):
        """Δγ̄(Q) (q, g) and, in the first round, σ*²(Q) (q,) from the raw-cost system."""
        q = Q.shape[0]
        if self.m == 0:
            return np.zeros((q, self.gammas.shape[1])), (kss.copy() if first_round else None)
        if self.naive:
            fm, fa = self._naive_factors()
            K = self.kernel.gram(self.states[: self.m], Q)
            mean = K.T @ cho_solve(fm, self.gammas[: self.m], check_finite=False)
            star = None
            if first_round:
                star = kss - np.einsum("ij,ij->j", K, cho_solve(fa, K, check_finite=False))
            return mean, star
        K = self.kernel_columns(Q)
        if q == 1:  # the hot path of sampling: vector solves and dot products
            K = K[:, 0]
        V = self.f_mean.solve(K)
        mean = (V.T @ self.Z[: self.m]).reshape(q, -1)
        star = None
        if first_round:
            W = V if self.f_abs is self.f_mean else self.f_abs.solve(K)
            star = kss - (W @ W if q == 1 else np.einsum("ij,ij->j", W, W))
        return mean, star

    def weights(self) -> np.ndarray:
        """A = (K(S) + λ diag(c_mean))⁻¹ Γ = L⁻ᵀ Z, the round's block of the accumulated mean."""
        m = self.m
        if self.naive:
            return cho_solve(self._naive_factors()[0], self.gammas[:m], check_finite=False)
        return self.f_mean.solve_transposed(self.Z[:m])


class LastRound:
    """The last finished round: its states and the factor of K(S_last) + λ diag(c_abs,last)."""

    def __init__(self, kernel: Kernel, states: np.ndarray, costs: np.ndarray, lam: float, floor: float, naive: bool):
        self.kernel, self.states, self.costs = kernel, states, costs
        kss = kernel.diag(states)
        diag = kss + lam * costs
        self.naive = naive
        if naive:
            self.cho = dense_factor(kernel.gram(states, states), diag)
            return
        self.factor = PackedFactor(states.shape[0])
        for i in range(states.shape[0]):  # the same kernel calls as a round growing: bit-identical
            self.factor.add(kernel.gram(states[:i], states[i][None])[:, 0], diag[i], floor)

    @classmethod
    def from_round(cls, rnd: Round) -> "LastRound":
        """Reuse the round's raw-cost factor (no refactorisation when a round closes)."""
        last = cls.__new__(cls)
        m = rnd.m
        last.kernel, last.naive = rnd.kernel, rnd.naive
        last.states, last.costs = rnd.states[:m].copy(), rnd.c_abs[:m].copy()
        if rnd.naive:
            last.cho = rnd._naive_factors()[1]
        else:
            last.factor = rnd.f_abs
        return last

    def star_variance(self, Q: np.ndarray, kss: np.ndarray) -> np.ndarray:
        K = self.kernel.gram(self.states, Q)
        if self.naive:
            return kss - np.einsum("ij,ij->j", K, cho_solve(self.cho, K, check_finite=False))
        if Q.shape[0] == 1:
            W = self.factor.solve(K[:, 0])
            return kss - W @ W
        W = self.factor.solve(K)
        return kss - np.einsum("ij,ij->j", W, W)


class Block:
    """The unit's own accumulated rounds, T and A, grown by doubling."""

    def __init__(self, d: int, g: int):
        self.T = np.zeros((0, d))
        self.A = np.zeros((0, g))
        self.n = 0

    def append(self, T: np.ndarray, A: np.ndarray) -> None:
        need = self.n + T.shape[0]
        if need > self.T.shape[0]:
            cap = max(need, 2 * self.T.shape[0])
            for name in ("T", "A"):
                old = getattr(self, name)
                new = np.zeros((cap, old.shape[1]))
                new[: self.n] = old[: self.n]
                setattr(self, name, new)
        self.T[self.n : need], self.A[self.n : need] = T, A
        self.n = need
