"""A plan's DAG: the order its steps run in and their ancestry, and how it is shown (plain
text, Mermaid and Graphviz DOT)."""

from __future__ import annotations

from f3l_cli.f3l.plan import BranchStep, LearnStep, MergeStep, Plan, Step


class Cycle(Exception):
    """``after`` goes round: ``steps`` is the loop, its first step repeated at its end."""

    def __init__(self, steps: list[str]):
        super().__init__(" -> ".join(steps))
        self.steps = steps


def topological_order(after: dict[str, tuple[str, ...]]) -> list[str]:
    """Each step after its ``after`` steps, ready ones in the mapping's (file) order, so the
    order is stable; every step named in ``after`` must be a key. Raises :class:`Cycle`."""
    ids = list(after)
    done, opened = set(), set()

    def visit(sid: str, trail: list[str]) -> None:
        if sid in done:
            return
        if sid in opened:
            raise Cycle(trail[trail.index(sid):] + [sid])
        opened.add(sid)
        for dep in after[sid]:
            visit(dep, trail + [sid])
        done.add(sid)

    for sid in ids:
        visit(sid, [])
    # Kahn's algorithm, ready steps in file order
    pending = {sid: set(after[sid]) for sid in ids}
    out = []
    while pending:
        ready = [sid for sid in ids if sid in pending and not pending[sid]]
        for sid in ready:
            out.append(sid)
            del pending[sid]
        for deps in pending.values():
            deps.difference_update(ready)
    return out


def ancestry(order: list[str], after: dict[str, tuple[str, ...]]) -> dict[str, frozenset[str]]:
    """Per step, the steps reachable by ``after`` (``order`` topological)."""
    out: dict[str, frozenset[str]] = {}
    for sid in order:
        acc = set()
        for dep in after[sid]:
            acc |= {dep} | out[dep]
        out[sid] = frozenset(acc)
    return out


def _label(step: Step) -> str:
    if isinstance(step, LearnStep):
        learn = " + ".join(u.primitive for u in step.learn)
        mode = "mutual " if len(step.learn) > 1 else ""
        fixed = f"; fixed {', '.join(n for n, _ in step.fixed)}" if step.fixed else ""
        start = ", ".join(f"{u.primitive} from {'step ' + u.source if u.source else 'zero'}" for u in step.learn)
        return f"{mode}learn {learn} ({start}){fixed}"
    if isinstance(step, BranchStep):
        return f"branch {step.inputs[0][0] if step.inputs else '?'} -> {', '.join(step.outputs)}"
    assert isinstance(step, MergeStep), step
    return f"merge {', '.join(n for n, _ in step.inputs)} -> {step.outputs[0]} ({step.combine})"


def text(plan: Plan) -> str:
    lines = [f"structure {plan.name}: task {plan.performer}, {len(plan.states)} states -> "
             f"{len(plan.parameters)} parameters, {len(plan.steps)} steps"]
    for step in plan.steps:
        after = f"after {', '.join(step.after)}" if step.after else "first"
        samples = f", samplesToStop {step.settings.samplesToStop}" if isinstance(step, LearnStep) else ""
        lines.append(f"  step {step.id} [{after}] {_label(step)}{samples}")
    lines.append("  result: " + " (+) ".join(f"{n}@{v}" for n, v in plan.result))
    return "\n".join(lines)


def _node(step_id: str) -> str:
    return "s_" + "".join(c if c.isalnum() else "_" for c in step_id)


def mermaid(plan: Plan) -> str:
    lines = ["flowchart TD"]
    for step in plan.steps:
        label = _label(step).replace('"', "'")
        shape = ('["', '"]') if isinstance(step, LearnStep) else ('{{"', '"}}')
        lines.append(f'  {_node(step.id)}{shape[0]}{step.id}: {label}{shape[1]}')
    for step in plan.steps:
        for dep in step.after:
            lines.append(f"  {_node(dep)} --> {_node(step.id)}")
    return "\n".join(lines)


def dot(plan: Plan) -> str:
    lines = ["digraph structure {", "  rankdir=TB;"]
    for step in plan.steps:
        label = _label(step).replace('"', "'")
        shape = "box" if isinstance(step, LearnStep) else "hexagon"
        lines.append(f'  {_node(step.id)} [shape={shape}, label="{step.id}: {label}"];')
    for step in plan.steps:
        for dep in step.after:
            lines.append(f"  {_node(dep)} -> {_node(step.id)};")
    lines.append("}")
    return "\n".join(lines)
