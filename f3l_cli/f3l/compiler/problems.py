"""What every pass of the compiler reports to: problems, each with its place (the file's line
and the key path, or the command-line option that set it), raised together as one
:class:`~f3l_cli.errors.StructureError`; and pydantic's errors in the structure's words."""

from __future__ import annotations

import reprlib
from collections.abc import Mapping
from typing import Any

from f3l_cli.crkr.settings import boolean_note
from f3l_cli.errors import StructureError
from f3l_cli.f3l import schema
from f3l_cli.f3l.yaml_source import Source, key_path


class Problems:
    """Collects every problem with its place, then raises them together."""

    def __init__(self, source: Source, overrides: dict[tuple, str]):
        self.source, self.overrides = source, overrides
        self.items: list[str] = []

    def add(self, path: tuple, message: str) -> None:
        """One problem at a key path (a tuple of keys and indices)."""
        where = None
        for k in self.overrides:  # a problem inside what the command line set is the command line's
            if tuple(path[: len(k)]) == k:
                where = self.overrides[k]
        place = where or self.source.where(path)
        item = f"{place}: {key_path(path) or '(top level)'}: {message}"
        if item not in self.items:  # a bad default is met once per step
            self.items.append(item)

    def raise_if_any(self) -> None:
        """Raise the problems found so far, if any, as one StructureError."""
        if self.items:
            head = self.items[0] if len(self.items) == 1 else \
                f"{len(self.items)} problems in the structure:\n  " + "\n  ".join(self.items)
            raise StructureError(head)


def pydantic_message(err: Mapping[str, Any]) -> str:
    """One of pydantic's errors in the words of a structure file."""
    if err["type"] == "extra_forbidden":
        return "unknown key (check its spelling)"
    if err["type"] == "missing":
        return "required key is missing"
    if err["type"] in ("model_type", "dict_type"):
        return _mapping_message(err)
    return err["msg"] + boolean_note(err.get("input"))


def _mapping_message(err: Mapping[str, Any]) -> str:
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


def loc_path(loc: tuple) -> tuple:
    """A pydantic error's location as a key path of the structure."""
    # pydantic adds union branch names ("list[float]", "literal['all']") to locs; drop them
    return tuple(p for p in loc if not (isinstance(p, str) and ("[" in p or p in {"float", "int", "str"})))
