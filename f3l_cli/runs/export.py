"""A run directory's policy as a self-contained file (`f3l export`), and the learning curves
its steps recorded."""

from __future__ import annotations

import math
from pathlib import Path

from f3l_cli.errors import F3lError
from f3l_cli.f3l.plan import LearnStep, Plan
from f3l_cli.f3l.policy import Policy
from f3l_cli.runs.results import fingerprints, policy
from f3l_cli.runs.rundir import RunDir, utc_now
from f3l_cli.runs.session import load_plan
from f3l_cli.runs.shipped import policies, resolve_policy


def run_policy(path: str | Path, step: str | None = None) -> tuple[Policy, Plan, RunDir]:
    """The final policy of a completed run (or a completed step's mix), with its provenance."""
    rd = RunDir.open(path, lock=False)
    plan = load_plan(rd)
    completed = set(rd.completed_steps())
    if step is not None:
        plan.step(step)
        if step not in completed:
            raise F3lError(f"step {step} has not completed in {rd.path} ({_why_unfinished(rd)}); completed: "
                           f"{', '.join(sorted(completed)) or 'none'}")
    elif not {v for _, v in plan.result} <= completed:
        missing = sorted({v for _, v in plan.result} - completed)
        raise F3lError(f"{rd.path} has not finished (steps {', '.join(missing)} pending): {_why_unfinished(rd)}; "
                       "or use a completed step with --step")
    primitives = policy(plan, rd, step)
    learn = [plan.step(step)] if step is not None and isinstance(plan.step(step), LearnStep) else plan.learn_steps
    source = {"run_dir": str(rd.path), "step": step, "exported": utc_now(), "structure": structure_copy(rd),
              "resolved": plan.resolved(),
              "run_fingerprints": {n: v["sha256"] for n, v in fingerprints(plan, rd).items()}}
    pol = Policy(tuple(primitives), plan.combine, plan.states, plan.parameters, plan.space, plan.performer,
                 dict(plan.task_options), plan.task_states, plan.task_space, plan.task_parameters,
                 plan.task_defaults, source, structure_name=plan.name, seed=plan.seed,
                 overrides=tuple(rd.info().overrides), fingerprints={p.name: p.fingerprint() for p in primitives},
                 training_ranges={name: (min(s.ranges[i][0] for s in learn), max(s.ranges[i][1] for s in learn))
                                  for i, name in enumerate(plan.states)},
                 test_ranges={s.id: tuple(s.ranges) for s in plan.learn_steps}, curves=curves(plan, rd),
                 evaluation_options=plan.evaluation_options,
                 evaluation_grid=tuple(a.spec for a in plan.evaluation_grid), search_path=tuple(plan.search_path))
    return pol, plan, rd


def structure_copy(rd: RunDir) -> str | None:
    """The run's copy of its structure file (provenance only: the run reads its plan.json), None
    where it was deleted."""
    try:
        return (rd.path / "structure.yaml").read_text(encoding="utf-8")
    except FileNotFoundError:
        return None


def _why_unfinished(rd: RunDir) -> str:
    """What holds the run back, and what will finish it: a resume is refused while it runs, and
    fails the same way again after a failure left unfixed."""
    if rd.is_live():
        pid = (rd.path / "lock").read_text().strip() or "?"
        return f"the run is still running (pid {pid}); wait for it to finish, or stop it (kill -INT {pid} keeps a checkpoint)"
    info = rd.info()
    if info.status == "FAILED":
        return f"the run FAILED: {info.error}; fix that, then `f3l resume {rd.path}`"
    return f"`f3l resume {rd.path}` finishes it"


def open_policy(path: str | Path, step: str | None = None) -> Policy:
    """A policy file (`f3l export`), the policy of a run directory, or a shipped policy's name."""
    path = resolve_policy(Path(path))
    if path.suffix.lower() in (".yaml", ".yml"):
        raise F3lError(f"{path} is a learning structure, not a policy: learn it with `f3l run {path}`, then "
                       "give the run directory, or the file `f3l export RUN -o policy.npz` writes")
    if path.is_file():
        if step is not None:
            raise F3lError("--step applies to a run directory, not to a policy file")
        return Policy.load(path)
    if not path.is_dir():
        raise F3lError(f"{path}: neither a run directory nor a policy file, nor a shipped policy "
                       f"({', '.join(policies()) or 'none'})")
    return run_policy(path, step)[0]


def curves(plan: Plan, rd: RunDir) -> dict[str, tuple[tuple[int, float | None], ...]]:
    """Per learning step: (rollouts, mean test cost) points (cost None where every test rollout
    failed), from results or checkpoints."""
    out = {}
    for s in plan.learn_steps:
        out[s.id] = tuple((int(c.rollouts), None if c.cost is None or (isinstance(c.cost, float) and math.isnan(c.cost))
                           else c.cost) for c in rd.test_curve(s.id))
    return out
