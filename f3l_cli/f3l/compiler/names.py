"""Pass 2 of the compiler, names: the structure's states and parameters chosen among the task's,
its declared primitives' signatures, its steps' order (the DAG of ``after``, checked for unknown
steps and cycles) and each step's ancestors, and its ``combine`` reference."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from f3l_cli.errors import StructureError, TaskError
from f3l_cli.f3l.compiler.problems import Problems
from f3l_cli.f3l.graph import Cycle, ancestry, topological_order
from f3l_cli.f3l.mix import combining_function
from f3l_cli.f3l.plan import Signature
from f3l_cli.f3l.schema import StructureSpec
from f3l_cli.tasks.protocol import Task


@dataclass(frozen=True)
class Names:
    """What the names pass resolved: the name spaces the later passes check against."""

    states: tuple[str, ...]  # the structure's states, in its order
    parameters: tuple[str, ...]
    space: tuple[tuple[float, float], ...]  # the task's range per structure state
    task_states: tuple[str, ...]  # the task's own, in its order
    task_space: tuple[tuple[float, float], ...]
    task_parameters: tuple[str, ...]
    task_defaults: tuple[float, ...]
    declared: dict[str, Signature]  # the primitives the structure declares
    order: tuple[str, ...]  # the steps, topological, ties in file order
    ancestors: dict[str, frozenset[str]]  # step -> the steps reachable by its 'after'


def resolve_names(spec: StructureSpec, cls: type[Task], problems: Problems) -> Names:
    """The names pass; raises the problems found before the order of the steps, and those of the
    order, before going on (the later checks would only repeat them)."""
    task_states, task_params = list(cls.state_space), list(cls.parameters)
    states = tuple(_chosen(spec.states, task_states, ("states",), "state", problems))
    params = tuple(_chosen(spec.parameters, task_params, ("parameters",), "parameter", problems))
    space = tuple(_bounds(cls.state_space[s]) for s in states)
    declared = {}
    for name, prim in spec.primitives.items():
        sig = _signature(prim.states, prim.parameters, ("primitives", name), states, params, problems)
        if sig is not None:
            declared[name] = sig
    problems.raise_if_any()
    order = _order(spec, problems)
    problems.raise_if_any()
    ancestors = ancestry(order, {sid: tuple(st.after) for sid, st in spec.steps.items()})
    check_combine(spec.combine, ("combine",), problems)
    return Names(states, params, space, tuple(task_states),
                 tuple(_bounds(cls.state_space[s]) for s in task_states), tuple(task_params),
                 tuple(float(v) for v in cls.parameters.values()), declared, tuple(order), ancestors)


def _bounds(pair: Iterable[float]) -> tuple[float, float]:
    low, high = pair  # the task's class was checked: (low, high)
    return float(low), float(high)


def check_combine(ref, path: tuple, problems: Problems) -> None:
    """A ``combine`` is ``oplus`` or a ``module:function`` that imports."""
    if not isinstance(ref, str):
        problems.add(path, "combine is 'oplus' or 'module:function'")
        return
    try:
        combining_function(ref)
    except (StructureError, TaskError) as exc:
        problems.add(path, str(exc))


def _chosen(given, known: list[str], path: tuple, what: str, problems: Problems) -> list[str]:
    if given is None:
        return list(known)
    out = []
    for i, name in enumerate(given):
        if name not in known:
            problems.add(path + (i,), f"unknown {what} {name!r}; the task has: {', '.join(known)}")
        elif name in out:
            problems.add(path + (i,), f"{what} {name!r} listed twice")
        else:
            out.append(name)
    return out


def _signature(st: list[str], pa: list[str], path: tuple, states: tuple[str, ...], params: tuple[str, ...],
               problems: Problems) -> Signature | None:
    ok = True
    for i, s in enumerate(st):
        if s not in states:
            problems.add(path + ("states", i), f"unknown state {s!r}; states: {', '.join(states)}")
            ok = False
    for i, q in enumerate(pa):
        if q not in params:
            problems.add(path + ("parameters", i), f"unknown parameter {q!r}; parameters: {', '.join(params)}")
            ok = False
    for what, names in (("states", st), ("parameters", pa)):
        if len(set(names)) != len(names):
            problems.add(path + (what,), f"a name is listed twice in {what}")
            ok = False
    if not ok:
        return None
    return Signature(tuple(states.index(s) for s in st), tuple(params.index(q) for q in pa))


def _order(spec: StructureSpec, problems: Problems) -> list[str]:
    steps = spec.steps
    ids = list(steps)
    for sid, st in steps.items():
        for i, dep in enumerate(st.after):
            if dep not in steps:
                problems.add(("steps", sid, "after", i), f"unknown step {dep!r}; steps: {', '.join(ids)}")
            elif dep == sid:
                problems.add(("steps", sid, "after", i), "a step cannot come after itself")
    if problems.items:
        return []
    try:
        return topological_order({sid: tuple(st.after) for sid, st in steps.items()})
    except Cycle as cycle:
        problems.add(("steps", cycle.steps[0], "after"), "cycle in 'after': " + " -> ".join(cycle.steps))
        return []
