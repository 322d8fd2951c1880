"""From a YAML structure to a checked plan: names resolved, versions chosen, settings built.

What is checked here (each error names the key path and line): unknown task, state, parameter,
primitive or step names; a parameter no primitive maps; cycles in ``after``; a step that fixes
or continues a primitive no ancestor produced; two unordered steps writing one primitive; ranges
outside the task's space; unit and step settings of the wrong type or sign.

Versions: a primitive's name in a step means its latest version among the step's ancestors (the
steps reachable by ``after``). Because unordered steps never see each other's results, and never
write the same primitive, independent branches give the same result whatever order they run in.
"""

from __future__ import annotations

import math
import reprlib
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import ValidationError

from f3l_cli.crkr import UnitSettings
from f3l_cli.errors import SettingsError, StructureError, TaskError
from f3l_cli.f3l import schema
from f3l_cli.f3l.graph import Cycle, ancestry, topological_order
from f3l_cli.f3l.learner_settings import unit_learner
from f3l_cli.f3l.mix import combining_function
from f3l_cli.f3l.overrides import apply_overrides
from f3l_cli.f3l.plan import ZERO, BranchStep, Learned, LearnStep, MergeStep, Plan, Signature, Step
from f3l_cli.f3l.schema import FRAMEWORK_UNIT_KEYS, LEARNER_KEYS, STEP_SETTING_KEYS, StepSettings, StepSpec, StructureSpec
from f3l_cli.f3l.yaml_source import Source, key_path, load_file
from f3l_cli.tasks.protocol import build_task
from f3l_cli.tasks.registry import add_search_path, task_class


class _Problems:
    """Collects every problem with its place, then raises them together."""

    def __init__(self, source: Source, overrides: dict[tuple, str]):
        self.source, self.overrides, self.items = source, overrides, []

    def add(self, path: tuple, message: str) -> None:
        where = None
        for k in self.overrides:  # a problem inside what the command line set is the command line's
            if tuple(path[: len(k)]) == k:
                where = self.overrides[k]
        place = where or self.source.where(path)
        item = f"{place}: {key_path(path) or '(top level)'}: {message}"
        if item not in self.items:  # a bad default is met once per step
            self.items.append(item)

    def raise_if_any(self) -> None:
        if self.items:
            head = self.items[0] if len(self.items) == 1 else \
                f"{len(self.items)} problems in the structure:\n  " + "\n  ".join(self.items)
            raise StructureError(head)


def _pydantic_message(err: dict) -> str:
    if err["type"] == "extra_forbidden":
        return "unknown key (check its spelling)"
    if err["type"] == "missing":
        return "required key is missing"
    if err["type"] in ("model_type", "dict_type"):
        return _mapping_message(err)
    return err["msg"] + _boolean_note(err.get("input"))


def _mapping_message(err: dict) -> str:
    """A value where a mapping belongs, said with the YAML's keys (pydantic names the model's class)."""
    given = "nothing" if err.get("input") is None else reprlib.repr(err["input"])
    if err["type"] == "dict_type":
        return f"must be a mapping (KEY: VALUE), got {given}"
    fields = getattr(schema, err["ctx"]["class_name"]).model_fields
    required = [f.alias or n for n, f in fields.items() if f.is_required()]
    optional = [f.alias or n for n, f in fields.items() if not f.is_required()]
    keys = (f"with {', '.join(required)}" + (f" (optional: {', '.join(optional)})" if optional else "")
            if required else f"of {', '.join(optional)} (each optional)")
    return f"must be a mapping {keys}, got {given}"


def _boolean_note(value: Any) -> str:
    """What to say when a number was expected and YAML gave a boolean (``no``, ``off``, ``yes``)."""
    if isinstance(value, bool):
        return (f", got {str(value).lower()}: YAML reads yes/no/on/off/true/false as booleans; "
                "write a number")
    return ""


def _loc_path(loc: tuple) -> tuple:
    # pydantic adds union branch names ("list[float]", "literal['all']") to locs; drop them
    return tuple(p for p in loc if not (isinstance(p, str) and ("[" in p or p in {"float", "int", "str"})))


def compile_file(path: str | Path, overrides: list[str] = (), seed: int | None = None) -> Plan:
    """Load, override, validate and compile a structure file."""
    source = load_file(path)
    # user modules: next to the structure file first, then the working directory
    return compile_source(source, overrides, seed,
                          search_path=(str(Path(path).resolve().parent), str(Path.cwd().resolve())))


