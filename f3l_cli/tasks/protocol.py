"""The task protocol (the thesis' PolicyPerformer) and the check of its class attributes.

A task is a class with two ordered class attributes and one method::

    class MyTask:
        state_space = {"s": (-1.0, 1.0)}        # name -> (low, high)
        parameters = {"gain": 0.0, "bias": 0.0}  # name -> default value
        def __init__(self, **options): ...
        def cost(self, state, params) -> float:  # arrays in the declared orders; params absolute
            ...

The framework adds the mix's offsets to the defaults, so ``params`` are what the task runs.
Costs must be finite and positive; anything else is recorded as a failed rollout.

Optionally, a class attribute ``units = {name: unit}`` gives the unit of states and parameters
("rad", "deg") for the reports' axes. Optionally, ``summary(state, params) -> dict`` returns the cost under "cost" together with
JSON values that explain it (a walking task: "fell", "fall_time", the thesis' cost beside a
modified one); when it exists the framework calls it instead of ``cost`` and keeps the rest in
the recording and the evaluation reports. Optionally, ``reporting =``
:class:`~f3l_cli.tasks.reporting.Reporting` names the summary fields the reports count and
compare (the robot's falls, the thesis' cost) and the cost difference they call worse.
Optionally, a batch entry point ``summary_many(states, params, rngs) -> list`` runs several
rollouts in one call (one ``summary`` dict, or the exception that rollout raised, per job; each
``rngs`` entry is that rollout's own generator, or None without a seed): the pools then hand a
worker a chunk of a step's rollouts at a time (:mod:`f3l_cli.tasks.rollout`); each result must
be the one ``summary`` gives for the same job, whatever the batch.

Randomness. A task whose ``cost`` (or ``summary``, when it has one) accepts a keyword ``rng``
is called with ``rng=`` a ``numpy.random.Generator`` of its own for that very rollout, built
where the rollout runs from ``SeedSequence(root seed, spawn_key=(step key, stream, index...))``
(:func:`f3l_cli.f3l.seeds.task_seed`): stream 2 and the rollout index for a learning rollout,
stream 3 and the grid point for a learning-curve test point (the same at every curve point),
and, under the key of "evaluate", stream 4, a key of the cell's state and the repeat for
``f3l evaluate``. So a rollout draws the same numbers whatever the worker count, the
``batchSize`` packing, the executor, and any kills and resumes. Draw every random number from
it, never from numpy's or Python's global state. A task without the keyword is called without
it, as before, and must then give the same cost for the same call. ``f3l check-task``
(:mod:`f3l_cli.tasks.checker`) checks both, and more.
"""

from __future__ import annotations

import math
from typing import Any, Protocol

import numpy as np

from f3l_cli.errors import TaskError
from f3l_cli.tasks.reporting import Reporting


class Task(Protocol):
    """What the framework asks of a task: the states and parameters it declares, and a cost.

    A user's task needs no base class, only these names; ``check_task_class`` refuses one that
    lacks them, saying what is missing:

    >>> import numpy as np
    >>> from f3l_cli.tasks.protocol import check_task_class
    >>> class Reach:
    ...     state_space = {"target": (-1.0, 1.0)}
    ...     parameters = {"position": 0.0}
    ...     def cost(self, state, params):          # params: absolute, in the declared order
    ...         return 1.0 + float((params[0] - state[0]) ** 2)
    >>> check_task_class(Reach, "Reach")             # silent: the class follows the protocol
    >>> Reach().cost(np.array([0.5]), np.array([0.5]))
    1.0
    >>> check_task_class(type("NoCost", (), {"state_space": {"s": (0, 1)}, "parameters": {"p": 0.0}}), "NoCost")
    Traceback (most recent call last):
    ...
    f3l_cli.errors.TaskError: task NoCost: needs a method cost(state, params) -> float
    """

    state_space: dict[str, tuple[float, float]]
    parameters: dict[str, float]

    def cost(self, state: np.ndarray, params: np.ndarray) -> float: ...  # optionally also *, rng


def check_task_class(cls: type, label: str) -> None:
    """Refuse a class that does not follow the protocol, saying what is wrong."""
    space = getattr(cls, "state_space", None)
    params = getattr(cls, "parameters", None)
    if not isinstance(space, dict) or not space:
        raise TaskError(f"task {label}: class attribute state_space must be a non-empty dict "
                        "{name: (low, high)}")
    for name, bounds in space.items():
        try:
            low, high = (float(b) for b in bounds)
        except (TypeError, ValueError):
            raise TaskError(f"task {label}: state_space[{name!r}] must be (low, high), got {bounds!r}") from None
        if not (math.isfinite(low) and math.isfinite(high) and low < high):
            raise TaskError(f"task {label}: state_space[{name!r}] needs finite low < high, got {bounds!r}")
    if not isinstance(params, dict) or not params:
        raise TaskError(f"task {label}: class attribute parameters must be a non-empty dict "
                        "{name: default}")
    for name, default in params.items():
        if isinstance(default, bool) or not isinstance(default, (int, float)) or not math.isfinite(default):
            raise TaskError(f"task {label}: parameters[{name!r}] must be a finite number, got {default!r}")
    if not callable(getattr(cls, "cost", None)):
        raise TaskError(f"task {label}: needs a method cost(state, params) -> float")
    reporting = getattr(cls, "reporting", None)
    if reporting is not None and not isinstance(reporting, Reporting):
        raise TaskError(f"task {label}: class attribute reporting must be a f3l_cli.tasks.reporting.Reporting")


def build_task(cls: type, options: dict[str, Any], label: str) -> Task:
    """Instantiate with ``**options``; a constructor that refuses them becomes a TaskError."""
    try:
        return cls(**options)
    except TypeError as exc:
        raise TaskError(f"task {label}: options {sorted(options)} refused: {exc}") from None
    except Exception as exc:  # user code: any failure to build is reported, not a traceback
        raise TaskError(f"task {label}: could not be built: {type(exc).__name__}: {exc}") from None
