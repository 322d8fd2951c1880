"""The slope grid's costs as a Markdown table (rows s_frontal, columns s_lateral, F = fell), as
``benchmarks/darwin_baseline_grid.py`` and ``darwin_cross_engine.py`` print their grids."""

from __future__ import annotations

from collections.abc import Collection, Iterable


def markdown(cells: Iterable[dict], fronts: Iterable[float], laterals: Collection[float]) -> str:
    """A row per s_frontal, a column per s_lateral; a cell with no entry in ``cells`` stays blank."""
    by = {(round(c["s_frontal"], 6), round(c["s_lateral"], 6)): c for c in cells}
    head = "| s_frontal \\ s_lateral | " + " | ".join(f"{s:+.2f}" for s in laterals) + " |"
    lines = [head, "|" + "---|" * (len(laterals) + 1)]
    for f in fronts:
        row = []
        for s in laterals:
            c = by.get((round(f, 6), round(s, 6)))
            row.append("" if c is None else f"{c['cost']:.3g}" + (" F" if c["fell"] else ""))
        lines.append(f"| {f:+.2f} | " + " | ".join(row) + " |")
    return "\n".join(lines)
