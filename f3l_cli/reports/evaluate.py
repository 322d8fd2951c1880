"""`f3l evaluate`: a policy's cost over a 1-D or 2-D grid of states, beside the baseline (the
task's defaults, nothing learned), plus the learning curves the steps recorded.

Writes ``grid.json``, ``grid.csv``, ``heatmap.png``, ``curves.png`` and a self-contained
``report.html`` into the report folder and prints a table on stderr.
"""

from __future__ import annotations

import csv
import itertools
import json
import math
from pathlib import Path

import numpy as np

from f3l_cli.errors import F3lError, StructureError
from f3l_cli.execution.executor import TaskRef, make_executor
from f3l_cli.f3l.runner import mix_offsets, policy
from f3l_cli.f3l.step import TaskFrame
from f3l_cli.f3l.structure import Plan
from f3l_cli.reports import plots
from f3l_cli.runs.rundir import RunDir, write_json
from f3l_cli.runs.session import load_plan

DEFAULT_POINTS = 9


def parse_grid(plan: Plan, specs: list[str], step_id: str | None) -> list[np.ndarray]:
    """One axis per plan state: ``--grid VAR=LO:HI:N`` where given, else the span of the
    training ranges (of the step, or of all learning steps) with 9 points; pinned stays pinned."""
    chosen = plan.step(step_id) if step_id else None
    learn_steps = [chosen] if chosen is not None and chosen.kind == "learn" else \
        [s for s in plan.steps if s.kind == "learn"]
    axes: list[np.ndarray | None] = [None] * len(plan.states)
    for spec in specs:
        name, sep, rest = spec.partition("=")
        parts = rest.split(":")
        if not sep or name not in plan.states or len(parts) != 3:
            raise StructureError(f"--grid {spec!r}: expected VAR=LO:HI:N with VAR one of {', '.join(plan.states)}")
        try:
            lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
        except ValueError:
            raise StructureError(f"--grid {spec!r}: LO and HI must be numbers and N an integer") from None
        i = plan.states.index(name)
        low, high = plan.space[i]
        if not (lo <= hi and n >= 1 and low <= lo and hi <= high):
            raise StructureError(f"--grid {spec!r}: need LO <= HI inside the task's range [{low}, {high}] and N >= 1")
        axes[i] = np.linspace(lo, hi, n)
    for i, axis in enumerate(axes):
        if axis is None:
            lo = min(s.ranges[i][0] for s in learn_steps)
            hi = max(s.ranges[i][1] for s in learn_steps)
            axes[i] = np.array([lo]) if lo == hi else np.linspace(lo, hi, DEFAULT_POINTS)
    if sum(len(a) > 1 for a in axes) > 2:
        raise StructureError("the grid varies more than 2 states; pin the others with --grid VAR=V:V:1")
    return axes


