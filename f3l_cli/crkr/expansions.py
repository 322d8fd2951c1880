"""Primitives as the engine's data: kernel expansions, the baseline a unit starts from, and their
one stored form.

An :class:`Expansion` γ(s) = k(s, centres)ᵀ weights is one learned block; a :class:`Baseline` is
a sum of them plus what a unit needs to continue learning it (the last finished round, the
standardization pool, the sample count). Every file that holds expansions (a unit's saved
state, a peer's, a stored primitive) writes them with :func:`expansion_arrays` and reads them
with :func:`expansions_from_arrays`: arrays ``expansion{i}_centres`` / ``expansion{i}_weights``,
one kernel dict each in the JSON meta; the carried round and pool (``CARRIED``) as arrays of
those names (:func:`carried_arrays`, :func:`baseline_from_arrays`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from f3l_cli.crkr.kernels import Kernel, kernel_from_dict
from f3l_cli.errors import StoredFileError

CARRIED = ("last_states", "last_costs", "pool_states", "pool_costs")  # a Baseline's arrays besides its expansions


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


# -- the stored form ------------------------------------------------------------------------


def expansion_arrays(expansions) -> dict[str, np.ndarray]:
    """The arrays of some expansions, ``expansion{i}_centres`` and ``expansion{i}_weights``."""
    arrays: dict[str, np.ndarray] = {}
    for i, e in enumerate(expansions):
        arrays[f"expansion{i}_centres"] = np.asarray(e.centres, float)
        arrays[f"expansion{i}_weights"] = np.asarray(e.weights, float)
    return arrays


def expansion_kernels(expansions) -> list[dict[str, Any]]:
    """Their kernels, one dict each, for the JSON meta."""
    return [e.kernel.to_dict() for e in expansions]


def expansions_from_arrays(arrays: dict[str, np.ndarray], kernels: list[dict[str, Any]],
                           dims: tuple[int, int] | None = None, what: str = "") -> tuple[Expansion, ...]:
    """The expansions :func:`expansion_arrays` and :func:`expansion_kernels` wrote. With ``dims``
    (d, g), a file read from outside: each is checked and damage is a
    :class:`~f3l_cli.errors.StoredFileError` naming ``what``."""
    if dims is None:
        return tuple(Expansion(kernel_from_dict(k), arrays[f"expansion{i}_centres"], arrays[f"expansion{i}_weights"])
                     for i, k in enumerate(kernels))
    return tuple(_checked(arrays, i, kernel_from_dict(k), *dims, what) for i, k in enumerate(kernels))


def carried_arrays(b: Baseline) -> dict[str, np.ndarray]:
    """A baseline's last round and pool (``CARRIED``), those it has."""
    return {key: np.asarray(getattr(b, key), float) for key in CARRIED if getattr(b, key) is not None}


def baseline_from_arrays(arrays: dict[str, np.ndarray], expansions: tuple[Expansion, ...], n_samples: int) -> Baseline:
    """The baseline of these expansions with the last round and pool :func:`carried_arrays` wrote."""
    return Baseline(expansions, arrays.get("last_states"), arrays.get("last_costs"), arrays.get("pool_states"),
                    arrays.get("pool_costs"), n_samples)


def _checked(arrays: dict[str, np.ndarray], i: int, kernel: Kernel, d: int, g: int, what: str) -> Expansion:
    """Expansion i, checked: its centres (n, d) and weights (·, g) present, finite, and as many
    rows of weights as the kernel gives values over the centres (n for a kernel, fewer for a
    peer's feature map)."""
    out = []
    for key, width in ((f"expansion{i}_centres", d), (f"expansion{i}_weights", g)):
        if key not in arrays:
            raise StoredFileError(f"{what}: damaged (array {key} is missing)")
        a = arrays[key]
        if a.ndim != 2 or a.shape[1] != width:
            raise StoredFileError(f"{what}: damaged ({key} has shape {a.shape}; the primitive maps {d} "
                                  f"state(s) to {g} parameter(s), so it needs (n, {width}))")
        if not np.issubdtype(a.dtype, np.number) or not np.isfinite(a).all():
            raise StoredFileError(f"{what}: damaged ({key} holds NaN, infinite or non-numeric values)")
        out.append(a)
    centres, weights = out
    try:
        with np.errstate(all="ignore"):
            values = kernel.gram(np.zeros((1, d)), centres).shape[1]
    except (ValueError, IndexError):
        values = -1
    if values != weights.shape[0]:
        raise StoredFileError(f"{what}: damaged (expansion{i}'s {centres.shape[0]} centres give {max(values, 0)} "
                              f"kernel values but its weights have {weights.shape[0]} rows)")
    return Expansion(kernel, centres, weights)
