"""`f3l evaluate`: a policy's cost over a 1-D or 2-D grid of states, beside the task's defaults
(nothing learned), plus the learning curves the steps recorded.

The policy comes from a run directory (its final policy, or a step's mix) or from a policy file
(`f3l export`). The task runs with the structure's options, replaced by its ``evaluation.options``
and then by ``--option`` (e.g. the thesis' 100 s episode for a structure that trains on shorter
ones). A task with a ``summary`` also reports, per cell, whether the robot fell and its other
costs. Writes ``grid.json``, ``grid.csv``, ``heatmap.png``, ``curves.png`` and a self-contained
``report.html`` into the report folder and prints a table on stderr. Every evaluation gets a
folder of its own (``reports/final``, then ``reports/final-2``, ...): a second evaluation never
replaces an earlier one unless ``--out`` names its folder. The folder is written under a
temporary name and renamed when complete, so a full disk or a Ctrl-C leaves the earlier report
whole and no half-written one. Episodes show progress as they finish.

A task that takes ``rng`` gets, per cell and repeat, a generator seeded from the policy's root
seed, the cell's state and the repeat number: the policy and the defaults see the same noise in
a cell (common random numbers), two cells see different noise, and the same evaluation again
gives the same numbers bit for bit. ``repeats`` K > 1 averages K such episodes per cell and
reports their spread (sample standard deviation); JSON and CSV carry every repeat.
"""

from __future__ import annotations

import csv
import hashlib
import itertools
import logging
import math
import shutil
from concurrent.futures import FIRST_COMPLETED, wait
from pathlib import Path

import numpy as np
import yaml

from f3l_cli.errors import Interrupted, StructureError
from f3l_cli.execution.executor import make_executor
from f3l_cli.f3l.grid import MAX_GRID_CELLS, GridAxis
from f3l_cli.f3l.policy import Policy
from f3l_cli.f3l.step import EVALUATION_STREAM, TaskFrame, task_seed
from f3l_cli.reports import held_out
from f3l_cli.runs.export import open_policy
from f3l_cli.runs.progress import EpisodeProgress
from f3l_cli.runs.rundir import check_output, swap_in, utc_now, write_json
from f3l_cli.runs.shipped import resolve_policy
from f3l_cli.tasks.registry import TaskRef

log = logging.getLogger(__name__)

DEFAULT_POINTS = 9
TOLERANCE = 0.05  # a cell is counted as worse than the defaults when its cost exceeds theirs by more


def parse_grid(policy: Policy, specs: list[str], repeats: int = 1) -> list[np.ndarray]:
    """One axis per policy state: ``VAR=LO:HI:N`` where given (on the command line, else in the
    structure's ``evaluation.grid``), else the span of the training ranges with 9 points. At
    most two states vary, and the grid (times ``repeats``) has at most MAX_GRID_CELLS cells."""
    given = _axes(policy, policy.source.get("evaluation", {}).get("grid", []), "evaluation.grid")
    given.update(_axes(policy, specs, "--grid"))
    ranges = policy.source.get("training_ranges", {})
    axes = []
    for name, (low, high) in zip(policy.states, policy.space):
        if name in given:
            axes.append(given[name].points())
            continue
        lo, hi = ranges.get(name, (low, high))
        axes.append(np.array([lo]) if lo == hi else np.linspace(lo, hi, DEFAULT_POINTS))
    if sum(len(a) > 1 for a in axes) > 2:
        raise StructureError("the grid varies more than 2 states; pin the others with --grid VAR=V:V:1")
    cells = math.prod(len(a) for a in axes)
    if cells * repeats > MAX_GRID_CELLS:
        size = " x ".join(str(len(a)) for a in axes if len(a) > 1) + (f" cells x {repeats} repeats" if repeats > 1
                                                                       else " cells")
        raise StructureError(f"the grid has {size} = {cells * repeats} episodes of the policy (and as many of "
                             f"the defaults); one evaluation runs at most {MAX_GRID_CELLS}: give fewer points")
    return axes


def _axes(policy: Policy, specs: list[str], where: str) -> dict[str, GridAxis]:
    """The axes ``VAR=LO:HI:N`` given (the stored form of the structure's axes, or --grid), by state."""
    out: dict[str, GridAxis] = {}
    for spec in specs:
        name, sep, rest = spec.partition("=")
        if not sep or name not in policy.states:
            raise StructureError(f"{where} {spec!r}: expected VAR=LO:HI:N with VAR one of {', '.join(policy.states)}")
        if name in out:
            raise StructureError(f"{where} {spec!r}: {name} is given twice; give each state once")
        low, high = policy.space[policy.states.index(name)]
        try:
            out[name] = GridAxis.read(name, rest, low, high)
        except ValueError as exc:
            raise StructureError(f"{where} {spec!r}: {exc}") from None
    return out


