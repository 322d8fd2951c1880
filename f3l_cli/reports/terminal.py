"""A GridReport on the terminal (stderr): a row per cell, the events the task declares marked
beside the costs, and the summary in a line."""

from __future__ import annotations

from f3l_cli.reports import held_out
from f3l_cli.reports.grid_report import Cell, GridReport


def _marks(report: GridReport, cell: Cell, prefix: str = "") -> str:
    """The marks of the events that happened in a cell (``prefix`` "default_": to the defaults),
    each with its count when repeats make one (F, F2)."""
    out = ""
    for e in (count.event for count in report.summary.events):
        happened = cell.values.get(prefix + e.field)
        if happened:
            out += f" {e.mark}" if happened is True else f" {e.mark}{happened}"
    return out


def table(report: GridReport) -> None:
    from rich.console import Console
    from rich.table import Table
    t = Table(title=f"{report.policy} policy vs the task's defaults")
    for name in report.states:
        t.add_column(name, justify="right")
    for col in ("cost", "defaults", "difference"):
        t.add_column(col, justify="right")
    fmt = lambda v: "failed" if v is None else f"{v:.4g}"  # noqa: E731
    spread = lambda c, k: f" ± {c.values[k + '_std']:.2g}" if c.values.get(k + "_std") is not None else ""  # noqa: E731
    for c in report.cells:
        diff = c.cost - c.default_cost if c.cost is not None and c.default_cost is not None else None
        t.add_row(*[f"{v:.3g}" for v in c.state.values()], fmt(c.cost) + spread(c, "cost") + _marks(report, c),
                  fmt(c.default_cost) + spread(c, "default_cost") + _marks(report, c, "default_"), fmt(diff))
    console = Console(stderr=True)
    console.print(t)
    s = report.summary
    line = f"mean cost {fmt(s.cost.mean)} vs defaults {fmt(s.cost.default_mean)}"
    if s.cost.ratio is not None:
        line += f" (ratio {s.cost.ratio:.3f})"
    if report.spread is not None:
        line += (f"; {report.repeats} repeats per cell, the grid mean's spread over them "
                 f"{fmt(report.spread.std)} vs {fmt(report.spread.default_std)}")
    for count in s.events:
        line += f"; {count.event.plural} {count.policy} vs {count.defaults} ({count.event.mark})"
    line += f"; {s.cost.worse} cells worse and {s.cost.better} better by > {s.tolerance}"
    console.print(line)
    if report.held_out is not None:
        console.print(held_out.line(report.held_out, report.held_out_seed))
