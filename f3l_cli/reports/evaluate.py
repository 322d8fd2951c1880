"""`f3l evaluate`: a policy's cost over a 1-D or 2-D grid of states, beside the task's defaults
(nothing learned), plus the learning curves the steps recorded.

The policy comes from a run directory (its final policy, or a step's mix) or from a policy file
(`f3l export`). The task runs with the structure's options, replaced by its ``evaluation.options``
and then by ``--option`` (e.g. the thesis' 100 s episode for a structure that trains on shorter
ones). A task with a ``summary`` also reports it per cell, and sums up the fields its
``reporting`` declares (the robot's falls, the thesis' cost). Writes ``grid.json``,
``grid.csv``, ``heatmap.png``, ``curves.png`` and a self-contained ``report.html`` into the
report folder and prints a table on stderr. Every evaluation gets a folder of its own
(``reports/final``, then ``reports/final-2``, ...): a second evaluation never replaces an
earlier one unless ``--out`` names its folder. The folder is written under a temporary name and
renamed when complete, so a full disk or a Ctrl-C leaves the earlier report whole and no
half-written one. Episodes show progress as they finish.

A task that takes ``rng`` gets, per cell and repeat, a generator seeded from the policy's root
seed, the cell's state and the repeat number: the policy and the defaults see the same noise in
a cell (common random numbers), two cells see different noise, and the same evaluation again
gives the same numbers bit for bit. ``repeats`` K > 1 averages K such episodes per cell and
reports their spread (sample standard deviation); JSON and CSV carry every repeat.

A module each job: what to run, settled before any episode (`evaluation`); the episodes
(here); the `GridReport` they make (`aggregate`); its files (`report_files`); its table
(`terminal`).
"""

from __future__ import annotations

from collections.abc import Sequence
from concurrent.futures import FIRST_COMPLETED, wait
from pathlib import Path

import numpy as np

from f3l_cli.errors import Interrupted
from f3l_cli.execution.executor import make_executor
from f3l_cli.f3l.frame import TaskFrame
from f3l_cli.reports.aggregate import Pair, aggregate
from f3l_cli.reports.evaluation import Evaluation, cell_seed, default_folder, prepare
from f3l_cli.reports.report_files import check_folder, write
from f3l_cli.reports.terminal import table
from f3l_cli.runs.progress import EpisodeProgress
from f3l_cli.runs.rundir import check_output, write_json


def evaluate(path: str | Path, *, step: str | None = None, grid: Sequence[str] = (), options: Sequence[str] = (),
             json_path: Path | None = None, workers: int = 1, out: Path | None = None, show: bool = True,
             repeats: int = 1, progress: bool | None = None, random: int | None = None,
             seed: int | None = None) -> Path:
    """Evaluate on the grid, or with ``random`` N on N held-out states drawn with ``seed`` inside
    the grid's box (`held_out`); the report folder is returned."""
    if json_path:
        check_output(Path(json_path), "--json")
    evaluation = prepare(path, step=step, grid=list(grid), options=list(options), repeats=repeats, random=random,
                         seed=seed)
    folder = Path(out) if out else default_folder(evaluation.path, step, "random" if evaluation.held_out else None)
    check_folder(folder)
    report = aggregate(evaluation, run_episodes(evaluation, workers, progress))
    write(folder, report, evaluation.policy)
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        write_json(Path(json_path), report.to_json())
    if show:
        table(report)
    return folder


def run_episodes(evaluation: Evaluation, workers: int, progress: bool | None) -> list[list[Pair]]:
    """Per cell, per repeat: the policy's episode and the defaults' beside it, with the same seed."""
    ev = evaluation
    frame = TaskFrame(ev.policy)
    executor = make_executor(ev.task, workers)
    try:
        # per repeat: the policy on every cell, then the defaults on every cell, with the same seeds
        seeds = [cell_seed(ev.noise_root, s, r) for r in range(ev.repeats) for _ in (0, 1) for s in ev.states]
        jobs = (frame.jobs(ev.states, ev.offsets) + frame.jobs(ev.states, np.zeros_like(ev.offsets))) * ev.repeats
        outcomes = _run(executor, list(jobs), seeds, progress)
    except KeyboardInterrupt:
        raise Interrupted("evaluation stopped by Ctrl-C; nothing was written") from None
    finally:
        executor.close()
    n = len(ev.states)
    return [[(outcomes[2 * r * n + j], outcomes[(2 * r + 1) * n + j]) for r in range(ev.repeats)] for j in range(n)]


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
