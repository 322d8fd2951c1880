"""Live progress on stderr (rich): per step, samples, rollouts, rollouts/s, ETA, recent mean cost,
rejected and failed rollouts, and a line for the whole run: the rollouts still to come and when
they will be done at the rate measured in this session. Off the terminal (``2>log``), and in the
run's console log either way, a line per running step and one for the run every
``F3L_PROGRESS_EVERY`` seconds (default 60), and a line per finished step. ``f3l evaluate``
shows its episodes the same way (:class:`EpisodeProgress`).

The bar keeps its numbers whole at 80 columns: below 110 it uses short labels and a short bar,
and only the step's name is cut short when even that is too wide.
"""

from __future__ import annotations

import math
import os
import time

import numpy as np
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Column
from rich.text import Text

from f3l_cli.runs.console import ConsoleLog

DEFAULT_EVERY_S = 60.0
WIDE = 110  # columns from which the bar uses its long labels


def report_every() -> float:
    """Seconds between progress lines off the terminal: ``F3L_PROGRESS_EVERY`` (default 60)."""
    try:
        value = float(os.environ.get("F3L_PROGRESS_EVERY", DEFAULT_EVERY_S))
    except ValueError:
        return DEFAULT_EVERY_S
    return value if math.isfinite(value) and value > 0 else DEFAULT_EVERY_S


def rollouts_left(plan, completed: set, loops: dict) -> float:
    """Rollouts the run still needs, tests and searches included: per learning step, the samples
    it lacks times the samples it has drawn per accepted one so far (the run's ratio for a step
    that has not started, or has fewer than 10 samples; 1 before any) times its walks per sample,
    plus what is left of its search (rechecks counted in full) and of its confirmation."""
    def drawn(step_id, r):  # the samples a step has drawn after its search, before its confirmation
        confirmed = len(r.confirm.costs) if r.confirm is not None else 0
        return (r.rollouts - r.searched - confirmed) / plan.step(step_id).settings.sampleRepeats
    accepted = sum(r.new_samples for r in loops.values())
    overall = sum(drawn(sid, r) for sid, r in loops.items()) / accepted if accepted >= 10 else 1.0
    left = 0.0
    for step in plan.learn_steps:
        if step.id in completed:
            continue
        st = step.settings
        loop = loops.get(step.id)
        searched = loop.searched if loop is not None else 0
        ratio = drawn(step.id, loop) / loop.new_samples if loop is not None and loop.new_samples >= 10 else overall
        need = max(st.samplesToStop - (loop.new_samples if loop is not None else 0), 0)
        rollouts = min(need * ratio * st.sampleRepeats, st.maxRollouts or math.inf)
        free = sum(lo != hi for lo, hi in step.ranges)
        if st.search is not None:
            rollouts += max(st.search.most_walks(step.ranges) - searched, 0)
        if st.confirm is not None:
            rollouts += st.confirm.walks - (len(loop.confirm.costs) if loop is not None else 0)
        if st.testEvery:
            rollouts += (math.ceil(rollouts / st.testEvery) + 1) * st.testStates ** free * st.testRepeats
        left += rollouts
    return left


class _Bars(Progress):
    """rich's progress table with one line of text under it (the run's line)."""

    footer = ""

    def get_renderables(self):
        yield self.make_tasks_table(self.tasks)
        if self.footer:
            yield Text(self.footer, no_wrap=True, overflow="ellipsis")


def _columns(width: int) -> list:
    fixed = Column(no_wrap=True)
    name = Column(no_wrap=True, overflow="ellipsis", min_width=6)
    if width >= WIDE:
        return [TextColumn("[bold]step {task.fields[step]}[/] {task.fields[learn]}", table_column=name),
                BarColumn(bar_width=24),
                TextColumn("{task.completed}/{task.total} samples", table_column=fixed),
                TextColumn("{task.fields[rollouts]} rollouts {task.fields[rate]:.1f}/s", table_column=fixed),
                TimeRemainingColumn(table_column=fixed),
                TextColumn("cost {task.fields[cost]} rejected {task.fields[rejected]} failed "
                           "{task.fields[failed]}", table_column=fixed)]
    return [TextColumn("[bold]{task.fields[step]}[/] {task.fields[learn]}", table_column=name),
            BarColumn(bar_width=8),
            TextColumn("{task.completed}/{task.total}", table_column=fixed),
            TextColumn("{task.fields[rollouts]}r {task.fields[rate]:.1f}/s", table_column=fixed),
            TimeRemainingColumn(compact=True, table_column=fixed),
            TextColumn("c {task.fields[cost]} rej {task.fields[rejected]} fail {task.fields[failed]}",
                       table_column=fixed)]


class _Reporter:
    """A rich bar (drawn on a terminal only) and a line due every ``F3L_PROGRESS_EVERY`` seconds:
    what the run's and the evaluation's progress share. Subclasses set ``_bar``."""

    _bar: Progress

    def __enter__(self):
        self._bar.start()
        return self

    def __exit__(self, *exc):
        self._bar.stop()

    def _due(self) -> bool:
        """True once every report interval (the first time one interval after the start)."""
        now = time.perf_counter()
        if now - self._last < self._every:
            return False
        self._last = now
        return True


