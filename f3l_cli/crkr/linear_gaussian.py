"""What C-REPS and C-CMA-ES share: a linear-Gaussian upper-level policy behind the unit's ask/tell shape.

The policy is γ_res ~ N(Wᵀφ(s), Σ) on state features φ (:mod:`f3l_cli.crkr.features`). Like a
CrKR++ unit, a peer answers ``sample`` / ``sample_many`` with residuals around what it learned,
``accumulated_mean`` with what it started from (a baseline primitive: learning from baseline
learns a correction on top of it), ``mean`` with both, and ``train(state, residual, cost)`` with
a :class:`~f3l_cli.crkr.TrainResult`. Costs are minimised (reward = −cost); peers reject
nothing. Its primitive (``baseline()``) is the start's expansions plus ``Expansion(basis,
centres, W)``, so the framework stores, merges, branches and evaluates it unchanged; the start's
last round, pool and sample count pass through for a later CrKR++ unit.

Subclasses hold the update (``_learn`` appends a sample and returns True when it updated the
policy) and their own state (``_extra_state`` / ``_restore_extra``). State is plain arrays +
JSON (the generator state included); a restored peer continues bit-identically.
"""

from __future__ import annotations

import math
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator
from scipy.linalg import lstsq

from f3l_cli.crkr.base import TrainResult, Unit, check_state, rng_from_state, rng_state
from f3l_cli.crkr.expansions import (
    Baseline,
    Expansion,
    baseline_from_arrays,
    carried_arrays,
    expansion_arrays,
    expansion_kernels,
    expansions_from_arrays,
)
from f3l_cli.crkr.features import feature_map
from f3l_cli.crkr.settings import settings_error
from f3l_cli.errors import InputError

STATE_FORMAT = "f3l-linear-gaussian-unit"
STATE_VERSION = 1
Features = Literal["linear", "quadratic", "rbf"]


class PeerSettings(BaseModel):
    """Settings every linear-Gaussian peer has (camelCase aliases, as the thesis' settings)."""

    model_config = ConfigDict(frozen=True, extra="forbid", populate_by_name=True, strict=True)

    number_state_variables: int = Field(1, alias="numberStateVariables", ge=1, description="d, the dimension of the state.")
    number_meta_parameters: int = Field(1, alias="numberMetaParameters", ge=1,
                                        description="g, the number of parameters the unit maps to.")
    min_state_values: tuple[float, ...] | None = Field(
        None, alias="minStateValues", strict=False,
        description="Lower corner of the box the features span (set by the framework from the step's ranges).")
    max_state_values: tuple[float, ...] | None = Field(
        None, alias="maxStateValues", strict=False, description="Upper corner of that box.")
    features: Features = Field("quadratic", description="φ(s) of the policy mean Wᵀφ(s): 'linear', "
                               "'quadratic' (monomials of the box-normalised state) or 'rbf' "
                               "(normalised Gaussian RBFs on a grid over the box).")
    value_features: Features | None = Field(None, alias="valueFeatures", description="ψ(s) of the "
                                            "context baseline (C-REPS' V(s), C-CMA-ES' reward baseline); "
                                            "default: the same as features.")
    rbf_centres: int = Field(9, alias="rbfCentres", ge=1, description="RBF grid points per state.")
    rbf_width: float = Field(1.0, alias="rbfWidth", gt=0, allow_inf_nan=False,
                             description="RBF standard deviation, in grid spacings.")
    initial_std_dev: float = Field(1.0, alias="initialStdDev", gt=0, allow_inf_nan=False,
                                   description="Exploration standard deviation of every parameter before learning.")
    ridge: float = Field(1e-4, ge=0, allow_inf_nan=False, description="Ridge of the weighted regressions "
                         "(weights summing to 1): the policy mean is pulled toward the current mean, the "
                         "baseline toward zero.")

    def __init__(self, **data: Any) -> None:
        try:
            super().__init__(**data)
        except ValidationError as exc:
            raise settings_error(exc) from None

    @model_validator(mode="after")
    def _check_box(self) -> "PeerSettings":
        lows, highs = self.min_state_values, self.max_state_values
        if (lows is None) != (highs is None):
            raise ValueError("give both minStateValues and maxStateValues, or neither")
        if lows is not None:
            d = self.number_state_variables
            if len(lows) != d or len(highs) != d:
                raise ValueError(f"minStateValues and maxStateValues need {d} values each")
            if any(not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi) for lo, hi in zip(lows, highs)):
                raise ValueError("each minStateValues entry must be finite and <= its maxStateValues entry")
        elif "rbf" in (self.features, self.value_features):
            raise ValueError("rbf features need the state box (minStateValues, maxStateValues)")
        return self

    def camel(self) -> dict[str, Any]:
        return self.model_dump(by_alias=True)

    def basis(self, value: bool = False):
        """(basis, centres) of the policy features, or of the baseline's with ``value``."""
        kind = (self.value_features or self.features) if value else self.features
        return feature_map(kind, self.number_state_variables, self.min_state_values, self.max_state_values,
                           self.rbf_centres, self.rbf_width)


