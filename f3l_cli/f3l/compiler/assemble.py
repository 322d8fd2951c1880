"""Pass 4 of the compiler, plan: every step compiled in plan order, the writers and the
parameters' mapping checked, the result chosen (the primitives of the structure's only last
step, unless ``result`` names them), and the :class:`~f3l_cli.f3l.plan.Plan` record built."""

from __future__ import annotations

from pathlib import Path

from f3l_cli.f3l.compiler import space
from f3l_cli.f3l.compiler.names import Names
from f3l_cli.f3l.compiler.problems import Problems
from f3l_cli.f3l.compiler.steps import StepCompiler
from f3l_cli.f3l.compiler.task import evaluation_options
from f3l_cli.f3l.compiler.versions import Ledger
from f3l_cli.f3l.plan import LearnStep, Plan, Step
from f3l_cli.f3l.schema import StructureSpec
from f3l_cli.f3l.yaml_source import Source
from f3l_cli.tasks.protocol import Task


def assemble(spec: StructureSpec, source: Source, cls: type[Task], names: Names, problems: Problems,
             search_path: tuple[str, ...]) -> Plan:
    """The plan pass; raises every problem found, in the order found."""
    steps = StepCompiler(spec, names, problems)
    plans = [steps.step(sid) for sid in names.order]
    problems.raise_if_any()
    ledger = steps.ledger
    ledger.check_writers()
    _check_mapped(spec, names, ledger, problems)
    result = _result(spec, plans, ledger, problems)
    problems.raise_if_any()
    return Plan(
        name=spec.name or Path(source.name).stem, seed=spec.seed,
        performer=spec.task.performer, task_options=dict(spec.task.options),
        states=names.states, parameters=names.parameters, space=names.space,
        task_states=names.task_states, task_space=names.task_space,
        task_parameters=names.task_parameters, task_defaults=names.task_defaults,
        primitives=ledger.signatures, combine=spec.combine, steps=tuple(plans), result=result,
        search_path=tuple(search_path), evaluation_options=evaluation_options(cls, spec, problems),
        evaluation_grid=space.evaluation_grid(spec, names, problems))


def _check_mapped(spec: StructureSpec, names: Names, ledger: Ledger, problems: Problems) -> None:
    """Every learned parameter is mapped by a primitive."""
    mapped = {i for sig in ledger.signatures.values() for i in sig.parameters}
    for i, name in enumerate(names.parameters):
        if i not in mapped:
            problems.add(("parameters", i) if spec.parameters else ("primitives",),
                         f"parameter {name!r} is not mapped by any primitive; map it, or "
                         + ("leave it out of 'parameters'" if spec.parameters else
                            "list the learned parameters under 'parameters'")
                         + " (the others stay at the task's defaults)")


def _result(spec: StructureSpec, plans: list[Step], ledger: Ledger, problems: Problems) -> tuple[tuple[str, str], ...]:
    def latest(name):
        return ledger.latest(name, None)
    if spec.result is not None:
        out = []
        for i, name in enumerate(spec.result):
            v = latest(name)
            if v is None:
                problems.add(("result", i), f"no step produces {name!r}")
            else:
                out.append((name, v))
        return tuple(out)
    sinks = [s for s in plans if not any(s.id in o.after for o in plans)]
    if len(sinks) != 1:
        problems.add(("result",), f"the structure ends in {len(sinks)} steps "
                     f"({', '.join(s.id for s in sinks)}); say which primitives form the policy in 'result'")
        return ()
    last = sinks[0]
    names = [n for n, _ in last.mix] if isinstance(last, LearnStep) else list(last.outputs)
    return tuple((n, latest(n)) for n in names if latest(n))
