"""Showing a plan's DAG: plain text, Mermaid and Graphviz DOT."""

from __future__ import annotations

from f3l_cli.f3l.structure import Plan, StepPlan


def _label(step: StepPlan) -> str:
    if step.kind == "learn":
        learn = " + ".join(u.primitive for u in step.learn)
        mode = "mutual " if len(step.learn) > 1 else ""
        fixed = f"; fixed {', '.join(n for n, _ in step.fixed)}" if step.fixed else ""
        start = ", ".join(f"{u.primitive} from {'step ' + u.source if u.source else 'zero'}" for u in step.learn)
        return f"{mode}learn {learn} ({start}){fixed}"
    if step.kind == "branch":
        return f"branch {step.inputs[0][0] if step.inputs else '?'} -> {', '.join(step.outputs)}"
    return f"merge {', '.join(n for n, _ in step.inputs)} -> {step.outputs[0]} ({step.combine})"


def text(plan: Plan) -> str:
    lines = [f"structure {plan.name}: task {plan.performer}, {len(plan.states)} states -> "
             f"{len(plan.parameters)} parameters, {len(plan.steps)} steps"]
    for step in plan.steps:
        after = f"after {', '.join(step.after)}" if step.after else "first"
        samples = f", samplesToStop {step.settings.samplesToStop}" if step.kind == "learn" else ""
        lines.append(f"  step {step.id} [{after}] {_label(step)}{samples}")
    lines.append("  result: " + " (+) ".join(f"{n}@{v}" for n, v in plan.result))
    return "\n".join(lines)


def _node(step_id: str) -> str:
    return "s_" + "".join(c if c.isalnum() else "_" for c in step_id)


def mermaid(plan: Plan) -> str:
    lines = ["flowchart TD"]
    for step in plan.steps:
        label = _label(step).replace('"', "'")
        shape = ('["', '"]') if step.kind == "learn" else ('{{"', '"}}')
        lines.append(f'  {_node(step.id)}{shape[0]}{step.id}: {label}{shape[1]}')
    for step in plan.steps:
        for dep in step.after:
            lines.append(f"  {_node(dep)} --> {_node(step.id)}")
    return "\n".join(lines)


def dot(plan: Plan) -> str:
    lines = ["digraph structure {", "  rankdir=TB;"]
    for step in plan.steps:
        label = _label(step).replace('"', "'")
        shape = "box" if step.kind == "learn" else "hexagon"
        lines.append(f'  {_node(step.id)} [shape={shape}, label="{step.id}: {label}"];')
    for step in plan.steps:
        for dep in step.after:
            lines.append(f"  {_node(dep)} -> {_node(step.id)};")
    lines.append("}")
    return "\n".join(lines)
