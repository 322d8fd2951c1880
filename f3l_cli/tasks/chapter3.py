"""The thesis' section 3.4 test problems, as tasks.

Each follows the task protocol (``state_space``, ordered ``parameters`` with their defaults,
``cost(state, params)`` with absolute parameters) and adds a vectorised ``costs`` for fast grid
evaluation and, where the optimum is known in closed form, ``optimum(states)``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np


def beale(a, b):
    """Minimum 0 at (3, 0.5)."""
    return (1.5 - a + a * b) ** 2 + (2.25 - a + a * b**2) ** 2 + (2.625 - a + a * b**3) ** 2


def goldstein_price(a, b):
    """Minimum 3 at (0, -1)."""
    first = 1 + (a + b + 1) ** 2 * (19 - 14 * a + 3 * a**2 - 14 * b + 6 * a * b + 3 * b**2)
    second = 30 + (2 * a - 3 * b) ** 2 * (18 - 32 * a + 12 * a**2 + 48 * b - 36 * a * b + 27 * b**2)
    return first * second


def booth(a, b):
    """Minimum 0 at (1, 3)."""
    return (a + 2 * b - 7) ** 2 + (2 * a + b - 5) ** 2


def landscape_weights(s):
    """The hat weights w1, w2, w3 of the thesis over s in [-50, 50]."""
    s = np.asarray(s, dtype=float)
    w1 = np.where(s <= 0, -s / 50.0, 0.0)
    w2 = np.where(s <= 0, (s + 50.0) / 50.0, (50.0 - s) / 50.0)
    w3 = np.where(s <= 0, 0.0, s / 50.0)
    return w1, w2, w3


class _Problem(ABC):
    state_space: dict[str, tuple[float, float]]
    parameters: dict[str, float]

    def __init__(self, **options):
        if options:
            raise TypeError(f"{type(self).__name__} takes no options, got {sorted(options)}")

    def cost(self, state, params) -> float:
        return float(self.costs(np.atleast_2d(state), np.atleast_2d(params))[0])

    @abstractmethod
    def costs(self, states: np.ndarray, params: np.ndarray) -> np.ndarray:
        """Costs of many (state, absolute parameters) rows at once, (q,)."""


class ArtificialLandscape(_Problem):
    """γ(s) = (a, b) through a blend of Beale, Goldstein-Price and Booth; s in [-50, 50].

    C = w1(s)·1000|Beale| + w2(s)·10|GoldsteinPrice| + w3(s)·1000|Booth|.
    """

    state_space = {"s": (-50.0, 50.0)}
    parameters = {"a": 0.0, "b": 0.0}
    known_minima = {-50.0: (3.0, 0.5), 0.0: (0.0, -1.0), 50.0: (1.0, 3.0)}

    def costs(self, states, params):
        s = np.asarray(states, dtype=float)[:, 0]
        a, b = np.asarray(params, dtype=float).T
        w1, w2, w3 = landscape_weights(s)
        return w1 * 1000 * np.abs(beale(a, b)) + w2 * 10 * np.abs(goldstein_price(a, b)) + w3 * 1000 * np.abs(booth(a, b))


class TriangularWave(_Problem):
    """Approximate f(x) = arcsin(sin x); cost (f(s) - γ(s))². Two periods: s in [-2π, 2π]."""

    state_space = {"x": (-2 * np.pi, 2 * np.pi)}
    parameters = {"y": 0.0}

    @staticmethod
    def target(states):
        return np.arcsin(np.sin(np.asarray(states, dtype=float)[:, 0]))

    def optimum(self, states):
        return self.target(states)[:, None]

    def costs(self, states, params):
        return (self.target(states) - np.asarray(params, dtype=float)[:, 0]) ** 2


class Bivariate(_Problem):
    """Approximate f(x, y) = exp(-sqrt(x² + y²)); cost (f(s) - γ(s))², s in [-2, 2]²."""

    state_space = {"x": (-2.0, 2.0), "y": (-2.0, 2.0)}
    parameters = {"z": 0.0}

    @staticmethod
    def target(states):
        s = np.asarray(states, dtype=float)
        return np.exp(-np.sqrt(s[:, 0] ** 2 + s[:, 1] ** 2))

    def optimum(self, states):
        return self.target(states)[:, None]

    def costs(self, states, params):
        return (self.target(states) - np.asarray(params, dtype=float)[:, 0]) ** 2
