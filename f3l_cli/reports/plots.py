"""Figures (matplotlib, Agg) and the self-contained HTML report."""

from __future__ import annotations

import base64
import html
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _values(cells, key):
    return np.array([np.nan if c[key] is None else c[key] for c in cells], dtype=float)


def grid_figure(path: Path, plan, axes, varying: list[int], cells: list[dict]) -> None:
    """Policy, baseline and difference: heatmaps for 2-D grids, curves for 1-D ones."""
    cost, base = _values(cells, "cost"), _values(cells, "baseline_cost")
    if len(varying) == 2:
        shape = [len(a) for a in axes]
        grids = [v.reshape(shape).squeeze() for v in (cost, base, cost - base)]
        i, j = varying
        fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
        vmax = np.nanmax([np.nanmax(grids[0]), np.nanmax(grids[1])])
        for k, (g, title) in enumerate(zip(grids, ("policy", "baseline", "policy - baseline"))):
            cmap, lim = ("viridis", dict(vmin=0, vmax=vmax)) if k < 2 else ("RdBu_r", dict(
                vmin=-np.nanmax(np.abs(g)), vmax=np.nanmax(np.abs(g))))
            im = ax[k].imshow(g.T, origin="lower", aspect="auto", cmap=cmap, **lim,
                              extent=[axes[i][0], axes[i][-1], axes[j][0], axes[j][-1]])
            ax[k].set(title=title, xlabel=plan.states[i], ylabel=plan.states[j])
            fig.colorbar(im, ax=ax[k])
    else:
        fig, ax = plt.subplots(figsize=(7, 4))
        x = axes[varying[0]] if varying else np.arange(len(cells))
        ax.plot(x, cost, "o-", label="policy")
        ax.plot(x, base, "s--", label="baseline")
        ax.set(xlabel=plan.states[varying[0]] if varying else "cell", ylabel="cost")
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def curve_figure(path: Path, curves: dict[str, list]) -> None:
    """Learning curves per step, one after the other on a shared rollout axis (as Fig. 5.16)."""
    fig, ax = plt.subplots(figsize=(8, 4))
    offset = 0
    for sid, points in curves.items():
        pts = [p for p in points if p[1] is not None]
        if not pts:
            continue
        x = np.array([p[0] for p in pts]) + offset
        ax.plot(x, [p[1] for p in pts], marker=".", label=f"step {sid}")
        offset = x[-1]
    ax.set(xlabel="rollouts (steps in order)", ylabel="mean test cost")
    if curves:
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def html_report(path: Path, report: dict, images: list[Path]) -> None:
    imgs = "".join(f'<p><img alt="{p.name}" src="data:image/png;base64,{base64.b64encode(p.read_bytes()).decode()}"></p>'
                   for p in images)
    states = list(report["cells"][0]["state"]) if report["cells"] else []
    rows = "".join("<tr>" + "".join(f"<td>{v:.4g}</td>" for v in c["state"].values())
                   + "".join(f"<td>{'failed' if c[k] is None else f'{c[k]:.4g}'}</td>" for k in ("cost", "baseline_cost"))
                   + "</tr>" for c in report["cells"])
    fmt = lambda v: "n/a" if v is None else f"{v:.4g}"  # noqa: E731
    body = (f"<h1>f3l evaluation: {html.escape(report['policy'])} policy</h1>"
            f"<p>run: {html.escape(report['run_dir'])}<br>primitives: {html.escape(', '.join(report['primitives']))}</p>"
            f"<p>mean cost <b>{fmt(report['mean_cost'])}</b> vs baseline <b>{fmt(report['baseline_mean_cost'])}</b>"
            f" (difference {fmt(report['difference'])}, failed cells {report['failed_cells']})</p>{imgs}"
            "<table border=1 cellpadding=3><tr>" + "".join(f"<th>{html.escape(s)}</th>" for s in states)
            + "<th>cost</th><th>baseline</th></tr>" + rows + "</table>")
    path.write_text(f"<!doctype html><html><head><meta charset='utf-8'><title>f3l evaluation</title></head>"
                    f"<body style='font-family:sans-serif'>{body}</body></html>", encoding="utf-8")
