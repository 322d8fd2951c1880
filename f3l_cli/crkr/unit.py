"""CrKR++ units (thesis Algorithm 2, exactly as ``shared/spec/crkr.md`` states it) and exact CrKR.

A unit learns a mapping state -> parameter offsets from (state, residual, cost) samples:

- the *accumulated mean* k(s,T)ᵀA holds every finished round (plus the expansions of a
  baseline primitive, each with its own kernel);
- the *current round* is a cost-regularised kernel regression on at most r samples;
- the variance comes from the current round until the first round ends, then from the last
  finished round, and is shaped by the variance multiplier, the aging term and the floor.

Numerics: the round's system K(S) + λ diag(c) is symmetric positive definite for c > 0. Its
Cholesky factor grows one row per sample (O(r²)), together with L⁻¹Γ (O(r·g)), so a query is a
triangular solve plus O(n·(d+g)) for the accumulated mean, flat in the number of rounds, and no
inverse is ever formed. ``naive=True`` refactorises from scratch at every query instead: the
thesis-style algorithm, kept for honest timing.
"""

from __future__ import annotations

import math
import os
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy.linalg import cho_factor, cho_solve, solve_triangular
from scipy.linalg.blas import dtpsv

from f3l_cli.crkr.kernels import GaussianKernel, Kernel, kernel_from_dict
from f3l_cli.crkr.settings import UnitSettings
from f3l_cli.crkr.standardization import Pool, neighbour_costs, standardized_cost
from f3l_cli.errors import InputError
from f3l_cli.storage import check_header, read_npz, write_npz

STATE_FORMAT = "f3l-crkr-unit"
STATE_VERSION = 1

# Floor on a Cholesky pivot², relative to kernelMultiplier: squared-error costs reach ~1e-8,
# so λc alone does not keep a system with repeated states positive definite.
PIVOT_FLOOR = 1e-10


# ---------------------------------------------------------------------------------------------
# Primitives as data


@dataclass(frozen=True, eq=False)
class Expansion:
    """A kernel expansion γ(s) = k(s, centres)ᵀ weights: one learned block of a primitive."""

    kernel: Kernel
    centres: np.ndarray  # (n, d)
    weights: np.ndarray  # (n, g)

    def __call__(self, states: np.ndarray) -> np.ndarray:
        return self.kernel.gram(states, self.centres) @ self.weights

    def columns(self, idx) -> "Expansion":
        """The same block restricted to some parameters (a branch by parameter groups)."""
        return Expansion(self.kernel, self.centres, self.weights[:, idx])


@dataclass(frozen=True, eq=False)
class Baseline:
    """What a stored primitive is: its expansions, plus what a unit needs to continue learning it."""

    expansions: tuple[Expansion, ...]
    last_states: np.ndarray | None = None  # (r, d): the last finished round, for the variance
    last_costs: np.ndarray | None = None  # (r,): its raw costs
    pool_states: np.ndarray | None = None  # (k, d), oldest first
    pool_costs: np.ndarray | None = None  # (k,)
    n_samples: int = 0

    def mean(self, states: np.ndarray) -> np.ndarray:
        states = np.atleast_2d(np.asarray(states, dtype=float))
        g = self.expansions[0].weights.shape[1] if self.expansions else 0
        out = np.zeros((states.shape[0], g))
        for e in self.expansions:
            out += e(states)
        return out


@dataclass(frozen=True)
class TrainResult:
    """What ``train`` did with one rollout."""

    accepted: bool
    reason: str | None  # "maximumCost" or "maximumCostStandardized" when rejected
    cost_used: float  # the cost the round learned from (c_mean), or the one that was rejected
    standardized: bool
    round_closed: bool


# ---------------------------------------------------------------------------------------------
# The regression system of one round


