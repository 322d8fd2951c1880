"""Figures of the benchmarks: learning curves (Figs. 3.7-3.9), ms per iteration (Fig. 3.10), the
learned policy against the optimum (Figs. 3.11-3.13, chapter-3 problems), and the learners'
median curves with their interquartile range on one axis (the peers' comparison)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from f3l_cli.bench.chapter3 import PROBLEMS  # noqa: E402
from f3l_cli.bench.protocol import label  # noqa: E402


def _runs_by_label(report: dict) -> dict[str, list[dict]]:
    out: dict[str, list[dict]] = {}
    for run in report["runs"]:
        out.setdefault(label(run), []).append(run)
    return out


def _title(name: str) -> str:
    return {"crkr": "exact CrKR (no split)"}.get(name, name)


def plot_curves(report: dict, path: Path) -> Path:
    """Box plots of the policy's mean cost across repeats, every 60 rollouts, one panel per configuration."""
    groups = _runs_by_label(report)
    fig, axes = plt.subplots(1, len(groups), figsize=(4.2 * len(groups), 3.6), sharey=True, squeeze=False)
    for ax, (name, runs) in zip(axes[0], groups.items()):
        xs = [x for x, _ in runs[0]["curve"]]
        data = [[r["curve"][i][1] for r in runs] for i in range(len(xs))]
        step = max(1, len(xs) // 16)  # at most ~16 boxes a panel stay readable
        idx = list(range(0, len(xs), step))
        width = 0.6 * step * (xs[1] - xs[0]) if len(xs) > 1 else 1
        ax.boxplot([data[i] for i in idx], positions=[xs[i] for i in idx], widths=width,
                   manage_ticks=False, showfliers=True, flierprops={"markersize": 3})
        ax.set_yscale("log")
        ax.set_title(_title(name))
        ax.set_xlabel("rollouts")
    axes[0][0].set_ylabel("mean cost of the policy")
    fig.suptitle(f"{report['problem']}: {len(next(iter(groups.values())))} repeats")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_timing(report: dict, path: Path) -> Path:
    """Milliseconds per learning iteration against rollouts: mean and standard deviation over repeats."""
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for name, runs in _runs_by_label(report).items():
        if not runs[0]["ms_per_iteration"]:
            continue
        n = np.array([x for x, _ in runs[0]["ms_per_iteration"]])
        ms = np.array([[y for _, y in r["ms_per_iteration"]] for r in runs])
        ax.errorbar(n, ms.mean(0), yerr=ms.std(0), label=_title(name), capsize=2, marker=".")
    ax.set_yscale("log")
    ax.set_xlabel("rollouts")
    ax.set_ylabel("ms per iteration (query, draw, train)")
    ax.legend()
    ax.set_title(f"{report['problem']}: time per iteration"
                 + (" (unsplit refactorised every iteration)" if report["settings"]["naive"] else ""))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_policy(report: dict, path: Path) -> Path:
    """The first repeat's final policy of the last configuration, against the known optimum."""
    problem = PROBLEMS[report["problem"]]
    name, runs = list(_runs_by_label(report).items())[-1]
    policy = np.array(runs[0]["policy"])
    states = problem.eval_states
    names = list(problem.task.parameters)
    caption = f"after {report['settings']['rollouts']} rollouts, {_title(name)}"
    if states.shape[1] == 1:
        fig, axes = plt.subplots(1, len(names), figsize=(5 * len(names), 3.6), squeeze=False)
        for j, (ax, name) in enumerate(zip(axes[0], names)):
            ax.plot(states[:, 0], policy[:, j], label="learned γ(s)")
            if hasattr(problem.task, "optimum"):
                ax.plot(states[:, 0], problem.task.optimum(states)[:, j], "--", label="optimum")
            for s, minimum in getattr(problem.task, "known_minima", {}).items():
                ax.plot([s], [minimum[j]], "o", color="C3", label="optimum" if s == -50.0 else None)
            ax.set_xlabel(list(problem.task.state_space)[0])
            ax.set_ylabel(name)
            ax.legend()
        fig.suptitle(f"{report['problem']}: {caption}")
    else:
        n = int(round(np.sqrt(states.shape[0])))
        extent = [states[:, 1].min(), states[:, 1].max(), states[:, 0].min(), states[:, 0].max()]
        target = problem.task.optimum(states)[:, 0]
        fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
        for ax, values, title in zip(axes, (policy[:, 0], target, policy[:, 0] - target),
                                     ("learned γ(s)", "optimum", "learned - optimum")):
            diff = "-" in title
            lim = float(np.abs(values).max()) if diff else None
            im = ax.imshow(values.reshape(n, n), origin="lower", extent=extent, aspect="auto",
                           cmap="coolwarm" if diff else "viridis",
                           vmin=-lim if diff else None, vmax=lim if diff else None)
            ax.set_title(title)
            fig.colorbar(im, ax=ax)
        fig.suptitle(f"{report['problem']}: {caption}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_comparison(report: dict, path: Path) -> Path:
    """Each configuration's median policy cost against rollouts, its interquartile range shaded."""
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for name, runs in _runs_by_label(report).items():
        xs = np.array([x for x, _ in runs[0]["curve"]])
        ys = np.array([[y for _, y in r["curve"]] for r in runs])
        q1, med, q3 = np.percentile(ys, [25, 50, 75], axis=0)
        ax.plot(xs, med, label=_title(name))
        ax.fill_between(xs, q1, q3, alpha=0.25)
    ax.set_yscale("log")
    ax.set_xlabel("rollouts")
    ax.set_ylabel("mean cost of the policy")
    ax.legend()
    ax.set_title(f"{report['problem']}: median and IQR over {len(runs)} repeat(s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_plots(report: dict, directory: Path) -> list[Path]:
    """Every figure the report supports (the policy plot needs a chapter-3 problem's optimum)."""
    directory.mkdir(parents=True, exist_ok=True)
    stem = report["problem"]
    out = [plot_curves(report, directory / f"{stem}_curves.png"),
           plot_comparison(report, directory / f"{stem}_compare.png"),
           plot_timing(report, directory / f"{stem}_ms_per_iteration.png")]
    if stem in PROBLEMS:
        out.append(plot_policy(report, directory / f"{stem}_policy.png"))
    return out
