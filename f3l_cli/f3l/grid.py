"""An evaluation grid's axis as a typed record: one state's ``LO:HI:N``, read and checked once.

The compiler reads a structure's ``evaluation.grid`` into :class:`GridAxis` records that the
plan keeps; `f3l evaluate` reads its ``--grid VAR=LO:HI:N`` options, and the grid a policy file
stores, with the same :meth:`GridAxis.read`, and takes the points from :meth:`GridAxis.points`.
The stored form (resolved.json, a policy's source) stays the text as written, ``VAR=LO:HI:N``
(:attr:`GridAxis.spec`). Also the bound on how many cells one evaluation runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

MAX_GRID_CELLS = 40_000  # cells (times repeats) of one evaluation: 201 x 201, or hours of robot time


@dataclass(frozen=True)
class GridAxis:
    """One state's axis of an evaluation grid: ``count`` points from ``low`` to ``high``."""

    state: str
    low: float
    high: float
    count: int
    text: str  # LO:HI:N as written, which the stored forms keep

    @classmethod
    def read(cls, state: str, text: str, low: float, high: float) -> GridAxis:
        """The axis ``LO:HI:N`` of ``state`` inside the task's range [low, high]; a ValueError
        says what is wrong with it."""
        parts = text.split(":")
        if len(parts) != 3:
            raise ValueError("expected LO:HI:N")
        try:
            lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
        except ValueError:
            raise ValueError("LO and HI must be numbers and N a whole number") from None
        if not (math.isfinite(lo) and math.isfinite(hi) and low <= lo <= hi <= high):
            raise ValueError(f"need LO <= HI inside the task's range [{low}, {high}]")
        if n < 1:
            raise ValueError("N must be at least 1")
        if n == 1 and lo != hi:
            raise ValueError(f"N=1 is a single point, but LO and HI differ; pin the state with {lo:g}:{lo:g}:1 "
                             "or give N >= 2")
        if n > MAX_GRID_CELLS:
            raise ValueError(f"N={n} is more points than one evaluation runs (at most {MAX_GRID_CELLS} cells)")
        return cls(state, lo, hi, n, text)

    @property
    def spec(self) -> str:
        """``VAR=LO:HI:N``, the form `f3l evaluate --grid` takes and the stored forms keep."""
        return f"{self.state}={self.text}"

    def points(self) -> np.ndarray:
        """The axis' values, evenly spaced."""
        return np.linspace(self.low, self.high, self.count)
