"""The `f3l` command line: a thin Typer app; each command group lives in f3l_cli.commands."""

from __future__ import annotations

import importlib
import logging
import sys
from typing import Optional

import typer

from f3l_cli.errors import F3lError

app = typer.Typer(
    name="f3l",
    help="Structured robot motion learning with CrKR++ and the F3L framework.",
    no_args_is_help=True,
    pretty_exceptions_show_locals=False,
    rich_markup_mode=None,  # plain help: fits 80 columns, and flags show no value type
)

# Each module defines register(app), adding its commands.
COMMAND_MODULES = ("bench", "walk", "structure", "runs", "policy", "check_task")
for _name in COMMAND_MODULES:
    importlib.import_module(f"f3l_cli.commands.{_name}").register(app)


def _version(value: bool) -> None:
    if value:
        from f3l_cli import __version__
        from f3l_cli.runs.provenance import provenance
        git = provenance()["git"]
        where = f" (git {git['commit'][:12]}{', dirty' if git['dirty'] else ''})" if git["commit"] else ""
        typer.echo(f"f3l {__version__}{where}")
        raise typer.Exit()


_SESSION = {"verbose": False}  # set by the root option, read when an error reaches main()


@app.callback()
def _root(version: Optional[bool] = typer.Option(None, "--version", callback=_version, is_eager=True,
                                                  help="Print the version and exit."),
          verbose: bool = typer.Option(False, "--verbose",
                                       help="Show tracebacks on errors and debug messages "
                                            "(before the command: f3l --verbose run ...).")) -> None:
    """Structured robot motion learning with CrKR++ and the F3L framework."""
    _SESSION["verbose"] = verbose
    logging.getLogger("f3l_cli").setLevel(logging.DEBUG if verbose else logging.INFO)


def main() -> None:
    """Entry point: user errors become one line on stderr and a non-zero exit, no traceback.
    The library's messages (logging, logger "f3l_cli") go to stderr as plain lines."""
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(message)s"))
    logger = logging.getLogger("f3l_cli")
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    logger.propagate = False
    try:
        app()  # standalone: Typer handles usage errors (exit 2) and Ctrl-C (exit 130) itself
    except F3lError as exc:
        if _SESSION["verbose"]:
            raise
        typer.echo(f"error: {exc}", err=True)
        sys.exit(exc.exit_code)
    except OSError as exc:  # a path that cannot be read or written, a full disk: the user's to fix
        if _SESSION["verbose"]:
            raise
        where = f": {exc.filename}" if exc.filename else ""
        typer.echo(f"error: {exc.strerror or exc}{where}", err=True)
        sys.exit(1)
