"""Every shipped structure compiles, and the robot-shaped ones have the thesis' shape."""

import json
from pathlib import Path

import pytest

from f3l_cli.f3l import graph
from f3l_cli.f3l.compiler import compile_file, compile_source
from f3l_cli.f3l.yaml_source import load_text

SHIPPED = sorted((Path(__file__).parents[2] / "learning_structures").glob("*.yaml"))


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_shipped_structure_compiles(path):
    plan = compile_file(path)
    assert graph.mermaid(plan).startswith("flowchart TD")


@pytest.mark.parametrize("name", ["synthetic_robot", "darwin_slopes"])
def test_robot_structures_follow_figs_5_9_to_5_12(name):
    plan = compile_file(Path(__file__).parents[2] / "learning_structures" / f"{name}.yaml")
    assert [s.id for s in plan.steps] == ["1", "3", "2", "4", "5.1", "5.2", "6.1", "6.2"]
    v = {s.id: s.learn[0].settings.variance_multiplier for s in plan.steps}
    assert v == {"1": 25, "2": 15, "3": 25, "4": 12, "5.1": 15, "5.2": 9, "6.1": 15, "6.2": 7.5}  # Appendix B
    s52 = plan.step("5.2")
    assert [(u.primitive, u.source) for u in s52.learn] == [("omniA", "5.1"), ("omniB", "5.1")]
    assert {n for n, _ in plan.step("6.1").fixed} == {"frontalA", "frontalB", "lateralA", "lateralB", "omniA", "omniB"}
    assert len({p for p, _ in plan.result}) == 8
    assert plan.step("1").ranges[1] == (0.0, 0.0) and plan.step("3").ranges[0] == (0.0, 0.0)


def test_the_shipped_policy_was_learned_by_the_shipped_mujoco_structure():
    """The committed policy is regenerated whenever its structure changes (docs/darwin_learning.md
    has the command): it must carry the structure's current text and all 8 primitives."""
    from f3l_cli.f3l.policy import Policy
    root = Path(__file__).parents[2]
    policy = Policy.load(root / "learning_structures" / "policies" / "darwin_slopes_mujoco.npz")
    assert policy.performer == "darwin_slopes" and policy.states == ("s_frontal", "s_lateral")
    assert policy.task_options["engine"] == "mujoco"
    assert policy.source["structure"] == (root / "learning_structures" / "darwin_slopes_mujoco.yaml").read_text()
    assert len(policy.fingerprints) == 8 and policy.overrides == ()


MAX_HINTS = 6  # a person's prior knowledge, not a table searched at the test cells


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_a_shipped_structure_carries_at_most_six_hints_per_unit(path):
    """Searches that shape a shipped policy run inside `f3l run` (a step's ``search:``); hints are
    prior knowledge only (the cell-search oracle, with 81 per unit, lives in benchmarks/oracle/)."""
    plan = compile_file(path)
    for step in plan.learn_steps:
        for unit in step.learn:
            count = 0 if unit.hints is None else len(unit.hints[2])
            assert count <= MAX_HINTS, f"step {step.id} {unit.primitive}: {count} hints"


def test_the_hint_rule_refuses_the_cell_search_oracle():
    plan = compile_file(Path(__file__).parents[2] / "benchmarks" / "oracle" / "darwin_slopes_quick.yaml")
    counts = [len(u.hints[2]) for s in plan.learn_steps for u in s.learn if u.hints is not None]
    assert max(counts) == 81 > MAX_HINTS


COMMITTED = [
    ("learning_structures/policies/darwin_slopes_mujoco.npz", "learning_structures/darwin_slopes_mujoco.yaml"),
    ("benchmarks/oracle/darwin_slopes_quick.npz", "benchmarks/oracle/darwin_slopes_quick.yaml"),
    ("benchmarks/darwin_pilots/mujoco_confirm.npz", "benchmarks/darwin_pilots/mujoco_confirm.yaml"),
    ("benchmarks/darwin_pilots/mujoco_centred_tests.npz", "benchmarks/darwin_pilots/mujoco_centred_tests.yaml"),
    ("benchmarks/darwin_pilots/quick_lean.npz", "benchmarks/darwin_pilots/quick_lean.yaml"),
    ("benchmarks/darwin_pilots/quick_bal.npz", "benchmarks/darwin_pilots/quick_bal.yaml"),
    ("benchmarks/darwin_pilots/quick_cells.npz", "benchmarks/darwin_pilots/quick_cells.yaml"),
    ("benchmarks/darwin_pilots/quick_hinted.npz", "benchmarks/darwin_pilots/quick_hinted.yaml"),
    ("benchmarks/darwin_pilots/quick_cellwise.npz", "benchmarks/darwin_pilots/quick_cellwise.yaml"),
    ("benchmarks/darwin_pilots/quick_defaults.npz", "benchmarks/darwin_pilots/quick_defaults.yaml"),
]


@pytest.mark.parametrize("policy_path, structure_path", COMMITTED)
def test_a_committed_policy_s_structure_still_resolves_as_its_run_did(policy_path, structure_path):
    """A committed policy carries its structure's text and its run's resolved structure, which
    today's compiler still produces (settings added since, at their defaults, aside): the policy
    came from this file, and a run of it from before plan.json existed still resumes."""
    from f3l_cli.f3l.policy import Policy
    from f3l_cli.runs.session import differences
    root = Path(__file__).parents[2]
    policy = Policy.load(root / policy_path)
    text = (root / structure_path).read_text()
    assert policy.source["structure"] == text  # the docs say so: the policy came from this file
    plan = compile_source(load_text(text, structure_path), [])
    assert differences(json.loads(json.dumps(plan.resolved(), default=str)), policy.source["resolved"]) == []


@pytest.mark.parametrize("policy_path", [p for p, _ in COMMITTED])
def test_a_committed_policy_saved_again_keeps_its_header(policy_path, tmp_path):
    """The typed fields read the keys `f3l export` has always written, and write them back."""
    from f3l_cli.f3l.policy import Policy
    from f3l_cli.storage import read_npz
    root = Path(__file__).parents[2]
    Policy.load(root / policy_path).save(tmp_path / "again.npz")
    assert read_npz(tmp_path / "again.npz")[1] == read_npz(root / policy_path)[1]


def test_a_policy_file_older_than_a_provenance_key_loads_with_its_default(tmp_path):
    """Before the evaluation block, the ranges and the curves travelled in the file: such a file
    loads, and is evaluated on the task's whole range."""
    from f3l_cli.f3l.policy import Policy
    from f3l_cli.reports.evaluation import parse_grid
    from f3l_cli.storage import read_npz, write_npz
    arrays, meta = read_npz(Path(__file__).parents[2] / COMMITTED[0][0])
    for key in ("training_ranges", "test_ranges", "curves", "evaluation", "search_path", "overrides"):
        del meta["source"][key]
    write_npz(tmp_path / "old.npz", arrays, meta)
    policy = Policy.load(tmp_path / "old.npz")
    assert (policy.training_ranges, policy.test_ranges, policy.curves) == ({}, {}, {})
    assert (policy.evaluation_grid, policy.evaluation_options, policy.search_path, policy.overrides) == ((), {}, (), ())
    assert policy.structure_name == "darwin-slopes-mujoco" and policy.seed == 1 and len(policy.fingerprints) == 8
    assert set(policy.source) == {"run_dir", "step", "exported", "structure", "resolved", "run_fingerprints"}
    assert [(a[0], a[-1], len(a)) for a in parse_grid(policy, [])] == [(-0.2, 0.2, 9), (-0.2, 0.2, 9)]
