"""`learner:` in a structure: any step or unit can be CrKR++, exact CrKR, C-REPS or C-CMA-ES,
with the peers' settings checked like every other setting."""

import textwrap
from pathlib import Path

import numpy as np
import pytest

from f3l_cli.crkr import CCmaEsSettings, CRepsSettings, UnitSettings
from f3l_cli.errors import StructureError
from f3l_cli.f3l.compiler import compile_file, compile_source
from f3l_cli.f3l.yaml_source import load_text
from f3l_cli.runs.results import fingerprints, policy
from f3l_cli.runs.session import load_plan, start

ROOT = Path(__file__).resolve().parents[2]
PEERS = ROOT / "tests" / "runs" / "structure_peers.yaml"
SMALL = ROOT / "tests" / "runs" / "structure_small.yaml"

BASE = """\
task: {performer: synthetic_robot}
defaults: {lambda: 150, samplesToStop: 30}
primitives:
  frontal: {states: [s_frontal], parameters: [O_hPitch, O_kPitch, O_aPitch, A_flexHip, A_flexKnee]}
  lateral: {states: [s_lateral], parameters: [C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch, O_aRoll, A_balancingLeft, A_balancingRight]}
steps:
  "1": {learn: [frontal, lateral], ranges: {s_frontal: [-0.1, 0.1]}, SETTINGS}
"""


def compile_text(settings, overrides=()):
    text = textwrap.dedent(BASE).replace("SETTINGS", settings)
    return compile_source(load_text(text, "s.yaml"), list(overrides))


def refused(settings, *fragments):
    with pytest.raises(StructureError) as info:
        compile_text(settings)
    for fragment in fragments:
        assert fragment in str(info.value), str(info.value)
    return str(info.value)


def test_learner_per_step_and_per_unit_with_merged_blocks_and_the_step_box():
    plan = compile_text("settings: {learner: creps, creps: {epsilon: 0.7}}, "
                        "units: {lateral: {learner: ccmaes, creps: {windowSize: 40}}}",
                        ["defaults.creps={epsilon: 0.2, updateEvery: 10}"])
    frontal, lateral = plan.step("1").learn
    assert (frontal.learner, lateral.learner) == ("creps", "ccmaes")
    assert frontal.settings.epsilon == 0.7 and frontal.settings.update_every == 10  # key by key, step over defaults
    assert frontal.settings.min_state_values == (-0.1,) and frontal.settings.max_state_values == (0.1,)
    assert lateral.settings.number_meta_parameters == 7
    resolved = plan.resolved()["steps"]["1"]["learn"]
    assert resolved["frontal"]["learner"] == "creps" and resolved["frontal"]["settings"]["epsilon"] == 0.7
    assert resolved["lateral"]["learner"] == "ccmaes"


def test_the_default_learner_leaves_the_resolved_structure_as_it_was():
    resolved = compile_file(SMALL).resolved()
    assert all("learner" not in u for s in resolved["steps"].values() for u in s.get("learn", {}).values())
    assert compile_file(SMALL, ["defaults.learner=crkr++"]).resolved() == resolved


def test_bad_learners_and_peer_settings_are_refused_with_their_path():
    refused("settings: {learner: reps}", "steps.1.settings.learner", "unknown learner 'reps'", "crkr++, crkr, creps, ccmaes")
    msg = refused("settings: {creps: {epsilom: 0.3}}", "steps.1.settings.creps.epsilom", "unknown creps setting",
                  "epsilon, windowSize, updateEvery")
    assert msg.startswith("s.yaml:7:")
    refused("settings: {ccmaes: {populationSize: '50'}}", "steps.1.settings.ccmaes.populationSize", "valid integer")
    refused("settings: {creps: {epsilon: -1}}", "steps.1.settings.creps.epsilon", "greater than 0")
    refused("settings: {creps: {maxStateValues: [1]}}", "steps.1.settings.creps.maxStateValues", "set by the framework")
    refused("settings: {creps: 3}", "steps.1.settings.creps", "a mapping of creps settings")
    refused("settings: {learner: creps, lambda: -1}", "steps.1.settings.lambda")  # CrKR's stay checked


def test_a_structure_runs_with_every_learner_and_units_cross_learners(tmp_path):
    rd = start(PEERS, out=None, run_dir=tmp_path / "run", seed=None, workers=1, overrides=[], argv=["test"],
               progress=False)
    plan = load_plan(rd)
    assert set(fingerprints(plan, rd)) == {"frontal", "lateral", "omni"}
    primitives = {p.name: p for p in policy(plan, rd)}
    states = np.array([[0.1, -0.05], [-0.15, 0.1]])
    # step 3 continued the C-REPS primitive with CrKR++: its C-REPS block is kept, one CrKR++ block added
    kernels = [e.kernel.name for e in primitives["frontal"].baseline.expansions]
    assert kernels == ["monomials", "gaussian"]
    assert [e.kernel.name for e in primitives["omni"].baseline.expansions] == ["monomials"]
    for p in primitives.values():
        assert np.isfinite(p(states, plan.states)).all()
    for learner, settings in (("crkr", UnitSettings), ("crkr++", UnitSettings), ("creps", CRepsSettings),
                              ("ccmaes", CCmaEsSettings)):  # one key switches the whole structure
        plan = compile_file(PEERS, [f"defaults.learner={learner}", f"steps.2.units.omni.learner={learner}",
                                    f"steps.3.settings.learner={learner}"])
        units = [u for s in plan.steps for u in s.learn]
        assert {u.learner for u in units} == {learner} and all(type(u.settings) is settings for u in units)
