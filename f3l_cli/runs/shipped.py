"""The learning structures that ship with f3l, named instead of a path: `f3l run synthetic_robot`.

They are the data package `f3l_cli.learning_structures` (the top-level `learning_structures/`
folder of a checkout), so a name finds the same files in a wheel's install as in an editable one.
"""

from __future__ import annotations

import re
from importlib import resources
from pathlib import Path

from f3l_cli.errors import StructureError
from f3l_cli.f3l.yaml_source import load_text

PACKAGE = "f3l_cli.learning_structures"


def structures() -> dict[str, Path]:
    """Each shipped structure's name (its file's stem) -> its file, by name."""
    # an installed package is a folder of files, so each resource is a path
    files = (Path(str(f)) for f in resources.files(PACKAGE).iterdir() if f.name.endswith(".yaml"))
    return {path.stem: path for path in sorted(files)}


def resolve(structure: Path) -> Path:
    """The file a command's structure argument means: a path that exists, else a shipped name."""
    if structure.exists():
        return structure
    shipped = structures()
    if str(structure) in shipped:
        return shipped[str(structure)]
    raise StructureError(f"{structure}: no such file, nor a shipped structure "
                         f"({', '.join(shipped)}; `f3l structures` describes them)")


def description(path: Path) -> str:
    """The structure's `description:`, else the first sentence of the comment that opens its file
    (where the shipped ones say what they are)."""
    text = path.read_text(encoding="utf-8")
    data = load_text(text, str(path)).data
    if isinstance(data, dict) and data.get("description"):
        return " ".join(str(data["description"]).split())
    opening = []
    for line in text.splitlines():
        comment = line.strip()
        if not comment.startswith("#") or not comment.lstrip("#").strip():
            break  # the comment's first paragraph ends at code or at an empty comment line
        opening.append(comment.lstrip("#").strip())
    # a sentence ends at a full stop before a capital ("Figs. 5.9" goes on)
    first = re.split(r"(?<=\.)\s+(?=[A-Z])", " ".join(opening))[0]
    return first.rstrip(".:")
