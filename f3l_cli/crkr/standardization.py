"""Cost standardization (thesis section 3.2.2): a cost is judged against its neighbours' costs.

The pool is a ring buffer of the last ``o`` accepted (state, raw cost) pairs. Once full, a new
cost c at state s becomes č = exp((c - mean(C_m)) / std(C_m)) over the costs C_m of the m pool
states nearest to s, provided all of them lie within the admissible distance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# exp() overflows float64 past ~709.78; a z-score that large is rejected by any finite
# maximumCostStandardized anyway, and with an infinite one it is capped here.
_MAX_EXPONENT = 700.0


@dataclass
class Pool:
    """Ring buffer of the last ``size`` (state, cost) pairs; ``count`` = pairs ever pushed."""

    states: np.ndarray  # (size, d)
    costs: np.ndarray  # (size,)
    count: int = 0

    @classmethod
    def empty(cls, size: int, d: int) -> "Pool":
        return cls(np.zeros((size, d)), np.zeros(size), 0)

    @property
    def size(self) -> int:
        return self.costs.shape[0]

    @property
    def full(self) -> bool:
        return self.size > 0 and self.count >= self.size

    def push(self, state: np.ndarray, cost: float) -> None:
        if self.size == 0:
            return
        i = self.count % self.size
        self.states[i] = state
        self.costs[i] = cost
        self.count += 1

    def filled(self) -> tuple[np.ndarray, np.ndarray]:
        """The pairs held, oldest first."""
        n = min(self.count, self.size)
        if self.count <= self.size:
            return self.states[:n].copy(), self.costs[:n].copy()
        order = np.roll(np.arange(self.size), -(self.count % self.size))
        return self.states[order], self.costs[order]


def standardized_cost(cost: float, neighbour_costs: np.ndarray) -> float | None:
    """č = exp((c - mean) / std) with the sample standard deviation (ddof = 1, as Matlab's std).

    Returns None when the neighbours' costs do not vary (std = 0): there is nothing to
    standardize against, so the raw cost is used.
    """
    sd = float(np.std(neighbour_costs, ddof=1))
    if not sd > 0.0:
        return None
    z = (cost - float(np.mean(neighbour_costs))) / sd
    return math.exp(min(z, _MAX_EXPONENT))


def neighbour_costs(pool: Pool, state: np.ndarray, m: int, max_distance: float) -> np.ndarray | None:
    """Costs of the m pool states nearest to ``state``, or None if any is too far away."""
    d2 = np.einsum("ij,ij->i", pool.states - state, pool.states - state)
    nearest = np.argpartition(d2, m - 1)[:m] if m < d2.shape[0] else np.arange(d2.shape[0])
    if np.sqrt(d2[nearest].max()) > max_distance:
        return None
    return pool.costs[nearest]
