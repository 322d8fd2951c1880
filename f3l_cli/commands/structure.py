"""`f3l run / resume / evaluate / inspect / validate / graph / structures`: learning structures from YAML.

Results other tools read (paths, JSON) go to stdout; progress, logs and errors to stderr.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import List, Optional

import typer

from f3l_cli.errors import StructureError


def _argv() -> list[str]:
    return ["f3l", *sys.argv[1:]]


WORKERS_HELP = ("Rollouts in parallel: local worker processes, or Ray actors (default 1; with "
                "--address, one actor per CPU of the cluster).")
EXECUTOR_HELP = ("'local' (this process, or a process pool with --workers) or 'ray' (the optional extra: "
                 "pip install -e '.[ray]').")
ADDRESS_HELP = "With --executor ray: an existing cluster ('auto', or HOST:PORT); default: start a local Ray."
STRUCTURE_HELP = "A YAML learning structure, or a shipped one's name (f3l structures lists them)."


def run(structure: Path = typer.Argument(..., help=STRUCTURE_HELP),
        out: Optional[Path] = typer.Option(None, "--out", help="Parent folder for a new run directory (default runs/)."),
        run_dir: Optional[Path] = typer.Option(None, "--run-dir", help="Exact run directory (new or empty)."),
        seed: Optional[int] = typer.Option(None, "--seed", help="Root seed (overrides the structure's)."),
        workers: Optional[int] = typer.Option(None, "--workers", min=1, help=WORKERS_HELP),
        executor: str = typer.Option("local", "--executor", help=EXECUTOR_HELP),
        address: Optional[str] = typer.Option(None, "--address", help=ADDRESS_HELP),
        set_: List[str] = typer.Option([], "--set", metavar="KEY=VALUE",
                                       help="Override a key: dotted.key=value (value is YAML; repeatable)."),
        reuse: Optional[Path] = typer.Option(None, "--reuse", metavar="RUN",
                                             help="Take RUN's recorded rollouts instead of walking them wherever "
                                                  "this run asks for the same ones (same task and seed; a step's "
                                                  "state and parameters bit for bit); tests are walked anew."),
        ) -> None:
    """Validate, compile and run every step, checkpointing and recording; prints the run directory."""
    from f3l_cli.runs.session import start
    from f3l_cli.runs.shipped import resolve
    _check_executor(executor, address)
    if out is not None and run_dir is not None:
        raise StructureError("give --out or --run-dir, not both")
    rd = start(resolve(structure), out=out, run_dir=run_dir, seed=seed, workers=workers, overrides=set_,
               argv=_argv(), executor=executor, address=address, reuse=reuse)
    typer.echo(str(rd.path))


def resume(run_dir: Path = typer.Argument(..., help="An interrupted run directory."),
           workers: Optional[int] = typer.Option(None, "--workers", min=1, help=WORKERS_HELP),
           executor: str = typer.Option("local", "--executor", help=EXECUTOR_HELP),
           address: Optional[str] = typer.Option(None, "--address", help=ADDRESS_HELP)) -> None:
    """Continue an interrupted run from its checkpoints and recording, bit-identically (with any
    executor and worker count)."""
    from f3l_cli.runs.session import resume as resume_run
    _check_executor(executor, address)
    rd = resume_run(run_dir, workers=workers, argv=_argv(), executor=executor, address=address)
    typer.echo(str(rd.path))


def _check_executor(executor: str, address: str | None) -> None:
    from f3l_cli.execution.executor import EXECUTORS
    if executor not in EXECUTORS:
        raise StructureError(f"--executor must be one of {', '.join(EXECUTORS)}, got {executor!r}")
    if address is not None and executor != "ray":
        raise StructureError("--address is for --executor ray")
    if executor == "ray":
        from f3l_cli.execution.ray_pool import check_address, require_ray
        require_ray()
        if address is not None:
            check_address(address)


def validate(structure: Path = typer.Argument(..., help=STRUCTURE_HELP),
             set_: List[str] = typer.Option([], "--set", metavar="KEY=VALUE",
                                            help="Override a key: dotted.key=value (repeatable)."),
             resolved: bool = typer.Option(False, "--resolved", help="Print the resolved structure as JSON.")) -> None:
    """Check a structure (keys, names, DAG, ranges, settings); exit 0 if it can run."""
    from f3l_cli.f3l.compiler import compile_file
    from f3l_cli.runs.shipped import resolve
    structure = resolve(structure)
    plan = compile_file(structure, set_)
    if resolved:
        typer.echo(json.dumps(plan.resolved(), indent=2, default=str))
    else:
        typer.echo(f"{structure}: ok ({len(plan.steps)} steps, {len(plan.primitives)} primitives, "
                   f"task {plan.performer}, {len(plan.states)} states -> {len(plan.parameters)} parameters)")


def graph(structure: Path = typer.Argument(..., help=STRUCTURE_HELP),
          format: str = typer.Option("text", "--format", help="text, mermaid or dot.")) -> None:
    """Show the structure's DAG of steps."""
    from f3l_cli.f3l import graph as g
    from f3l_cli.f3l.compiler import compile_file
    from f3l_cli.runs.shipped import resolve
    render = {"text": g.text, "mermaid": g.mermaid, "dot": g.dot}.get(format)
    if render is None:
        raise StructureError(f"--format must be text, mermaid or dot, got {format!r}")
    typer.echo(render(compile_file(resolve(structure))))


