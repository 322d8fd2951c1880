"""The C library's math, one element at a time, for the batched episodes (`batch`).

A robot's episode must come out the same to the bit whether it ran alone (`walker`, `controller`
and `mujoco_sim` compute with `math` on floats) or in a batch (NumPy over the robots). NumPy's
+, −, ×, ÷, sin, cos, remainder and radians are the C library's operations there; its SIMD exp,
arcsin, arccos, arctan2, tan and power round differently in the last place on this AVX-512
machine (200,000 samples: exp 4.6 %, arctan2 7.7 %, arccos 9.4 %, x**2 0.09 % differ), and a
last-place difference grows in a walk that falls or not. Those go through `math` here: a map over
Python floats, about 0.1 µs an element.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from itertools import repeat

import numpy as np


def elementwise(fn: Callable[..., float], *args) -> np.ndarray:
    """`fn` (a `math` function of floats) on each element of its arguments: arrays of one shape,
    or floats that hold for every element."""
    arrays = [np.asarray(a, float) for a in args]
    shape = next((a.shape for a in arrays if a.ndim), ())
    if any(a.ndim and a.shape != shape for a in arrays):
        raise ValueError(f"elementwise takes arrays of one shape, got {[a.shape for a in arrays]}")
    values = map(fn, *(a.ravel().tolist() if a.ndim else repeat(float(a)) for a in arrays))
    return np.fromiter(values, float, math.prod(shape)).reshape(shape)
