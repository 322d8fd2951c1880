"""State features for the linear-Gaussian peers (C-REPS, C-CMA-ES): φ(s), so that γ(s) = Wᵀφ(s).

A feature map is stored the way a kernel block is, so that a peer's policy becomes an ordinary
:class:`~f3l_cli.crkr.Expansion` ``basis.gram(states, centres) @ W`` that every primitive
operation (evaluate, ⊕ merge, branch, learn from baseline with any learner) already handles.
The ``centres`` array holds the rows that define the features, then two rows per state: the
origin and the scale of z = (s − origin) / scale. Keeping them in the array, not in the basis
object, means reordering the state columns (what a ⊕ merge does) keeps them with their state.

- ``linear`` / ``quadratic``: the monomials of z up to that degree (z in [−1, 1] over the box),
  each row of exponents one feature; the constant is the row of zeros.
- ``rbf``: normalised Gaussian radial basis functions φ_j = k_j / Σ_i k_i on a grid of
  ``rbfCentres`` points per state over the box, of standard deviation ``rbfWidth`` grid
  spacings; normalised so that far from the grid the nearest centre takes over (no underflow:
  the smallest squared distance is subtracted before exponentiating).

A state whose box is one value (a pinned state) gets no features of its own.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from f3l_cli.crkr.kernels import register_kernel
from f3l_cli.errors import SettingsError

FEATURES = ("linear", "quadratic", "rbf")


def _z(X: np.ndarray, C: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The normalised states and the feature rows of a centres array."""
    return (X - C[-2]) / C[-1], C[:-2]


@register_kernel
@dataclass(frozen=True)
class MonomialFeatures:
    """φ_j(s) = Π_i z_i^{e_ji}: the rows of ``centres`` before origin and scale are exponents."""

    name = "monomials"

    def gram(self, X: np.ndarray, C: np.ndarray) -> np.ndarray:
        Z, E = _z(X, C)
        return np.prod(Z[:, None, :] ** E[None, :, :], axis=2)

    def to_dict(self) -> dict:
        return {"name": self.name}


@register_kernel
@dataclass(frozen=True)
class NormalisedRBFFeatures:
    """φ_j(s) = exp(−|z − c_j|²/2) / Σ_i exp(−|z − c_i|²/2): rows before origin and scale are c_j."""

    name = "normalised_rbf"

    def gram(self, X: np.ndarray, C: np.ndarray) -> np.ndarray:
        from scipy.spatial.distance import cdist  # imported when first used, as in kernels.py
        Z, P = _z(X, C)
        d2 = cdist(Z, P, "sqeuclidean")
        d2 -= d2.min(axis=1, keepdims=True)
        np.exp(-0.5 * d2, out=d2)
        d2 /= d2.sum(axis=1, keepdims=True)
        return d2


def feature_map(kind: str, d: int, lows, highs, rbf_centres: int = 9, rbf_width: float = 1.0
                ) -> tuple[MonomialFeatures | NormalisedRBFFeatures, np.ndarray]:
    """The basis and its centres array for ``kind`` over the box [lows, highs] (None: z = s)."""
    if kind not in FEATURES:
        raise SettingsError(f"features: unknown kind {kind!r}; choose one of {', '.join(FEATURES)}")
    if lows is None:
        if kind == "rbf":
            raise SettingsError("rbf features need the state box (minStateValues, maxStateValues)")
        lows, highs = np.full(d, -1.0), np.full(d, 1.0)
    lows, highs = np.asarray(lows, float), np.asarray(highs, float)
    free = [i for i in range(d) if highs[i] > lows[i]]
    if kind == "rbf":
        n = max(int(rbf_centres), 1)
        spacing = np.where(highs > lows, (highs - lows) / max(n - 1, 1), 1.0)
        origin, scale = lows, np.where(highs > lows, rbf_width * spacing, 1.0)
        axes = [np.arange(n) / rbf_width if i in free else np.zeros(1) for i in range(d)]
        rows = np.array(list(itertools.product(*axes)), dtype=float).reshape(-1, d)
        basis: MonomialFeatures | NormalisedRBFFeatures = NormalisedRBFFeatures()
    else:
        origin = 0.5 * (lows + highs)
        scale = np.where(highs > lows, 0.5 * (highs - lows), 1.0)
        exps = [np.zeros(d)]
        for i in free:
            exps.append(np.eye(d)[i])
        if kind == "quadratic":
            for a, b in itertools.combinations_with_replacement(free, 2):
                exps.append(np.eye(d)[a] + np.eye(d)[b])
        rows = np.array(exps)
        basis = MonomialFeatures()
    return basis, np.vstack([rows, origin, scale])
