"""Built-in tasks by name, and user tasks by ``package.module:Class``.

Entries are import paths, resolved only when used: ``darwin_slopes`` pulls in PyBullet, which
is slow to import and not needed to validate or run the synthetic structures.
"""

from __future__ import annotations

import importlib
import sys
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from f3l_cli.errors import TaskError
from f3l_cli.tasks.protocol import build_task, check_task_class

BUILTIN = {
    "landscape": "f3l_cli.tasks.chapter3:ArtificialLandscape",
    "triangular": "f3l_cli.tasks.chapter3:TriangularWave",
    "bivariate": "f3l_cli.tasks.chapter3:Bivariate",
    "synthetic_robot": "f3l_cli.tasks.synthetic_robot:SyntheticRobot",
    "darwin_slopes": "f3l_cli.tasks.darwin_slopes:DarwinSlopes",
}


_FOLDERS: list[str] = []  # where import_object looks for user modules first, in order


def add_search_path(*paths: str | Path) -> None:
    """Let ``module:Class`` find user modules (tasks, combiners) in these folders, the first
    taking precedence. They are on ``sys.path`` only while :func:`import_object` imports: a
    structure's folder never shadows what the rest of the process imports."""
    for path in reversed(paths):
        text = str(Path(path).resolve())
        if text in _FOLDERS:
            _FOLDERS.remove(text)
        _FOLDERS.insert(0, text)


@contextmanager
def _user_folders_on_path():
    added = list(_FOLDERS)
    sys.path[:0] = added
    try:
        yield
    finally:
        for text in added:  # the first occurrence is ours: they went in at the front
            if text in sys.path:
                sys.path.remove(text)


def import_object(reference: str, what: str):
    """``package.module:name`` -> the object; failures name the reference and the cause. A user
    module imports its own helpers while it is imported (at its top), as they are found then."""
    module_name, sep, attr = reference.partition(":")
    if not sep or not module_name or not attr:
        raise TaskError(f"{what} {reference!r}: expected 'package.module:Name'")
    try:
        with _user_folders_on_path():
            module = importlib.import_module(module_name)
    except ImportError as exc:
        raise TaskError(f"{what} {reference!r}: cannot import {module_name!r}: {exc}") from None
    except Exception as exc:  # user code raising at import time
        raise TaskError(f"{what} {reference!r}: importing {module_name!r} failed: "
                        f"{type(exc).__name__}: {exc}") from None
    try:
        return getattr(module, attr)
    except AttributeError:
        raise TaskError(f"{what} {reference!r}: module {module_name!r} has no {attr!r}") from None


def task_class(performer: str) -> type:
    """The class for a built-in name or a ``module:Class`` reference, checked against the protocol."""
    if ":" not in performer and performer not in BUILTIN:
        raise TaskError(f"unknown task {performer!r}; built-in tasks: {', '.join(sorted(BUILTIN))}, "
                        "or give your own as 'package.module:Class'")
    cls = import_object(BUILTIN.get(performer, performer), "task")
    if not isinstance(cls, type):
        raise TaskError(f"task {performer!r} is not a class")
    check_task_class(cls, performer)
    return cls


@dataclass(frozen=True)
class TaskRef:
    """How a worker rebuilds the task: plain strings and JSON-like options."""

    performer: str
    options: dict
    search_path: tuple[str, ...] = ()

    def load_class(self) -> type:
        """The task's class, its module found where a worker finds it."""
        add_search_path(*self.search_path)
        return task_class(self.performer)

    def build(self):
        return build_task(self.load_class(), dict(self.options), self.performer)
