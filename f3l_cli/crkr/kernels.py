"""Kernels: how far what was learned at one state carries to another.

A kernel is a small frozen object with ``gram(X, Y)`` (the matrix of k between rows) and
``diag(X)`` (k(x, x) per row), plus ``to_dict``/``kernel_from_dict`` so that a stored
primitive names the kernel each of its blocks was learned with. Register your own with
:func:`register_kernel`.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Protocol

import numpy as np

from f3l_cli.errors import SettingsError


class Kernel(Protocol):
    name: str

    def gram(self, X: np.ndarray, Y: np.ndarray) -> np.ndarray: ...

    def diag(self, X: np.ndarray) -> np.ndarray: ...

    def to_dict(self) -> dict: ...


@dataclass(frozen=True)
class GaussianKernel:
    """k(a, b) = M exp(-||a - b||² / (2 σ²)), the thesis' default (``kernelStdDev``, ``kernelMultiplier``)."""

    std_dev: float
    multiplier: float = 1.0
    name = "gaussian"

    def __post_init__(self) -> None:
        if not (np.isfinite(self.std_dev) and self.std_dev > 0):
            raise SettingsError(f"kernelStdDev must be a finite positive number, got {self.std_dev}")
        if not (np.isfinite(self.multiplier) and self.multiplier > 0):
            raise SettingsError(f"kernelMultiplier must be a finite positive number, got {self.multiplier}")

    def gram(self, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
        # Squared distances pair by pair (no |x|²+|y|²-2xy cancellation); a single query row,
        # the hot path of sampling and training, skips cdist's call overhead.
        if X.shape[0] == 1:
            diff = Y - X
            d2 = np.einsum("ij,ij->i", diff, diff)[None, :]
        elif Y.shape[0] == 1:
            diff = X - Y
            d2 = np.einsum("ij,ij->i", diff, diff)[:, None]
        else:
            from scipy.spatial.distance import cdist  # scipy.spatial: ~0.25 s to import, here when first used
            d2 = cdist(X, Y, "sqeuclidean")
        d2 *= -0.5 / (self.std_dev * self.std_dev)
        np.exp(d2, out=d2)
        if self.multiplier != 1.0:
            d2 *= self.multiplier
        return d2

    def diag(self, X: np.ndarray) -> np.ndarray:
        return np.full(X.shape[0], self.multiplier)

    def to_dict(self) -> dict:
        return {"name": self.name, **asdict(self)}


_KERNELS: dict[str, type] = {"gaussian": GaussianKernel}


def register_kernel(cls: type) -> type:
    """Make a kernel class loadable from stored primitives by its ``name`` (usable as a decorator)."""
    _KERNELS[cls.name] = cls
    return cls


def kernel_from_dict(data: dict) -> Kernel:
    fields = dict(data)
    name = fields.pop("name", None)
    if name not in _KERNELS:
        raise SettingsError(f"unknown kernel {name!r}; known: {sorted(_KERNELS)}")
    return _KERNELS[name](**fields)
