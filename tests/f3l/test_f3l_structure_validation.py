"""Broken structures are refused with the key path and line; good ones compile."""

import textwrap

import pytest

from f3l_cli.errors import StructureError
from f3l_cli.f3l.compiler import compile_source
from f3l_cli.f3l.grid import GridAxis
from f3l_cli.f3l.yaml_source import load_text

GOOD = """\
name: t
seed: 3
task: {performer: synthetic_robot}
defaults: {lambda: 150, agingFactor: 2.5e-5, samplesToStop: 50}
primitives:
  frontal: {states: [s_frontal], parameters: [O_hPitch, O_kPitch, O_aPitch, A_flexHip, A_flexKnee]}
  lateral: {states: [s_lateral], parameters: [C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch, O_aRoll, A_balancingLeft, A_balancingRight]}
steps:
  "1": {learn: [frontal], ranges: {s_frontal: [-0.1, 0.1], s_lateral: 0}}
  "2": {learn: [lateral]}
  "3": {after: ["1", "2"], learn: [frontal], fixed: [lateral], settings: {varianceMultiplier: 2}}
"""


def compile_text(text, overrides=()):
    return compile_source(load_text(textwrap.dedent(text), "s.yaml"), list(overrides))


def refused(text, *fragments, overrides=()):
    with pytest.raises(StructureError) as info:
        compile_text(text, overrides)
    message = str(info.value)
    for fragment in fragments:
        assert fragment in message, message
    return message


def test_good_structure_compiles_with_versions_and_numbers():
    plan = compile_text(GOOD)
    step3 = plan.step("3")
    assert [(u.primitive, u.source) for u in step3.learn] == [("frontal", "1")]
    assert step3.fixed == (("lateral", "2"),)
    assert step3.learn[0].settings.aging_factor == 2.5e-5  # '2.5e-5' is a number, not a string
    assert plan.step("1").ranges == ((-0.1, 0.1), (0.0, 0.0))
    assert plan.step("2").ranges == ((-0.2, 0.2), (-0.2, 0.2))
    assert [s.id for s in plan.steps] == ["1", "2", "3"]
    assert dict(plan.result) == {"frontal": "3", "lateral": "2"}


def test_unknown_key_names_its_path_and_line():
    msg = refused(GOOD.replace("samplesToStop: 50}", "samplesToStop: 50, varianceMultipler: 3}"),
                  "defaults.varianceMultipler", "unknown setting")
    assert msg.startswith("s.yaml:4:")
    refused(GOOD.replace('"2": {learn', '"2": {lern: [x], learn'), "s.yaml:10:", "steps.2.lern", "unknown key")


def test_unknown_names():
    refused(GOOD.replace("performer: synthetic_robot", "performer: nosuchtask"), "task.performer", "unknown task")
    refused(GOOD.replace("[O_hPitch, O_kPitch", "[O_hPitchh, O_kPitch"), "primitives.frontal.parameters[0]",
            "unknown parameter 'O_hPitchh'")
    refused(GOOD.replace("fixed: [lateral]", "fixed: [lateal]"), "steps.3.fixed[0]", "unknown primitive")
    refused(GOOD.replace('after: ["1", "2"]', 'after: ["1", "9"]'), "steps.3.after[1]", "unknown step '9'")
    refused(GOOD.replace("s_lateral: 0}", "s_lat: 0}"), "steps.1.ranges.s_lat", "unknown state")


def test_cycles_are_refused_with_the_cycle():
    text = GOOD.replace('"1": {learn', '"1": {after: ["3"], learn')
    refused(text, "cycle in 'after'", "->")


def test_wrong_types_and_negative_settings():
    refused(GOOD.replace("lambda: 150", "lambda: fast"), "defaults.lambda")
    refused(GOOD.replace("varianceMultiplier: 2", "varianceMultiplier: -2"), "steps.3.settings.varianceMultiplier",
            "greater than or equal to 0")
    refused(GOOD.replace("samplesToStop: 50", "samplesToStop: -5"), "defaults.samplesToStop")
    refused(GOOD.replace("samplesToStop: 50", "samplesToStop: '50'"), "defaults.samplesToStop")
    refused(GOOD.replace("seed: 3", "seed: no"), "seed")  # YAML 1.1's no is a boolean, not a seed
    refused(GOOD.replace('learn: [lateral]}', 'learn: lateral}'), "steps.2.learn", "valid list")
    refused(GOOD.replace("lambda: 150", "lambda: 150, numberStateVariables: 2"), "defaults.numberStateVariables",
            "set by the framework")
    # YAML typed the values: a string or a boolean is no number, 30.0 no integer, a plain inf is infinity
    msg = refused(GOOD.replace("lambda: 150", "lambda: '150', rolloutsPerRun: 30.0, maximumCost: inf, "
                                              "minimumVariance: off, kernelStdDev: -1"),
                  "defaults.lambda: must be a number, got '150'", "defaults.rolloutsPerRun: must be an integer, got 30.0",
                  "defaults.minimumVariance: must be a number, got false: YAML reads yes/no/on/off/true/false",
                  "defaults.kernelStdDev: Input should be greater than 0")  # reported with the types, not after
    assert "maximumCost" not in msg


