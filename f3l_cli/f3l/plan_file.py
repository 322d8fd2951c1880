"""The plan as data: what a run directory stores as ``plan.json``, and reads back as the very plan
it ran, so that resuming, inspecting, exporting or evaluating a run never compiles its YAML again.

Everything the runner uses is in it: the task and its options, the state space, each step with
its units' settings, ranges and hint arrays, the result and the evaluation grid. Floats are
written by their shortest repr, which reads back to the same bits; the file is versioned
(``format``/``version``) and refused with a clear message when it is not this version's.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any, cast

import numpy as np

from f3l_cli.crkr import UnitSettings
from f3l_cli.crkr.learners import SETTINGS
from f3l_cli.crkr.linear_gaussian import PeerSettings
from f3l_cli.errors import StructureError
from f3l_cli.f3l.grid import GridAxis
from f3l_cli.f3l.plan import BranchStep, Learned, LearnStep, MergeStep, Plan, Signature, Step
from f3l_cli.f3l.schema import StepSettings

FORMAT = "f3l-plan"
VERSION = 1


def plan_to_data(plan: Plan) -> dict[str, Any]:
    """The plan as JSON-ready data (lists, dicts, numbers, strings, None)."""
    return {
        "format": FORMAT, "version": VERSION,
        "name": plan.name, "seed": plan.seed, "performer": plan.performer, "task_options": plan.task_options,
        "states": list(plan.states), "parameters": list(plan.parameters), "space": [list(r) for r in plan.space],
        "task_states": list(plan.task_states), "task_space": [list(r) for r in plan.task_space],
        "task_parameters": list(plan.task_parameters), "task_defaults": list(plan.task_defaults),
        "primitives": {n: {"states": list(s.states), "parameters": list(s.parameters)}
                       for n, s in plan.primitives.items()},
        "combine": plan.combine, "steps": [_step_to_data(s) for s in plan.steps],
        "result": [list(pair) for pair in plan.result], "search_path": list(plan.search_path),
        "evaluation_options": plan.evaluation_options,
        "evaluation_grid": [asdict(a) for a in plan.evaluation_grid],
    }


def plan_from_data(data: Any, where: str) -> Plan:
    """The plan that `plan_to_data` wrote; a StructureError names `where` and what is wrong."""
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise StructureError(f"{where}: not an f3l plan (no \"format\": \"{FORMAT}\")")
    if data.get("version") != VERSION:
        raise StructureError(f"{where}: plan version {data.get('version')!r}; this f3l reads version {VERSION} "
                             "(use the f3l that started the run)")
    try:
        return Plan(
            name=data["name"], seed=int(data["seed"]), performer=data["performer"], task_options=data["task_options"],
            states=tuple(data["states"]), parameters=tuple(data["parameters"]), space=_pairs(data["space"]),
            task_states=tuple(data["task_states"]), task_space=_pairs(data["task_space"]),
            task_parameters=tuple(data["task_parameters"]),
            task_defaults=tuple(float(v) for v in data["task_defaults"]),
            primitives={n: Signature(tuple(s["states"]), tuple(s["parameters"])) for n, s in data["primitives"].items()},
            combine=data["combine"], steps=tuple(_step_from_data(s) for s in data["steps"]),
            result=tuple((p, v) for p, v in data["result"]), search_path=tuple(data["search_path"]),
            evaluation_options=data["evaluation_options"],
            evaluation_grid=tuple(GridAxis(**a) for a in data["evaluation_grid"]),
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise StructureError(f"{where}: damaged plan ({type(exc).__name__}: {exc})") from None


def _pairs(rows) -> tuple[tuple[float, float], ...]:
    return tuple((float(lo), float(hi)) for lo, hi in rows)


def _step_to_data(step: Step) -> dict[str, Any]:
    out: dict[str, Any] = {"kind": step.kind, "id": step.id, "after": list(step.after),
                           "ancestors": sorted(step.ancestors), "outputs": list(step.outputs)}
    if isinstance(step, LearnStep):
        out.update(learn=[_learned_to_data(u) for u in step.learn], fixed=[list(f) for f in step.fixed],
                   ranges=[list(r) for r in step.ranges], settings=step.settings.model_dump(), combine=step.combine)
    elif isinstance(step, BranchStep):
        out.update(inputs=[list(i) for i in step.inputs], columns={k: list(v) for k, v in step.columns.items()})
    elif isinstance(step, MergeStep):
        out.update(inputs=[list(i) for i in step.inputs], combine=step.combine)
    return out


def _step_from_data(d: dict) -> Step:
    common = {"id": d["id"], "after": tuple(d["after"]), "ancestors": frozenset(d["ancestors"]),
              "outputs": tuple(d["outputs"])}
    inputs = tuple((p, v) for p, v in d.get("inputs", ()))
    if d["kind"] == LearnStep.kind:
        return LearnStep(**common, learn=tuple(_learned_from_data(u) for u in d["learn"]),
                         fixed=tuple((p, v) for p, v in d["fixed"]), ranges=_pairs(d["ranges"]),
                         settings=StepSettings.model_validate(d["settings"]), combine=d["combine"])
    if d["kind"] == BranchStep.kind:
        return BranchStep(**common, inputs=inputs, columns={k: tuple(v) for k, v in d["columns"].items()})
    if d["kind"] == MergeStep.kind:
        return MergeStep(**common, inputs=inputs, combine=d["combine"])
    raise ValueError(f"step {d['id']!r} of unknown kind {d['kind']!r}")


def _learned_to_data(u: Learned) -> dict[str, Any]:
    hints = None if u.hints is None else {k: a.tolist() for k, a in zip(("states", "outputs", "costs"), u.hints)}
    return {"primitive": u.primitive, "source": u.source, "learner": u.learner, "settings": u.settings.camel(),
            "hints": hints}


def _learned_from_data(d: dict) -> Learned:
    if d["learner"] not in SETTINGS:
        raise ValueError(f"unknown learner {d['learner']!r}")
    hints = None if d["hints"] is None else (np.array(d["hints"]["states"], dtype=np.float64),
                                             np.array(d["hints"]["outputs"], dtype=np.float64),
                                             np.array(d["hints"]["costs"], dtype=np.float64))
    settings = cast(UnitSettings | PeerSettings, SETTINGS[d["learner"]](**d["settings"]))  # every learner's are
    return Learned(d["primitive"], d["source"], settings, hints, d["learner"])
