"""Figures (matplotlib, Agg) and the self-contained HTML report."""

from __future__ import annotations

import base64
import html
from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm, SymLogNorm  # noqa: E402

from f3l_cli.reports.grid_report import Cell, GridReport  # noqa: E402
from f3l_cli.reports.held_out import line  # noqa: E402
from f3l_cli.tasks.reporting import Event  # noqa: E402


def _values(cells: tuple[Cell, ...], key: str) -> np.ndarray:
    return np.array([np.nan if c.values.get(key) is None else c.values[key] for c in cells], dtype=float)


def _happened(cells: tuple[Cell, ...], key: str) -> np.ndarray:
    """Per cell: did the event under ``key`` happen (in some repeat)?"""
    return np.array([bool(c.values.get(key)) for c in cells])


def _marks(cells: tuple[Cell, ...], events: list[Event], prefix: str) -> np.ndarray:
    """Per cell, the marks of the events that happened there (``prefix`` "default_": to the defaults)."""
    return np.array(["".join(e.mark for e in events if c.values.get(prefix + e.field)) for c in cells], dtype=object)


def label(name: str, units: dict | None) -> str:
    """An axis label: the name and, when the task gives one, its unit."""
    unit = (units or {}).get(name)
    return f"{name} ({unit})" if unit else name


def cost_table(ax, values: np.ndarray, marks: np.ndarray | None, rows: np.ndarray, cols: np.ndarray,
               *, title: str, row_label: str, col_label: str, norm=None, cmap="RdYlGn_r"):
    """The thesis' cell tables (Figs. 5.13, 5.17): one coloured cell per state with its cost and,
    under it, its marks (the events that happened there). values and marks: (len(rows),
    len(cols)). Returns the image for a colour bar."""
    im = ax.imshow(values, cmap=cmap, norm=norm, aspect="auto")
    for r in range(values.shape[0]):
        for c in range(values.shape[1]):
            v = values[r, c]
            text = "n/a" if np.isnan(v) else f"{v:.2f}" if abs(v) < 10 else f"{v:.3g}"
            if marks is not None and marks[r, c]:
                text += "\n" + marks[r, c]
            ax.text(c, r, text, ha="center", va="center", fontsize=6.5)
    ax.set_xticks(range(len(cols)), [f"{v:+.2f}" for v in cols], fontsize=7)
    ax.set_yticks(range(len(rows)), [f"{v:+.2f}" for v in rows], fontsize=7)
    ax.set(title=title, xlabel=col_label, ylabel=row_label)
    return im