def test_hints_in_standardize_pool_is_a_boolean_and_reaches_the_unit():
    plan = compile_text(GOOD.replace("varianceMultiplier: 2}", "varianceMultiplier: 2, hintsInStandardizePool: false}"))
    assert plan.step("3").learn[0].settings.hints_in_standardize_pool is False
    assert plan.step("1").learn[0].settings.hints_in_standardize_pool is True
    refused(GOOD.replace("varianceMultiplier: 2}", "varianceMultiplier: 2, hintsInStandardizePool: 0}"),
            "steps.3.settings.hintsInStandardizePool", "must be true or false, got 0")


def test_ranges_outside_the_task_space():
    refused(GOOD.replace("[-0.1, 0.1]", "[-0.1, 0.5]"), "steps.1.ranges.s_frontal", "outside the task's range")
    refused(GOOD.replace("s_lateral: 0}", "s_lateral: 3}"), "steps.1.ranges.s_lateral")
    refused(GOOD.replace("[-0.1, 0.1]", "[0.1, -0.1]"), "low <= high")


def test_dag_semantics():
    # a fixed primitive needs a version among the ancestors
    msg = refused(GOOD.replace('after: ["1", "2"]', 'after: ["1"]'), "steps.3.fixed[0]", "no version in this step's ancestry")
    assert "not ancestors" in msg
    # two unordered steps writing one primitive
    refused(GOOD.replace('"2": {learn: [lateral]}', '"2": {learn: [lateral, frontal]}'),
            "both write 'frontal'")
    # a parameter nobody maps
    refused(GOOD.replace("O_aRoll, ", ""), "'O_aRoll' is not mapped")
    # a step that does nothing, or two things
    refused(GOOD.replace('"2": {learn: [lateral]}', '"2": {}'), "steps.2", "exactly one of")


def test_yaml_problems():
    refused("a: [1, 2\nb: 3\n", "s.yaml:2:", "not valid YAML")
    refused(GOOD.replace("seed: 3\n", "seed: 3\nseed: 4\n"), "s.yaml:3:", "duplicate key", "line 2")
    refused("just a string\n", "a structure is a mapping")
    refused("", "empty")
    refused("task: !!python/object/apply:os.system [ls]\n", "not valid YAML")


def test_overrides_use_dotted_keys_and_yaml_values():
    plan = compile_text(GOOD, ["defaults.batchSize=4", "steps.3.settings.samplesToStop=7",
                               "defaults.agingFactor=1e-3"])
    assert plan.step("1").settings.batchSize == 4
    assert plan.step("3").settings.samplesToStop == 7
    assert plan.step("3").learn[0].settings.aging_factor == 1e-3
    refused(GOOD, "--set defaults.lambda=-1", "defaults.lambda", overrides=["defaults.lambda=-1"])


def test_many_problems_are_reported_together():
    text = GOOD.replace("lambda: 150", "lambda: -1").replace("varianceMultiplier: 2", "kernelStdDev: 0")
    msg = refused(text, "problems in the structure", "defaults.lambda", "steps.3.settings.kernelStdDev")
    assert msg.count("\n") >= 2


def test_a_merge_across_state_sets_cannot_be_learned_further():
    text = GOOD + """  "4": {after: ["3"], merge: {sources: [frontal, lateral], into: both}}
  "5": {after: ["4"], learn: [both]}
"""
    refused(text, "steps.5.learn[0]", "not learned further")
    ok = text.replace('learn: [both]}', 'learn: [both], from: {both: zero}}')
    assert [u.source for u in compile_text(ok).step("5").learn] == [None]


def test_an_oplus_merge_of_primitives_declaring_their_states_in_another_order_stays_learnable():
    text = """\
    name: t
    task: {performer: synthetic_robot}
    defaults: {samplesToStop: 20}
    primitives:
      a: {states: [s_lateral, s_frontal], parameters: [O_hPitch]}
      b: {states: [s_lateral, s_frontal], parameters: [O_kPitch]}
      ab: {states: [s_frontal, s_lateral], parameters: [O_hPitch, O_kPitch]}
    parameters: [O_hPitch, O_kPitch]
    steps:
      "1": {learn: [a, b]}
      "2": {after: ["1"], merge: {sources: [a, b], into: ab}}
      "3": {after: ["2"], learn: [ab]}
    """
    plan = compile_text(text)
    assert [(u.primitive, u.source) for u in plan.step("3").learn] == [("ab", "2")]


