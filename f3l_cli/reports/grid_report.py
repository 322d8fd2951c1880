"""What one `f3l evaluate` produced, as records: the cells, the costs beside the defaults', the
summaries of the fields the task declares, the spread over repeats and, for a held-out set, its
statistics. ``to_json`` is the stored form of ``grid.json`` / ``random.json``, key for key as
every earlier report wrote it (`f3l runs` and the figures read old ones back).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from f3l_cli.tasks.reporting import Cost, Event, Reporting


@dataclass(frozen=True)
class Cell:
    """One state: the parameters the policy ran there and what its episode measured (with
    repeats, their mean), policy and defaults side by side: ``cost``, ``default_cost``, the
    task's summary under its own keys and ``default_`` ones, errors, spreads."""

    state: dict[str, float]
    parameters: dict[str, float]
    values: dict
    repeats: tuple[dict, ...] = ()  # every episode, when the cell has more than one

    @property
    def cost(self) -> float | None:
        return self.values["cost"]

    @property
    def default_cost(self) -> float | None:
        return self.values["default_cost"]

    @property
    def compared(self) -> bool:
        """Both the policy and the defaults have a cost here (the cells the means are over)."""
        return self.cost is not None and self.default_cost is not None

    @property
    def episodes(self) -> tuple[dict, ...]:
        """One entry per episode: the repeats, or the cell's one episode."""
        return self.repeats or (self.values,)

    def to_json(self) -> dict:
        return {"state": self.state, "parameters": self.parameters, **self.values,
                **({"repeats": list(self.repeats)} if self.repeats else {})}

    @classmethod
    def from_json(cls, stored: dict) -> "Cell":
        values = {k: v for k, v in stored.items() if k not in ("state", "parameters", "repeats")}
        return cls(stored["state"], stored["parameters"], values, tuple(stored.get("repeats", ())))


@dataclass(frozen=True)
class Comparison:
    """A cost over the compared cells: both means, and the cells where the policy's is higher
    (worse) or lower (better) than the defaults' by more than the tolerance."""

    mean: float | None
    default_mean: float | None
    worse: int
    better: int

    @property
    def difference(self) -> float | None:
        return None if self.mean is None or self.default_mean is None else self.mean - self.default_mean

    @property
    def ratio(self) -> float | None:
        return None if not self.default_mean or self.mean is None else self.mean / self.default_mean


@dataclass(frozen=True)
class EventCount:
    """How often an event happened over the grid (with repeats, in how many episodes)."""

    event: Event
    policy: int
    defaults: int


@dataclass(frozen=True)
class Summary:
    """The grid at a glance: the cost compared, and each declared field the cells report."""

    cost: Comparison
    failed_cells: int
    tolerance: float
    events: tuple[EventCount, ...] = ()
    costs: tuple[tuple[Cost, Comparison], ...] = ()

    def to_json(self) -> dict:
        c = self.cost
        out = {"mean_cost": c.mean, "default_mean_cost": c.default_mean, "difference": c.difference,
               "ratio": c.ratio, "failed_cells": self.failed_cells, "cells_worse": c.worse, "cells_better": c.better,
               "tolerance": self.tolerance}
        for e in self.events:
            out[e.event.plural] = e.policy
            out[f"default_{e.event.plural}"] = e.defaults
        for cost, comparison in self.costs:
            out[f"mean_{cost.field}"] = comparison.mean
            out[f"default_mean_{cost.field}"] = comparison.default_mean
            out[f"{cost.name}_cells_worse"] = comparison.worse
            out[f"{cost.name}_cells_better"] = comparison.better
        return out


@dataclass(frozen=True)
class Spread:
    """With repeats: the grid's mean cost in each repeat, and its sample standard deviation."""

    mean_costs: tuple[float, ...]
    default_mean_costs: tuple[float, ...]
    std: float | None
    default_std: float | None


