"""A step's end confirmed at its own training states (``settings.confirm``).

After a search, CrKR++ samples around the gait the search's hints made; each sample is a mean of
noisy walks, and a run of lucky draws can move the units away from a gait that walked better.
Once the sampling has ended, the end mix and the mix the sampling started from walk at the same
training states with the same task generators (common random numbers: the difference is the
mixes', not the noise's), and the step keeps the mix with the lower mean cost. The states are
drawn uniformly in the step's ranges from a stream of their own: never the test grid, which
judges the learning curve and picks nothing.
"""

from __future__ import annotations

import numpy as np

from f3l_cli.f3l.schema import ConfirmSettings

END, START = 0, 1  # the two mixes, in walk order: the sampling's end first


class Confirm:
    """The walks of one step's confirmation, their costs and its verdict."""

    def __init__(self, settings: ConfirmSettings, ranges: np.ndarray, seed: np.random.SeedSequence):
        rng = np.random.default_rng(seed)
        lows, highs = ranges[:, 0], ranges[:, 1]
        self.settings = settings
        #: the training states both mixes walk at, (states, len(plan.states)); pinned states stay pinned
        self.states = lows + (highs - lows) * rng.random((settings.states, len(lows)))
        #: the walked costs in walk order; None where a walk failed
        self.costs: list[float | None] = []

    @property
    def over(self) -> bool:
        return len(self.costs) >= self.settings.walks

    def walk(self, k: int) -> tuple[int, int, int]:
        """Walk k's mix (END or START), state and repeat: each mix's walks repeat by repeat."""
        per_mix = self.settings.states * self.settings.repeats
        mix, rest = divmod(k, per_mix)
        repeat, state = divmod(rest, self.settings.states)
        return mix, state, repeat

    def keeps_start(self) -> bool:
        """Whether the sampling's start walked better than its end."""
        return verdict(self.settings, self.costs)[2]


def verdict(settings: ConfirmSettings, costs: list[float | None]) -> tuple[float, float, bool]:
    """Each mix's mean cost over its walks (inf for a mix with a failed walk), the end's first, and
    whether the start is kept: only where it walked better (a tie keeps the end)."""
    per_mix = settings.states * settings.repeats
    means = []
    for mix in (END, START):
        walked = costs[mix * per_mix:(mix + 1) * per_mix]
        values = [c for c in walked if c is not None]
        means.append(float(np.mean(values)) if values and len(values) == len(walked) else float("inf"))
    return means[0], means[1], means[1] < means[0]
