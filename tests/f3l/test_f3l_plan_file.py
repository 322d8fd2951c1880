"""The plan as data (plan.json): every shipped structure's plan reads back as the same plan, to
the bit (hint arrays, settings, ranges), and a file that is not a plan of this version is refused."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from f3l_cli.errors import StructureError
from f3l_cli.f3l.compiler import compile_file
from f3l_cli.f3l.plan import LearnStep
from f3l_cli.f3l.plan_file import plan_from_data, plan_to_data
from f3l_cli.runs.session import differences

ROOT = Path(__file__).parents[2]
SHIPPED = sorted(p.relative_to(ROOT) for d in ("learning_structures", "benchmarks") for p in (ROOT / d).rglob("*.yaml"))


@pytest.mark.parametrize("path", SHIPPED, ids=str)
def test_every_shipped_structure_s_plan_reads_back_as_the_same_plan(path):
    plan = compile_file(ROOT / path)
    text = json.dumps(plan_to_data(plan))
    back = plan_from_data(json.loads(text), str(path))
    assert json.dumps(plan_to_data(back)) == text
    assert back.resolved() == plan.resolved()
    for step, again in zip(plan.steps, back.steps):
        assert type(again) is type(step) and again.ancestors == step.ancestors
        if isinstance(step, LearnStep):
            assert again.settings == step.settings and again.ranges == step.ranges
            for unit, read in zip(step.learn, again.learn):
                assert read.settings == unit.settings and read.learner == unit.learner
                assert (read.hints is None) == (unit.hints is None)
                for a, b in zip(unit.hints or (), read.hints or ()):
                    assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def test_the_hinted_structures_hint_arrays_travel_in_the_plan():
    plan = compile_file(ROOT / "benchmarks" / "oracle" / "darwin_slopes_quick.yaml")
    hinted = [u for s in plan.learn_steps for u in s.learn if u.hints is not None]
    assert hinted
    back = plan_from_data(json.loads(json.dumps(plan_to_data(plan))), "oracle")
    read = [u for s in back.learn_steps for u in s.learn if u.hints is not None]
    assert [len(u.hints[2]) for u in read] == [len(u.hints[2]) for u in hinted]
    np.testing.assert_array_equal(read[0].hints[1], hinted[0].hints[1])


@pytest.mark.parametrize("change, fragment", [
    ({"format": "f3l-run"}, "p.json: not an f3l plan"),
    ({"version": 2}, "p.json: plan version 2; this f3l reads version 1"),
    ({"steps": [{"kind": "learn"}]}, "p.json: damaged plan (KeyError"),
    ({"seed": "seven"}, "p.json: damaged plan (ValueError"),
])
def test_a_file_that_is_not_this_version_s_plan_is_refused_by_name(change, fragment):
    data = {**plan_to_data(compile_file(ROOT / "learning_structures" / "bivariate.yaml")), **change}
    with pytest.raises(StructureError, match="^" + re.escape(fragment)):
        plan_from_data(data, "p.json")


def test_a_setting_added_since_is_no_difference_but_any_other_key_is():
    stored = {"steps": {"1": {"settings": {"lambda": 1.0}, "ranges": {"s": [0, 1]}}}}
    assert differences({"steps": {"1": {"settings": {"lambda": 1.0, "margin": 0.0}, "ranges": {"s": [0, 1]}}}},
                       stored) == []
    assert differences({"steps": {"1": {"settings": {"lambda": 2.0}, "ranges": {"s": [0, 1]}}}},
                       stored) == ["steps.1.settings.lambda"]
    assert differences({"steps": {"1": stored["steps"]["1"], "2": {}}}, stored) == ["steps.2"]
    assert differences({"steps": {"1": {"ranges": {"s": [0, 1]}}}}, stored) == ["steps.1.settings"]
