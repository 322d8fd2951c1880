"""An evaluation's episodes gathered into its GridReport: a cell per state (its repeats averaged),
the costs compared with the defaults', the fields the task declares summarized, the spread over
repeats and a held-out set's statistics. Only the task's ``reporting`` names summary fields.
"""

from __future__ import annotations

import numpy as np

from f3l_cli.reports import held_out
from f3l_cli.reports.evaluation import Evaluation
from f3l_cli.reports.grid_report import Cell, Comparison, EventCount, GridReport, Spread, Summary
from f3l_cli.runs.rundir import utc_now
from f3l_cli.tasks.reporting import Reporting
from f3l_cli.tasks.rollout import Outcome

Pair = tuple[Outcome, Outcome]  # one episode of a cell: the policy's and the defaults', with the same noise


def aggregate(evaluation: Evaluation, episodes: list[list[Pair]]) -> GridReport:
    """The report of ``episodes``: per cell, per repeat, the policy's and the defaults' outcome."""
    ev, policy = evaluation, evaluation.policy
    absolute = policy.defaults + ev.offsets  # what the episodes ran (a one-state query can differ in the last bits)
    cells = tuple(cell(dict(zip(policy.states, map(float, s))), dict(zip(policy.parameters, a.tolist())), pairs)
                  for s, a, pairs in zip(ev.states, absolute, episodes))
    summary = summarize(cells, ev.reporting)
    return GridReport(
        policy=ev.label, source=str(ev.path), primitives=tuple(p.name for p in policy.primitives),
        performer=ev.task.performer, task_options=ev.task.options, structure=policy.structure_name,
        seed=policy.seed, overrides=policy.overrides, evaluated=utc_now(), units=ev.units, states=policy.states,
        axes=ev.axes, cells=cells, curves=policy.curves, reporting=ev.reporting,
        summary=summary, repeats=ev.repeats, spread=spread(cells, ev.repeats) if ev.repeats > 1 else None,
        held_out=held_out.statistics(cells, ev.repeats, ev.reporting, summary.cost) if ev.held_out else None,
        held_out_seed=ev.noise_root if ev.held_out else None)


def cell(state: dict[str, float], parameters: dict[str, float], pairs: list[Pair]) -> Cell:
    """A cell of one episode as it ran, or of several as their mean, with every episode kept."""
    episodes = [_episode(mine, default) for mine, default in pairs]
    if len(episodes) == 1:
        return Cell(state, parameters, episodes[0])
    return Cell(state, parameters, _over_repeats(episodes), tuple(episodes))


def _episode(mine: Outcome, default: Outcome) -> dict:
    """One episode of a cell, policy and defaults: costs, the task's summary, errors."""
    out: dict = {"cost": mine.cost, "default_cost": default.cost}
    for prefix, o in (("", mine), ("default_", default)):
        for key, value in (o.info or {}).items():
            out[prefix + key] = value
        if o.error:
            out[prefix + "error"] = o.error
        if o.traceback:
            out[prefix + "traceback"] = o.traceback
    return out


def _over_repeats(episodes: list[dict]) -> dict:
    """A cell over its repeats: mean costs (None if any repeat failed) and their sample standard
    deviation; of the task's summary, how many repeats were true (an event's count) and the mean
    of numbers."""
    out: dict = {}
    for key in dict.fromkeys(k for e in episodes for k in e):
        values: list = [e.get(key) for e in episodes]
        if key in ("cost", "default_cost"):
            ok = all(v is not None for v in values)
            out[key] = float(np.mean(values)) if ok else None
            out[f"{key}_std"] = float(np.std(values, ddof=1)) if ok else None
        elif key.endswith(("error", "traceback")):
            out[key] = next(v for v in values if v)
        elif all(isinstance(v, bool) for v in values):
            out[key] = sum(values)
        elif all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
            out[key] = float(np.mean(values))
    return out


def summarize(cells: tuple[Cell, ...], reporting: Reporting) -> Summary:
    """Means over the cells both policy and defaults evaluated; each event the cells report
    counted (with repeats, its episodes), each other cost compared as the cost is."""
    both = [c for c in cells if c.compared]
    present = both[0].values if both else {}
    return Summary(
        _compare(both, "cost", reporting.tolerance), len(cells) - len(both), reporting.tolerance,
        tuple(EventCount(e, sum(int(c.values.get(e.field) or 0) for c in cells),
                         sum(int(c.values.get(f"default_{e.field}") or 0) for c in cells))
              for e in reporting.events if e.field in present),
        tuple((cost, _compare(both, cost.field, reporting.tolerance)) for cost in reporting.costs
              if cost.field in present))


def _compare(both: list[Cell], field: str, tolerance: float) -> Comparison:
    """A cost of the compared cells, the policy's beside the defaults' (``default_`` + field)."""
    mine = [c.values[field] for c in both]
    base = [c.values[f"default_{field}"] for c in both]
    return Comparison(float(np.mean(mine)) if both else None, float(np.mean(base)) if both else None,
                      sum(m > b + tolerance for m, b in zip(mine, base)),
                      sum(m < b - tolerance for m, b in zip(mine, base)))


def spread(cells: tuple[Cell, ...], repeats: int) -> Spread:
    """The grid's mean cost in each repeat (over the cells where every episode ran), and their spread."""
    both = [c for c in cells if c.compared]
    mine = [float(np.mean([c.repeats[r]["cost"] for c in both])) for r in range(repeats)] if both else []
    base = [float(np.mean([c.repeats[r]["default_cost"] for c in both])) for r in range(repeats)] if both else []
    return Spread(tuple(mine), tuple(base), float(np.std(mine, ddof=1)) if mine else None,
                  float(np.std(base, ddof=1)) if base else None)
