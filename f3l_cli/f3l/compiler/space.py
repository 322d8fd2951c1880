"""Pass 3 of the compiler, settings (the numbers in the task's space): a step's ranges, a unit's
hints as arrays, and the evaluation's grid as typed axes, each checked against the task's range
of every state it names."""

from __future__ import annotations

import math

import numpy as np

from f3l_cli.f3l.compiler.names import Names
from f3l_cli.f3l.compiler.problems import Problems
from f3l_cli.f3l.grid import GridAxis
from f3l_cli.f3l.plan import Signature
from f3l_cli.f3l.schema import StructureSpec


def ranges(given: dict, path: tuple, names: Names, problems: Problems) -> tuple[tuple[float, float], ...]:
    """A step's range per structure state: the task's, narrowed or pinned where ``given`` says."""
    states, space = names.states, names.space
    out = list(space)
    for name, value in given.items():
        if name not in states:
            problems.add(path + (name,), f"unknown state {name!r}; states: {', '.join(states)}")
            continue
        i = states.index(name)
        low, high = space[i]
        if isinstance(value, list):
            if len(value) == 2 and not all(math.isfinite(v) for v in value):
                problems.add(path + (name,), f"a range's bounds must be finite numbers, got {value}")
                continue
            if len(value) != 2 or value[0] > value[1]:
                problems.add(path + (name,), f"a range is [low, high] with low <= high, got {value}")
                continue
            r = (float(value[0]), float(value[1]))
        else:
            if not math.isfinite(value):
                problems.add(path + (name,), f"a pinned state must be finite, got {value}")
                continue
            r = (float(value), float(value))
        if r[0] < low or r[1] > high:
            problems.add(path + (name,), f"{list(r) if r[0] != r[1] else r[0]} is outside the task's "
                         f"range for {name!r}: [{low}, {high}]")
            continue
        out[i] = r
    return tuple(out)


def hints(given, sig: Signature, path: tuple, names: Names, problems: Problems):
    """A unit's hints as (states, outputs, costs) arrays in its signature's order; None: none."""
    if not given:
        return None
    s_names = [names.states[i] for i in sig.states]
    p_names = [names.parameters[i] for i in sig.parameters]
    S, P, C = [], [], []
    for i, h in enumerate(given):
        if set(h.state) != set(s_names):
            problems.add(path + (i, "state"), f"give exactly the primitive's states: {', '.join(s_names)}")
            continue
        if set(h.parameters) != set(p_names):
            problems.add(path + (i, "parameters"), f"give exactly the primitive's parameters: {', '.join(p_names)}")
            continue
        bad = False
        for j, n in zip(sig.states, s_names):
            low, high = names.space[j]
            value = h.state[n]
            if not math.isfinite(value) or not low <= value <= high:
                problems.add(path + (i, "state", n), f"a hint's state must be finite, got {value}"
                             if not math.isfinite(value) else
                             f"{value} is outside the task's range for {n!r}: [{low}, {high}]")
                bad = True
        for n in p_names:
            if not math.isfinite(h.parameters[n]):
                problems.add(path + (i, "parameters", n), f"a hint's parameter must be finite, got {h.parameters[n]}")
                bad = True
        if bad:
            continue
        S.append([h.state[n] for n in s_names])
        P.append([h.parameters[n] for n in p_names])
        C.append(h.cost)
    if not S:
        return None
    return np.array(S, float), np.array(P, float), np.array(C, float)


def evaluation_grid(spec: StructureSpec, names: Names, problems: Problems) -> tuple[GridAxis, ...]:
    """The axes of the structure's ``evaluation.grid``, in its order."""
    axes = []
    for name, text in spec.evaluation.grid.items():
        path = ("evaluation", "grid", name)
        if name not in names.states:
            problems.add(path, f"unknown state {name!r}; states: {', '.join(names.states)}")
            continue
        low, high = names.space[names.states.index(name)]
        try:
            axes.append(GridAxis.read(name, str(text), low, high))
        except ValueError as exc:
            problems.add(path, f"{text!r}: {exc}")
    problems.raise_if_any()
    return tuple(axes)
