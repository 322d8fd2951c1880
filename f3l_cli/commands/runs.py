"""`f3l runs [PATH ...]`: list and compare run directories (a table on stdout, or --json)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import List

import typer


def runs(paths: List[Path] = typer.Argument(None, help="Run directories, or folders of them (default: runs/)."),
         as_json: bool = typer.Option(False, "--json", help="Print the rows as JSON.")) -> None:
    """List runs side by side: status, steps, rollouts, final test cost, newest evaluation, seed,
    start, overrides."""
    from f3l_cli.errors import RunDirError
    from f3l_cli.runs.listing import run_dirs, summary, table

    folders = list(paths or [Path("runs")])
    if not paths and not folders[0].is_dir():
        raise RunDirError("no runs/ folder here; name run directories or the folder that holds them")
    rows = sorted((summary(p) for p in run_dirs(folders)), key=lambda r: str(r.get("started") or ""))
    if as_json:
        typer.echo(json.dumps(rows, indent=2, default=str))
    elif rows:
        typer.echo(table(rows))
    else:
        typer.echo(f"no run directories in {', '.join(map(str, folders))}", err=True)


def register(app: typer.Typer) -> None:
    app.command("runs")(runs)