def evaluate_run(path: str | Path, *, step: str | None = None, grid: list[str] = (), json_path: Path | None = None,
                 workers: int = 1, out: Path | None = None, show: bool = True) -> Path:
    rd = RunDir.open(path, lock=False)
    plan = load_plan(rd)
    completed = set(rd.completed_steps())
    if step is not None:
        plan.step(step)
        if step not in completed:
            raise F3lError(f"step {step} has not completed in {rd.path}; completed: {', '.join(sorted(completed)) or 'none'}")
    elif not {v for _, v in plan.result} <= completed:
        missing = sorted({v for _, v in plan.result} - completed)
        raise F3lError(f"{rd.path} has not finished (steps {', '.join(missing)} pending); evaluate a "
                       f"completed step with --step, or `f3l resume {rd.path}` first")
    primitives = policy(plan, rd, step)
    axes = parse_grid(plan, list(grid), step)
    states = np.array(list(itertools.product(*axes)), dtype=float)
    frame = TaskFrame(plan)
    offsets = mix_offsets(plan, primitives, states)
    executor = make_executor(TaskRef(plan.performer, plan.task_options, plan.search_path), workers)
    try:
        jobs = frame.jobs(states, offsets) + frame.jobs(states, np.zeros_like(offsets))
        outcomes = [f.result() for f in executor.submit(list(jobs))]
    finally:
        executor.close()
    n = len(states)
    cells = [{"state": {name: float(v) for name, v in zip(plan.states, s)}, "cost": outcomes[j].cost,
              "baseline_cost": outcomes[n + j].cost,
              **({"error": outcomes[j].error} if outcomes[j].error else {})} for j, s in enumerate(states)]
    both = [c for c in cells if c["cost"] is not None and c["baseline_cost"] is not None]
    mean = float(np.mean([c["cost"] for c in both])) if both else None
    base = float(np.mean([c["baseline_cost"] for c in both])) if both else None
    report = {"run_dir": str(rd.path), "policy": "final" if step is None else f"step {step}",
              "primitives": [p.name for p in primitives],
              "grid": {name: [float(a[0]), float(a[-1]), len(a)] for name, a in zip(plan.states, axes)},
              "cells": cells, "mean_cost": mean, "baseline_mean_cost": base,
              "difference": None if mean is None else mean - base,
              "ratio": None if not base else mean / base, "failed_cells": n - len(both),
              "curves": curves(plan, rd)}
    folder = Path(out) if out else rd.reports / ("final" if step is None else f"step-{step}")
    folder.mkdir(parents=True, exist_ok=True)
    write_json(folder / "grid.json", report)
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        write_json(Path(json_path), report)
    with open(folder / "grid.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([*plan.states, "cost", "baseline_cost", "difference"])
        for c in cells:
            diff = None if c["cost"] is None or c["baseline_cost"] is None else c["cost"] - c["baseline_cost"]
            w.writerow([*c["state"].values(), c["cost"], c["baseline_cost"], diff])
    varying = [i for i, a in enumerate(axes) if len(a) > 1]
    plots.grid_figure(folder / "heatmap.png", plan, axes, varying, cells)
    plots.curve_figure(folder / "curves.png", report["curves"])
    plots.html_report(folder / "report.html", report, [folder / "heatmap.png", folder / "curves.png"])
    if show:
        table(report, plan)
    return folder


def curves(plan: Plan, rd: RunDir) -> dict[str, list]:
    """Per learning step: [rollouts, mean test cost] points, from results or checkpoints."""
    out = {}
    completed = set(rd.completed_steps())
    for s in plan.steps:
        if s.kind != "learn":
            continue
        if s.id in completed:
            curve = rd.step_summary(s.id).get("curve", [])
        else:
            ck = rd.load_checkpoint(s.id)
            curve = ck[1]["curve"] if ck else []
        out[s.id] = [[int(c[0]), None if c[1] is None or (isinstance(c[1], float) and math.isnan(c[1])) else c[1]]
                     for c in curve]
    return out


def table(report: dict, plan: Plan) -> None:
    from rich.console import Console
    from rich.table import Table
    t = Table(title=f"{report['policy']} policy vs baseline")
    for name in plan.states:
        t.add_column(name, justify="right")
    for col in ("cost", "baseline", "difference"):
        t.add_column(col, justify="right")
    fmt = lambda v: "failed" if v is None else f"{v:.4g}"  # noqa: E731
    for c in report["cells"]:
        diff = None if c["cost"] is None or c["baseline_cost"] is None else c["cost"] - c["baseline_cost"]
        t.add_row(*[f"{v:.3g}" for v in c["state"].values()], fmt(c["cost"]), fmt(c["baseline_cost"]), fmt(diff))
    console = Console(stderr=True)
    console.print(t)
    console.print(f"mean cost {fmt(report['mean_cost'])} vs baseline {fmt(report['baseline_mean_cost'])}"
                  + (f" (ratio {report['ratio']:.3f})" if report["ratio"] is not None else ""))
