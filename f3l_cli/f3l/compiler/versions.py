"""Pass 4 of the compiler, plan (the versions): what the steps compiled so far have made, kept
as the plan pass goes: each primitive's signature (declared, or made by a branch or merge) and
the steps writing it, so that a name in a step means its latest version among the step's
ancestors; and the merged versions that can no longer be learned.

Because unordered steps never see each other's results, and never write the same primitive
(:meth:`Ledger.check_writers`), independent branches give the same result whatever order they
run in."""

from __future__ import annotations

from f3l_cli.f3l.compiler.names import Names
from f3l_cli.f3l.compiler.problems import Problems
from f3l_cli.f3l.plan import Signature


class Ledger:
    """The primitives and versions the steps so far have made."""

    def __init__(self, names: Names, problems: Problems):
        self.names, self.p = names, problems
        self.ancestors = names.ancestors
        self.signatures: dict[str, Signature] = dict(names.declared)  # primitive -> signature, declared or made
        self.writers: dict[str, list[str]] = {}  # primitive -> the steps writing it, in compile order
        self.outputs: dict[str, tuple[str, ...]] = {}  # step -> primitives it writes
        self.composite: set[tuple[str, str | None]] = set()  # (primitive, step): merged, not learnable

    def latest(self, name: str, ancestors: frozenset[str] | None) -> str | None:
        """The step holding the latest version of ``name`` among ``ancestors`` (None: all steps)."""
        found = [w for w in self.writers.get(name, []) if ancestors is None or w in ancestors]
        if not found:
            return None
        # writers are ordered (checked later); the latest is the one all others precede
        return max(found, key=lambda w: len(self.ancestors[w]))

    def version(self, name: str, ancestors: frozenset[str], path: tuple, why: str) -> str | None:
        """The latest version of ``name`` among ``ancestors``; a problem at ``path`` if none."""
        version = self.latest(name, ancestors)
        if version is None:
            elsewhere = self.writers.get(name)
            hint = (f"; step(s) {', '.join(elsewhere)} produce it but are not ancestors: add them to 'after'"
                    if elsewhere else "; no step produces it")
            self.p.add(path, f"{why} {name!r} has no version in this step's ancestry{hint}")
        return version

    def record(self, sid: str, outputs) -> None:
        """Step ``sid`` writes ``outputs``."""
        self.outputs[sid] = tuple(outputs)
        for name in outputs:
            self.writers.setdefault(name, []).append(sid)

    def declare(self, name: str, sig: Signature, path: tuple) -> None:
        """A step makes primitive ``name`` with signature ``sig``; it must match a declared one."""
        signatures, states, params = self.signatures, self.names.states, self.names.parameters
        if name in signatures and signatures[name] != sig:
            have = signatures[name]
            self.p.add(path, f"{name!r} is declared with states {[states[i] for i in have.states]} "
                       f"and parameters {[params[i] for i in have.parameters]}; this step would make "
                       f"it {[states[i] for i in sig.states]} -> {[params[i] for i in sig.parameters]}")
        signatures.setdefault(name, sig)

    def check_writers(self) -> None:
        """Two steps writing one primitive must be ordered."""
        ancestors = self.ancestors
        for name, ws in self.writers.items():
            for i, a in enumerate(ws):
                for b in ws[i + 1:]:
                    if a not in ancestors[b] and b not in ancestors[a]:
                        self.p.add(("steps", b), f"steps {a!r} and {b!r} both write {name!r} but neither "
                                   "comes after the other; order them with 'after'")