def compile_source(source: Source, overrides: list[str] = (), seed: int | None = None,
                   search_path: tuple[str, ...] = ()) -> Plan:
    data = source.data
    if not isinstance(data, dict):
        raise StructureError(f"{source.name}: a structure is a mapping of keys (name, task, steps, ...), "
                             f"got {type(data).__name__}")
    placed = apply_overrides(data, list(overrides))
    if seed is not None:
        data["seed"] = seed
        placed[("seed",)] = f"--seed {seed}"
    problems = _Problems(source, placed)
    try:
        spec = StructureSpec.model_validate(data)
    except ValidationError as exc:
        for err in exc.errors():
            problems.add(_loc_path(err["loc"]), _pydantic_message(err))
        problems.raise_if_any()
    return _Compiler(spec, source, problems, search_path).plan()


class _Compiler:
    """Compiles one structure; what it learns about the steps so far is kept on it."""

    def __init__(self, spec: StructureSpec, source: Source, problems: _Problems, search_path: tuple[str, ...]):
        self.spec, self.source, self.p, self.search_path = spec, source, problems, search_path
        self.signatures: dict[str, Signature] = {}  # primitive -> its signature, declared or made by steps
        self.ancestors: dict[str, frozenset[str]] = {}  # step -> the steps reachable by its 'after'
        self.writers: dict[str, list[str]] = {}  # primitive -> the steps writing it, in compile order
        self._outputs: dict[str, tuple[str, ...]] = {}  # step -> primitives it writes
        self._composite: set[tuple[str, str]] = set()  # (primitive, step): merged, not learnable

    # -- the task and the name spaces ------------------------------------------------------
    def _task(self):
        add_search_path(*self.search_path)
        try:
            cls = task_class(self.spec.task.performer)
        except TaskError as exc:
            self.p.add(("task", "performer"), str(exc))
            self.p.raise_if_any()
        try:  # constructors only check their options; a bad one is a structure error
            build_task(cls, dict(self.spec.task.options), self.spec.task.performer)
        except TaskError as exc:
            self.p.add(("task", "options"), str(exc))
            self.p.raise_if_any()
        return cls

    def _names(self, given, known: list[str], path: tuple, what: str) -> list[str]:
        if given is None:
            return list(known)
        out = []
        for i, name in enumerate(given):
            if name not in known:
                self.p.add(path + (i,), f"unknown {what} {name!r}; the task has: {', '.join(known)}")
            elif name in out:
                self.p.add(path + (i,), f"{what} {name!r} listed twice")
            else:
                out.append(name)
        return out

    def plan(self) -> Plan:
        spec = self.spec
        cls = self._task()
        task_states = list(cls.state_space)
        task_params = list(cls.parameters)
        states = self._names(spec.states, task_states, ("states",), "state")
        params = self._names(spec.parameters, task_params, ("parameters",), "parameter")
        space = tuple(tuple(float(b) for b in cls.state_space[s]) for s in states)
        self.states, self.params, self.space = states, params, space
        self.signatures = self._declared_primitives()
        self.p.raise_if_any()
        order = self._order()
        self.p.raise_if_any()
        self.ancestors = ancestry(order, {sid: tuple(st.after) for sid, st in spec.steps.items()})
        self._check_combine(spec.combine, ("combine",))
        plans = [self._step(sid, spec.steps[sid]) for sid in order]
        self.p.raise_if_any()
        self._check_writers()
        mapped = {i for sig in self.signatures.values() for i in sig.parameters}
        for i, name in enumerate(params):
            if i not in mapped:
                self.p.add(("parameters", i) if spec.parameters else ("primitives",),
                           f"parameter {name!r} is not mapped by any primitive; map it, or "
                           + ("leave it out of 'parameters'" if spec.parameters else
                              "list the learned parameters under 'parameters'")
                           + " (the others stay at the task's defaults)")
        result = self._result(plans)
        self.p.raise_if_any()
        return Plan(
            name=spec.name or Path(self.source.name).stem, seed=spec.seed,
            performer=spec.task.performer, task_options=dict(spec.task.options),
            states=tuple(states), parameters=tuple(params), space=space,
            task_states=tuple(task_states),
            task_space=tuple(tuple(float(b) for b in cls.state_space[s]) for s in task_states),
            task_parameters=tuple(task_params),
            task_defaults=tuple(float(v) for v in cls.parameters.values()),
            primitives=self.signatures, combine=spec.combine, steps=tuple(plans), result=result,
            search_path=tuple(self.search_path), evaluation_options=self._evaluation_options(cls),
            evaluation_grid=self._evaluation_grid())

    def _evaluation_options(self, cls) -> dict:
        options = dict(self.spec.evaluation.options)
        if options:
            try:
                build_task(cls, {**self.spec.task.options, **options}, self.spec.task.performer)
            except TaskError as exc:
                self.p.add(("evaluation", "options"), str(exc))
                self.p.raise_if_any()
        return options

    def _evaluation_grid(self) -> tuple[str, ...]:
        specs = []
        for name, text in self.spec.evaluation.grid.items():
            path = ("evaluation", "grid", name)
            if name not in self.states:
                self.p.add(path, f"unknown state {name!r}; states: {', '.join(self.states)}")
                continue
            low, high = self.space[self.states.index(name)]
            try:
                grid_axis(str(text), low, high)
            except ValueError as exc:
                self.p.add(path, f"{text!r}: {exc}")
                continue
            specs.append(f"{name}={text}")
        self.p.raise_if_any()
        return tuple(specs)

    def _signature(self, st: list[str], pa: list[str], path: tuple) -> Signature | None:
        ok = True
        for i, s in enumerate(st):
            if s not in self.states:
                self.p.add(path + ("states", i), f"unknown state {s!r}; states: {', '.join(self.states)}")
                ok = False
        for i, q in enumerate(pa):
            if q not in self.params:
                self.p.add(path + ("parameters", i),
                           f"unknown parameter {q!r}; parameters: {', '.join(self.params)}")
                ok = False
        for what, names in (("states", st), ("parameters", pa)):
            if len(set(names)) != len(names):
                self.p.add(path + (what,), f"a name is listed twice in {what}")
                ok = False
        if not ok:
            return None
        return Signature(tuple(self.states.index(s) for s in st), tuple(self.params.index(q) for q in pa))

    def _declared_primitives(self) -> dict[str, Signature]:
        out = {}
        for name, prim in self.spec.primitives.items():
            sig = self._signature(prim.states, prim.parameters, ("primitives", name))
            if sig is not None:
                out[name] = sig
        return out

    # -- the DAG ---------------------------------------------------------------------------
    def _order(self) -> list[str]:
        steps = self.spec.steps
        ids = list(steps)
        for sid, st in steps.items():
            for i, dep in enumerate(st.after):
                if dep not in steps:
                    self.p.add(("steps", sid, "after", i), f"unknown step {dep!r}; steps: {', '.join(ids)}")
                elif dep == sid:
                    self.p.add(("steps", sid, "after", i), "a step cannot come after itself")
        if self.p.items:
            return []
        try:
            return topological_order({sid: tuple(st.after) for sid, st in steps.items()})
        except Cycle as cycle:
            self.p.add(("steps", cycle.steps[0], "after"), "cycle in 'after': " + " -> ".join(cycle.steps))
            return []

    # -- one step --------------------------------------------------------------------------
    def _latest(self, name: str, ancestors: frozenset[str] | None) -> str | None:
        """The step holding the latest version of ``name`` among ``ancestors`` (None: all steps)."""
        found = [w for w in self.writers.get(name, []) if ancestors is None or w in ancestors]
        if not found:
            return None
        # writers are ordered (checked later); the latest is the one all others precede
        return max(found, key=lambda w: len(self.ancestors[w]))

    def _step(self, sid: str, st: StepSpec) -> Step:
        path = ("steps", sid)
        kinds = [k for k, v in (("learn", st.learn), ("branch", st.branch), ("merge", st.merge)) if v]
        if len(kinds) != 1:
            self.p.add(path, "a step does exactly one of: learn (a list of primitives), branch, merge"
                       + (f"; this one has {', '.join(kinds)}" if kinds else ""))
            return LearnStep(sid, tuple(st.after), self.ancestors[sid])
        kind = kinds[0]
        if kind != "learn":
            extra = [k for k in ("fixed", "from_", "hints", "ranges", "settings", "units")
                     if getattr(st, k)]
            for k in extra:
                self.p.add(path + (k.rstrip("_"),), f"a {kind} step learns nothing; remove {k.rstrip('_')!r}")
            return (self._branch if kind == "branch" else self._merge)(sid, st)
        return self._learn(sid, st)

    def _version(self, name: str, ancestors: frozenset[str], path: tuple, why: str) -> str | None:
        version = self._latest(name, ancestors)
        if version is None:
            elsewhere = self.writers.get(name)
            hint = (f"; step(s) {', '.join(elsewhere)} produce it but are not ancestors: add them to 'after'"
                    if elsewhere else "; no step produces it")
            self.p.add(path, f"{why} {name!r} has no version in this step's ancestry{hint}")
        return version

    def _learn(self, sid: str, st: StepSpec) -> LearnStep:
        path = ("steps", sid)
        ancestors, signatures = self.ancestors[sid], self.signatures
        for field_name, names in (("learn", st.learn), ("fixed", st.fixed)):
            for i, name in enumerate(names):
                if name not in signatures:
                    self.p.add(path + (field_name, i), f"unknown primitive {name!r}; primitives: "
                               f"{', '.join(signatures) or '(none declared)'}")
                elif names.index(name) != i:
                    self.p.add(path + (field_name, i), f"primitive {name!r} listed twice")
        both = set(st.learn) & set(st.fixed)
        if both:
            self.p.add(path + ("fixed",), f"{', '.join(sorted(both))} cannot be both learned and fixed")
        for name in list(st.from_) + list(st.hints) + list(st.units):
            if name not in st.learn:
                key = "from" if name in st.from_ else ("hints" if name in st.hints else "units")
                self.p.add(path + (key, name), f"{name!r} is not learned in this step")
        ranges = self._ranges(st.ranges, path + ("ranges",))
        merged = {**self.spec.defaults, **st.settings}
        step_settings = self._step_settings(merged, sid)
        if step_settings is not None:
            self._check_test_grid(step_settings.testStates, ranges, sid)
        search = step_settings.search if step_settings is not None else None
        if search is not None and ranges:
            points = search.states ** sum(lo != hi for lo, hi in ranges)
            if search.rollouts <= points:
                self.p.add(self._place("search", sid), f"rollouts: {search.rollouts} walks only the incumbents of "
                           f"the {points} search points; give more than {points}, or fewer states")
        if search is not None and isinstance(search.spread, dict):
            wanted = [self.params[i] for name in st.learn if name in signatures for i in signatures[name].parameters]
            missing, unknown = [p for p in wanted if p not in search.spread], sorted(set(search.spread) - set(wanted))
            if missing or unknown:
                self.p.add(self._place("search", sid), "spread: name a half-width for each parameter the step "
                           f"learns, {', '.join(wanted)}" + (f"; missing {', '.join(missing)}" if missing else "")
                           + (f"; not learned here: {', '.join(unknown)}" if unknown else ""))
        learned, fixed = [], []
        for i, name in enumerate(st.learn):
            if name not in signatures:
                continue
            wanted = st.from_.get(name)
            if wanted == ZERO:
                source = None
            elif wanted is not None:
                if wanted not in ancestors or name not in self._outputs.get(wanted, ()):
                    self.p.add(path + ("from", name), f"step {wanted!r} is not an ancestor that produces "
                               f"{name!r}; use 'zero' or one of: "
                               f"{', '.join(w for w in self.writers.get(name, []) if w in ancestors) or '(none)'}")
                source = wanted
            else:
                source = self._latest(name, ancestors)
            if (name, source) in self._composite:
                self.p.add(path + ("learn", i), f"{name!r} (from step {source}) was merged from primitives "
                           "on different states or by a user function: it can be fixed or evaluated, not "
                           f"learned further; use from: {{{name}: zero}} or learn its parts")
            sig = signatures[name]
            unit = self._unit_settings({**merged, **st.units.get(name, {})}, sig, sid, name)
            learner, peer = self._learner(sid, st, name, sig, ranges)
            hints = self._hints(st.hints.get(name, []), sig, path + ("hints", name))
            if unit is not None and peer is not False:
                learned.append(Learned(name, source, unit if peer is None else peer, hints, learner))
        for i, name in enumerate(st.fixed):
            if name in signatures:
                v = self._version(name, ancestors, path + ("fixed", i), "fixed primitive")
                if v is not None:
                    fixed.append((name, v))
        outputs = tuple(st.learn)
        self._record(sid, outputs)
        return LearnStep(sid, tuple(st.after), ancestors, outputs, tuple(learned), tuple(fixed), ranges,
                         step_settings or StepSettings(), self.spec.combine)

    def _record(self, sid: str, outputs) -> None:
        self._outputs[sid] = tuple(outputs)
        for name in outputs:
            self.writers.setdefault(name, []).append(sid)

    def _branch(self, sid: str, st: StepSpec) -> BranchStep:
        path = ("steps", sid, "branch")
        b, ancestors = st.branch, self.ancestors[sid]
        if b.source not in self.signatures:
            self.p.add(path + ("source",), f"unknown primitive {b.source!r}")
            return BranchStep(sid, tuple(st.after), ancestors)
        version = self._version(b.source, ancestors, path + ("source",), "branched primitive")
        src = self.signatures[b.source]
        src_names = [self.params[i] for i in src.parameters]
        columns = {}
        for new, group in b.into.items():
            names = src_names if group == "all" else group
            bad = [q for q in names if q not in src_names]
            if bad:
                self.p.add(path + ("into", new), f"{', '.join(bad)} not among {b.source!r}'s parameters "
                           f"({', '.join(src_names)})")
                continue
            if not names or len(set(names)) != len(names):
                self.p.add(path + ("into", new), "give each parameter once, at least one")
                continue
            sig = Signature(src.states, tuple(self.params.index(q) for q in names))
            self._declare(new, sig, path + ("into", new))
            columns[new] = tuple(src_names.index(q) for q in names)
        if (b.source, version) in self._composite:
            self._composite.update((new, sid) for new in b.into)
        self._record(sid, tuple(b.into))
        return BranchStep(sid, tuple(st.after), ancestors, tuple(b.into),
                          ((b.source, version),) if version else (), columns)

    def _merge(self, sid: str, st: StepSpec) -> MergeStep:
        path = ("steps", sid, "merge")
        m, ancestors, signatures = st.merge, self.ancestors[sid], self.signatures
        inputs = []
        for i, name in enumerate(m.sources):
            if name not in signatures:
                self.p.add(path + ("sources", i), f"unknown primitive {name!r}")
                continue
            v = self._version(name, ancestors, path + ("sources", i), "merged primitive")
            if v is not None:
                inputs.append((name, v))
        self._check_combine(m.combine, path + ("combine",))
        known = [signatures[n] for n in m.sources if n in signatures]
        sig = Signature(tuple(sorted({i for s in known for i in s.states})),
                        tuple(sorted({i for s in known for i in s.parameters})))
        self._declare(m.into, sig, path + ("into",))
        if m.combine != "oplus" or any(set(s.states) != set(sig.states) for s in known) or \
                any((n, v) in self._composite for n, v in inputs):
            self._composite.add((m.into, sid))
        self._record(sid, (m.into,))
        return MergeStep(sid, tuple(st.after), ancestors, (m.into,), tuple(inputs), m.combine)

    def _declare(self, name: str, sig: Signature, path: tuple) -> None:
        signatures = self.signatures
        if name in signatures and signatures[name] != sig:
            have = signatures[name]
            self.p.add(path, f"{name!r} is declared with states {[self.states[i] for i in have.states]} "
                       f"and parameters {[self.params[i] for i in have.parameters]}; this step would make "
                       f"it {[self.states[i] for i in sig.states]} -> {[self.params[i] for i in sig.parameters]}")
        signatures.setdefault(name, sig)

    def _check_writers(self) -> None:
        ancestors = self.ancestors
        for name, ws in self.writers.items():
            for i, a in enumerate(ws):
                for b in ws[i + 1:]:
                    if a not in ancestors[b] and b not in ancestors[a]:
                        self.p.add(("steps", b), f"steps {a!r} and {b!r} both write {name!r} but neither "
                                   "comes after the other; order them with 'after'")

    def _result(self, plans: list[Step]) -> tuple[tuple[str, str], ...]:
        def latest(name):
            return self._latest(name, None)
        if self.spec.result is not None:
            out = []
            for i, name in enumerate(self.spec.result):
                v = latest(name)
                if v is None:
                    self.p.add(("result", i), f"no step produces {name!r}")
                else:
                    out.append((name, v))
            return tuple(out)
        sinks = [s for s in plans if not any(s.id in o.after for o in plans)]
        if len(sinks) != 1:
            self.p.add(("result",), f"the structure ends in {len(sinks)} steps "
                       f"({', '.join(s.id for s in sinks)}); say which primitives form the policy in 'result'")
            return ()
        last = sinks[0]
        names = [n for n, _ in last.mix] if isinstance(last, LearnStep) else list(last.outputs)
        return tuple((n, latest(n)) for n in names if latest(n))

    # -- settings, ranges, hints -----------------------------------------------------------
    def _place(self, key: str, sid: str, unit: str | None = None) -> tuple:
        st = self.spec.steps[sid]
        if unit is not None and key in st.units.get(unit, {}):
            return ("steps", sid, "units", unit, key)
        if key in st.settings:
            return ("steps", sid, "settings", key)
        return ("defaults", key)

    def _step_settings(self, merged: dict, sid: str) -> StepSettings | None:
        values = {k: v for k, v in merged.items() if k in STEP_SETTING_KEYS}
        try:
            return StepSettings.model_validate(values)
        except ValidationError as exc:
            for err in exc.errors():
                inner = ".".join(map(str, err["loc"][1:]))  # a key inside a nested setting (search)
                self.p.add(self._place(str(err["loc"][0]), sid), f"{inner}: {_pydantic_message(err)}" if inner
                           else _pydantic_message(err))
            return None

    def _unit_settings(self, merged: dict, sig: Signature, sid: str, name: str) -> UnitSettings | None:
        values = {}
        for k, v in merged.items():
            if k in STEP_SETTING_KEYS or k in LEARNER_KEYS:
                continue
            if k in FRAMEWORK_UNIT_KEYS:
                self.p.add(self._place(k, sid, name), "set by the framework (from the primitive's "
                           "mapping and the step's ranges); remove it")
                continue
            if isinstance(v, str) and v.strip().lower() in {"inf", "+inf", "infinity"}:
                v = math.inf
            values[k] = v
        values["numberStateVariables"] = len(sig.states)
        values["numberMetaParameters"] = len(sig.parameters)
        ok = True
        for key, value in values.items():
            problem = _type_problem(key, value)
            if problem:
                self.p.add(self._place(key, sid, name), problem)
                ok = False
        if not ok:
            return None
        try:
            return UnitSettings(**values)
        except SettingsError as exc:
            # the engine names each setting: "key: message; key: message"
            for part in str(exc).split("; "):
                key, sep, msg = part.partition(": ")
                if sep and key in values:
                    if "unknown setting" in msg:
                        msg = ("unknown setting; unit settings use the thesis' names (lambda, "
                               "varianceMultiplier, kernelStdDev, ...) and step keys are "
                               f"{', '.join(sorted(STEP_SETTING_KEYS))}")
                    self.p.add(self._place(key, sid, name), msg)
                else:
                    self.p.add(("steps", sid, "settings"), part.removeprefix("Value error, "))
            return None

    def _learner(self, sid: str, st: StepSpec, name: str, sig: Signature, ranges):
        """The unit's learner and a peer's settings (None: it takes UnitSettings; False: refused)."""
        levels = [(("defaults",), self.spec.defaults), (("steps", sid, "settings"), st.settings),
                  (("steps", sid, "units", name), st.units.get(name, {}))]
        learner, peer, problems = unit_learner(levels, [ranges[i] for i in sig.states], len(sig.parameters),
                                               ("steps", sid))
        for path, message in problems:
            self.p.add(path, message)
        return learner, (False if problems else peer)

    def _check_test_grid(self, points: int, ranges, sid: str) -> None:
        """The step's test grid has testStates points per free state: bounded as an evaluation's grid."""
        free = sum(lo != hi for lo, hi in ranges)
        if points ** free > MAX_GRID_CELLS:
            most = int(MAX_GRID_CELLS ** (1 / free))
            while (most + 1) ** free <= MAX_GRID_CELLS:  # the float root may fall short by one
                most += 1
            self.p.add(self._place("testStates", sid), f"{points} points on each of step {sid}'s {free} free "
                       f"states make a test grid of {points ** free} points, more than an evaluation's grid "
                       f"may have ({MAX_GRID_CELLS}): give testStates at most {most}")

    def _ranges(self, given: dict, path: tuple) -> tuple[tuple[float, float], ...]:
        out = list(self.space)
        for name, value in given.items():
            if name not in self.states:
                self.p.add(path + (name,), f"unknown state {name!r}; states: {', '.join(self.states)}")
                continue
            i = self.states.index(name)
            low, high = self.space[i]
            if isinstance(value, list):
                if len(value) == 2 and not all(math.isfinite(v) for v in value):
                    self.p.add(path + (name,), f"a range's bounds must be finite numbers, got {value}")
                    continue
                if len(value) != 2 or value[0] > value[1]:
                    self.p.add(path + (name,), f"a range is [low, high] with low <= high, got {value}")
                    continue
                r = (float(value[0]), float(value[1]))
            else:
                if not math.isfinite(value):
                    self.p.add(path + (name,), f"a pinned state must be finite, got {value}")
                    continue
                r = (float(value), float(value))
            if r[0] < low or r[1] > high:
                self.p.add(path + (name,), f"{list(r) if r[0] != r[1] else r[0]} is outside the task's "
                           f"range for {name!r}: [{low}, {high}]")
                continue
            out[i] = r
        return tuple(out)

    def _hints(self, hints, sig: Signature, path: tuple):
        if not hints:
            return None
        s_names = [self.states[i] for i in sig.states]
        p_names = [self.params[i] for i in sig.parameters]
        S, P, C = [], [], []
        for i, h in enumerate(hints):
            if set(h.state) != set(s_names):
                self.p.add(path + (i, "state"), f"give exactly the primitive's states: {', '.join(s_names)}")
                continue
            if set(h.parameters) != set(p_names):
                self.p.add(path + (i, "parameters"), f"give exactly the primitive's parameters: {', '.join(p_names)}")
                continue
            bad = False
            for j, n in zip(sig.states, s_names):
                low, high = self.space[j]
                value = h.state[n]
                if not math.isfinite(value) or not low <= value <= high:
                    self.p.add(path + (i, "state", n), f"a hint's state must be finite, got {value}"
                               if not math.isfinite(value) else
                               f"{value} is outside the task's range for {n!r}: [{low}, {high}]")
                    bad = True
            for n in p_names:
                if not math.isfinite(h.parameters[n]):
                    self.p.add(path + (i, "parameters", n), f"a hint's parameter must be finite, got {h.parameters[n]}")
                    bad = True
            if bad:
                continue
            S.append([h.state[n] for n in s_names])
            P.append([h.parameters[n] for n in p_names])
            C.append(h.cost)
        if not S:
            return None
        return np.array(S, float), np.array(P, float), np.array(C, float)

    def _check_combine(self, ref, path: tuple) -> None:
        if not isinstance(ref, str):
            self.p.add(path, "combine is 'oplus' or 'module:function'")
            return
        try:
            combining_function(ref)
        except (StructureError, TaskError) as exc:
            self.p.add(path, str(exc))


