"""From a YAML structure to a checked plan, in four passes; this module runs them in order.

1. **read** (:mod:`~f3l_cli.f3l.compiler.read`): the command line's edits applied, the form
   checked (keys, types, signs).
2. **names** (:mod:`~f3l_cli.f3l.compiler.task`, :mod:`~f3l_cli.f3l.compiler.names`): the task
   found and its options checked; unknown state, parameter, primitive or step names; a cycle in
   ``after``.
3. **settings** (:mod:`~f3l_cli.f3l.compiler.settings`, :mod:`~f3l_cli.f3l.compiler.space`):
   unit and step settings of the wrong type or sign; ranges, hints and the evaluation grid
   outside the task's space.
4. **plan** (:mod:`~f3l_cli.f3l.compiler.versions`, :mod:`~f3l_cli.f3l.compiler.steps`,
   :mod:`~f3l_cli.f3l.compiler.assemble`): a step that fixes or continues a primitive no
   ancestor produced; two unordered steps writing one primitive; a parameter no primitive
   maps; the result.

Each problem names its key path and line (:mod:`~f3l_cli.f3l.compiler.problems`); a pass
raises them together. A module of a pass imports only from its own pass and the earlier ones
(tests/architecture). The plan pass calls the settings pass step by step, so that the problems
of a structure are listed in its steps' order.

Versions: a primitive's name in a step means its latest version among the step's ancestors (the
steps reachable by ``after``). Because unordered steps never see each other's results, and never
write the same primitive, independent branches give the same result whatever order they run in.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from f3l_cli.f3l.compiler.assemble import assemble
from f3l_cli.f3l.compiler.names import resolve_names
from f3l_cli.f3l.compiler.read import read
from f3l_cli.f3l.compiler.task import find_task
from f3l_cli.f3l.plan import Plan
from f3l_cli.f3l.yaml_source import Source, load_file


def compile_file(path: str | Path, overrides: Sequence[str] = (), seed: int | None = None) -> Plan:
    """Load, override, validate and compile a structure file."""
    source = load_file(path)
    # user modules: next to the structure file first, then the working directory
    return compile_source(source, overrides, seed,
                          search_path=(str(Path(path).resolve().parent), str(Path.cwd().resolve())))


def compile_source(source: Source, overrides: Sequence[str] = (), seed: int | None = None,
                   search_path: tuple[str, ...] = ()) -> Plan:
    """Compile a parsed structure, with ``--set`` edits and a seed, importing user modules from
    ``search_path``."""
    spec, problems = read(source, overrides, seed)
    cls = find_task(spec, problems, search_path)
    names = resolve_names(spec, cls, problems)
    return assemble(spec, source, cls, names, problems, search_path)
