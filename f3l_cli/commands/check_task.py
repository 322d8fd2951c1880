"""`f3l check-task`: build a task and report, one line per check, whether it keeps the protocol.

The lines go to stdout; the exit status is 0 only when every check passed.
"""

from __future__ import annotations

from typing import List

import typer

from f3l_cli.errors import TaskError


def check_task(task: str = typer.Argument(..., help="A built-in task name or 'package.module:Class' "
                                          "(modules in the current folder are found)."),
               option: List[str] = typer.Option([], "--option", metavar="KEY=VALUE",
                                                help="Task option (YAML value), repeatable."),
               ) -> None:
    """Check a task: protocol attributes, options, pickling, cost finite and > 0 on a few states,
    the same cost for the same rng seed (or the same call), time per rollout."""
    from f3l_cli.reports.evaluate import parse_options
    from f3l_cli.tasks.checker import check_task as run_checks

    checks = run_checks(task, parse_options(list(option)), (".",))
    for c in checks:
        typer.echo(c.line())
    failed = [c.name for c in checks if c.ok is False]
    if failed:
        raise TaskError(f"task {task}: {len(failed)} of {len(checks)} checks failed ({', '.join(failed)})")


def register(app: typer.Typer) -> None:
    app.command("check-task")(check_task)
