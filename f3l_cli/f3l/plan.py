"""A checked structure as records: the plan the runner follows and the run directory stores.

A step is one of three kinds, each its own type: a learning step (:class:`LearnStep`) runs
rollouts; a branch (:class:`BranchStep`) and a merge (:class:`MergeStep`) manipulate
primitives and learn nothing. Every step carries its place in the DAG and the primitives it
writes; ``kind`` is the name the stored and printed forms use.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from f3l_cli.crkr import UnitSettings
from f3l_cli.crkr.learners import DEFAULT_LEARNER
from f3l_cli.crkr.linear_gaussian import PeerSettings
from f3l_cli.errors import StructureError
from f3l_cli.f3l.grid import GridAxis
from f3l_cli.f3l.mix import OPLUS
from f3l_cli.f3l.schema import StepSettings

ZERO = "zero"


@dataclass(frozen=True)
class Signature:
    """Which states a primitive reads and which parameters it writes (indices into the plan)."""

    states: tuple[int, ...]
    parameters: tuple[int, ...]


@dataclass(frozen=True)
class Learned:
    """One unit of a learning step: its primitive, where it starts, its settings, its hints, its learner."""

    primitive: str
    source: str | None  # step id whose version it continues; None = from zero
    settings: UnitSettings | PeerSettings  # the learner's own settings
    hints: tuple[np.ndarray, np.ndarray, np.ndarray] | None  # states, outputs, costs
    learner: str = DEFAULT_LEARNER


@dataclass(frozen=True)
class Step:
    """What every step has: its place in the DAG and the primitives it writes."""

    kind: ClassVar[str]
    id: str
    after: tuple[str, ...]
    ancestors: frozenset[str]
    outputs: tuple[str, ...] = ()

    def resolved(self, plan: Plan) -> dict:
        """The step's entry in :meth:`Plan.resolved`; each kind adds its own keys after these."""
        return {"kind": self.kind, "after": list(self.after)}


@dataclass(frozen=True)
class LearnStep(Step):
    """Rollouts of a mix: learned units (mutual learning when several) beside fixed primitives."""

    kind: ClassVar[str] = "learn"
    learn: tuple[Learned, ...] = ()
    fixed: tuple[tuple[str, str], ...] = ()  # (primitive, step id of its version)
    ranges: tuple[tuple[float, float], ...] = ()  # per plan state; low == high pins it
    settings: StepSettings = field(default_factory=lambda: StepSettings())
    combine: str = OPLUS

    @property
    def mix(self) -> tuple[tuple[str, str | None], ...]:
        """(primitive, version) pairs of the step's mix; learned ones at their starting version."""
        return tuple((u.primitive, u.source) for u in self.learn) + self.fixed

    def resolved(self, plan: Plan) -> dict:
        def rng(r):
            return r[0] if r[0] == r[1] else [r[0], r[1]]
        return {**super().resolved(plan),
                "learn": {u.primitive: {"from": u.source or ZERO, "settings": u.settings.camel(),
                                        "hints": 0 if u.hints is None else int(len(u.hints[2])),
                                        **({} if u.learner == DEFAULT_LEARNER else {"learner": u.learner})}
                          for u in self.learn},
                "fixed": {p: v for p, v in self.fixed},
                "ranges": {n: rng(r) for n, r in zip(plan.states, self.ranges)},
                "settings": self.settings.model_dump(),
                "combine": self.combine}


@dataclass(frozen=True)
class Manipulation(Step):
    """A step that rewrites primitives without rollouts: it reads ``inputs``, learns nothing."""

    inputs: tuple[tuple[str, str], ...] = ()  # (primitive, version step id)

    def resolved(self, plan: Plan) -> dict:
        return {**super().resolved(plan), "inputs": {p: v for p, v in self.inputs}, "outputs": list(self.outputs)}


@dataclass(frozen=True)
class BranchStep(Manipulation):
    """Splits its one input into column groups (or copies it whole)."""

    kind: ClassVar[str] = "branch"
    columns: dict[str, tuple[int, ...]] = field(default_factory=dict)  # output -> source columns

    def resolved(self, plan: Plan) -> dict:
        source = plan.primitives[self.inputs[0][0]].parameters
        return {**super().resolved(plan),
                "columns": {k: [plan.parameters[source[i]] for i in v] for k, v in self.columns.items()}}


@dataclass(frozen=True)
class MergeStep(Manipulation):
    """Combines its inputs into its one output."""

    kind: ClassVar[str] = "merge"
    combine: str = OPLUS

    def resolved(self, plan: Plan) -> dict:
        return {**super().resolved(plan), "combine": self.combine}


@dataclass(frozen=True)
class Plan:
    """A checked structure: everything the runner needs, nothing it has to look up again."""

    name: str
    seed: int
    performer: str
    task_options: dict
    states: tuple[str, ...]
    parameters: tuple[str, ...]
    space: tuple[tuple[float, float], ...]  # per plan state
    task_states: tuple[str, ...]  # the task's own order
    task_space: tuple[tuple[float, float], ...]  # per task state
    task_parameters: tuple[str, ...]
    task_defaults: tuple[float, ...]
    primitives: dict[str, Signature]
    combine: str
    steps: tuple[Step, ...]  # topological, ties in file order
    result: tuple[tuple[str, str], ...]  # (primitive, version step id)
    search_path: tuple[str, ...] = ()  # where module:Name references are imported from
    evaluation_options: dict = field(default_factory=dict)  # task options for `f3l evaluate`
    evaluation_grid: tuple[GridAxis, ...] = ()  # the structure's axes for `f3l evaluate`

    def step(self, step_id: str) -> Step:
        for s in self.steps:
            if s.id == step_id:
                return s
        raise StructureError(f"no step {step_id!r}; steps: {', '.join(s.id for s in self.steps)}")

    @property
    def learn_steps(self) -> tuple[LearnStep, ...]:
        """The steps that run rollouts, in plan order."""
        return tuple(s for s in self.steps if isinstance(s, LearnStep))

    def resolved(self) -> dict:
        """The structure with every default filled in (what the run directory stores)."""
        out: dict[str, Any] = {
            "name": self.name, "seed": self.seed,
            "task": {"performer": self.performer, "options": self.task_options},
            "states": list(self.states), "parameters": list(self.parameters),
            "space": {n: list(r) for n, r in zip(self.states, self.space)},
            "primitives": {n: {"states": [self.states[i] for i in sig.states],
                               "parameters": [self.parameters[i] for i in sig.parameters]}
                           for n, sig in self.primitives.items()},
            "combine": self.combine, "steps": {s.id: s.resolved(self) for s in self.steps},
            "result": {p: v for p, v in self.result},
        }
        if self.evaluation_options or self.evaluation_grid:
            out["evaluation"] = {"options": self.evaluation_options, "grid": [a.spec for a in self.evaluation_grid]}
        return out