def test_the_evaluation_block_is_checked_and_kept_in_the_resolved_structure():
    plan = compile_text(GOOD + 'evaluation: {options: {}, grid: {s_frontal: "-0.16:0.16:9"}}\n')
    assert plan.evaluation_grid == (GridAxis("s_frontal", -0.16, 0.16, 9, "-0.16:0.16:9"),)
    assert plan.resolved()["evaluation"] == {"options": {}, "grid": ["s_frontal=-0.16:0.16:9"]}
    assert "evaluation" not in compile_text(GOOD).resolved()  # older run directories still match
    refused(GOOD + 'evaluation: {grid: {s_up: "0:1:3"}}\n', "evaluation.grid.s_up", "unknown state")
    refused(GOOD + 'evaluation: {grid: {s_frontal: "0:1"}}\n', "evaluation.grid.s_frontal", "LO:HI:N")
    refused(GOOD + 'evaluation: {grid: {s_frontal: "-0.5:0.1:3"}}\n', "inside the task's range")
    refused(GOOD + 'evaluation: {options: {nope: 1}}\n', "evaluation.options", "nope")


# -- issue 26: what `validate` passed and a run then crashed or hung on ---------------------------
def test_yaml_aliases_are_refused_at_once(tmp_path, one_error_line):
    import os
    import subprocess
    import sys
    import time
    # six levels of nine aliases: 9^6 values once expanded (nine levels ran past a minute at 3.3 GB)
    lines = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]" for i in range(1, 7)]
    (tmp_path / "laughs.yaml").write_text("\n".join(lines) + "\n")
    started = time.monotonic()
    done = subprocess.run([sys.executable, "-m", "f3l_cli", "validate", "laughs.yaml"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=60, env={**os.environ, "OPENBLAS_NUM_THREADS": "1"})
    one_error_line(done, "laughs.yaml:1:", "anchor &a0", "write the values out")
    assert time.monotonic() - started < 20
    refused(GOOD.replace("defaults: {lambda: 150", "defaults: &d {lambda: 150"), "s.yaml:4:", "anchor &d")
    refused(GOOD.replace('"2": {learn: [lateral]}', '"2": {learn: [lateral], settings: *x}'), "alias *x")


def test_a_test_grid_larger_than_an_evaluations_is_refused():
    # step 2 draws both states: testStates² points (20000 -> 4e8, memory exhausted)
    refused(GOOD.replace("samplesToStop: 50}", "samplesToStop: 50, testStates: 20000}"), "defaults.testStates",
            "step 2's 2 free states", "400000000 points", "testStates at most 200")
    compile_text(GOOD.replace("samplesToStop: 50}", "samplesToStop: 50, testStates: 200}"))
    refused(GOOD.replace('"2": {learn: [lateral]}', '"2": {learn: [lateral], settings: {testStates: 40001}}'),
            "steps.2.settings.testStates", "testStates at most 200")


def test_a_round_too_large_for_memory_and_a_kernel_whose_square_underflows_are_refused():
    refused(GOOD.replace("lambda: 150", "lambda: 150, rolloutsPerRun: 1000000000000"), "defaults.rolloutsPerRun",
            "do not fit in memory", "at most 10000")
    refused(GOOD.replace("varianceMultiplier: 2", "kernelStdDev: 1e-300"), "steps.3.settings.kernelStdDev",
            "square underflows", "at least 2.1e-154")
    compile_text(GOOD.replace("lambda: 150", "lambda: 150, rolloutsPerRun: 10000, kernelStdDev: 1e-150"))


def test_a_rollout_timeout_beyond_a_day_is_refused():
    refused(GOOD.replace("samplesToStop: 50}", "samplesToStop: 50, rolloutTimeout: 1e300}"),
            "defaults.rolloutTimeout", "at most 86400 s", "leave rolloutTimeout out for no limit")
    assert compile_text(GOOD.replace("samplesToStop: 50}", "samplesToStop: 50, rolloutTimeout: 86400}")) \
        .step("1").settings.rolloutTimeout == 86400


HINTED = GOOD.replace('"2": {learn: [lateral]}', '''"2": {learn: [lateral], hints: {lateral: [
        {state: {s_lateral: 0.1}, parameters: {C_left_hPitch: 0, C_left_kPitch: 0, C_right_hPitch: 0,
         C_right_kPitch: 0, O_aRoll: 0, A_balancingLeft: 1, A_balancingRight: 0}, cost: 0.5}]}}''')


def test_a_hint_with_nan_or_a_state_outside_the_tasks_range_is_refused():
    assert compile_text(HINTED).step("2").learn[0].hints[0].tolist() == [[0.1]]
    refused(HINTED.replace("s_lateral: 0.1", "s_lateral: 5"), "steps.2.hints.lateral[0].state.s_lateral",
            "5.0 is outside the task's range", "[-0.2, 0.2]")
    refused(HINTED.replace("s_lateral: 0.1", "s_lateral: .nan"), "steps.2.hints.lateral[0].state.s_lateral",
            "must be finite")
    refused(HINTED.replace("A_balancingLeft: 1", "A_balancingLeft: .nan"),
            "steps.2.hints.lateral[0].parameters.A_balancingLeft", "must be finite, got nan")


def test_infinite_range_bounds_are_blamed_on_finiteness_not_order():
    message = refused(GOOD.replace("[-0.1, 0.1]", "[-.inf, .inf]"), "steps.1.ranges.s_frontal",
                      "bounds must be finite")
    assert "low <= high" not in message
