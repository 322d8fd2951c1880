"""Live progress on stderr (rich): per step, samples, rollouts, rollouts/s, ETA, recent mean cost,
rejected and failed rollouts. Off the terminal, one line per finished step instead."""

from __future__ import annotations

import sys
import time

import numpy as np
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn


class StepProgress:
    def __init__(self, enabled: bool | None = None):
        self.console = Console(stderr=True)
        live = self.console.is_terminal if enabled is None else enabled
        self._bar = Progress(
            TextColumn("[bold]step {task.fields[step]}[/] {task.fields[learn]}"), BarColumn(),
            TextColumn("{task.completed}/{task.total} samples"),
            TextColumn("{task.fields[rollouts]} rollouts {task.fields[rate]:.0f}/s"),
            TimeRemainingColumn(),
            TextColumn("cost {task.fields[cost]} rejected {task.fields[rejected]} failed {task.fields[failed]}"),
            console=self.console, disable=not live)
        self.live = live
        self._tasks: dict[str, int] = {}
        self._t0: dict[str, tuple[float, int]] = {}

    def __enter__(self):
        self._bar.start()
        return self

    def __exit__(self, *exc):
        self._bar.stop()

    def add(self, step, run) -> None:
        learn = "+".join(u.primitive for u in step.learn)
        self._tasks[step.id] = self._bar.add_task(
            "", total=step.settings.samplesToStop, completed=min(run.new_samples, step.settings.samplesToStop),
            step=step.id, learn=learn, rollouts=run.rollouts, rate=0.0, cost="-", rejected=run.rejected,
            failed=run.failed)
        self._t0[step.id] = (time.perf_counter(), run.rollouts)

    def update(self, run, active) -> None:
        sid = run.step.id
        t0, r0 = self._t0[sid]
        elapsed = max(time.perf_counter() - t0, 1e-9)
        costs = [c for c in active.recent if c is not None]
        self._bar.update(self._tasks[sid], completed=min(run.new_samples, run.settings.samplesToStop),
                         rollouts=run.rollouts, rate=(run.rollouts - r0) / elapsed,
                         cost=f"{np.mean(costs):.3g}" if costs else "-", rejected=run.rejected, failed=run.failed)

    def finish(self, run) -> None:
        sid = run.step.id
        t0, r0 = self._t0[sid]
        elapsed = time.perf_counter() - t0
        self._bar.update(self._tasks[sid], completed=run.settings.samplesToStop)
        curve = f", test cost {run.curve[0][1]:.4g} -> {run.curve[-1][1]:.4g}" if run.curve else ""
        line = (f"step {sid} done: {run.rollouts} rollouts ({run.rejected} rejected, {run.failed} failed) "
                f"in {elapsed:.1f}s{curve}")
        if self.live:
            self._bar.console.print(line)
        else:
            print(line, file=sys.stderr, flush=True)
