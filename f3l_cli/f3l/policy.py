"""A learned policy as a product: the mix of primitives, the combining function, the task's
defaults and the structure it came from, in one file that needs no run directory.

The file is an ``.npz`` of plain arrays with a JSON header (never pickle): each primitive's
arrays under ``primitiveI/``, and the header holding their metadata, the state and parameter
names, the defaults the offsets are added to, the task (performer and options) and, under
``source``, where the policy came from (run directory, step, structure text, resolved
structure, fingerprints, the ranges it learned and was tested on, its evaluation block). What
the readers of a policy use of ``source`` is a typed field, read from and written to the keys
`f3l export` has always written (a file older than a key gets the field's default); the rest
stays in ``source``, as stored.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from f3l_cli.errors import InputError, StoredFileError
from f3l_cli.f3l.mix import combine_outputs
from f3l_cli.f3l.primitive import Primitive
from f3l_cli.storage import check_header, read_npz, write_npz

FORMAT = "f3l-policy"
VERSION = 1


@dataclass(frozen=True, eq=False)
class Policy:
    """γ(state) = defaults + combine(primitives(state)), over the structure's names.

    The shipped policy of ``darwin_slopes_mujoco`` (``f3l export``'s file, learned on MuJoCo),
    queried on the steepest uphill: the hip pitch offset moves to -27° from the default -25°, the
    knee's to 49° from 40° and the ankle pitch to 33° from 20°:

    >>> from importlib.resources import files
    >>> from f3l_cli.f3l.policy import Policy
    >>> policy = Policy.load(files("f3l_cli.learning_structures.policies") / "darwin_slopes_mujoco.npz")
    >>> policy.performer, policy.states, len(policy.parameters), len(policy.primitives)
    ('darwin_slopes', ('s_frontal', 's_lateral'), 12, 8)
    >>> policy.task_options["engine"]
    'mujoco'
    >>> up = policy.parameters_at({"s_frontal": -0.16, "s_lateral": 0.0})
    >>> round(up["O_hPitch"]), round(up["O_aPitch"])
    (-27, 33)
    >>> policy.absolute([[-0.16, 0.0], [0.0, 0.0]]).shape   # (states, parameters), as the task runs them
    (2, 12)
    >>> policy.parameters_at({"s_frontal": -0.5, "s_lateral": 0.0})
    Traceback (most recent call last):
    ...
    f3l_cli.errors.InputError: s_frontal=-0.5 is outside the task's range [-0.2, 0.2]
    """

    primitives: tuple[Primitive, ...]
    combine: str
    states: tuple[str, ...]  # the structure's states and parameters (a subset of the task's)
    parameters: tuple[str, ...]
    space: tuple[tuple[float, float], ...]  # the task's range of each of `states`
    performer: str
    task_options: dict
    task_states: tuple[str, ...]  # the task's own names, order, ranges and defaults
    task_space: tuple[tuple[float, float], ...]
    task_parameters: tuple[str, ...]
    task_defaults: tuple[float, ...]
    source: dict = field(default_factory=dict)  # the rest: run_dir, step, exported, structure, resolved, ...
    structure_name: str | None = None
    seed: int | None = None  # the run's root seed: the evaluation's noise, the held-out set's forbidden seed
    overrides: tuple[str, ...] = ()  # the run's --set options
    fingerprints: dict[str, str] = field(default_factory=dict)  # primitive -> sha256
    training_ranges: dict[str, tuple[float, float]] = field(default_factory=dict)  # per state, over the steps
    test_ranges: dict[str, tuple[tuple[float, float], ...]] = field(default_factory=dict)  # per learning step
    curves: dict[str, tuple[tuple[int, float | None], ...]] = field(default_factory=dict)  # (rollouts, test cost)
    evaluation_options: dict = field(default_factory=dict)  # the structure's evaluation block
    evaluation_grid: tuple[str, ...] = ()  # its axes in their stored form, VAR=LO:HI:N
    search_path: tuple[str, ...] = ()  # where the task's and combiners' modules were found

    @property
    def steps_after(self) -> dict[str, tuple[str, ...]]:
        """The steps each step comes after (the resolved structure's DAG): how curves line up."""
        return {sid: tuple(s.get("after", [])) for sid, s in self.source.get("resolved", {}).get("steps", {}).items()}

    @property
    def defaults(self) -> np.ndarray:
        """The task's default value of each of `parameters`: what the offsets are added to."""
        return np.array([self.task_defaults[self.task_parameters.index(p)] for p in self.parameters])

    def offsets(self, states: np.ndarray) -> np.ndarray:
        """(q, len(parameters)) offsets from the defaults at states (q, len(self.states))."""
        states = np.atleast_2d(np.asarray(states, dtype=float))
        if states.shape[1] != len(self.states) or not np.isfinite(states).all():
            raise InputError(f"states must be finite rows of {len(self.states)} values "
                             f"({', '.join(self.states)}), got shape {states.shape}")
        outputs = [p(states, self.states) for p in self.primitives]
        return combine_outputs(self.combine, outputs, [p.parameters for p in self.primitives], self.parameters)

    def absolute(self, states: np.ndarray) -> np.ndarray:
        """(q, len(parameters)) parameter values the task runs at the states."""
        return self.defaults + self.offsets(states)

    def state_vector(self, state: Mapping[str, float]) -> np.ndarray:
        """A state given by name, checked: every state named once, finite, inside the task's range."""
        unknown = set(state) - set(self.states)
        missing = [s for s in self.states if s not in state]
        if unknown or missing:
            raise InputError(f"the policy reads the states {', '.join(self.states)}"
                             + (f"; unknown: {', '.join(sorted(unknown))}" if unknown else "")
                             + (f"; missing: {', '.join(missing)}" if missing else ""))
        values = []
        for name, (low, high) in zip(self.states, self.space):
            v = float(state[name])
            if not math.isfinite(v) or not low <= v <= high:
                raise InputError(f"{name}={v} is outside the task's range [{low}, {high}]")
            values.append(v)
        return np.array(values)

    def parameters_at(self, state: Mapping[str, float]) -> dict[str, float]:
        """The absolute parameters at one named state."""
        row = self.absolute(self.state_vector(state)[None, :])[0]
        return dict(zip(self.parameters, row.tolist()))

    # -- stored form -------------------------------------------------------------------------
    def save(self, path: str | os.PathLike) -> None:
        arrays: dict[str, np.ndarray] = {}
        metas = []
        for i, p in enumerate(self.primitives):
            a, m = p.arrays()
            arrays.update({f"primitive{i}/{k}": v for k, v in a.items()})
            metas.append(m)
        write_npz(path, arrays, {
            "format": FORMAT, "version": VERSION, "combine": self.combine, "states": list(self.states),
            "parameters": list(self.parameters), "space": [list(r) for r in self.space],
            "performer": self.performer, "task_options": self.task_options,
            "task_states": list(self.task_states), "task_space": [list(r) for r in self.task_space],
            "task_parameters": list(self.task_parameters), "task_defaults": list(self.task_defaults),
            "primitives": metas, "source": {
                **self.source, "structure_name": self.structure_name, "seed": self.seed,
                "overrides": list(self.overrides), "fingerprints": self.fingerprints,
                "training_ranges": {k: list(r) for k, r in self.training_ranges.items()},
                "test_ranges": {k: [list(r) for r in rs] for k, rs in self.test_ranges.items()},
                "curves": {k: [list(p) for p in c] for k, c in self.curves.items()},
                "evaluation": {"options": self.evaluation_options, "grid": list(self.evaluation_grid)},
                "search_path": list(self.search_path)}})

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Policy":
        arrays, meta = read_npz(path)
        check_header(meta, FORMAT, VERSION, str(path), "make one with `f3l export RUN_DIR -o policy.npz`")

        def ranges(rows):
            return tuple((float(lo), float(hi)) for lo, hi in rows)
        try:
            primitives = tuple(
                Primitive.from_arrays({k.split("/", 1)[1]: v for k, v in arrays.items()
                                       if k.startswith(f"primitive{i}/")}, m)
                for i, m in enumerate(meta["primitives"]))
            policy = cls(primitives, meta["combine"], tuple(meta["states"]), tuple(meta["parameters"]),
                         ranges(meta["space"]), meta["performer"], dict(meta["task_options"]),
                         tuple(meta["task_states"]), ranges(meta["task_space"]), tuple(meta["task_parameters"]),
                         tuple(float(v) for v in meta["task_defaults"]), **_provenance(meta.get("source", {})))
        except StoredFileError as exc:
            raise StoredFileError(f"{path}: {exc}") from None
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise StoredFileError(f"{path}: damaged policy header ({type(exc).__name__}: {exc})") from None
        problem = policy._inconsistency()
        if problem:
            raise StoredFileError(f"{path}: damaged policy ({problem})")
        return policy

    def _inconsistency(self) -> str | None:
        """What in a loaded policy does not fit together (names, lengths), or None."""
        if len(self.space) != len(self.states):
            return f"{len(self.space)} state ranges for {len(self.states)} states"
        if len(self.task_defaults) != len(self.task_parameters):
            return f"{len(self.task_defaults)} task defaults for {len(self.task_parameters)} task parameters"
        if not set(self.parameters) <= set(self.task_parameters):
            return f"parameters {sorted(set(self.parameters) - set(self.task_parameters))} are not the task's"
        for p in self.primitives:
            if not (set(p.states) <= set(self.states) and set(p.parameters) <= set(self.parameters)):
                return (f"primitive {p.name} maps {', '.join(p.states)} to {', '.join(p.parameters)}, "
                        f"outside the policy's states {', '.join(self.states)} and parameters")
        return None


def _provenance(stored: Mapping) -> dict:
    """The ``source`` of a policy file as the typed fields (each under its stored key) and the rest."""
    rest = dict(stored)
    evaluation = rest.pop("evaluation", {})
    seed = rest.pop("seed", None)

    def span(r) -> tuple[float, float]:
        lo, hi = r
        return float(lo), float(hi)
    return {"structure_name": rest.pop("structure_name", None), "seed": None if seed is None else int(seed),
            "overrides": tuple(str(o) for o in rest.pop("overrides", ())),
            "fingerprints": {str(k): str(v) for k, v in rest.pop("fingerprints", {}).items()},
            "training_ranges": {str(k): span(r) for k, r in rest.pop("training_ranges", {}).items()},
            "test_ranges": {str(k): tuple(span(r) for r in rs) for k, rs in rest.pop("test_ranges", {}).items()},
            "curves": {str(k): tuple((int(n), None if c is None else float(c)) for n, c in points)
                       for k, points in rest.pop("curves", {}).items()},
            "evaluation_options": dict(evaluation.get("options", {})),
            "evaluation_grid": tuple(str(a) for a in evaluation.get("grid", ())),
            "search_path": tuple(str(p) for p in rest.pop("search_path", ())), "source": rest}
