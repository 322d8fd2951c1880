"""``--set KEY=VALUE``: command-line edits of a parsed structure, before it is checked.

Each edit remembers the option that made it, so a problem the compiler finds there is
reported against the command line, not against a line of the file.
"""

from __future__ import annotations

from f3l_cli.errors import StructureError
from f3l_cli.f3l.yaml_source import load_text


def apply_overrides(data: dict, assignments: list[str]) -> dict[tuple, str]:
    """``--set a.b.c=value`` edits the parsed document in place; values parse as YAML. Returns
    each key path set (or created) with the option that did it, so that problems found there
    are reported against the command line. A step is added only whole (``--set
    'steps.9={learn: [p], after: [8]}'``); a path through a step the file lacks is refused."""
    placed: dict[tuple, str] = {}
    for text in assignments:
        key, sep, raw = text.partition("=")
        if not sep or not key.strip():
            raise StructureError(f"--set {text!r}: expected dotted.key=value")
        value = load_text(raw or '""', f"--set {key}").data if raw.strip() else None
        parts = key.strip().split(".")
        # step ids may contain dots (5.1): join parts after 'steps' greedily to a known id
        if parts[0] == "steps" and isinstance(data.get("steps"), dict) and len(parts) > 2:
            for j in range(len(parts) - 1, 1, -1):
                candidate = ".".join(parts[1:j])
                if candidate in data["steps"]:
                    parts = ["steps", candidate, *parts[j:]]
                    break
            else:
                raise StructureError(f"--set {text}: the structure has no step {parts[1]!r} (steps: "
                                     f"{', '.join(data['steps'])}); to add one, set it whole: "
                                     f"--set 'steps.ID={{learn: [...], after: [...]}}'")
        node = data
        for i, part in enumerate(parts[:-1]):
            if not isinstance(node, dict):
                raise StructureError(f"--set {text!r}: {part!r} is not inside a mapping")
            if part not in node:
                placed.setdefault(tuple(parts[: i + 1]), f"--set {text}")
            node = node.setdefault(part, {})
        if not isinstance(node, dict):
            raise StructureError(f"--set {text!r}: cannot set a key inside a non-mapping")
        node[parts[-1]] = value
        placed[tuple(parts)] = f"--set {text}"
    return placed
