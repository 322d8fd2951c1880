"""The thesis' chapter-5 figures, each from one command; PNGs (and the data behind them, JSON)
land in docs/figures/.

    .venv/bin/python benchmarks/figures.py 5.13 [--report GRID.json]  # defaults' grid, ankle feedback off / on
    .venv/bin/python benchmarks/figures.py 5.14                   # flat walk with / without direction feedback
    .venv/bin/python benchmarks/figures.py 5.15                   # turning with the direction feedback
    .venv/bin/python benchmarks/figures.py 5.16 --run RUN_DIR     # each step's learning curve (or --run POLICY.npz)
    .venv/bin/python benchmarks/figures.py 5.17 --report GRID.json   # grid before / after learning (f3l evaluate)
    .venv/bin/python benchmarks/figures.py 5.18 --policy POLICY   # pivot walks on a 0.08 rad slope, learned policy

Each figure's episodes are the thesis' (67 s fade + 33 s hold on slopes; 100 s on flat ground).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import multiprocessing
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[1]

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

from f3l_cli.reports.plots import cost_table, curve_figure  # noqa: E402

OUT = ROOT / "docs" / "figures"
GRID = np.round(np.linspace(-0.16, 0.16, 9), 6)


def _grid_cell(job):
    from f3l_cli.tasks.darwin_slopes import DarwinSlopes
    ankle, sf, sl = job
    task = DarwinSlopes(ankle_feedback=ankle)
    out = task.summary([sf, sl], list(task.parameters.values()))
    return {"s_frontal": sf, "s_lateral": sl, "cost": out["thesis_cost"], "fell": out["fell"],
            "fall_time": out["fall_time"]}


def _tables(path: Path, panels: list[tuple[str, np.ndarray, np.ndarray]], suptitle: str) -> None:
    """Cell tables (rows s_frontal, columns s_lateral) on one shared log colour scale."""
    values = np.concatenate([v.ravel() for _, v, _ in panels])
    finite = values[np.isfinite(values) & (values > 0)]
    norm = LogNorm(vmin=finite.min(), vmax=min(finite.max(), 10.0))
    fig, axs = plt.subplots(1, len(panels), figsize=(7.2 * len(panels), 6.2), squeeze=False)
    for ax, (title, v, fell) in zip(axs[0], panels):
        im = cost_table(ax, v, np.where(fell, "F", ""), GRID, GRID, title=title, row_label="s_frontal (rad; < 0 uphill)",
                        col_label="s_lateral (rad; < 0 ground higher on the right)", norm=norm)
    fig.colorbar(im, ax=list(axs[0]), label="cost, section 5.3.3 (log scale); F = fell", shrink=0.85)
    fig.suptitle(suptitle)
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)


def _report_cells(path: Path) -> dict[tuple[float, float], dict]:
    """The cells of an `f3l evaluate` grid.json on the 9×9 grid, by (s_frontal, s_lateral)."""
    report = json.loads(Path(path).read_text())
    by = {(round(c["state"]["s_frontal"], 6), round(c["state"]["s_lateral"], 6)): c for c in report["cells"]}
    missing = [(f, s) for f in GRID for s in GRID if (f, s) not in by]
    if missing:
        sys.exit(f"error: {path} is not a 9x9 grid over +-0.16 rad (no cell at {missing[0]})")
    return by


def fig_5_13(args) -> None:
    ankles = (False,) if args.report else (False, True)
    jobs = [(ankle, float(f), float(s)) for ankle in ankles for f in GRID for s in GRID]
    with ProcessPoolExecutor(args.workers, mp_context=multiprocessing.get_context("forkserver")) as pool:
        cells = list(pool.map(_grid_cell, jobs))
    n = len(GRID) ** 2
    if args.report:  # the defaults' cells of `f3l evaluate` are these very episodes, ankle feedbacks on
        by = _report_cells(args.report)
        cells += [{"s_frontal": float(f), "s_lateral": float(s), "cost": by[(f, s)]["default_thesis_cost"],
                   "fell": bool(by[(f, s)]["default_fell"]), "from": str(args.report)} for f in GRID for s in GRID]
    data = {"off": cells[:n], "on": cells[n:]}
    (OUT / "fig5_13.json").write_text(json.dumps(data, indent=1))
    panels = []
    for key, label in (("off", "without ankle feedbacks"), ("on", "with ankle feedbacks")):
        v = np.array([c["cost"] for c in data[key]]).reshape(9, 9)
        fell = np.array([c["fell"] for c in data[key]]).reshape(9, 9)
        panels.append((f"{label}: mean {v.mean():.3f}, falls {int(fell.sum())}", v, fell))
    _tables(OUT / "fig5_13.png", panels, "Fig. 5.13: the task's defaults, 67 s fade + 33 s hold per cell")


def _walk(job):
    from f3l_cli.sim import episode
    kind, kwargs = job
    kwargs = dict(kwargs)
    if kind == "schedule":
        kwargs["heading_goal"] = episode.heading_schedule(kwargs.pop("schedule"))
    if "noise" in kwargs:
        kwargs = {**kwargs, "noise": episode.Noise(**kwargs["noise"])}
    if "switches" in kwargs:
        from f3l_cli.sim.feedback import FeedbackSwitches
        kwargs = {**kwargs, "switches": FeedbackSwitches(**kwargs["switches"])}
    r = episode.walk(episode.EpisodeConfig(**kwargs))
    return {"track": r.track[::25].tolist(), "times": r.times[::25].tolist(),
            "headings": np.degrees(r.headings[::25]).tolist(), "goals": np.degrees(r.goals[::25]).tolist(),
            "fell": r.fell, "fall_time": r.fall_time, "cost": r.cost}


def _trajectories(path: Path, runs: list[tuple[str, dict]], title: str, pivot=None) -> None:
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.8))
    for label, r in runs:
        t = np.array(r["track"])
        line, = ax.plot(t[:, 0], t[:, 1], lw=1.3, label=label + (f" (fell at {r['fall_time']:.0f} s)" if r["fell"] else ""))
        ax.plot(*t[-1], "x" if r["fell"] else "s", color=line.get_color())
        bx.plot(r["times"], r["headings"], color=line.get_color(), label=f"{label}: heading")
        bx.plot(r["times"], r["goals"], "--", color=line.get_color(), lw=0.8)
    if pivot is not None:
        ax.plot(*pivot, "k+", ms=12, label="pivot")
    ax.plot(0, 0, "go", label="start")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set(xlabel="x (m)", ylabel="y (m)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    bx.set(xlabel="time (s)", ylabel="heading θ and goal (dashed), degrees")
    bx.legend(fontsize=8)
    bx.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _pool_walks(jobs, workers):
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("forkserver")) as pool:
        return list(pool.map(_walk, jobs))


def fig_5_14(args) -> None:
    noise = {"servo_rad": 0.02, "imu_rad": 0.002, "seed": 3}
    base = {"fade_s": 0.0, "hold_s": 100.0, "noise": noise}
    jobs = [("plain", {**base, "switches": {"direction": True}}), ("plain", {**base, "switches": {"direction": False}})]
    with_fb, without = _pool_walks(jobs, args.workers)
    (OUT / "fig5_14.json").write_text(json.dumps({"noise": noise, "with": with_fb, "without": without}))
    _trajectories(OUT / "fig5_14.png", [("with direction feedback", with_fb), ("without", without)],
                  "Fig. 5.14: 100 s on flat ground, servo noise 0.02 rad and IMU noise 0.002 rad (seed 3)")


def fig_5_15(args) -> None:
    schedule = [(0.0, 0.0), (10.0, 45.0), (40.0, -45.0)]
    (r,) = _pool_walks([("schedule", {"fade_s": 0.0, "hold_s": 70.0, "schedule": schedule})], 1)
    (OUT / "fig5_15.json").write_text(json.dumps({"schedule": schedule, "walk": r}))
    _trajectories(OUT / "fig5_15.png", [("goal 0° → 45° at 10 s → −45° at 40 s", r)],
                  "Fig. 5.15: turning by changing θ_goal (direction feedback), flat ground")


def fig_5_16(args) -> None:
    """The run's learning curves as `f3l evaluate` draws them (steps on the same test ranges share
    a panel; a step that continues another starts where it ended)."""
    from f3l_cli.runs.export import open_policy
    policy = open_policy(args.run)  # a completed run directory, or the policy `f3l export` made of it
    curve_figure(OUT / "fig5_16.png", policy.curves, policy.test_ranges, after=policy.steps_after,
                 states=policy.states)
    (OUT / "fig5_16.json").write_text(json.dumps({"run": str(args.run), "curves": policy.curves}))


def fig_5_17(args) -> None:
    from f3l_cli.reports.aggregate import summarize
    from f3l_cli.reports.grid_report import Cell
    from f3l_cli.tasks.darwin_slopes import DarwinSlopes
    by = _report_cells(args.report)
    report = json.loads(Path(args.report).read_text())
    structure = report.get("structure")
    summary = summarize(tuple(Cell.from_json(c) for c in report["cells"]), DarwinSlopes.reporting).to_json()
    (OUT / "fig5_17.json").write_text(json.dumps({"report": str(args.report), "summary": summary}, indent=1))
    print(json.dumps(summary, indent=1))
    panels = []
    for key, fell_key, label in (("default_thesis_cost", "default_fell", "before learning (defaults)"),
                                 ("thesis_cost", "fell", "after learning")):
        v = np.array([[by[(f, s)][key] for s in GRID] for f in GRID])
        fell = np.array([[bool(by[(f, s)][fell_key]) for s in GRID] for f in GRID])
        panels.append((f"{label}: mean {v.mean():.3f}, falls {int(fell.sum())}", v, fell))
    _tables(OUT / "fig5_17.png", panels, f"Fig. 5.17: {structure} — 67 s fade + 33 s hold per cell")


def fig_5_18(args) -> None:
    from f3l_cli.runs.export import open_policy
    open_policy(args.policy)  # fail early on a bad file
    jobs = [(direction, float(s)) for direction, s in itertools.product(("clockwise", "counter-clockwise"), (0.08,))]
    with ProcessPoolExecutor(args.workers, mp_context=multiprocessing.get_context("forkserver")) as pool:
        runs = list(pool.map(_pivot_walk, [(str(args.policy), d, s, args.use_policy, 160.0) for d, s in jobs]))
    (OUT / "fig5_18.json").write_text(json.dumps(runs))
    _trajectories(OUT / "fig5_18.png", [(f"{r['direction']}: cost {r['cost']:.3g}", r) for r in runs],
                  "Fig. 5.18: around a pivot at (0, ±1.5) m on a 0.08 rad slope (uphill along +x), "
                  "parameters from the learned policy at the slopes faced", pivot=(0, 0))


def _pivot_walk(job):
    """Around a pivot 1.5 m to the left (counter-clockwise) or right (clockwise), the policy
    re-queried with the slopes faced as the heading turns."""
    from f3l_cli.runs.export import open_policy
    from f3l_cli.sim import episode
    path, direction, slope, use_policy, hold_s = job
    policy = open_policy(path)
    sign = 1.0 if direction == "counter-clockwise" else -1.0
    pivot = (0.0, sign * 1.5)

    def goal(t, pos):
        return math.atan2(pivot[1] - pos[1], pivot[0] - pos[0]) - sign * math.pi / 2

    def adapt(sf, sl):
        state = {"s_frontal": float(np.clip(sf, -0.2, 0.2)), "s_lateral": float(np.clip(sl, -0.2, 0.2))}
        return policy.parameters_at(state)
    r = episode.walk(episode.EpisodeConfig(s_frontal=-slope, fade_s=20.0, hold_s=hold_s, heading_goal=goal,
                                          adapt=adapt if use_policy else None))
    t = r.track[::25] - np.array(pivot)
    return {"direction": direction, "track": t.tolist(), "times": r.times[::25].tolist(),
            "headings": np.degrees(r.headings[::25]).tolist(), "goals": np.degrees(r.goals[::25]).tolist(),
            "fell": r.fell, "fall_time": r.fall_time, "cost": r.cost}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("figure", choices=["5.13", "5.14", "5.15", "5.16", "5.17", "5.18"])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--run", type=Path, help="5.16: a completed run directory, or its exported policy")
    ap.add_argument("--report", type=Path, help="5.17: grid.json of `f3l evaluate` on the 9×9 grid; 5.13: its "
                    "defaults' cells stand for the ankle-on panel instead of rerunning them")
    ap.add_argument("--policy", type=Path, help="5.18: a policy file or run directory")
    ap.add_argument("--defaults", dest="use_policy", action="store_false", help="5.18: the defaults instead")
    args = ap.parse_args()
    need = {"5.16": "run", "5.17": "report", "5.18": "policy"}.get(args.figure)
    if need and getattr(args, need) is None:
        ap.error(f"figure {args.figure} needs --{need}")
    OUT.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    globals()["fig_" + args.figure.replace(".", "_")](args)
    print(f"docs/figures/fig{args.figure.replace('.', '_')}.png in {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
