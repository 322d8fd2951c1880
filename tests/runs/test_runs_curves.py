"""A step's learning curve judges and picks nothing: the primitives a real `f3l run` learns are
the same whether it walks a curve point every 80 rollouts, every 160 or never (with a search,
sample repeats and confirmations, beside branch, merge and a step learning from a baseline; on
one worker and on two). So a structure may thin its curves to save walks and still learn what it
learned."""

import json
from pathlib import Path

import pytest
from f3l_process import f3l

STRUCTURE = Path(__file__).parent / "structure_small.yaml"
SEARCHED = ["--set", "steps.1.settings={search: {rollouts: 60, rounds: 2, restart: 0.2, focus: 0.75, states: 3, "
            "spread: 4.0, finalists: 2, recheck: 2, recheckWithin: 0.02, margin: 0.1, hintCost: 0.001, checkBetween: 2}, "
            "confirm: {states: 4, repeats: 2}, sampleRepeats: 2}",
            "--set", "steps.6.settings.confirm={states: 4, repeats: 2}", "--set", "defaults.samplesToStop=120"]


def learned(run_dir, *args):
    """The run's primitives' SHA-256 and how many curve points it walked."""
    f3l("run", STRUCTURE, "--run-dir", run_dir, *SEARCHED, *args, check=True)
    info = json.loads(f3l("inspect", run_dir, "--json", check=True).stdout)
    assert info["status"] == "COMPLETED"
    points = sum(len(step.get("curve") or []) for step in info["steps"].values())  # branch, merge: none
    return {n: p["sha256"] for n, p in info["primitives"].items()}, points


@pytest.fixture(scope="module")
def every80(tmp_path_factory):
    return learned(tmp_path_factory.mktemp("curves") / "every80")


@pytest.mark.parametrize("every, workers", [(160, "1"), (0, "2")])
def test_the_primitives_do_not_depend_on_how_often_the_curve_is_walked(every80, tmp_path, every, workers):
    reference, points = every80
    other, other_points = learned(tmp_path / "run", "--workers", workers, "--set", f"defaults.testEvery={every}")
    assert points > other_points  # the runs did walk different curves
    assert other == reference and len(reference) == 3
