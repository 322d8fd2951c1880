"""Pass 4 of the compiler, plan (the steps): one step of the structure as a plan step of its
kind (learn, branch, merge), its primitives' names and versions checked against the steps
before it; a learning step's ranges, settings and units come from the settings pass."""

from __future__ import annotations

from f3l_cli.f3l.compiler import space
from f3l_cli.f3l.compiler.names import Names, check_combine
from f3l_cli.f3l.compiler.problems import Problems
from f3l_cli.f3l.compiler.settings import StepSettingsPass
from f3l_cli.f3l.compiler.versions import Ledger
from f3l_cli.f3l.plan import ZERO, BranchStep, Learned, LearnStep, MergeStep, Signature, Step
from f3l_cli.f3l.schema import StepSettings, StepSpec, StructureSpec


class StepCompiler:
    """Compiles the steps of one structure, in plan order, into its ledger."""

    def __init__(self, spec: StructureSpec, names: Names, problems: Problems):
        self.spec, self.names, self.p = spec, names, problems
        self.ledger = Ledger(names, problems)
        self.settings = StepSettingsPass(spec, problems)

    def step(self, sid: str) -> Step:
        """Step ``sid`` as a plan step; problems are collected, not raised."""
        st = self.spec.steps[sid]
        path = ("steps", sid)
        kinds = [k for k, v in (("learn", st.learn), ("branch", st.branch), ("merge", st.merge)) if v]
        if len(kinds) != 1:
            self.p.add(path, "a step does exactly one of: learn (a list of primitives), branch, merge"
                       + (f"; this one has {', '.join(kinds)}" if kinds else ""))
            return LearnStep(sid, tuple(st.after), self.ledger.ancestors[sid])
        kind = kinds[0]
        if kind != "learn":
            extra = [k for k in ("fixed", "from_", "hints", "ranges", "settings", "units")
                     if getattr(st, k)]
            for k in extra:
                self.p.add(path + (k.rstrip("_"),), f"a {kind} step learns nothing; remove {k.rstrip('_')!r}")
            return (self._branch if kind == "branch" else self._merge)(sid, st)
        return self._learn(sid, st)

    # -- a learning step --------------------------------------------------------------------
    def _learn(self, sid: str, st: StepSpec) -> LearnStep:
        path = ("steps", sid)
        self._check_learn_names(st, path)
        ranges = space.ranges(st.ranges, path + ("ranges",), self.names, self.p)
        merged = {**self.spec.defaults, **st.settings}
        signatures, params = self.ledger.signatures, self.names.parameters
        learned_parameters = [params[i] for name in st.learn if name in signatures for i in signatures[name].parameters]
        step_settings = self.settings.step_settings(merged, sid, ranges, learned_parameters)
        learned = []
        for i, name in enumerate(st.learn):
            if name in self.ledger.signatures:
                unit = self._unit(sid, st, i, name, merged, ranges)
                if unit is not None:
                    learned.append(unit)
        fixed = []
        for i, name in enumerate(st.fixed):
            if name in self.ledger.signatures:
                v = self.ledger.version(name, self.ledger.ancestors[sid], path + ("fixed", i), "fixed primitive")
                if v is not None:
                    fixed.append((name, v))
        outputs = tuple(st.learn)
        self.ledger.record(sid, outputs)
        return LearnStep(sid, tuple(st.after), self.ledger.ancestors[sid], outputs, tuple(learned), tuple(fixed),
                         ranges, step_settings or StepSettings(), self.spec.combine)

    def _check_learn_names(self, st: StepSpec, path: tuple) -> None:
        """The learned and fixed primitives exist, once each; from, hints and units name learned ones."""
        signatures = self.ledger.signatures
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

    def _unit(self, sid: str, st: StepSpec, i: int, name: str, merged: dict, ranges) -> Learned | None:
        """The learned unit ``name`` (the i-th of the step's list): where it starts, its settings,
        learner and hints; None when any is refused."""
        path, ledger = ("steps", sid), self.ledger
        source = self._start(sid, st, name)
        if (name, source) in ledger.composite:
            self.p.add(path + ("learn", i), f"{name!r} (from step {source}) was merged from primitives "
                       "on different states or by a user function: it can be fixed or evaluated, not "
                       f"learned further; use from: {{{name}: zero}} or learn its parts")
        sig = ledger.signatures[name]
        unit = self.settings.unit_settings({**merged, **st.units.get(name, {})}, sig, sid, name)
        learner, peer = self.settings.learner(sid, name, sig, ranges)
        hints = space.hints(st.hints.get(name, []), sig, path + ("hints", name), self.names, self.p)
        if unit is None or peer is False:
            return None
        return Learned(name, source, unit if peer is None else peer, hints, learner)

    def _start(self, sid: str, st: StepSpec, name: str) -> str | None:
        """The step whose version of ``name`` a unit continues (``from``, else the latest among the
        step's ancestors); None: from zero."""
        ancestors, ledger = self.ledger.ancestors[sid], self.ledger
        wanted = st.from_.get(name)
        if wanted == ZERO:
            return None
        if wanted is not None:
            if wanted not in ancestors or name not in ledger.outputs.get(wanted, ()):
                self.p.add(("steps", sid, "from", name), f"step {wanted!r} is not an ancestor that produces "
                           f"{name!r}; use 'zero' or one of: "
                           f"{', '.join(w for w in ledger.writers.get(name, []) if w in ancestors) or '(none)'}")
            return wanted
        return ledger.latest(name, ancestors)

    # -- manipulations ----------------------------------------------------------------------
    def _branch(self, sid: str, st: StepSpec) -> BranchStep:
        path = ("steps", sid, "branch")
        ledger, params = self.ledger, self.names.parameters
        b, ancestors = st.branch, ledger.ancestors[sid]
        assert b is not None  # step() gives a branch step only
        if b.source not in ledger.signatures:
            self.p.add(path + ("source",), f"unknown primitive {b.source!r}")
            return BranchStep(sid, tuple(st.after), ancestors)
        version = ledger.version(b.source, ancestors, path + ("source",), "branched primitive")
        src = ledger.signatures[b.source]
        src_names = [params[i] for i in src.parameters]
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
            sig = Signature(src.states, tuple(params.index(q) for q in names))
            ledger.declare(new, sig, path + ("into", new))
            columns[new] = tuple(src_names.index(q) for q in names)
        if (b.source, version) in ledger.composite:
            ledger.composite.update((new, sid) for new in b.into)
        ledger.record(sid, tuple(b.into))
        return BranchStep(sid, tuple(st.after), ancestors, tuple(b.into),
                          ((b.source, version),) if version else (), columns)

    def _merge(self, sid: str, st: StepSpec) -> MergeStep:
        path = ("steps", sid, "merge")
        ledger = self.ledger
        m, ancestors, signatures = st.merge, ledger.ancestors[sid], ledger.signatures
        assert m is not None  # step() gives a merge step only
        inputs = []
        for i, name in enumerate(m.sources):
            if name not in signatures:
                self.p.add(path + ("sources", i), f"unknown primitive {name!r}")
                continue
            v = ledger.version(name, ancestors, path + ("sources", i), "merged primitive")
            if v is not None:
                inputs.append((name, v))
        check_combine(m.combine, path + ("combine",), self.p)
        known = [signatures[n] for n in m.sources if n in signatures]
        sig = Signature(tuple(sorted({i for s in known for i in s.states})),
                        tuple(sorted({i for s in known for i in s.parameters})))
        ledger.declare(m.into, sig, path + ("into",))
        if m.combine != "oplus" or any(set(s.states) != set(sig.states) for s in known) or \
                any((n, v) in ledger.composite for n, v in inputs):
            ledger.composite.add((m.into, sid))
        ledger.record(sid, (m.into,))
        return MergeStep(sid, tuple(st.after), ancestors, (m.into,), tuple(inputs), m.combine)