def grid_figure(path: Path, report: GridReport) -> None:
    """Policy, defaults and difference: cell tables for 2-D grids, curves for 1-D ones.

    Policy and defaults each get their own logarithmic colour scale (one shared scale flattens
    the better of the two), each bar labelled with what it measures; the task's events are
    marked in the cells they happened in, each mark named in the title; the state axes carry
    the task's units."""
    cells, states, axes, varying, units = report.cells, report.states, report.axes, report.varying, report.units
    events = [count.event for count in report.summary.events]
    cost, base = _values(cells, "cost"), _values(cells, "default_cost")
    titled = "".join(f" ({e.mark}: {e.field})" for e in events)
    if len(varying) == 2:
        i, j = varying
        shape = (len(axes[i]), len(axes[j]))
        rows, cols = label(states[i], units), label(states[j], units)
        fig, ax = plt.subplots(1, 3, figsize=(17, 5.2))
        for k, (v, prefix, title) in enumerate(((cost, "", "policy"), (base, "default_", "task defaults"))):
            g = v.reshape(shape)
            finite = g[np.isfinite(g) & (g > 0)]
            norm = LogNorm(vmin=finite.min(), vmax=finite.max()) if finite.size and finite.min() < finite.max() else None
            marks = _marks(cells, events, prefix).reshape(shape) if events else None
            im = cost_table(ax[k], g, marks, axes[i], axes[j], title=title + titled, row_label=rows, col_label=cols,
                            norm=norm)
            fig.colorbar(im, ax=ax[k], label=f"{title}: cost (no unit; log scale, its own)")
        d = (cost - base).reshape(shape)
        lim = np.nanmax(np.abs(d)) if np.isfinite(d).any() else 1.0
        im = cost_table(ax[2], d, None, axes[i], axes[j], title="policy − defaults (green: lower)",
                        row_label=rows, col_label=cols, cmap="RdYlGn_r")
        im.set_clim(-lim, lim)
        fig.colorbar(im, ax=ax[2], label="policy cost − defaults' cost (linear scale)")
    else:
        fig, ax = plt.subplots(figsize=(7, 4))
        x = axes[varying[0]] if varying else np.arange(len(cells))
        ax.plot(x, cost, "o-", label="policy")
        ax.plot(x, base, "s--", label="task defaults")
        for e in events:
            mine, theirs = _happened(cells, e.field), _happened(cells, "default_" + e.field)
            ax.plot(x[mine], cost[mine], "rx", ms=10, label=f"{e.field} (policy)")
            ax.plot(x[theirs], base[theirs], "r+", ms=10, label=f"{e.field} (defaults)")
        ax.set(xlabel=label(states[varying[0]], units) if varying else "cell", ylabel="cost (no unit; log scale)")
        ax.set_yscale("log")
        ax.legend()
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def scatter_figure(path: Path, report: GridReport) -> None:
    """A held-out set: the states coloured by policy − defaults (green: lower; linear within the
    tolerance; x: the task's first event, in some repeat), and the policy's cost against the
    defaults' state by state (log-log; below the diagonal is better)."""
    cells, states, varying, units = report.cells, report.states, report.varying, report.units
    event = report.summary.events[0].event if report.summary.events else None
    cost, base = _values(cells, "cost"), _values(cells, "default_cost")
    xy = np.array([list(c.state.values()) for c in cells], dtype=float)
    fig, ax = plt.subplots(1, 2, figsize=(12, 5))
    d = cost - base
    lim = float(np.nanmax(np.abs(d))) if np.isfinite(d).any() else 1.0
    i = varying[0] if varying else 0
    j = varying[1] if len(varying) > 1 else None
    y = xy[:, j] if j is not None else np.zeros(len(cells))
    tolerance = report.summary.tolerance
    norm = SymLogNorm(linthresh=tolerance, vmin=-max(lim, tolerance), vmax=max(lim, tolerance))
    sc = ax[0].scatter(xy[:, i], y, c=d, cmap="RdYlGn_r", norm=norm, s=60, edgecolors="k", linewidths=0.4)
    ok = np.isfinite(cost) & np.isfinite(base) & (cost > 0) & (base > 0)
    groups: tuple[tuple[np.ndarray, str, str], ...] = ((ok, "o", "states"),)
    mine = np.zeros(len(cells), dtype=bool)
    if event is not None:
        mine, theirs = _happened(cells, event.field), _happened(cells, "default_" + event.field)
        ax[0].scatter(xy[mine, i], y[mine], marker="x", c="k", s=90, label=f"the policy {event.field} (some repeat)")
        groups = ((ok & ~mine & ~theirs, "o", f"neither {event.field}"), (ok & theirs & ~mine, "s", f"defaults {event.field}"),
                  (ok & mine, "x", f"policy {event.field}"))
    fig.colorbar(sc, ax=ax[0], label=f"policy cost − defaults' cost (symmetric log, linear within ±{tolerance:g})")
    ax[0].set(xlabel=label(states[i], units), ylabel=label(states[j], units) if j is not None else "",
              title="held-out states: policy − defaults")
    if mine.any():
        ax[0].legend(loc="best", fontsize=8)
    for mask, mark, text in groups:
        if mask.any():
            ax[1].scatter(base[mask], cost[mask], marker=mark, label=text)
    if ok.any():
        lo, hi = float(min(base[ok].min(), cost[ok].min())), float(max(base[ok].max(), cost[ok].max()))
        ax[1].plot([lo, hi], [lo, hi], "k--", lw=0.8)
        ax[1].set_xscale("log")
        ax[1].set_yscale("log")
    ax[1].set(xlabel="defaults' cost (log)", ylabel="policy cost (log)", title="state by state (below the line: better)")
    ax[1].legend(fontsize=8)
    ax[1].grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def chains(curves: Mapping[str, Sequence], ranges: Mapping[str, Sequence] | None = None) -> list[list[str]]:
    """Steps grouped for plotting: steps tested on the same ranges share a panel, in order (the
    thesis' Fig. 5.16 draws frontal, lateral and omni steps as three panels)."""
    groups: dict[str, list[str]] = {}
    for sid in curves:
        key = repr((ranges or {}).get(sid, sid))
        groups.setdefault(key, []).append(sid)
    return list(groups.values())


def curve_panels(curves: Mapping[str, Sequence], ranges: Mapping[str, Sequence] | None = None,
                 after: Mapping[str, Sequence[str]] | None = None) -> list[list[tuple[str, int]]]:
    """The learning-curve panels as (step, rollout offset) lists: steps tested on the same
    ranges share a panel, and a step starts where the panel's last step it comes after (in the
    DAG, directly or not) ended, at 0 when it comes after none: independent steps are laid
    over each other, not end to end (which would read as one step getting worse)."""
    after = after or {}

    def ancestors(sid: str, seen: set) -> set:
        for parent in after.get(sid, []):
            if parent not in seen:
                seen.add(parent)
                ancestors(parent, seen)
        return seen

    panels = []
    for group in chains(curves, ranges):
        ends: dict[str, int] = {}
        panel = []
        for sid in group:
            done = [p[0] for p in curves[sid] if p[1] is not None]
            if not done:
                continue
            before = ancestors(sid, set())
            offset = max((end for p, end in ends.items() if p in before), default=0)
            ends[sid] = offset + done[-1]
            panel.append((sid, offset))
        if panel:
            panels.append(panel)
    return panels


