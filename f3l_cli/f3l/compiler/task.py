"""Pass 2 of the compiler, names (the task): the structure's task found by its name, with the
structure's folders added to where ``module:Name`` references are imported from, and its
options (and the evaluation's) checked by building it once."""

from __future__ import annotations

from f3l_cli.errors import TaskError
from f3l_cli.f3l.compiler.problems import Problems
from f3l_cli.f3l.schema import StructureSpec
from f3l_cli.tasks.protocol import Task, build_task
from f3l_cli.tasks.registry import add_search_path, task_class


def find_task(spec: StructureSpec, problems: Problems, search_path: tuple[str, ...]) -> type[Task]:
    """The task's class; its options are checked (constructors only check their options)."""
    add_search_path(*search_path)
    try:
        cls = task_class(spec.task.performer)
    except TaskError as exc:
        problems.add(("task", "performer"), str(exc))
        problems.raise_if_any()
    _check_options(cls, spec, dict(spec.task.options), ("task", "options"), problems)
    return cls


def evaluation_options(cls: type[Task], spec: StructureSpec, problems: Problems) -> dict:
    """The task options `f3l evaluate` runs with, checked over the task's own."""
    options = dict(spec.evaluation.options)
    if options:
        _check_options(cls, spec, {**spec.task.options, **options}, ("evaluation", "options"), problems)
    return options


def _check_options(cls: type[Task], spec: StructureSpec, options: dict, path: tuple, problems: Problems) -> None:
    try:  # a bad option is a structure error
        build_task(cls, options, spec.task.performer)
    except TaskError as exc:
        problems.add(path, str(exc))
        problems.raise_if_any()