def parse_options(items: list[str]) -> dict:
    """``--option KEY=VALUE`` with VALUE read as YAML (``fade_s=67``, ``fall_cost=null``)."""
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise StructureError(f"--option {item!r}: expected KEY=VALUE (VALUE is YAML)")
        try:
            out[key.strip()] = yaml.safe_load(value)
        except yaml.YAMLError as exc:
            raise StructureError(f"--option {item!r}: the value is not YAML ({exc})") from None
    return out


def default_folder(path: Path, step: str | None, kind: str | None = None) -> Path:
    """RUN/reports/final (or step-ID) for a run directory, reports/STEM for a policy file, each
    with ``-KIND`` after it for a held-out set; if that folder holds an earlier report, the first
    free NAME-2, NAME-3, ..."""
    base = Path("reports") / path.stem if path.is_file() else \
        path / "reports" / ("final" if step is None else f"step-{step}")
    if kind:
        base = base.with_name(f"{base.name}-{kind}")
    folder, k = base, 1
    while folder.exists():
        k += 1
        folder = base.with_name(f"{base.name}-{k}")
    return folder


def cell_seed(root: int, state: np.ndarray, repeat: int) -> tuple[int, ...]:
    """The task generator's seed for one cell and repeat: it depends on the state's value, not
    on the grid around it."""
    key = int.from_bytes(hashlib.sha256(np.asarray(state, dtype="<f8").tobytes()).digest()[:4], "little")
    return task_seed(root, "evaluate", EVALUATION_STREAM, key, repeat)


def evaluate(path: str | Path, *, step: str | None = None, grid: list[str] = (), options: list[str] = (),
             json_path: Path | None = None, workers: int = 1, out: Path | None = None, show: bool = True,
             repeats: int = 1, progress: bool | None = None, random: int | None = None,
             seed: int | None = None) -> Path:
    """Evaluate on the grid, or with ``random`` N on N held-out states drawn with ``seed`` inside
    the grid's box (`held_out`); the report folder is returned."""
    if repeats < 1:
        raise StructureError(f"--repeats must be at least 1, got {repeats}")
    if seed is not None and random is None:
        raise StructureError("--seed draws the held-out states of --random N: give --random too")
    if json_path:
        check_output(Path(json_path), "--json")
    path = resolve_policy(Path(path))  # a shipped policy's name: its report goes to reports/NAME here
    policy = open_policy(path, step)
    axes = parse_grid(policy, list(grid), 1 if random is not None else repeats)
    root = int(policy.source.get("seed") or 0)
    if random is None:
        states = np.array(list(itertools.product(*axes)), dtype=float)
        noise_root = root
    else:
        noise_root = held_out.DEFAULT_SEED if seed is None else seed
        states = held_out.draw_states(axes, random, noise_root, policy.source.get("seed"))
        if random * repeats > MAX_GRID_CELLS:
            raise StructureError(f"--random {random} x --repeats {repeats} = {random * repeats} episodes of the "
                                 f"policy; one evaluation runs at most {MAX_GRID_CELLS}")
    folder = Path(out) if out else default_folder(Path(path), step, "random" if random is not None else None)
    _check_folder(folder)
    task_options = {**policy.task_options, **policy.source.get("evaluation", {}).get("options", {}),
                    **parse_options(list(options))}
    ref = TaskRef(policy.performer, task_options, tuple(policy.source.get("search_path", ())))
    frame = TaskFrame(policy)
    offsets = policy.offsets(states)
    executor = make_executor(ref, workers)
    units = _units(policy.performer)
    try:
        # per repeat: the policy on every cell, then the defaults on every cell, with the same seeds
        seeds = [cell_seed(noise_root, s, r) for r in range(repeats) for _ in (0, 1) for s in states]
        jobs = (frame.jobs(states, offsets) + frame.jobs(states, np.zeros_like(offsets))) * repeats
        outcomes = _run(executor, list(jobs), seeds, progress)
    except KeyboardInterrupt:
        raise Interrupted("evaluation stopped by Ctrl-C; nothing was written") from None
    finally:
        executor.close()
    n = len(states)
    absolute = policy.defaults + offsets  # what the episodes ran (a one-state query can differ in the last bits)
    cells = []
    for j, s in enumerate(states):
        cell = {"state": {name: float(v) for name, v in zip(policy.states, s)},
                "parameters": dict(zip(policy.parameters, absolute[j].tolist()))}
        episodes = [_episode(outcomes[2 * r * n + j], outcomes[(2 * r + 1) * n + j]) for r in range(repeats)]
        if repeats == 1:
            cell.update(episodes[0])
        else:
            cell.update(_over_repeats(episodes))
            cell["repeats"] = episodes
        cells.append(cell)
    report = summarize(cells)
    if repeats > 1:
        report.update(_spread(cells, repeats))
    report.update({
        "source": str(path), "policy": "final" if step is None else f"step {step}",
        "primitives": [p.name for p in policy.primitives], "task": {"performer": policy.performer,
                                                                     "options": task_options},
        "structure": policy.source.get("structure_name"), "seed": policy.source.get("seed"),
        "overrides": policy.source.get("overrides", []), "evaluated": utc_now(),
        "units": units, "cells": cells, "curves": policy.source.get("curves", {})})
    box = {name: [float(a[0]), float(a[-1])] for name, a in zip(policy.states, axes)}
    if random is None:
        report["grid"] = {name: [float(a[0]), float(a[-1]), len(a)] for name, a in zip(policy.states, axes)}
    else:
        report["random"] = {"states": random, "seed": noise_root, "box": box}
        report["held_out"] = held_out.statistics(cells, repeats, TOLERANCE)
    _write(folder, report, policy, axes, repeats)
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        write_json(Path(json_path), report)
    if show:
        table(report, policy.states)
    return folder


