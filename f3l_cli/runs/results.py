"""What a run has produced so far, read from its run directory: the primitives of its final
policy or of a step's mix, and their fingerprints (each checked against its step.json)."""

from __future__ import annotations

from f3l_cli.f3l.plan import LearnStep, Plan
from f3l_cli.runs.rundir import RunDir


def fingerprints(plan: Plan, rundir: RunDir) -> dict[str, dict]:
    """SHA-256 per primitive of the final policy (the plan's result), for the steps completed so far."""
    completed = set(rundir.completed_steps())
    out = {}
    for name, version in plan.result:
        if version in completed:
            out[name] = {"sha256": rundir.step_result(version).primitives[name], "step": version}
    return out


def policy(plan: Plan, rundir: RunDir, step_id: str | None = None):
    """The primitives of the final policy, or of a step's mix as it ended."""
    if step_id is None:
        pairs = plan.result
    else:
        step = plan.step(step_id)
        if isinstance(step, LearnStep):
            pairs = tuple((u.primitive, step.id) for u in step.learn) + step.fixed
        else:
            pairs = tuple((n, step.id) for n in step.outputs)
    return [rundir.primitive(v, n) for n, v in pairs]
