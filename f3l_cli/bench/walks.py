"""The DARwIn-OP gait walks of ``benchmarks/darwin_perturb.py`` and ``darwin_scan.py``: one walk of
gait parameters given by name (run in a worker process), the gait a perturbation or a scan starts
from (the defaults, or a policy's at the slopes), and the command-line values both scripts read,
refused with a message and exit status 1 (``SystemExit``) as a script's own would be."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from f3l_cli.f3l.policy import Policy
from f3l_cli.sim import episode
from f3l_cli.sim.defaults import DEFAULTS, GAIT_PARAMETERS
from f3l_cli.tasks.darwin_slopes import DarwinSlopes


def walk(job: tuple) -> dict:
    """One episode in a worker: job = (fade_s, hold_s, state, absolute parameters by name). Names
    beyond the task's 12 gait parameters (controller constants such as A_compass) set the
    episode's controller too: a scan of a constant the learning does not touch."""
    fade, hold, state, params = job
    task = DarwinSlopes(fade_s=fade, hold_s=hold)
    config = task.config(state, [params[name] for name in task.parameters])
    result = episode.walk(replace(config, params={**params, **config.params}))
    return {"normalized": result.scored(normalized=True), "thesis": result.cost, "fell": result.fell,
            "fall_time": result.fall_time, "distance": result.distance_forward,
            "heading_error": result.final_heading_error_deg}


def base_parameters(policy: Path | None, state: tuple[float, float],
                    primitives: list[str] | None = None) -> dict[str, float]:
    """The defaults, or what a policy file (`f3l export`) gives at the state; with `primitives`,
    what only those of its primitives give (the mix of a structure's earlier steps, say)."""
    if policy is None:
        return {name: DEFAULTS[name] for name in GAIT_PARAMETERS}
    p = Policy.load(policy)
    if primitives is not None:
        unknown = set(primitives) - {q.name for q in p.primitives}
        if unknown:
            raise SystemExit(f"{policy} has no primitive {', '.join(sorted(unknown))}")
        p = replace(p, primitives=tuple(q for q in p.primitives if q.name in primitives))
    return p.parameters_at({"s_frontal": state[0], "s_lateral": state[1]})


def parse_episode(text: str) -> tuple[float, float]:
    """``FADE+HOLD`` seconds (``67+33``, the thesis' episode) as (fade, hold)."""
    fade, _, hold = text.partition("+")
    return float(fade), float(hold)


def parse_values(items: list[str]) -> dict[str, list[float]]:
    """``NAME=v1,v2,...`` items (gait parameters or controller constants) as lists of floats."""
    out = {}
    for item in items:
        name, _, values = item.partition("=")
        if name not in DEFAULTS:
            raise SystemExit(f"unknown parameter {name!r}")
        out[name] = [float(v) for v in values.split(",")]
    return out


def parse_primitives(text: str | None, policy: Path | None) -> list[str] | None:
    """``--primitives A,B`` (needs --policy): None for all of the policy's primitives."""
    if text is None:
        return None
    if policy is None:
        raise SystemExit("--primitives needs --policy")
    return [name for name in text.split(",") if name]