def _units(performer: str) -> dict[str, str]:
    """The task's optional ``units`` (state or parameter name -> unit) for labels."""
    from f3l_cli.errors import TaskError
    from f3l_cli.tasks.registry import task_class
    try:
        units = getattr(task_class(performer), "units", None)
    except TaskError:
        return {}
    return {str(k): str(v) for k, v in units.items()} if isinstance(units, dict) else {}


def _run(executor, jobs: list, seeds: list, progress: bool | None) -> list:
    """Every episode, in order, with progress as they finish: one at a time in this process,
    all at once on a pool."""
    with EpisodeProgress(len(jobs), "evaluate", progress) as bar:
        if executor.workers == 1:
            outcomes = []
            for job, seed in zip(jobs, seeds):
                outcomes.append(executor.submit([job], [seed])[0].result())
                bar.advance()
            return outcomes
        futures = executor.submit(jobs, seeds)
        pending = set(futures)
        while pending:
            done, pending = wait(pending, timeout=1.0, return_when=FIRST_COMPLETED)
            bar.advance(len(done))
        return [f.result() for f in futures]


REPORT_FILES = frozenset({"grid.json", "grid.csv", "heatmap.png", "curves.png", "report.html",
                          "random.json", "random.csv", "scatter.png"})


def _check_folder(folder: Path) -> None:
    """An --out folder that exists may hold an earlier report (it is replaced), nothing else."""
    check_output(folder, "--out", folder=True, parents=True)
    if folder.exists() and (not folder.is_dir() or not {p.name for p in folder.iterdir()} <= REPORT_FILES):
        raise StructureError(f"--out {folder}: exists and holds more than a report; name a new folder, "
                             "or one an earlier evaluation wrote")


