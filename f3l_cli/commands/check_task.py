"""`f3l check-task`: build a task and report, one line per check, whether it keeps the protocol.

The lines go to stdout; the exit status is 0 only when every check passed.
"""

from __future__ import annotations

from typing import List

import typer

from f3l_cli.errors import InputError, TaskError


def check_task(task: str = typer.Argument(..., help="A built-in task name or 'package.module:Class' "
                                          "(modules in the current folder are found)."),
               option: List[str] = typer.Option([], "--option", metavar="KEY=VALUE",
                                                help="Task option (YAML value), repeatable."),
               # the checker's CALL_TIMEOUT, not imported: the checker pulls numpy into every command's start
               timeout: float = typer.Option(120.0, "--timeout", metavar="SECONDS",
                                             help="Seconds one call of the task may take; one that takes "
                                                  "longer is stopped and fails its check."),
               ) -> None:
    """Check a task: protocol attributes, options, pickling, cost finite and > 0 on a few states,
    the same cost for the same rng seed (or the same call), time per rollout. The task is called
    in a child process: one that hangs or ends its process fails the check, with why."""
    from f3l_cli.f3l.schema import MAX_ROLLOUT_TIMEOUT
    from f3l_cli.reports.evaluation import parse_options
    from f3l_cli.tasks.checker import run_checks

    if not 0 < timeout <= MAX_ROLLOUT_TIMEOUT:  # NaN too
        raise InputError(f"--timeout {timeout:g}: give seconds > 0, at most {MAX_ROLLOUT_TIMEOUT:g} (a day)")
    checks = []
    for c in run_checks(task, parse_options(list(option)), (".",), timeout=timeout):
        typer.echo(c.line())  # each line as its check ends: a slow task shows how far it got
        checks.append(c)
    failed = [c.name for c in checks if c.ok is False]
    if failed:
        raise TaskError(f"task {task}: {len(failed)} of {len(checks)} checks failed ({', '.join(failed)})")


def register(app: typer.Typer) -> None:
    app.command("check-task")(check_task)
