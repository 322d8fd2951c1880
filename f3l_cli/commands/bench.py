"""`f3l bench crkr` (the thesis' chapter-3 comparison, and the peers on its problems) and
`f3l bench contextual` (the C-CMA-ES paper's contextual sphere and Rosenbrock)."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

from f3l_cli.errors import InputError

bench_app = typer.Typer(help="Benchmarks: the thesis' chapter-3 comparison; CrKR++ against C-REPS and C-CMA-ES.",
                        no_args_is_help=True)

LEARNER_HELP = "crkr++, crkr (exact), creps or ccmaes; repeatable: the learners run side by side on the same states."
SET_HELP = "LEARNER.KEY=VALUE: change one setting of one learner (e.g. creps.epsilon=0.5); repeatable."


def parse_overrides(assignments: list[str]) -> dict[str, dict]:
    """``creps.epsilon=0.5`` -> {"creps": {"epsilon": 0.5}}; values are read as YAML scalars."""
    from f3l_cli.f3l.yaml_source import load_text

    out: dict[str, dict] = {}
    for text in assignments:
        key, sep, raw = text.partition("=")
        learner, dot, name = key.strip().partition(".")
        if not (sep and dot and learner and name):
            raise InputError(f"--set {text!r}: expected LEARNER.KEY=VALUE, e.g. creps.epsilon=0.5")
        out.setdefault(learner, {})[name] = load_text(raw or '""', f"--set {key}").data
    return out


def _run(problems: dict, problem: str, rollouts: int, splits: list, learners: list[str] | None, naive: bool,
         repeats: int, seed: int, overrides: dict, json_path: Path | None, plots: Path | None) -> None:
    from f3l_cli.bench.protocol import plan_runs, run_benchmark, summary_rows
    from f3l_cli.runs.rundir import check_output

    if json_path:
        check_output(json_path, "--json", parents=True)
    if plots:
        check_output(plots, "--plots", folder=True, parents=True)
    err = Console(stderr=True)
    total = rollouts * repeats * len(plan_runs(learners, splits))
    with Progress(TextColumn(f"[bold]{problem}"), BarColumn(), MofNCompleteColumn(), TextColumn("rollouts"),
                  TimeRemainingColumn(), console=err, disable=not err.is_terminal) as progress:
        task = progress.add_task("bench", total=total)
        report = run_benchmark(problems, problem, rollouts, splits, repeats, seed, naive,
                               on_rollout=lambda: progress.advance(task), learners=learners, overrides=overrides)
    table = Table(title=f"{problem}: {rollouts} rollouts, {repeats} repeat(s), seed {seed}; median [IQR]")
    for col in ("learner", "final mean cost", "final mean |error|", "ms/iteration (run)", "ms (last window)"):
        table.add_column(col, justify="right")

    def cell(q, fmt):
        return "-" if q is None else f"{q[0]:{fmt}} [{q[1]:{fmt}}, {q[2]:{fmt}}]"

    for row in summary_rows(report):
        table.add_row(row["label"], cell(row["cost"], ".4g"), cell(row["error"], ".4g"), cell(row["ms"], ".3f"),
                      "-" if row["ms_last"] is None else f"{row['ms_last'][0]:.3f}")
    Console().print(table)
    if json_path:
        json_path.parent.mkdir(parents=True, exist_ok=True)
        json_path.write_text(json.dumps(report, indent=1))
        typer.echo(str(json_path))
    if plots:
        from f3l_cli.bench.plots import write_plots

        for path in write_plots(report, plots):
            typer.echo(str(path))


@bench_app.command("crkr")
def bench_crkr(
    problem: str = typer.Option("triangular", help="landscape, triangular or bivariate (thesis section 3.4)."),
    rollouts: int = typer.Option(900, help="Rollouts per run."),
    split: list[str] | None = typer.Option(None, help="'none' (exact CrKR) or R, CrKR++ with rounds of R rollouts; "
                                           "repeatable. Default: none, 450, 300, 150; with --learner, 300."),
    learner: list[str] | None = typer.Option(None, help=LEARNER_HELP + " Default: the split comparison."),
    naive: bool = typer.Option(False, "--naive", help="The unsplit runs refactorise every iteration (thesis-style)."),
    repeats: int = typer.Option(1, help="Repetitions of each configuration."),
    seed: int = typer.Option(0, help="Root seed; repeat i of every configuration sees the same states."),
    set_: list[str] = typer.Option([], "--set", help=SET_HELP),
    json_path: Path | None = typer.Option(None, "--json", help="Write the full report here."),
    plots: Path | None = typer.Option(None, help="Write the figures (curves, ms per iteration, policy) into this folder."),
) -> None:
    """Run CrKR / CrKR++ (and the peers) on a chapter-3 problem: final costs, errors, ms per iteration."""
    from f3l_cli.bench.chapter3 import PROBLEMS
    from f3l_cli.bench.protocol import parse_split

    default = ["300"] if learner else ["none", "450", "300", "150"]
    splits = [parse_split(s) for s in (split or default)]
    _run(PROBLEMS, problem, rollouts, splits, learner or None, naive, repeats, seed, parse_overrides(set_),
         json_path, plots)


@bench_app.command("contextual")
def bench_contextual(
    problem: str = typer.Option("sphere", help="sphere (context dimension 2) or rosenbrock (1); 20 parameters."),
    rollouts: int | None = typer.Option(None, help="Rollouts per run (default: the paper's, 10000 / 42500)."),
    learner: list[str] | None = typer.Option(None, help=LEARNER_HELP + " Default: crkr++, creps, ccmaes."),
    split: list[str] | None = typer.Option(None, help="CrKR++'s rounds R; repeatable (default 300)."),
    repeats: int = typer.Option(1, help="Repetitions of each learner (a new G and θ₀ per repeat)."),
    seed: int = typer.Option(0, help="Root seed; repeat i of every learner sees the same problem and states."),
    set_: list[str] = typer.Option([], "--set", help=SET_HELP),
    json_path: Path | None = typer.Option(None, "--json", help="Write the full report here."),
    plots: Path | None = typer.Option(None, help="Write the figures (curves, ms per iteration) into this folder."),
) -> None:
    """The C-CMA-ES paper's contextual sphere and Rosenbrock: CrKR++, C-REPS and C-CMA-ES side by side."""
    from f3l_cli.bench.contextual import PAPER_ROLLOUTS, PROBLEMS
    from f3l_cli.bench.protocol import parse_split

    if problem not in PROBLEMS:
        raise InputError(f"unknown problem {problem!r}; choose one of {sorted(PROBLEMS)}")
    splits = [parse_split(s) for s in (split or ["300"])]
    _run(PROBLEMS, problem, PAPER_ROLLOUTS[problem] if rollouts is None else rollouts, splits,
         learner or ["crkr++", "creps", "ccmaes"], False, repeats, seed, parse_overrides(set_), json_path, plots)


def register(app: typer.Typer) -> None:
    app.add_typer(bench_app, name="bench")
