"""Figures of the chapter-3 benchmark: learning curves (Figs. 3.7-3.9), ms per iteration
(Fig. 3.10) and the learned policy against the optimum (Figs. 3.11-3.13)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from f3l_cli.bench.chapter3 import PROBLEMS  # noqa: E402


def _runs_by_split(report: dict) -> dict[str, list[dict]]:
    out: dict[str, list[dict]] = {}
    for run in report["runs"]:
        out.setdefault(str(run["split"]), []).append(run)
    return out


def plot_curves(report: dict, path: Path) -> Path:
    """Box plots of the policy's mean cost across repeats, every 60 rollouts, one panel per split."""
    groups = _runs_by_split(report)
    fig, axes = plt.subplots(1, len(groups), figsize=(4.2 * len(groups), 3.6), sharey=True, squeeze=False)
    for ax, (split, runs) in zip(axes[0], groups.items()):
        xs = [x for x, _ in runs[0]["curve"]]
        data = [[r["curve"][i][1] for r in runs] for i in range(len(xs))]
        step = max(1, len(xs) // 16)  # at most ~16 boxes a panel stay readable
        idx = list(range(0, len(xs), step))
        ax.boxplot([data[i] for i in idx], positions=[xs[i] for i in idx], widths=0.6 * step * (xs[1] - xs[0]) if len(xs) > 1 else 1,
                   manage_ticks=False, showfliers=True, flierprops={"markersize": 3})
        ax.set_yscale("log")
        ax.set_title("no split" if split == "none" else f"split every {split}")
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
    for split, runs in _runs_by_split(report).items():
        if not runs[0]["ms_per_iteration"]:
            continue
        n = np.array([x for x, _ in runs[0]["ms_per_iteration"]])
        ms = np.array([[y for _, y in r["ms_per_iteration"]] for r in runs])
        ax.errorbar(n, ms.mean(0), yerr=ms.std(0), label="no split" if split == "none" else f"split {split}",
                    capsize=2, marker=".")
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
    """The first repeat's final policy of the last split setting, against the known optimum."""
    problem = PROBLEMS[report["problem"]]
    run = _runs_by_split(report)[str(report["settings"]["splits"][-1])][0]
    policy = np.array(run["policy"])
    states = problem.eval_states
    names = list(problem.task.parameters)
    label = f"after {report['settings']['rollouts']} rollouts, split {run['split']}"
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
        fig.suptitle(f"{report['problem']}: {label}")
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
        fig.suptitle(f"{report['problem']}: {label}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_plots(report: dict, directory: Path) -> list[Path]:
    directory.mkdir(parents=True, exist_ok=True)
    stem = report["problem"]
    return [
        plot_curves(report, directory / f"{stem}_curves.png"),
        plot_timing(report, directory / f"{stem}_ms_per_iteration.png"),
        plot_policy(report, directory / f"{stem}_policy.png"),
    ]