def curve_figure(path: Path, curves: Mapping[str, Sequence], ranges: Mapping[str, Sequence] | None = None, *,
                 after: Mapping[str, Sequence[str]] | None = None, states: tuple[str, ...] | None = None,
                 units: dict | None = None) -> None:
    """Learning curves: one panel per group of steps tested on the same ranges (titled with
    them), laid out by :func:`curve_panels` (a continuing step as in Fig. 5.16)."""
    panels = curve_panels(curves, ranges, after) or [[]]
    fig, axs = plt.subplots(1, len(panels), figsize=(5 * len(panels), 3.8), squeeze=False)
    for ax, panel in zip(axs[0], panels):
        for sid, offset in panel:
            pts = [p for p in curves[sid] if p[1] is not None]
            x = np.array([p[0] for p in pts]) + offset
            ax.plot(x, [p[1] for p in pts], marker=".", label=f"step {sid}" + (f" (from {offset})" if offset else ""))
            if offset:
                ax.axvline(offset, color="0.8", lw=0.8)
        ax.set(xlabel="rollouts (a continuing step starts where its source ended)",
               ylabel="mean test cost (no unit)")
        if panel and ranges and states and panel[0][0] in ranges:
            ax.set_title(_tested_on(ranges[panel[0][0]], states, units), fontsize=8)
        ax.grid(alpha=0.3)
        if panel:
            ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _tested_on(ranges: Sequence, states: tuple[str, ...], units: dict | None) -> str:
    parts = []
    for name, (lo, hi) in zip(states, ranges):
        unit = f" {units[name]}" if units and name in units else ""
        parts.append(f"{name} = {lo:g}{unit}" if lo == hi else f"{name} in [{lo:g}, {hi:g}]{unit}")
    return "tested on " + ", ".join(parts)


def html_report(path: Path, report: GridReport, images: list[Path]) -> None:
    """One page that needs nothing beside it: where the report came from, the summary, the
    figures inlined, a row per cell."""
    imgs = "".join(f'<p><img alt="{p.name}" src="data:image/png;base64,{base64.b64encode(p.read_bytes()).decode()}"></p>'
                   for p in images)
    events = [count.event for count in report.summary.events]

    def value(c: Cell, prefix: str) -> str:
        v = c.values.get(prefix + "cost")
        marks = "".join(f" {e.mark}" for e in events if c.values.get(prefix + e.field))
        return "failed" if v is None else f"{v:.4g}{marks}"
    rows = "".join("<tr>" + "".join(f"<td>{v:.4g}</td>" for v in c.state.values())
                   + "".join(f"<td>{value(c, prefix)}</td>" for prefix in ("", "default_")) + "</tr>"
                   for c in report.cells)
    fmt = lambda v: "n/a" if v is None else f"{v:.4g}"  # noqa: E731
    context = "".join(f"<tr><th align=left>{html.escape(k)}</th><td>{html.escape(str(v))}</td></tr>" for k, v in (
        ("source", report.source), ("structure", report.structure), ("seed", report.seed),
        ("overrides", " ".join(report.overrides) or "none"),
        ("task", {"performer": report.performer, "options": report.task_options}),
        ("grid" if report.held_out is None else "held-out set", report.where()), ("evaluated", report.evaluated)))
    s = report.summary
    summary = (f"mean cost <b>{fmt(s.cost.mean)}</b> vs the defaults' <b>{fmt(s.cost.default_mean)}</b>"
               f" (ratio {fmt(s.cost.ratio)}); {s.cost.worse} cells worse, {s.cost.better} "
               f"better by more than {s.tolerance}; failed cells {s.failed_cells}")
    for count in s.events:
        summary += f"; {count.event.plural} {count.policy} vs {count.defaults} ({count.event.mark})"
    if report.held_out is not None:
        summary += f"</p><p>{html.escape(line(report.held_out, report.held_out_seed))}"
    body = (f"<h1>f3l evaluation: {html.escape(report.policy)} policy</h1>"
            f"<table>{context}</table><p>primitives: {html.escape(', '.join(report.primitives))}</p>"
            f"<p>{summary}</p>{imgs}"
            "<table border=1 cellpadding=3><tr>"
            + "".join(f"<th>{html.escape(label(name, report.units))}</th>" for name in report.states)
            + "<th>cost</th><th>defaults</th></tr>" + rows + "</table>")
    path.write_text(f"<!doctype html><html><head><meta charset='utf-8'><title>f3l evaluation</title></head>"
                    f"<body style='font-family:sans-serif'>{body}</body></html>", encoding="utf-8")
