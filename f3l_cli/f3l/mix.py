"""Mixes and combining functions.

The thesis' combining function receives a matrix whose rows are the primitives' outputs and
whose columns are the parameters. Here each row is placed in the full parameter vector (zeros
where the primitive does not map) and comes with a boolean ``mask`` of the same shape, so a
user's ``module:function`` is ``f(outputs (k, P), mask (k, P)) -> (P,)``. The default ⊕ (oplus)
concatenates outputs that map to different parameters and adds outputs that map to the same one:
the column sums.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from f3l_cli.errors import StructureError, TaskError
from f3l_cli.tasks.registry import import_object

OPLUS = "oplus"


def oplus(outputs: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """⊕: concatenate different parameters, add shared ones."""
    return np.where(mask, outputs, 0.0).sum(axis=0)


def combining_function(reference: str) -> Callable[[np.ndarray, np.ndarray], np.ndarray]:
    """'oplus' or a user's ``module:function``."""
    if reference == OPLUS:
        return oplus
    if ":" not in reference:
        raise StructureError(f"unknown combining function {reference!r}: use 'oplus' or 'module:function'")
    fn = import_object(reference, "combining function")
    if not callable(fn):
        raise TaskError(f"combining function {reference!r} is not callable")
    return fn


def combine_outputs(reference: str, outputs: list[np.ndarray], mappings: list[tuple[str, ...]],
                    parameters: tuple[str, ...]) -> np.ndarray:
    """Combine per-primitive outputs (each (q, g_i) over ``mappings[i]``) into (q, len(parameters))."""
    q = outputs[0].shape[0] if outputs else 0
    k, P = len(outputs), len(parameters)
    placed = np.zeros((k, q, P))
    mask = np.zeros((k, P), dtype=bool)
    for i, (out, names) in enumerate(zip(outputs, mappings)):
        cols = [parameters.index(n) for n in names]
        placed[i][:, cols] = out
        mask[i, cols] = True
    if reference == OPLUS:
        return placed.sum(axis=0)
    fn = combining_function(reference)
    rows = []
    for j in range(q):
        try:
            value = np.asarray(fn(placed[:, j, :].copy(), mask.copy()), dtype=float)
        except Exception as exc:  # user code
            raise TaskError(f"combining function {reference!r} raised {type(exc).__name__}: {exc}") from None
        if value.shape != (P,) or not np.isfinite(value).all():
            raise TaskError(f"combining function {reference!r} must return {P} finite values, "
                            f"got shape {value.shape}")
        rows.append(value)
    return np.array(rows).reshape(q, P)