class _Factor:
    """Lower Cholesky factor L of K(S) + diag(λc), grown one sample (one row of L) at a time.

    Rows of L are stored one after another: that is exactly BLAS's packed column-major storage
    of U = Lᵀ, so appending a sample is a contiguous write and ``dtpsv`` solves with the m
    samples held so far, at O(m²), without copying a dense matrix.
    """

    def __init__(self, capacity: int):
        self.ap = np.zeros(capacity * (capacity + 1) // 2)
        self.m = 0
        self.jittered = 0  # pivots raised to the floor

    def grow(self, capacity: int) -> None:
        ap = np.zeros(capacity * (capacity + 1) // 2)
        used = self.m * (self.m + 1) // 2
        ap[:used] = self.ap[:used]
        self.ap = ap

    def add(self, k_col: np.ndarray, diag_value: float, floor: float) -> tuple[np.ndarray, float]:
        """Append the sample whose kernel column against the held samples, and diagonal, are given."""
        m = self.m
        row = self.solve(k_col)
        pivot2 = diag_value - float(row @ row)
        if not pivot2 > floor:
            pivot2 = floor
            self.jittered += 1
        pivot = math.sqrt(pivot2)
        off = m * (m + 1) // 2
        self.ap[off : off + m] = row
        self.ap[off + m] = pivot
        self.m = m + 1
        return row, pivot

    def dense(self) -> np.ndarray:
        L = np.zeros((self.m, self.m))
        L[np.tril_indices(self.m)] = self.ap[: self.m * (self.m + 1) // 2]
        return L

    def solve_transposed(self, Z: np.ndarray) -> np.ndarray:
        """L⁻ᵀZ for Z (m, g), column by column on the packed factor (g is small)."""
        cols = [dtpsv(self.m, self.ap, Z[:, j].copy(), lower=0, trans=0) for j in range(Z.shape[1])]
        return np.stack(cols, axis=1)

    def solve(self, k: np.ndarray) -> np.ndarray:
        """L⁻¹k for a vector (m,) or a matrix (m, q)."""
        if self.m == 0:
            return np.zeros(k.shape)
        if k.ndim == 1:
            return dtpsv(self.m, self.ap, k, lower=0, trans=1)
        return solve_triangular(self.dense(), k, lower=True, check_finite=False)


class _Round:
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
        self.f_mean = _Factor(capacity)
        self.f_abs = _Factor(capacity) if two_systems else self.f_mean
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
            fm = _cho(K, self.diag_mean[:m])
            fa = fm if self.f_abs is self.f_mean else _cho(K, self.diag_abs[:m])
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


def _cho(K: np.ndarray, diag: np.ndarray):
    A = K.copy()
    A[np.diag_indices_from(A)] = diag
    return cho_factor(A, lower=True, check_finite=False)


class _LastRound:
    """The last finished round: its states and the factor of K(S_last) + λ diag(c_abs,last)."""

    def __init__(self, kernel: Kernel, states: np.ndarray, costs: np.ndarray, lam: float, floor: float, naive: bool):
        self.kernel, self.states, self.costs = kernel, states, costs
        kss = kernel.diag(states)
        diag = kss + lam * costs
        self.naive = naive
        if naive:
            self.cho = _cho(kernel.gram(states, states), diag)
            return
        self.factor = _Factor(states.shape[0])
        for i in range(states.shape[0]):  # the same kernel calls as a round growing: bit-identical
            self.factor.add(kernel.gram(states[:i], states[i][None])[:, 0], diag[i], floor)

    @classmethod
    def from_round(cls, rnd: _Round) -> "_LastRound":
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


class _Block:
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


# ---------------------------------------------------------------------------------------------
# Units


class CrKRPlusPlus:
    """A CrKR++ unit: ask it for a residual with ``sample``, tell it the cost with ``train``.

    Learning γ(s) = 2 s on s ∈ [-1, 1] from costs alone (the cost is lowest, 1, on the line):

    >>> import numpy as np
    >>> from f3l_cli.crkr import CrKRPlusPlus, UnitSettings
    >>> settings = UnitSettings(numberStateVariables=1, numberMetaParameters=1, **{"lambda": 0.1},
    ...                         kernelStdDev=0.3, rolloutsPerRun=100, minimumVariance=1e-3, standardizePoolSize=0)
    >>> unit, states = CrKRPlusPlus(settings, seed=0), np.random.default_rng(1)
    >>> for _ in range(400):
    ...     state = states.uniform(-1, 1, 1)
    ...     residual = unit.sample(state)                          # drawn around the current round's mean
    ...     executed = unit.accumulated_mean(state)[0] + residual  # the parameters the rollout runs
    ...     result = unit.train(state, residual, float(np.exp(5 * (executed[0] - 2 * state[0]) ** 2)))
    >>> result.accepted
    True
    >>> bool(np.abs(unit.mean([[-0.5], [0.0], [0.5]])[:, 0] - [-1, 0, 1]).max() < 0.1)
    True
    """

    kind = "crkr++"
    splits = True

    def __init__(
        self,
        settings: UnitSettings,
        seed: int | None = None,
        *,
        rng: np.random.Generator | None = None,
        baseline: Baseline | None = None,
        kernel: Kernel | None = None,
        naive: bool = False,
    ):
        if not isinstance(settings, UnitSettings):
            raise InputError("settings must be a UnitSettings (build one with UnitSettings(**{...}))")
        self.settings = settings
        self.kernel = kernel or GaussianKernel(settings.kernel_std_dev, settings.kernel_multiplier)
        self.rng = rng if rng is not None else np.random.default_rng(seed)
        self.naive = naive
        d, g = self.dims
        self._floor = PIVOT_FLOOR * float(self.kernel.diag(np.zeros((1, d)))[0])
        self._expansions: list[Expansion] = []
        self._own = _Block(d, g)
        self._round = self._new_round()
        self._last: _LastRound | None = None
        self.pool = Pool.empty(settings.standardize_pool_size, d)
        self.n_samples = settings.number_samples_before
        self.n_rollouts = 0
        self._warned_jitter = False
        if baseline is not None:
            self._adopt(baseline)

    # -- construction helpers

    @property
    def dims(self) -> tuple[int, int]:
        return self.settings.number_state_variables, self.settings.number_meta_parameters

    def _new_round(self) -> _Round:
        d, g = self.dims
        cap = self.settings.rollouts_per_run if self.splits else 64
        return _Round(self.kernel, cap, d, g, self.settings.standardizing, self.naive)

    def _adopt(self, b: Baseline) -> None:
        d, g = self.dims
        for e in b.expansions:
            if e.centres.shape[1] != d or e.weights.shape[1] != g:
                raise InputError(f"baseline expansion maps {e.centres.shape[1]} states to {e.weights.shape[1]} "
                                 f"parameters; this unit maps {d} to {g}")
        self._expansions = list(b.expansions)
        if b.last_states is not None and len(b.last_states):
            self._last = _LastRound(self.kernel, np.asarray(b.last_states, float), np.asarray(b.last_costs, float),
                                    self.settings.lambda_, self._floor, self.naive)
        if b.pool_states is not None:
            for s, c in zip(b.pool_states, b.pool_costs):
                self.pool.push(s, c)
        self.n_samples += b.n_samples

    # -- input checks at the boundary

    def _states(self, states, name: str = "state") -> np.ndarray:
        d = self.dims[0]
        Q = np.asarray(states, dtype=float)
        if Q.ndim == 1:
            Q = Q[None] if Q.shape[0] == d else (Q[:, None] if d == 1 else Q)
        if Q.ndim != 2 or Q.shape[1] != d:
            raise InputError(f"{name} must have {d} value(s) per state (shape ({d},) or (q, {d})), "
                             f"got shape {np.shape(states)}")
        if not np.isfinite(Q).all():
            raise InputError(f"{name} contains NaN or infinite values: {Q.tolist() if Q.size < 20 else '...'}")
        return Q

    def _vector(self, values, n: int, name: str) -> np.ndarray:
        v = np.asarray(values, dtype=float).reshape(-1)
        if v.shape[0] != n:
            raise InputError(f"{name} must have {n} value(s), got shape {np.shape(values)}")
        if not np.isfinite(v).all():
            raise InputError(f"{name} contains NaN or infinite values: {v.tolist()}")
        return v

    def _cost(self, cost) -> float:
        try:
            c = float(cost)
        except (TypeError, ValueError):
            raise InputError(f"cost of rollout {self.n_rollouts + 1} must be a number, got {cost!r}") from None
        if not (math.isfinite(c) and c > 0):
            raise InputError(f"cost of rollout {self.n_rollouts + 1} must be finite and positive, got {c}")
        return c

    # -- queries

    def accumulated_mean(self, states) -> np.ndarray:
        """γ̄_acc(s) = k(s,T)ᵀA (+ the baseline's expansions): every finished round, (q, g)."""
        return self._accumulated(self._states(states))

    def _accumulated(self, Q: np.ndarray) -> np.ndarray:
        out = np.zeros((Q.shape[0], self.dims[1]))
        for e in self._expansions:
            out += e(Q)
        own = self._own
        if own.n:
            out += self.kernel.gram(Q, own.T[: own.n]) @ own.A[: own.n]
        return out

    def _policy(self, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Δγ̄(Q) and σ²(Q): the current round's mean and the shaped variance."""
        kss = self.kernel.diag(Q)
        first = self._last is None
        mean, star = self._round.mean_and_star_variance(Q, kss, first)
        if not first:
            star = self._last.star_variance(Q, kss)
        np.maximum(star, 0.0, out=star)
        st = self.settings
        var = st.variance_multiplier * star
        if st.aging_factor:
            var *= np.exp(-st.aging_factor * self.n_samples * (kss - star))
        np.maximum(var, st.minimum_variance, out=var)
        return mean, var

    def round_mean(self, states) -> np.ndarray:
        """Δγ̄(s) of the current round, (q, g)."""
        return self._policy(self._states(states))[0]

    def mean(self, states) -> np.ndarray:
        """The deterministic policy: accumulated + current round, (q, g)."""
        Q = self._states(states)
        return self._accumulated(Q) + self._policy(Q)[0]

    def variance(self, states) -> np.ndarray:
        """σ²(s) after the multiplier, the aging term and the floor, (q,)."""
        return self._policy(self._states(states))[1]

    def sample(self, state) -> np.ndarray:
        """A residual γ_res ~ N(Δγ̄(s), σ²(s) I), (g,); execute accumulated_mean(s) + γ_res."""
        Q = self._states(state)
        if Q.shape[0] != 1:
            raise InputError(f"sample takes one state, got {Q.shape[0]}; use sample_many for several")
        return self._draw(Q)[0]

    def sample_many(self, states) -> np.ndarray:
        """One residual per row, all from the current policy (batched sampling), (q, g)."""
        return self._draw(self._states(states))

    def _draw(self, Q: np.ndarray) -> np.ndarray:
        mean, var = self._policy(Q)
        noise = self.rng.standard_normal(mean.shape)
        return mean + np.sqrt(var)[:, None] * noise

    def draw_state(self) -> np.ndarray:
        """A state drawn uniformly in the active-learning box (minStateValues, maxStateValues)."""
        st = self.settings
        if st.min_state_values is None:
            raise InputError("draw_state needs minStateValues and maxStateValues in the settings")
        return self.rng.uniform(st.min_state_values, st.max_state_values)

    # -- learning

    def train(self, state, residual, cost) -> TrainResult:
        """Learn from one rollout: reject, standardize, append to the round, close it when full."""
        s = self._states(state)
        if s.shape[0] != 1:
            raise InputError(f"train takes one state, got {s.shape[0]}")
        s = s[0]
        res = self._vector(residual, self.dims[1], "residual")
        c = self._cost(cost)
        self.n_rollouts += 1
        st = self.settings
        # 1. rejection by raw cost
        if c > st.maximum_cost:
            return TrainResult(False, "maximumCost", c, False, False)
        # 2. standardization against the nearest pool entries, once the pool is full
        c_mean, standardized = c, False
        if self.pool.full:
            near = neighbour_costs(self.pool, s, st.number_tryouts_considered_when_standardizing,
                                   st.max_admissible_distance_to_use_standardize_pool)
            c_std = standardized_cost(c, near) if near is not None else None
            if c_std is not None:
                if c_std > st.maximum_cost_standardized:
                    return TrainResult(False, "maximumCostStandardized", c_std, True, False)
                c_mean, standardized = st.lambda_for_standardized_costs * c_std / st.lambda_, True
        # 3-4. append to the round (and the pool); close the round when it holds r samples
        closed = self._learn(s, res, c_mean, c)
        return TrainResult(True, None, c_mean, standardized, closed)

    def _learn(self, s: np.ndarray, residual: np.ndarray, c_mean: float, c_abs: float, pool: bool = True) -> bool:
        rnd = self._round
        rnd.add(s, residual, self.settings.lambda_, c_mean, c_abs, self._floor)
        if rnd.f_mean.jittered + rnd.f_abs.jittered and not self._warned_jitter:
            self._warned_jitter = True
            warnings.warn(f"near-singular round system: a Cholesky pivot was raised to {self._floor:.1e} "
                          "(repeated states with tiny costs); reported once per unit", RuntimeWarning, stacklevel=3)
        self.n_samples += 1
        if pool:
            self.pool.push(s, c_abs)  # raw cost: the variance never sees standardized costs
        if self.splits and rnd.m == self.settings.rollouts_per_run:
            self.close_round()
            return True
        return False

    def train_hints(self, states, parameters, costs) -> None:
        """Hints (``givenExamples``): absolute parameters with an artificial cost each, learned as
        samples with γ_res = γ_hint - γ̄_acc(s). Hints are the user's word: never rejected; they
        join the standardization pool unless ``hintsInStandardizePool`` is false."""
        Q = self._states(states, "hint states")
        P = np.asarray(parameters, dtype=float).reshape(Q.shape[0], -1)
        self._vector(P, Q.shape[0] * self.dims[1], "hint parameters")
        C = self._vector(costs, Q.shape[0], "hint costs")
        if not (C > 0).all():
            raise InputError(f"hint costs must be positive, got {C.tolist()}")
        for s, p, c in zip(Q, P, C):
            self._learn(s, p - self._accumulated(s[None])[0], c, c, pool=self.settings.hints_in_standardize_pool)

    def close_round(self) -> None:
        """Fold the current round into the accumulated mean (a split), e.g. when a step ends."""
        rnd = self._round
        if rnd.m == 0:
            return
        self._own.append(rnd.states[: rnd.m], rnd.weights())
        self._last = _LastRound.from_round(rnd)
        self._round = self._new_round()

    def baseline(self) -> Baseline:
        """The primitive learned so far (the current round is closed first)."""
        self.close_round()
        exps = list(self._expansions)
        if self._own.n:
            exps.append(Expansion(self.kernel, self._own.T[: self._own.n].copy(), self._own.A[: self._own.n].copy()))
        pool_s, pool_c = self.pool.filled()
        return Baseline(
            tuple(exps),
            None if self._last is None else self._last.states.copy(),
            None if self._last is None else self._last.costs.copy(),
            pool_s, pool_c, self.n_samples,
        )

    # -- state: plain arrays + JSON, never pickle

    def state_dict(self) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Everything needed to continue bit-identically: arrays and JSON-serialisable metadata."""
        rnd, m = self._round, self._round.m
        arrays = {
            "T": self._own.T[: self._own.n].copy(), "A": self._own.A[: self._own.n].copy(),
            "round_states": rnd.states[:m].copy(), "round_gammas": rnd.gammas[:m].copy(),
            "round_c_mean": rnd.c_mean[:m].copy(), "round_c_abs": rnd.c_abs[:m].copy(),
            "pool_states": self.pool.states.copy(), "pool_costs": self.pool.costs.copy(),
        }
        if self._last is not None:
            arrays["last_states"], arrays["last_c_abs"] = self._last.states.copy(), self._last.costs.copy()
        for i, e in enumerate(self._expansions):
            arrays[f"expansion{i}_centres"], arrays[f"expansion{i}_weights"] = e.centres, e.weights
        meta = {
            "format": STATE_FORMAT, "version": STATE_VERSION, "kind": self.kind, "naive": self.naive,
            "settings": self.settings.camel(), "kernel": self.kernel.to_dict(),
            "expansion_kernels": [e.kernel.to_dict() for e in self._expansions],
            "n_samples": self.n_samples, "n_rollouts": self.n_rollouts, "pool_count": self.pool.count,
            "rng": _jsonable_rng_state(self.rng), "warned_jitter": self._warned_jitter,
        }
        return arrays, meta

    @classmethod
    def from_state_dict(cls, arrays: dict[str, np.ndarray], meta: dict[str, Any]) -> "CrKRPlusPlus":
        check_state_meta(meta, cls.kind)
        settings = UnitSettings(**meta["settings"])
        unit = cls(settings, rng=_rng_from_state(meta["rng"]), kernel=kernel_from_dict(meta["kernel"]),
                   naive=meta["naive"])
        unit._expansions = [Expansion(kernel_from_dict(k), arrays[f"expansion{i}_centres"], arrays[f"expansion{i}_weights"])
                            for i, k in enumerate(meta["expansion_kernels"])]
        unit._own.append(arrays["T"], arrays["A"])
        if "last_states" in arrays:
            unit._last = _LastRound(unit.kernel, arrays["last_states"], arrays["last_c_abs"],
                                    settings.lambda_, unit._floor, unit.naive)
        # replaying the round's samples rebuilds its factors with the very same operations
        for s, gm, cm, ca in zip(arrays["round_states"], arrays["round_gammas"], arrays["round_c_mean"], arrays["round_c_abs"]):
            unit._round.add(s, gm, settings.lambda_, cm, ca, unit._floor)
        unit.pool.states[:], unit.pool.costs[:] = arrays["pool_states"], arrays["pool_costs"]
        unit.pool.count = meta["pool_count"]
        unit.n_samples, unit.n_rollouts = meta["n_samples"], meta["n_rollouts"]
        unit._warned_jitter = meta["warned_jitter"]
        return unit

    def save(self, path: str | os.PathLike) -> Path:
        """Write the unit to an .npz (arrays + JSON meta), atomically."""
        arrays, meta = self.state_dict()
        write_npz(path, arrays, meta)
        return Path(path)

    @classmethod
    def load(cls, path: str | os.PathLike) -> "CrKRPlusPlus":
        return cls.from_state_dict(*read_npz(path))


class CrKR(CrKRPlusPlus):
    """Exact CrKR (Kober et al.): one regression over all samples, never split.

    The reference the thesis improves on. Its incremental factor costs O(n²) per iteration
    and O(n²) memory; ``naive=True`` refactorises (O(n³)) every iteration as the thesis timed.
    CrKR++'s extras (multiplier, floor, rejection, standardization) act only if set; with their
    defaults this is the original algorithm. ``train(state, parameters, cost)``: with nothing
    accumulated, the residual is the parameters.
    """

    kind = "crkr"
    splits = False


def check_state_meta(meta: dict[str, Any], kind: str) -> None:
    check_header(meta, STATE_FORMAT, STATE_VERSION, f"{kind} unit state")
    if meta.get("kind") != kind:
        raise InputError(f"this state is of a {meta.get('kind')} unit, not {kind}")


def _jsonable_rng_state(rng: np.random.Generator) -> dict[str, Any]:
    return rng.bit_generator.state  # plain dict of str/int: JSON-safe (big ints included)


def _rng_from_state(state: dict[str, Any]) -> np.random.Generator:
    bitgen = getattr(np.random, state["bit_generator"])()
    bitgen.state = state
    return np.random.Generator(bitgen)
