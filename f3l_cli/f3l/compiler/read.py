"""Pass 1 of the compiler, read: a parsed structure with the command line's edits (``--set``,
``--seed``) applied, checked for form against :class:`~f3l_cli.f3l.schema.StructureSpec`
(keys, types, signs); meaning is for the later passes."""

from __future__ import annotations

from collections.abc import Sequence

from pydantic import ValidationError

from f3l_cli.errors import StructureError
from f3l_cli.f3l.compiler.problems import Problems, loc_path, pydantic_message
from f3l_cli.f3l.overrides import apply_overrides
from f3l_cli.f3l.schema import StructureSpec
from f3l_cli.f3l.yaml_source import Source


def read(source: Source, overrides: Sequence[str] = (), seed: int | None = None) -> tuple[StructureSpec, Problems]:
    """The structure's spec, and the problems collector the later passes report to (it knows
    which key paths the command line set)."""
    data = source.data
    if not isinstance(data, dict):
        raise StructureError(f"{source.name}: a structure is a mapping of keys (name, task, steps, ...), "
                             f"got {type(data).__name__}")
    placed = apply_overrides(data, list(overrides))
    if seed is not None:
        data["seed"] = seed
        placed[("seed",)] = f"--seed {seed}"
    problems = Problems(source, placed)
    try:
        spec = StructureSpec.model_validate(data)
    except ValidationError as exc:
        for err in exc.errors():
            problems.add(loc_path(err["loc"]), pydantic_message(err))
        problems.raise_if_any()
    return spec, problems
