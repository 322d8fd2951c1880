"""The packed Cholesky factor of a round's regression system, grown one sample at a time.

The system K(S) + λ diag(c) is symmetric positive definite for c > 0. Its lower factor L grows
one row per sample (O(m²) per sample), so a query is a triangular solve and no inverse is ever
formed; a pivot that rounding (repeated states with tiny costs) would make non-positive is
raised to a floor and counted. :func:`dense_factor` is the from-scratch factorisation
(``naive=True``: the thesis-style algorithm, kept for honest timing).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.linalg import cho_factor, solve_triangular
from scipy.linalg.blas import dtpsv


class PackedFactor:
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


def dense_factor(K: np.ndarray, diag: np.ndarray):
    """scipy's Cholesky factor of K with its diagonal replaced by ``diag`` (for ``cho_solve``)."""
    A = K.copy()
    A[np.diag_indices_from(A)] = diag
    return cho_factor(A, lower=True, check_finite=False)
