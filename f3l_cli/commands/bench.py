"""`f3l bench ...`: benchmarks (filled by the engine issue)."""

import typer

bench_app = typer.Typer(help="Benchmarks: the thesis' chapter-3 comparison.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    app.add_typer(bench_app, name="bench")
