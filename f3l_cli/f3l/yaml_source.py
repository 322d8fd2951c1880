"""Reading a structure file: a safe loader that refuses duplicate keys and anchors/aliases, reads
``1e-3`` as a number (YAML 1.1 would make it a string), and remembers where every key is so that
errors can name the line.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from f3l_cli.errors import StructureError

# YAML 1.2's float syntax: exponent without a dot, and signs, accepted as numbers.
_FLOAT = re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?(?:[eE][-+]?[0-9]+)?
                        |[-+]?\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                        |[-+]?\.(?:inf|Inf|INF)
                        |\.(?:nan|NaN|NAN))$""", re.X)


class _Loader(yaml.SafeLoader):
    """SafeLoader + YAML 1.2 floats + duplicate keys refused + anchors and aliases refused."""

    name = "<structure>"

    def compose_node(self, parent: Any, index: Any) -> Any:
        # An alias repeats its anchor's node: nine of nine ("billion laughs") expand to 9^9
        # values when the document is constructed. Refused at the first one, before any work.
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None) is not None:
            mark = event.start_mark
            what = f"alias *{event.anchor}" if isinstance(event, yaml.AliasEvent) else f"anchor &{event.anchor}"
            raise StructureError(f"{self.name}:{mark.line + 1}:{mark.column + 1}: YAML {what}: anchors "
                                 "and aliases (&name, *name, <<: *name) are not read in a structure; "
                                 "write the values out (shared settings go under 'defaults')")
        return super().compose_node(parent, index)


_Loader.yaml_implicit_resolvers = {k: list(v) for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
for _first in list("-+0123456789."):
    _Loader.yaml_implicit_resolvers[_first] = [
        (tag, regexp) for tag, regexp in _Loader.yaml_implicit_resolvers.get(_first, [])
        if tag != "tag:yaml.org,2002:float"]
_Loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT, list("-+0123456789."))


def _construct_float(loader: yaml.SafeLoader, node: yaml.Node) -> Any:
    text = loader.construct_scalar(node)
    if re.fullmatch(r"[-+]?[0-9_]+", text):  # an integer written in the float's slot
        return int(text.replace("_", ""))
    return loader.construct_yaml_float(node)


_Loader.add_constructor("tag:yaml.org,2002:float", _construct_float)


@dataclass
class Source:
    """The parsed document plus the position of each key path, for error messages."""

    data: Any
    name: str = "<structure>"
    text: str = ""
    marks: dict[tuple, tuple[int, int]] = field(default_factory=dict)

    def where(self, path: tuple) -> str:
        """``file:line:col`` of the longest known prefix of ``path``."""
        path = tuple(path)
        while path and path not in self.marks:
            path = path[:-1]
        line, col = self.marks.get(path, (0, 0))
        return f"{self.name}:{line + 1}:{col + 1}" if path or self.marks else self.name


def key_path(path: tuple) -> str:
    """``steps.1.settings.lambda`` / ``parameters[3]``: how messages name a place."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _walk(node: yaml.Node, path: tuple, marks: dict, seen_name: str) -> None:
    marks.setdefault(path, (node.start_mark.line, node.start_mark.column))
    if isinstance(node, yaml.MappingNode):
        keys: dict[Any, yaml.Node] = {}
        for key_node, value_node in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else str(key_node.value)
            if key in keys:
                first = keys[key].start_mark.line + 1
                raise StructureError(
                    f"{seen_name}:{key_node.start_mark.line + 1}:{key_node.start_mark.column + 1}: "
                    f"{key_path(path + (key,))}: duplicate key (first given on line {first}); "
                    "keep one of them")
            keys[key] = key_node
            marks[path + (key,)] = (key_node.start_mark.line, key_node.start_mark.column)
            _walk(value_node, path + (key,), marks, seen_name)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            marks[path + (i,)] = (item.start_mark.line, item.start_mark.column)
            _walk(item, path + (i,), marks, seen_name)


def load_text(text: str, name: str = "<structure>") -> Source:
    """Parse YAML text safely; syntax errors and duplicate keys become StructureError."""
    composer = _Loader(text)
    composer.name = name
    try:
        node = composer.get_single_node()
    except yaml.YAMLError as exc:
        raise _yaml_error(exc, name) from None
    finally:
        composer.dispose()
    if node is None:
        raise StructureError(f"{name}: the file is empty; a structure needs at least task, "
                             "parameters, primitives and steps")
    marks: dict[tuple, tuple[int, int]] = {}
    _walk(node, (), marks, name)
    loader = _Loader(text)
    try:
        data = loader.construct_document(node)
    except yaml.YAMLError as exc:
        raise _yaml_error(exc, name) from None
    finally:
        loader.dispose()
    # Keys are names: make 1: and "1": the same step.
    return Source(data=_stringify_keys(data), name=name, text=text, marks=_stringify_marks(marks))


def _yaml_error(exc: yaml.YAMLError, name: str) -> StructureError:
    mark = getattr(exc, "problem_mark", None)
    where = f"{name}:{mark.line + 1}:{mark.column + 1}" if mark else name
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    return StructureError(f"{where}: not valid YAML: {problem} (only plain YAML is read: "
                          "no tags, no Python objects)" if "constructor" in problem else
                          f"{where}: not valid YAML: {problem}")


def load_file(path: str | Path) -> Source:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise StructureError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise StructureError(f"{path}: cannot read: {exc}") from None
    return load_text(text, str(path))


def _stringify_keys(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k) if not isinstance(k, str) else k: _stringify_keys(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_stringify_keys(v) for v in value]
    return value


def _stringify_marks(marks: dict) -> dict:
    return {tuple(p if isinstance(p, (str, int)) and not isinstance(p, bool) else str(p) for p in k): v
            for k, v in marks.items()}