def weighted_ridge(Phi: np.ndarray, Y: np.ndarray, w: np.ndarray, ridge: float,
                   prior: np.ndarray | None = None) -> np.ndarray:
    """argmin_W Σ_i w_i |y_i − Wᵀφ_i|² + ridge·|W − prior|², the weights normalised to sum 1.

    The weighted maximum-likelihood mean of a linear-Gaussian policy, pulled toward ``prior``
    (the current mean: where the samples say nothing, e.g. RBF centres no sample came near, the
    policy stays as it was instead of jumping). Solved as one least-squares problem on the
    stacked rows [√w Φ; √ridge I] (no normal equations, no inverse).
    """
    w = w / w.sum()
    k = Phi.shape[1]
    if prior is not None:
        Y = Y - Phi @ prior
    A = np.vstack([np.sqrt(w)[:, None] * Phi, math.sqrt(ridge) * np.eye(k)])
    B = np.vstack([np.sqrt(w)[:, None] * Y, np.zeros((k, Y.shape[1]))])
    W = lstsq(A, B, check_finite=False)[0]
    return W if prior is None else prior + W


class LinearGaussianUnit(Unit):
    """Base of the peers: the policy, its sampling, its primitive and its saved state."""

    settings_class: type[PeerSettings] = PeerSettings
    settings: PeerSettings

    def __init__(self, settings: PeerSettings, seed: int | None = None, *, rng: np.random.Generator | None = None,
                 baseline: Baseline | None = None):
        if not isinstance(settings, self.settings_class):
            raise InputError(f"settings must be a {self.settings_class.__name__}")
        self.settings = settings
        self.rng = rng if rng is not None else np.random.default_rng(seed)
        d, g = self.dims
        self.basis, self.centres = settings.basis()
        self.value_basis, self.value_centres = settings.basis(value=True)
        self.W = np.zeros((self.centres.shape[0] - 2, g))
        self._expansions: list[Expansion] = []
        self._carry = Baseline(())  # the start's last round and pool, handed on untouched
        self.n_samples = self.n_rollouts = self.n_updates = 0
        if baseline is not None:
            self._adopt(baseline)
        self._start_policy()

    def _adopt(self, b: Baseline) -> None:
        self._check_baseline(b)
        self._expansions = list(b.expansions)
        self._carry = Baseline((), b.last_states, b.last_costs, b.pool_states, b.pool_costs, b.n_samples)
        self.n_samples = b.n_samples

    # -- subclass hooks
    def _start_policy(self) -> None:
        """Set the initial exploration (and ``self.factor``, the sampling factor of Σ)."""
        raise NotImplementedError

    def _learn(self, s: np.ndarray, residual: np.ndarray, cost: float) -> bool:
        """Take one sample; True when it triggered a policy update."""
        raise NotImplementedError

    def _extra_state(self) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        raise NotImplementedError

    def _restore_extra(self, arrays: dict[str, np.ndarray], meta: dict[str, Any]) -> None:
        raise NotImplementedError

    # -- queries
    def features(self, Q: np.ndarray) -> np.ndarray:
        return self.basis.gram(Q, self.centres)

    def accumulated_mean(self, states) -> np.ndarray:
        """What the unit started from (a baseline's expansions; zeros from zero), (q, g)."""
        Q = self._states(states)
        out = np.zeros((Q.shape[0], self.dims[1]))
        for e in self._expansions:
            out += e(Q)
        return out

    def round_mean(self, states) -> np.ndarray:
        """Wᵀφ(s): the mean of the residuals drawn, (q, g)."""
        return self.features(self._states(states)) @ self.W

    def mean(self, states) -> np.ndarray:
        """The deterministic policy: accumulated + Wᵀφ(s), (q, g)."""
        return self.accumulated_mean(states) + self.round_mean(states)

    def _draw(self, Q: np.ndarray) -> np.ndarray:
        """Residuals γ_res ~ N(Wᵀφ(s), Σ); execute accumulated_mean(s) + γ_res."""
        noise = self.rng.standard_normal((Q.shape[0], self.dims[1]))
        return self.features(Q) @ self.W + noise @ self.factor.T

    # -- learning
    def train(self, state, residual, cost) -> TrainResult:
        """Learn from one rollout (never rejected); ``round_closed`` says the policy was updated."""
        s, res, c = self._rollout(state, residual, cost)
        self.n_samples += 1
        updated = self._learn(s, res, c)
        self.n_updates += updated
        return TrainResult(True, None, c, False, updated)

    def train_hints(self, states, parameters, costs) -> None:
        """Hints (absolute parameters with a cost each) join the samples as if they were rollouts."""
        Q = self._states(states, "hint states")
        P = self._vector(parameters, Q.shape[0] * self.dims[1], "hint parameters").reshape(Q.shape[0], -1)
        C = self._vector(costs, Q.shape[0], "hint costs")
        if not (C > 0).all():
            raise InputError(f"hint costs must be positive, got {C.tolist()}")
        for s, p, c in zip(Q, P, C):
            self.n_samples += 1
            self.n_updates += self._learn(s, p - self.accumulated_mean(s[None])[0], float(c))

    def close_round(self) -> None:
        """Nothing to fold: the policy is one linear map at every moment (called when a step ends)."""

    def baseline(self) -> Baseline:
        """The primitive: the start's expansions plus Wᵀφ (once updated), the start's round and pool."""
        exps = list(self._expansions)
        if self.n_updates:
            exps.append(Expansion(self.basis, self.centres.copy(), self.W.copy()))
        c = self._carry
        return Baseline(tuple(exps), c.last_states, c.last_costs, c.pool_states, c.pool_costs, self.n_samples)

    # -- state: plain arrays + JSON, never pickle
    def state_dict(self) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        arrays, extra = self._extra_state()
        c = self._carry
        arrays = {**arrays, "W": self.W.copy(), **expansion_arrays(self._expansions), **carried_arrays(c)}
        meta = {"format": STATE_FORMAT, "version": STATE_VERSION, "kind": self.kind,
                "settings": self.settings.camel(), "rng": rng_state(self.rng),
                "expansion_kernels": expansion_kernels(self._expansions),
                "carried_samples": int(c.n_samples), "n_samples": self.n_samples, "n_rollouts": self.n_rollouts,
                "n_updates": self.n_updates, **extra}
        return arrays, meta

    @classmethod
    def from_state_dict(cls, arrays: dict[str, np.ndarray], meta: dict[str, Any]) -> "LinearGaussianUnit":
        check_state(meta, STATE_FORMAT, STATE_VERSION, cls.kind)
        unit = cls(cls.settings_class(**meta["settings"]), rng=rng_from_state(meta["rng"]))
        unit._expansions = list(expansions_from_arrays(arrays, meta["expansion_kernels"]))
        unit._carry = baseline_from_arrays(arrays, (), meta["carried_samples"])
        unit.W = arrays["W"].copy()
        unit.n_samples, unit.n_rollouts, unit.n_updates = meta["n_samples"], meta["n_rollouts"], meta["n_updates"]
        unit._restore_extra(arrays, meta)
        return unit