@dataclass(frozen=True)
class EventRate:
    """An event per episode on a held-out set: the rate with its 95 % interval, and the states
    where it happened at least once; policy, then defaults."""

    event: Event
    rate: float
    interval: tuple[float, float]
    states_with: int
    default_rate: float
    default_interval: tuple[float, float]
    default_states_with: int

    @property
    def ratio(self) -> float | None:
        return self.rate / self.default_rate if self.default_rate else None


@dataclass(frozen=True)
class HeldOut:
    """A held-out set's statistics over the compared states (none where no state was)."""

    states: int
    repeats: int
    episodes: int
    median_cost: float | None = None
    default_median_cost: float | None = None
    rates: tuple[EventRate, ...] = ()
    share_worse: float | None = None
    share_better: float | None = None

    def to_json(self) -> dict:
        out: dict = {"states": self.states, "repeats": self.repeats, "episodes": self.episodes}
        if self.median_cost is None:
            return out
        for prefix, median in (("", self.median_cost), ("default_", self.default_median_cost)):
            out[f"{prefix}median_cost"] = median
            for r in self.rates:
                noun = r.event.noun
                rate, interval, states = (r.rate, r.interval, r.states_with) if not prefix else \
                    (r.default_rate, r.default_interval, r.default_states_with)
                out[f"{prefix}{noun}_rate"] = rate
                out[f"{prefix}{noun}_rate_95"] = list(interval)
                out[f"{prefix}states_with_a_{noun}"] = states
        for r in self.rates:
            out[f"{r.event.noun}_ratio"] = r.ratio
        out["share_worse"] = self.share_worse
        out["share_better"] = self.share_better
        return out


@dataclass(frozen=True)
class GridReport:
    """One evaluation: what was evaluated (policy, task, states), every cell, and the summaries.
    A held-out set (``held_out`` set) drew its states at random inside the axes' box."""

    policy: str  # "final" or "step ID"
    source: str  # the run directory or policy file
    primitives: tuple[str, ...]
    performer: str
    task_options: dict
    structure: str | None
    seed: int | None
    overrides: tuple[str, ...]
    evaluated: str
    units: dict[str, str]
    states: tuple[str, ...]
    axes: tuple[np.ndarray, ...]
    cells: tuple[Cell, ...]
    curves: dict[str, tuple[tuple[int, float | None], ...]]
    reporting: Reporting
    summary: Summary
    repeats: int = 1
    spread: Spread | None = None  # with repeats
    held_out: HeldOut | None = None
    held_out_seed: int | None = None  # the seed the held-out states were drawn with

    @property
    def varying(self) -> list[int]:
        """The states the axes vary (at most two)."""
        return [i for i, a in enumerate(self.axes) if len(a) > 1]

    @property
    def name(self) -> str:
        """The stem of the report's JSON and CSV files."""
        return "grid" if self.held_out is None else "random"

    def where(self) -> dict:
        """The grid's axes (LO, HI, N), or the held-out set's count, seed and box."""
        if self.held_out is None:
            return {name: [float(a[0]), float(a[-1]), len(a)] for name, a in zip(self.states, self.axes)}
        return {"states": len(self.cells), "seed": self.held_out_seed,
                "box": {name: [float(a[0]), float(a[-1])] for name, a in zip(self.states, self.axes)}}

    def to_json(self) -> dict:
        out = self.summary.to_json()
        if self.spread is not None:
            s = self.spread
            out.update({"repeats": self.repeats, "repeat_mean_costs": list(s.mean_costs),
                        "repeat_default_mean_costs": list(s.default_mean_costs), "mean_cost_std": s.std,
                        "default_mean_cost_std": s.default_std})
        out.update({"source": self.source, "policy": self.policy, "primitives": list(self.primitives),
                    "task": {"performer": self.performer, "options": self.task_options},
                    "structure": self.structure, "seed": self.seed, "overrides": list(self.overrides),
                    "evaluated": self.evaluated, "units": self.units, "cells": [c.to_json() for c in self.cells],
                    "curves": {k: [list(p) for p in c] for k, c in self.curves.items()}})
        if self.held_out is None:
            out["grid"] = self.where()
        else:
            out["random"] = self.where()
            out["held_out"] = self.held_out.to_json()
        return out