MAX_GRID_CELLS = 40_000  # cells (times repeats) of one evaluation: 201 x 201, or hours of robot time


def grid_axis(text: str, low: float, high: float) -> tuple[float, float, int]:
    """An evaluation axis ``LO:HI:N`` inside the task's range [low, high]; a ValueError says
    what is wrong with it."""
    parts = text.split(":")
    if len(parts) != 3:
        raise ValueError("expected LO:HI:N")
    try:
        lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
    except ValueError:
        raise ValueError("LO and HI must be numbers and N a whole number") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and low <= lo <= hi <= high):
        raise ValueError(f"need LO <= HI inside the task's range [{low}, {high}]")
    if n < 1:
        raise ValueError("N must be at least 1")
    if n == 1 and lo != hi:
        raise ValueError(f"N=1 is a single point, but LO and HI differ; pin the state with {lo:g}:{lo:g}:1 "
                         "or give N >= 2")
    if n > MAX_GRID_CELLS:
        raise ValueError(f"N={n} is more points than one evaluation runs (at most {MAX_GRID_CELLS} cells)")
    return lo, hi, n


_ALIASES = {f.alias or n: f for n, f in UnitSettings.model_fields.items()}


def _type_problem(key: str, value: Any) -> str | None:
    """The engine's settings coerce strings to numbers; a structure file must not."""
    field = _ALIASES.get(key)
    if field is None:
        return None
    ann = field.annotation
    if ann is bool:
        return None if isinstance(value, bool) else f"must be true or false, got {value!r}"
    if isinstance(value, bool) or isinstance(value, str):
        wanted = {int: "an integer", float: "a number"}.get(ann)
        return (f"must be {wanted}" + (_boolean_note(value) or f", got {value!r}")) if wanted else None
    if ann is int and not isinstance(value, int):
        return f"must be an integer, got {value!r}"
    return None
