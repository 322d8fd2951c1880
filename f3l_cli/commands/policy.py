"""`f3l policy show`: what a policy file holds, and the parameters it gives at a state."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

import typer

from f3l_cli.errors import InputError

app = typer.Typer(help="Policy files written by `f3l export`.", no_args_is_help=True)


def parse_state(text: str) -> dict[str, float]:
    """'s_frontal=-0.1,s_lateral=0' -> {name: value}."""
    out = {}
    for part in filter(None, (p.strip() for p in text.split(","))):
        name, sep, value = part.partition("=")
        if not sep:
            raise InputError(f"--state {text!r}: expected NAME=VALUE,NAME=VALUE")
        name = name.strip()
        if name in out:
            raise InputError(f"--state {text!r}: {name} given twice; give each state once")
        try:
            out[name] = float(value)
        except ValueError:
            raise InputError(f"--state {text!r}: {value!r} is not a number") from None
    return out


@app.command("show")
def show(policy_path: Path = typer.Argument(..., help="A policy file (.npz) from `f3l export`, a run directory, "
                                                    "or a shipped policy's name (f3l structures lists them)."),
         state: Optional[str] = typer.Option(None, "--state", help="NAME=VALUE,... : print the parameters there."),
         as_json: bool = typer.Option(False, "--json", help="Print JSON instead of a table.")) -> None:
    """Where the policy came from; with --state, its parameters at that state."""
    from f3l_cli.runs.export import open_policy
    policy = open_policy(policy_path)
    src = policy.source
    if state is None:
        info = {"structure": policy.structure_name, "run_dir": src.get("run_dir"), "step": src.get("step"),
                "exported": src.get("exported"), "seed": policy.seed, "overrides": list(policy.overrides),
                "task": {"performer": policy.performer, "options": policy.task_options},
                "states": dict(zip(policy.states, [list(r) for r in policy.space])),
                "parameters": list(policy.parameters),
                "primitives": {p.name: {"states": list(p.states), "parameters": list(p.parameters),
                                        "sha256": policy.fingerprints.get(p.name)}
                               for p in policy.primitives}}
        if as_json:
            typer.echo(json.dumps(info, indent=2))
        else:
            for key, value in info.items():
                if key == "primitives":
                    typer.echo("primitives:")
                    for name, p in value.items():
                        typer.echo(f"  {name}: {', '.join(p['states'])} -> {', '.join(p['parameters'])} "
                                   f"({(p['sha256'] or '')[:12]})")
                else:
                    typer.echo(f"{key}: {value}")
        return
    values = policy.parameters_at(parse_state(state))
    defaults = dict(zip(policy.parameters, policy.defaults.tolist()))
    if as_json:
        typer.echo(json.dumps({"state": parse_state(state), "parameters": values, "defaults": defaults}, indent=2))
        return
    width = max(len(n) for n in values)
    typer.echo(f"{'parameter':<{width}}  {'value':>10}  {'default':>10}  {'offset':>9}")
    for name, v in values.items():
        typer.echo(f"{name:<{width}}  {v:>10.4f}  {defaults[name]:>10.4f}  {v - defaults[name]:>+9.4f}")


def register(root: typer.Typer) -> None:
    root.add_typer(app, name="policy")