class StepProgress(_Reporter):
    def __init__(self, enabled: bool | None = None, *, log: ConsoleLog | None = None,
                 console: Console | None = None):
        self.console = console or Console(stderr=True)
        live = self.console.is_terminal if enabled is None else enabled
        self.log = log or ConsoleLog(None)
        self._bar = _Bars(*_columns(self.console.width), console=self.console, disable=not live)
        self.live = live
        self._tasks: dict[str, int] = {}
        self._t0: dict[str, tuple[float, int]] = {}
        self._started = time.perf_counter()
        self._last = self._started
        self._every = report_every()

    def add(self, step, loop) -> None:
        learn = "+".join(u.primitive for u in step.learn)
        self._tasks[step.id] = self._bar.add_task(
            "", total=step.settings.samplesToStop, completed=min(loop.new_samples, step.settings.samplesToStop),
            step=step.id, learn=learn, rollouts=loop.rollouts, rate=0.0, cost="-", rejected=loop.rejected,
            failed=loop.failed)
        self._t0[step.id] = (time.perf_counter(), loop.rollouts)

    def first_test(self, step_id: str, points: int, repeats: int = 1) -> str:
        """Said at once when a step's first test batch starts: before it ends (a minute or more of
        robot episodes, longer on one worker) no rollout has finished to give a rate or an ETA."""
        times = f", {repeats} walks each" if repeats > 1 else ""
        line = (f"step {step_id}: testing the policy at {points} states{times} before learning "
                f"(the curve's first point)")
        self._emit(line)
        return line

    def update(self, loop, active) -> None:
        sid = loop.step.id
        t0, r0 = self._t0[sid]
        elapsed = max(time.perf_counter() - t0, 1e-9)
        costs = [c for c in active.recent if c is not None]
        self._bar.update(self._tasks[sid], completed=min(loop.new_samples, loop.settings.samplesToStop),
                         rollouts=loop.rollouts, rate=(loop.rollouts - r0) / elapsed,
                         cost=f"{np.mean(costs):.3g}" if costs else "-", rejected=loop.rejected, failed=loop.failed)

    def overall(self, evaluated: int, left: float) -> str:
        """The run's line: `evaluated` rollouts run in this session (replayed ones not counted),
        `left` still to come. Every ``F3L_PROGRESS_EVERY`` seconds it goes, with a line per
        running step, to the console log (and to stderr off the terminal). Returns the line."""
        elapsed = time.perf_counter() - self._started
        rate = evaluated / elapsed if elapsed > 0 else 0.0
        eta = _duration(left / rate) if rate > 0 else "unknown"
        line = f"run: {evaluated} rollouts in {_duration(elapsed)} ({rate:.2f}/s); ~{left:.0f} to go, ETA {eta}"
        self._bar.footer = line
        if self._due():
            for text in [self._step_line(t) for t in self._bar.tasks if not t.finished] + [line]:
                self._emit(text)
        return line

    def _emit(self, text: str) -> None:
        """Into the console log; onto stderr too when no bar is drawn (a live bar shows it)."""
        self.log.keep(text) if self.live else self.log.say(text)

    @staticmethod
    def _step_line(task) -> str:
        f = task.fields
        return (f"step {f['step']} {f['learn']}: {task.completed:.0f}/{task.total:.0f} samples, {f['rollouts']} "
                f"rollouts ({f['rate']:.2f}/s), cost {f['cost']}, rejected {f['rejected']}, failed {f['failed']}")

    def finish(self, loop) -> None:
        sid = loop.step.id
        t0, r0 = self._t0[sid]
        elapsed = time.perf_counter() - t0
        self._bar.update(self._tasks[sid], completed=loop.settings.samplesToStop)
        curve = f", test cost {loop.curve[0].cost:.4g} -> {loop.curve[-1].cost:.4g}" if loop.curve else ""
        line = (f"step {sid} done: {loop.rollouts} rollouts ({loop.rejected} rejected, {loop.failed} failed) "
                f"in {elapsed:.1f}s{curve}")
        if self.live:
            self._bar.console.print(line)
        self._emit(line)


class EpisodeProgress(_Reporter):
    """``f3l evaluate``'s episodes: a bar on the terminal, a line every ``F3L_PROGRESS_EVERY``
    seconds off it."""

    def __init__(self, total: int, label: str, enabled: bool | None = None, console: Console | None = None):
        self.console = console or Console(stderr=True)
        self.live = self.console.is_terminal if enabled is None else enabled
        self.total, self.label, self.done = total, label, 0
        self._bar = Progress(TextColumn("{task.description}"), BarColumn(bar_width=20),
                             TextColumn("{task.completed}/{task.total} episodes"), TimeRemainingColumn(),
                             console=self.console, disable=not self.live)
        self._task = self._bar.add_task(label, total=total)
        self._started = self._last = time.perf_counter()
        self._every = report_every()

    def advance(self, n: int = 1) -> None:
        self.done += n
        self._bar.update(self._task, completed=self.done)
        if not self.live and self._due():
            print(self.line(), file=self.console.file, flush=True)

    def line(self) -> str:
        elapsed = time.perf_counter() - self._started
        rate = self.done / elapsed if elapsed > 0 else 0.0
        eta = _duration((self.total - self.done) / rate) if rate > 0 else "unknown"
        return f"{self.label}: {self.done}/{self.total} episodes in {_duration(elapsed)}, ETA {eta}"


def _duration(seconds: float) -> str:
    minutes = int(round(seconds / 60))
    return f"{minutes // 60} h {minutes % 60:02d} min" if minutes >= 60 else f"{max(minutes, 0)} min"
