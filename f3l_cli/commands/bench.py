"""`f3l bench crkr`: the thesis' chapter-3 comparison, with and without splits."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

bench_app = typer.Typer(help="Benchmarks: the thesis' chapter-3 comparison.", no_args_is_help=True)


@bench_app.command("crkr")
def bench_crkr(
    problem: str = typer.Option("triangular", help="landscape, triangular or bivariate (thesis section 3.4)."),
    rollouts: int = typer.Option(900, help="Rollouts per run."),
    split: list[str] = typer.Option(["none", "450", "300", "150"],
                                    help="'none' (exact CrKR) or R, CrKR++ with rounds of R rollouts; repeatable."),
    naive: bool = typer.Option(False, "--naive", help="The unsplit runs refactorise every iteration (thesis-style)."),
    repeats: int = typer.Option(1, help="Repetitions of each split setting."),
    seed: int = typer.Option(0, help="Root seed; repeat i of every split sees the same states."),
    json_path: Path | None = typer.Option(None, "--json", help="Write the full report here."),
    plots: Path | None = typer.Option(None, help="Write the figures (curves, ms per iteration, policy) into this folder."),
) -> None:
    """Run CrKR / CrKR++ on a chapter-3 problem and report final costs, errors and ms per iteration."""
    from f3l_cli.bench.chapter3 import parse_split, run_benchmark, summary_rows

    splits = [parse_split(s) for s in split]
    err = Console(stderr=True)
    total = rollouts * repeats * len(splits)
    with Progress(TextColumn(f"[bold]{problem}"), BarColumn(), MofNCompleteColumn(), TextColumn("rollouts"),
                  TimeRemainingColumn(), console=err, disable=not err.is_terminal) as progress:
        task = progress.add_task("bench", total=total)
        report = run_benchmark(problem, rollouts, splits, repeats, seed, naive,
                               on_rollout=lambda: progress.advance(task))
    table = Table(title=f"{problem}: {rollouts} rollouts, {repeats} repeat(s), seed {seed}")
    for col in ("split", "median final mean cost", "median final mean |error|", "ms/iteration (last window)"):
        table.add_column(col, justify="right")
    for name, cost, mae, ms in summary_rows(report):
        table.add_row(name, f"{cost:.4g}", "-" if mae is None else f"{mae:.4g}", "-" if ms is None else f"{ms:.3f}")
    Console().print(table)
    if json_path:
        json_path.parent.mkdir(parents=True, exist_ok=True)
        json_path.write_text(json.dumps(report, indent=1))
        typer.echo(str(json_path))
    if plots:
        from f3l_cli.bench.plots import write_plots

        for path in write_plots(report, plots):
            typer.echo(str(path))


def register(app: typer.Typer) -> None:
    app.add_typer(bench_app, name="bench")
