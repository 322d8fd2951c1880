"""What one `f3l evaluate` runs, settled before any episode: the policy, the states (the grid, or
a held-out set), the repeats and their noise, the task as configured, and what the task's
reports show. Everything the command line or the policy could get wrong is refused here.
"""

from __future__ import annotations

import hashlib
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from f3l_cli.errors import StructureError, TaskError
from f3l_cli.f3l.grid import MAX_GRID_CELLS, GridAxis
from f3l_cli.f3l.policy import Policy
from f3l_cli.f3l.seeds import EVALUATION_STREAM, task_seed
from f3l_cli.reports import held_out
from f3l_cli.runs.export import open_policy
from f3l_cli.runs.shipped import resolve_policy
from f3l_cli.tasks.registry import TaskRef
from f3l_cli.tasks.reporting import Reporting, reporting_of

DEFAULT_POINTS = 9


@dataclass(frozen=True, eq=False)
class Evaluation:
    """The episodes to run and what their report needs to know of where they came from."""

    path: Path  # the run directory or policy file (a shipped policy's name resolved)
    step: str | None
    policy: Policy
    axes: tuple[np.ndarray, ...]  # one per policy state; a held-out set is drawn inside their box
    states: np.ndarray  # (cells, policy states)
    offsets: np.ndarray  # (cells, policy parameters): the policy's, from the task's defaults
    repeats: int
    noise_root: int  # the root of every episode's seed (`cell_seed`)
    held_out: bool  # the states were drawn at random (--random), not the grid's
    task: TaskRef
    units: dict[str, str]
    reporting: Reporting

    @property
    def label(self) -> str:
        return "final" if self.step is None else f"step {self.step}"


def prepare(path: str | Path, *, step: str | None = None, grid: Sequence[str] = (), options: Sequence[str] = (),
            repeats: int = 1, random: int | None = None, seed: int | None = None) -> Evaluation:
    """The evaluation on the grid, or with ``random`` N on N held-out states drawn with ``seed``
    inside the grid's box (`held_out`)."""
    if repeats < 1:
        raise StructureError(f"--repeats must be at least 1, got {repeats}")
    if seed is not None and random is None:
        raise StructureError("--seed draws the held-out states of --random N: give --random too")
    path = resolve_policy(Path(path))  # a shipped policy's name: its report goes to reports/NAME here
    policy = open_policy(path, step)
    axes = parse_grid(policy, list(grid), 1 if random is not None else repeats)
    if random is None:
        states = np.array(list(itertools.product(*axes)), dtype=float)
        noise_root = int(policy.seed or 0)
    else:
        noise_root = held_out.DEFAULT_SEED if seed is None else seed
        states = held_out.draw_states(axes, random, noise_root, policy.seed)
        if random * repeats > MAX_GRID_CELLS:
            raise StructureError(f"--random {random} x --repeats {repeats} = {random * repeats} episodes of the "
                                 f"policy; one evaluation runs at most {MAX_GRID_CELLS}")
    task = TaskRef(policy.performer, {**policy.task_options, **policy.evaluation_options,
                                      **parse_options(list(options))}, policy.search_path)
    units, reporting = _declared(task)
    return Evaluation(path, step, policy, tuple(axes), states, policy.offsets(states), repeats, noise_root,
                      random is not None, task, units, reporting)


def parse_grid(policy: Policy, specs: list[str], repeats: int = 1) -> list[np.ndarray]:
    """One axis per policy state: ``VAR=LO:HI:N`` where given (on the command line, else in the
    structure's ``evaluation.grid``), else the span of the training ranges with 9 points. At
    most two states vary, and the grid (times ``repeats``) has at most MAX_GRID_CELLS cells."""
    given = _axes(policy, list(policy.evaluation_grid), "evaluation.grid")
    given.update(_axes(policy, specs, "--grid"))
    axes = []
    for name, (low, high) in zip(policy.states, policy.space):
        if name in given:
            axes.append(given[name].points())
            continue
        lo, hi = policy.training_ranges.get(name, (low, high))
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


def _declared(task: TaskRef) -> tuple[dict[str, str], Reporting]:
    """The task's optional ``units`` (state or parameter name -> unit) for labels, and its
    ``reporting``; a task this process cannot import gets neither (its episodes say why)."""
    try:
        cls = task.load_class()
    except TaskError:
        return {}, Reporting()
    units = getattr(cls, "units", None)
    return {str(k): str(v) for k, v in units.items()} if isinstance(units, dict) else {}, reporting_of(cls)