def structures() -> None:
    """List the shipped learning structures. Their names work wherever a structure file does
    (f3l run, validate, graph)."""
    from f3l_cli.runs.shipped import description, policies
    from f3l_cli.runs.shipped import structures as shipped
    found = shipped()
    width = max(map(len, found))
    for name, path in found.items():
        typer.echo(f"{name:<{width}}  {description(path)}")
    learned = policies()
    if learned:  # after the structures, so that the first column stays the structure names above it
        typer.echo(f"\nshipped policies (f3l walk --policy NAME, f3l evaluate NAME, f3l policy show NAME): "
                   f"{', '.join(learned)}")


def inspect(run_dir: Path = typer.Argument(..., help="A run directory, or a recording (.mcap: a walk's or a run's)."),
            as_json: bool = typer.Option(False, "--json", help="Print JSON on stdout."),
            salvage: Optional[Path] = typer.Option(None, "--salvage", metavar="OUT.mcap",
                                                   help="With a recording: write what it holds (a torn file up to "
                                                        "its last complete chunk) as a complete, indexed copy here.")
            ) -> None:
    """What a run holds: status, overrides, steps, rollouts, checkpoints, costs, primitive
    fingerprints, whether the recording holds every rollout; or what a recording holds."""
    from f3l_cli.reports.inspect import describe, render
    if salvage is not None:
        from f3l_cli.recording.mcap_io import salvage as salvage_to
        if not run_dir.is_file():
            raise StructureError(f"--salvage reads a recording file; {run_dir} is not one")
        if salvage.exists() or not salvage.parent.is_dir():
            raise StructureError(f"--salvage {salvage}: name a new file in an existing folder (the recording "
                                 "itself is never rewritten)")
        report = salvage_to(run_dir, salvage)
        typer.echo(f"wrote {salvage}: {report.messages} messages, {report.attachments} attachments", err=True)
    info = describe(run_dir)
    typer.echo(json.dumps(info, indent=2, default=str) if as_json else render(info))


def evaluate(source: Path = typer.Argument(..., help="A run directory, a policy file from `f3l export`, or a "
                                                   "shipped policy's name (f3l structures lists them)."),
             step: Optional[str] = typer.Option(None, "--step",
                                                help="Evaluate this step's mix (run directories; default: the final policy)."),
             grid: List[str] = typer.Option([], "--grid", metavar="VAR=LO:HI:N", help="An axis of the grid (repeat for 2-D)."),
             option: List[str] = typer.Option([], "--option", metavar="KEY=VALUE",
                                              help="Task option (YAML value) for the evaluation, e.g. hold_s=33."),
             json_path: Optional[Path] = typer.Option(None, "--json", help="Also write the JSON here."),
             workers: int = typer.Option(1, "--workers", min=1, help="Local worker processes for grid cells."),
             out: Optional[Path] = typer.Option(None, "--out",
                                                help="Report folder (default RUN/reports/NAME, or reports/POLICY)."),
             repeats: int = typer.Option(1, "--repeats", min=1, help="Episodes per cell, each with its own noise "
                                         "(tasks that take rng); the report gives their mean and spread."),
             random: Optional[int] = typer.Option(None, "--random", metavar="N",
                                                  help="Instead of the grid, N held-out states drawn uniformly in "
                                                       "its box (fall rates with 95 % intervals, a scatter plot)."),
             seed: Optional[int] = typer.Option(None, "--seed", help="The held-out states' seed (with --random; "
                                                "default 2027; never the training seed)."),
             ) -> None:
    """The policy's cost on a grid (or held-out random states) beside the task's defaults: PNG, HTML, CSV, JSON."""
    from f3l_cli.reports.evaluate import evaluate as evaluate_policy
    folder = evaluate_policy(source, step=step, grid=grid, options=option, json_path=json_path, workers=workers,
                             out=out, repeats=repeats, random=random, seed=seed)
    typer.echo(str(folder))


def export(run_dir: Path = typer.Argument(..., help="A completed run directory."),
           step: Optional[str] = typer.Option(None, "--step", help="Export this step's mix (default: the final policy)."),
           output: Path = typer.Option(..., "-o", "--output", help="The policy file to write (.npz)."),
           ) -> None:
    """Write the learned policy as one file (arrays + JSON, no pickle) that needs no run directory."""
    from f3l_cli.runs.export import run_policy
    from f3l_cli.runs.rundir import check_output
    check_output(output, "-o")
    policy, _, _ = run_policy(run_dir, step)
    policy.save(output)
    typer.echo(str(output))


def register(app: typer.Typer) -> None:
    for fn in (run, resume, evaluate, export, inspect, validate, graph, structures):
        app.command(fn.__name__)(fn)
