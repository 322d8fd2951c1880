"""The learning structures and learned policies that ship with f3l, named instead of a path:
`f3l run synthetic_robot`, `f3l walk --policy darwin_slopes_mujoco`.

They are the data packages `f3l_cli.learning_structures` and its `policies` (the top-level
`learning_structures/` folder of a checkout), so a name finds the same files in a wheel's install
as in an editable one.
"""

from __future__ import annotations

import re
from importlib import resources
from pathlib import Path

from f3l_cli.errors import StructureError
from f3l_cli.f3l.yaml_source import load_text

PACKAGE = "f3l_cli.learning_structures"
POLICIES = f"{PACKAGE}.policies"


def _named(package: str, suffix: str) -> dict[str, Path]:
    # an installed package is a folder of files, so each resource is a path
    files = (Path(str(f)) for f in resources.files(package).iterdir() if f.name.endswith(suffix))
    return {path.stem: path for path in sorted(files)}


def structures() -> dict[str, Path]:
    """Each shipped structure's name (its file's stem) -> its file, by name."""
    return _named(PACKAGE, ".yaml")


def policies() -> dict[str, Path]:
    """Each shipped policy's name (the structure that learned it) -> its file (`f3l export`'s)."""
    return _named(POLICIES, ".npz")


def resolve(structure: Path) -> Path:
    """The file a command's structure argument means: a path that exists, else a shipped name."""
    if structure.exists():
        return structure
    shipped = structures()
    if str(structure) in shipped:
        return shipped[str(structure)]
    raise StructureError(f"{structure}: no such file, nor a shipped structure "
                         f"({', '.join(shipped)}; `f3l structures` describes them)")


def resolve_policy(path: Path) -> Path:
    """The file a policy argument means: a path that exists, else a shipped policy's name (else
    the path as given, for the caller to refuse)."""
    return path if path.exists() else policies().get(str(path), path)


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
