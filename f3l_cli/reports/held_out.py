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


def statistics(cells: list[dict], repeats: int, tolerance: float) -> dict:
    """Median costs and fall rates (per episode, with their 95 % intervals) of policy and defaults,
    over the states both evaluated; the means, worse and better counts are `summarize`'s."""
    both = [c for c in cells if c["cost"] is not None and c["default_cost"] is not None]
    out: dict = {"states": len(cells), "repeats": repeats, "episodes": len(cells) * repeats}
    if not both:
        return out
    for prefix in ("", "default_"):
        out[f"{prefix}median_cost"] = float(np.median([c[prefix + "cost"] for c in both]))
        if prefix + "fell" in both[0]:
            falls = sum(int(c.get(prefix + "fell") or 0) for c in both)
            episodes = len(both) * repeats
            out[f"{prefix}fall_rate"] = falls / episodes
            out[f"{prefix}fall_rate_95"] = list(wilson(falls, episodes))
            out[f"{prefix}states_with_a_fall"] = sum(bool(c.get(prefix + "fell")) for c in both)
    if "fall_rate" in out:
        out["fall_ratio"] = out["fall_rate"] / out["default_fall_rate"] if out["default_fall_rate"] else None
    out["share_worse"] = sum(c["cost"] > c["default_cost"] + tolerance for c in both) / len(both)
    out["share_better"] = sum(c["cost"] < c["default_cost"] - tolerance for c in both) / len(both)
    return out


def line(report: dict) -> str:
    """The held-out set in one line, for the terminal."""
    s = report["held_out"]
    text = (f"held-out: {s['states']} random states (seed {report['random']['seed']}) x {s['repeats']} repeats; "
            f"median cost {s.get('median_cost', float('nan')):.4g} vs {s.get('default_median_cost', float('nan')):.4g}")
    if "fall_rate" in s:
        lo, hi = s["fall_rate_95"]
        dlo, dhi = s["default_fall_rate_95"]
        text += (f"; fall rate {100 * s['fall_rate']:.1f} % [{100 * lo:.1f}, {100 * hi:.1f}] vs "
                 f"{100 * s['default_fall_rate']:.1f} % [{100 * dlo:.1f}, {100 * dhi:.1f}] (95 %)")
    return text + f"; {100 * s.get('share_worse', 0):.1f} % of states worse"
