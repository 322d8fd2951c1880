"""The held-out set of `f3l evaluate --random N`: states no one chose a policy by, and its statistics.

A grid names the cells a search could have tuned to; random states drawn with a seed of their
own (never the training seed) inside the evaluation box judge what a policy does between them.
Each state's episodes take their noise from the evaluation seed, the state and the repeat, so
two policies judged with one seed walk the very same episodes, as do the defaults beside them.
"""

from __future__ import annotations

import math

import numpy as np

from f3l_cli.errors import StructureError
from f3l_cli.reports.grid_report import Cell, Comparison, EventRate, HeldOut
from f3l_cli.tasks.reporting import Reporting

DEFAULT_SEED = 2027  # the developers' held-out seed; any seed but the training one will do
MAX_STATES = 10_000
Z95 = 1.959964  # the normal quantile of a two-sided 95 % interval


def draw_states(axes: list[np.ndarray], n: int, seed: int, training_seed: int | None) -> np.ndarray:
    """n states uniform in the box the grid axes span (an axis of one point pins its state)."""
    if not 1 <= n <= MAX_STATES:
        raise StructureError(f"--random must be between 1 and {MAX_STATES} states, got {n}")
    if seed < 0:
        raise StructureError(f"--seed must be an integer ≥ 0, got {seed}")
    if training_seed is not None and seed == int(training_seed):
        raise StructureError(f"--seed {seed} is the policy's training seed: a held-out set needs a seed of its "
                             "own (any other integer ≥ 0)")
    lows = np.array([a[0] for a in axes], dtype=float)
    highs = np.array([a[-1] for a in axes], dtype=float)
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(0x5EED,)))
    return lows + (highs - lows) * rng.random((n, len(axes)))


def wilson(k: int, n: int) -> tuple[float, float]:
    """The 95 % Wilson score interval of a rate k/n (sensible at 0 and at small n)."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    denom = 1 + Z95**2 / n
    centre = (p + Z95**2 / (2 * n)) / denom
    half = Z95 * math.sqrt(p * (1 - p) / n + Z95**2 / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


def statistics(cells: tuple[Cell, ...], repeats: int, reporting: Reporting, cost: Comparison) -> HeldOut:
    """Median costs and the rates of the task's events (per episode, with their 95 % intervals)
    of policy and defaults, over the states both evaluated; the shares of states worse and
    better are the summary's counts (``cost``) over them."""
    both = [c for c in cells if c.compared]
    if not both:
        return HeldOut(len(cells), repeats, len(cells) * repeats)
    episodes = len(both) * repeats
    rates = []
    for event in (e for e in reporting.events if e.field in both[0].values):
        counts = [sum(int(c.values.get(prefix + event.field) or 0) for c in both) for prefix in ("", "default_")]
        states = [sum(bool(c.values.get(prefix + event.field)) for c in both) for prefix in ("", "default_")]
        rates.append(EventRate(event, counts[0] / episodes, wilson(counts[0], episodes), states[0],
                               counts[1] / episodes, wilson(counts[1], episodes), states[1]))
    return HeldOut(len(cells), repeats, len(cells) * repeats,
                   float(np.median([c.cost for c in both])), float(np.median([c.default_cost for c in both])),
                   tuple(rates), cost.worse / len(both), cost.better / len(both))


def line(s: HeldOut, seed: int | None) -> str:
    """The held-out set drawn with ``seed`` in one line, for the terminal."""
    nan = float("nan")
    text = (f"held-out: {s.states} random states (seed {seed}) x {s.repeats} repeats; "
            f"median cost {nan if s.median_cost is None else s.median_cost:.4g} vs "
            f"{nan if s.default_median_cost is None else s.default_median_cost:.4g}")
    for r in s.rates:
        lo, hi = r.interval
        dlo, dhi = r.default_interval
        text += (f"; {r.event.noun} rate {100 * r.rate:.1f} % [{100 * lo:.1f}, {100 * hi:.1f}] vs "
                 f"{100 * r.default_rate:.1f} % [{100 * dlo:.1f}, {100 * dhi:.1f}] (95 %)")
    return text + f"; {100 * (s.share_worse or 0):.1f} % of states worse"
