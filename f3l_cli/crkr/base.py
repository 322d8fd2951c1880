"""The interface every learner implements: ask for a residual, tell the cost, hand over the primitive.

A unit maps d states to g parameter offsets. :class:`Unit` is the base of CrKR++, exact CrKR and
the linear-Gaussian peers (C-REPS, C-CMA-ES): it holds what they share — the checks at the
boundary (shapes, finiteness, costs > 0), drawing one residual or several, the shape check of a
baseline, and the saved file (an .npz of plain arrays plus JSON meta with the generator state,
never pickle) — and names what each learner supplies. :class:`TrainResult` is what ``train``
answers.
"""

from __future__ import annotations

import math
import os
from abc import ABC, abstractmethod
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from f3l_cli.crkr.expansions import Baseline
from f3l_cli.errors import InputError
from f3l_cli.storage import check_header, read_npz, write_npz


@dataclass(frozen=True)
class TrainResult:
    """What ``train`` did with one rollout."""

    accepted: bool
    reason: str | None  # "maximumCost" or "maximumCostStandardized" when rejected
    cost_used: float  # the cost the round learned from (c_mean), or the one that was rejected
    standardized: bool
    round_closed: bool


class Unit(ABC):
    """A learner behind the ask/tell calls: ``sample`` a residual at a state, run the rollout with
    ``accumulated_mean(s) + residual``, ``train`` it with the cost; ``baseline()`` is the primitive
    learned so far; ``save`` / ``load`` (``state_dict`` / ``from_state_dict``) continue it
    bit-identically."""

    kind: ClassVar[str] = ""  # the learner's name in a structure (``learner:``) and in its saved state
    settings: Any  # the learner's settings model (number_state_variables, number_meta_parameters, ...)
    rng: np.random.Generator
    n_samples: int
    n_rollouts: int

    @property
    def dims(self) -> tuple[int, int]:
        """(d, g): states in, parameters out."""
        return self.settings.number_state_variables, self.settings.number_meta_parameters

    # -- what each learner supplies

    @abstractmethod
    def accumulated_mean(self, states) -> np.ndarray:
        """What the unit adds its round to: every finished round, or what it started from, (q, g)."""

    @abstractmethod
    def round_mean(self, states) -> np.ndarray:
        """The mean of the residuals drawn, (q, g)."""

    @abstractmethod
    def mean(self, states) -> np.ndarray:
        """The deterministic policy: accumulated + round mean, (q, g)."""

    @abstractmethod
    def _draw(self, Q: np.ndarray) -> np.ndarray:
        """One residual per row of checked states (q, d), from the current policy, (q, g)."""

    @abstractmethod
    def train(self, state, residual, cost) -> TrainResult:
        """Learn from one rollout."""

    @abstractmethod
    def train_hints(self, states, parameters, costs) -> None:
        """Learn from hints: absolute parameters with an artificial cost each."""

    @abstractmethod
    def close_round(self) -> None:
        """End the current round (called when a step ends)."""

    @abstractmethod
    def baseline(self) -> Baseline:
        """The primitive learned so far."""

    @abstractmethod
    def state_dict(self) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Everything needed to continue bit-identically: arrays and JSON-serialisable metadata."""

    @classmethod
    @abstractmethod
    def from_state_dict(cls, arrays: dict[str, np.ndarray], meta: dict[str, Any]) -> "Unit":
        """The unit ``state_dict`` described."""

    # -- sampling

    def sample(self, state) -> np.ndarray:
        """A residual drawn around ``round_mean(s)``, (g,); execute accumulated_mean(s) + the residual."""
        Q = self._states(state)
        if Q.shape[0] != 1:
            raise InputError(f"sample takes one state, got {Q.shape[0]}; use sample_many for several")
        return self._draw(Q)[0]

    def sample_many(self, states) -> np.ndarray:
        """One residual per row, all from the current policy (batched sampling), (q, g)."""
        return self._draw(self._states(states))

    # -- checks at the boundary

    def _rollout(self, state, residual, cost) -> tuple[np.ndarray, np.ndarray, float]:
        """A rollout's state (d,), residual (g,) and cost, checked, and counted."""
        s = self._states(state)
        if s.shape[0] != 1:
            raise InputError(f"train takes one state, got {s.shape[0]}")
        res = self._vector(residual, self.dims[1], "residual")
        c = self._cost(cost)
        self.n_rollouts += 1
        return s[0], res, c

    def _check_baseline(self, b: Baseline) -> None:
        d, g = self.dims
        for e in b.expansions:
            if e.centres.shape[1] != d or e.weights.shape[1] != g:
                raise InputError(f"baseline expansion maps {e.centres.shape[1]} states to {e.weights.shape[1]} "
                                 f"parameters; this unit maps {d} to {g}")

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

    # -- the saved file

    def save(self, path: str | os.PathLike) -> Path:
        """Write the unit to an .npz (arrays + JSON meta), atomically."""
        arrays, meta = self.state_dict()
        write_npz(path, arrays, meta)
        return Path(path)

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Unit":
        return cls.from_state_dict(*read_npz(path))


def check_state(meta: dict[str, Any], fmt: str, version: int, kind: str) -> None:
    """Refuse a saved state that is not ``fmt`` at ``version``, or of another learner than ``kind``."""
    check_header(meta, fmt, version, f"{kind} unit state")
    if meta.get("kind") != kind:
        raise InputError(f"this state is of a {meta.get('kind')} unit, not {kind}")


def rng_state(rng: np.random.Generator) -> dict[str, Any]:
    """The generator's state for the JSON meta."""
    return dict(rng.bit_generator.state)  # plain dict of str/int: JSON-safe (big ints included)


def rng_from_state(state: dict[str, Any]) -> np.random.Generator:
    """The generator :func:`rng_state` described, continuing where it stood."""
    bitgen = getattr(np.random, state["bit_generator"])()
    bitgen.state = state
    return np.random.Generator(bitgen)