def _write(folder: Path, report: dict, policy: Policy, axes: list, repeats: int) -> None:
    """The report's files, written into FOLDER.tmp and renamed into place once all are written
    (an earlier report in an explicit --out folder is replaced only then)."""
    from f3l_cli.reports import plots  # matplotlib takes ~1 s to import: not before the episodes ran
    folder = folder.resolve()
    tmp = folder.with_name(folder.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    name, figure = ("random", "scatter.png") if "random" in report else ("grid", "heatmap.png")
    try:
        tmp.mkdir(parents=True)
        write_json(tmp / f"{name}.json", report)
        _csv(tmp / f"{name}.csv", report["cells"], policy.states, repeats)
        varying = [i for i, a in enumerate(axes) if len(a) > 1]
        if "random" in report:
            plots.scatter_figure(tmp / figure, policy.states, varying, report["cells"], units=report["units"])
        else:
            plots.grid_figure(tmp / figure, policy.states, axes, varying, report["cells"], units=report["units"])
        after = {sid: s.get("after", []) for sid, s in policy.source.get("resolved", {}).get("steps", {}).items()}
        plots.curve_figure(tmp / "curves.png", report["curves"], policy.source.get("test_ranges"), after=after,
                           states=policy.states, units=report["units"])
        plots.html_report(tmp / "report.html", report, [tmp / figure, tmp / "curves.png"])
        if folder.exists():
            log.info("replacing the report in %s", folder)
        swap_in(tmp, folder)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _csv(path: Path, cells: list[dict], states: tuple[str, ...], repeats: int) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        extra = [k for k in ("fell", "default_fell", "thesis_cost", "default_thesis_cost") if k in cells[0]]
        w.writerow([*states, *(["repeat"] if repeats > 1 else []), "cost", "default_cost", "difference", *extra])
        for c in cells:
            for r, e in enumerate(c.get("repeats", [c])):  # a row per episode
                diff = None if e["cost"] is None or e["default_cost"] is None else e["cost"] - e["default_cost"]
                w.writerow([*c["state"].values(), *([r] if repeats > 1 else []), e["cost"], e["default_cost"], diff,
                            *(e.get(k) for k in extra)])


def _episode(mine, default) -> dict:
    """One episode of a cell, policy and defaults: costs, the task's summary, errors."""
    out = {"cost": mine.cost, "default_cost": default.cost}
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
    deviation; of the task's summary, how many repeats were true (falls) and the mean of numbers."""
    out: dict = {}
    for key in dict.fromkeys(k for e in episodes for k in e):
        values = [e.get(key) for e in episodes]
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


def _spread(cells: list[dict], repeats: int) -> dict:
    """The grid's mean cost in each repeat (over the cells where every episode ran), and their spread."""
    both = [c for c in cells if c["cost"] is not None and c["default_cost"] is not None]
    mine = [float(np.mean([c["repeats"][r]["cost"] for c in both])) for r in range(repeats)] if both else []
    base = [float(np.mean([c["repeats"][r]["default_cost"] for c in both])) for r in range(repeats)] if both else []
    return {"repeats": repeats, "repeat_mean_costs": mine, "repeat_default_mean_costs": base,
            "mean_cost_std": float(np.std(mine, ddof=1)) if mine else None,
            "default_mean_cost_std": float(np.std(base, ddof=1)) if base else None}


def summarize(cells: list[dict]) -> dict:
    """Means over the cells both policy and defaults evaluated; falls where the task reports them
    (with repeats, falling episodes)."""
    both = [c for c in cells if c["cost"] is not None and c["default_cost"] is not None]
    mean = float(np.mean([c["cost"] for c in both])) if both else None
    base = float(np.mean([c["default_cost"] for c in both])) if both else None
    out = {"mean_cost": mean, "default_mean_cost": base, "difference": None if mean is None else mean - base,
           "ratio": None if not base else mean / base, "failed_cells": len(cells) - len(both),
           "cells_worse": sum(c["cost"] > c["default_cost"] + TOLERANCE for c in both),
           "cells_better": sum(c["cost"] < c["default_cost"] - TOLERANCE for c in both),
           "tolerance": TOLERANCE}
    if both and "fell" in both[0]:
        out["falls"] = sum(int(c.get("fell") or 0) for c in cells)
        out["default_falls"] = sum(int(c.get("default_fell") or 0) for c in cells)
    if both and "thesis_cost" in both[0]:
        out["mean_thesis_cost"] = float(np.mean([c["thesis_cost"] for c in both]))
        out["default_mean_thesis_cost"] = float(np.mean([c["default_thesis_cost"] for c in both]))
        out["thesis_cells_worse"] = sum(c["thesis_cost"] > c["default_thesis_cost"] + TOLERANCE for c in both)
        out["thesis_cells_better"] = sum(c["thesis_cost"] < c["default_thesis_cost"] - TOLERANCE for c in both)
    return out


def table(report: dict, states: tuple[str, ...]) -> None:
    from rich.console import Console
    from rich.table import Table
    t = Table(title=f"{report['policy']} policy vs the task's defaults")
    for name in states:
        t.add_column(name, justify="right")
    for col in ("cost", "defaults", "difference"):
        t.add_column(col, justify="right")
    falls = "falls" in report
    fmt = lambda v: "failed" if v is None else f"{v:.4g}"  # noqa: E731
    spread = lambda c, k: f" ± {c[k + '_std']:.2g}" if c.get(k + "_std") is not None else ""  # noqa: E731
    for c in report["cells"]:
        diff = None if c["cost"] is None or c["default_cost"] is None else c["cost"] - c["default_cost"]
        mark = (lambda fell: (" F" if fell is True else f" F{fell}") if fell else "") if falls else (lambda fell: "")
        t.add_row(*[f"{v:.3g}" for v in c["state"].values()], fmt(c["cost"]) + spread(c, "cost") + mark(c.get("fell")),
                  fmt(c["default_cost"]) + spread(c, "default_cost") + mark(c.get("default_fell")), fmt(diff))
    console = Console(stderr=True)
    console.print(t)
    line = f"mean cost {fmt(report['mean_cost'])} vs defaults {fmt(report['default_mean_cost'])}"
    if report["ratio"] is not None:
        line += f" (ratio {report['ratio']:.3f})"
    if "repeats" in report:
        line += (f"; {report['repeats']} repeats per cell, the grid mean's spread over them "
                 f"{fmt(report['mean_cost_std'])} vs {fmt(report['default_mean_cost_std'])}")
    if falls:
        line += f"; falls {report['falls']} vs {report['default_falls']} (F)"
    line += f"; {report['cells_worse']} cells worse and {report['cells_better']} better by > {report['tolerance']}"
    console.print(line)
    if "held_out" in report:
        console.print(held_out.line(report))
