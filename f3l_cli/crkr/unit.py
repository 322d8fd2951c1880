"""CrKR++ units (thesis Algorithm 2, exactly as ``shared/spec/crkr.md`` states it) and exact CrKR.

A unit learns a mapping state -> parameter offsets from (state, residual, cost) samples:

- the *accumulated mean* k(s,T)ᵀA holds every finished round (plus the expansions of a
  baseline primitive, each with its own kernel);
- the *current round* is a cost-regularised kernel regression on at most r samples;
- the variance comes from the current round until the first round ends, then from the last
  finished round, and is shaped by the variance multiplier, the aging term and the floor.

This module is the algorithm: rejection, standardization, rounds and splits, the variance's
shaping, and the saved state. How a round's system is held and solved (a Cholesky factor grown
one row per sample, never an inverse; ``naive=True`` refactorises from scratch at every query,
the thesis-style algorithm kept for honest timing) is :mod:`f3l_cli.crkr.rounds` and
:mod:`f3l_cli.crkr.factor`.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from f3l_cli.crkr.base import TrainResult, Unit, check_state, rng_from_state, rng_state
from f3l_cli.crkr.expansions import Baseline, Expansion, expansion_arrays, expansion_kernels, expansions_from_arrays
from f3l_cli.crkr.kernels import GaussianKernel, Kernel, kernel_from_dict
from f3l_cli.crkr.rounds import Block, LastRound, Round
from f3l_cli.crkr.settings import UnitSettings
from f3l_cli.crkr.standardization import Pool, neighbour_costs, standardized_cost
from f3l_cli.errors import InputError

STATE_FORMAT = "f3l-crkr-unit"
STATE_VERSION = 1

# Floor on a Cholesky pivot², relative to kernelMultiplier: squared-error costs reach ~1e-8,
# so λc alone does not keep a system with repeated states positive definite.
PIVOT_FLOOR = 1e-10


class CrKRPlusPlus(Unit):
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
    settings: UnitSettings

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
        self._own = Block(d, g)
        self._round = self._new_round()
        self._last: LastRound | None = None
        self.pool = Pool.empty(settings.standardize_pool_size, d)
        self.n_samples = settings.number_samples_before
        self.n_rollouts = 0
        self._warned_jitter = False
        if baseline is not None:
            self._adopt(baseline)

    # -- construction helpers

    def _new_round(self) -> Round:
        d, g = self.dims
        cap = self.settings.rollouts_per_run if self.splits else 64
        return Round(self.kernel, cap, d, g, self.settings.standardizing, self.naive)

    def _adopt(self, b: Baseline) -> None:
        self._check_baseline(b)
        self._expansions = list(b.expansions)
        if b.last_states is not None and len(b.last_states):
            self._last = LastRound(self.kernel, np.asarray(b.last_states, float), np.asarray(b.last_costs, float),
                                   self.settings.lambda_, self._floor, self.naive)
        if b.pool_states is not None:
            for s, c in zip(b.pool_states, b.pool_costs):
                self.pool.push(s, c)
        self.n_samples += b.n_samples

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

    def _draw(self, Q: np.ndarray) -> np.ndarray:
        """Residuals γ_res ~ N(Δγ̄(s), σ²(s) I); execute accumulated_mean(s) + γ_res."""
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
        s, res, c = self._rollout(state, residual, cost)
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
        self._last = LastRound.from_round(rnd)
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
        arrays.update(expansion_arrays(self._expansions))
        meta = {
            "format": STATE_FORMAT, "version": STATE_VERSION, "kind": self.kind, "naive": self.naive,
            "settings": self.settings.camel(), "kernel": self.kernel.to_dict(),
            "expansion_kernels": expansion_kernels(self._expansions),
            "n_samples": self.n_samples, "n_rollouts": self.n_rollouts, "pool_count": self.pool.count,
            "rng": rng_state(self.rng), "warned_jitter": self._warned_jitter,
        }
        return arrays, meta

    @classmethod
    def from_state_dict(cls, arrays: dict[str, np.ndarray], meta: dict[str, Any]) -> "CrKRPlusPlus":
        check_state(meta, STATE_FORMAT, STATE_VERSION, cls.kind)
        settings = UnitSettings(**meta["settings"])
        unit = cls(settings, rng=rng_from_state(meta["rng"]), kernel=kernel_from_dict(meta["kernel"]),
                   naive=meta["naive"])
        unit._expansions = list(expansions_from_arrays(arrays, meta["expansion_kernels"]))
        unit._own.append(arrays["T"], arrays["A"])
        if "last_states" in arrays:
            unit._last = LastRound(unit.kernel, arrays["last_states"], arrays["last_c_abs"],
                                   settings.lambda_, unit._floor, unit.naive)
        # replaying the round's samples rebuilds its factors with the very same operations
        for s, gm, cm, ca in zip(arrays["round_states"], arrays["round_gammas"], arrays["round_c_mean"], arrays["round_c_abs"]):
            unit._round.add(s, gm, settings.lambda_, cm, ca, unit._floor)
        unit.pool.states[:], unit.pool.costs[:] = arrays["pool_states"], arrays["pool_costs"]
        unit.pool.count = meta["pool_count"]
        unit.n_samples, unit.n_rollouts = meta["n_samples"], meta["n_rollouts"]
        unit._warned_jitter = meta["warned_jitter"]
        return unit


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
