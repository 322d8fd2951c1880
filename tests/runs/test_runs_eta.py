"""The run's ETA counts what is left: samples still needed times rollouts per sample, and tests."""

from types import SimpleNamespace

import pytest

from f3l_cli.f3l.compiler import compile_source
from f3l_cli.f3l.yaml_source import load_text
from f3l_cli.runs.progress import StepProgress, rollouts_left

STRUCTURE = """
task: {performer: synthetic_robot}
defaults: {testEvery: 50, testStates: 3}
primitives:
  f: {states: [s_frontal], parameters: [O_hPitch, O_kPitch, O_aPitch, A_flexHip, A_flexKnee]}
  l: {states: [s_lateral], parameters: [C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch, O_aRoll,
                                        A_balancingLeft, A_balancingRight]}
steps:
  "1": {learn: [f], ranges: {s_lateral: 0}, settings: {samplesToStop: 100}}
  "2": {after: ["1"], learn: [l], settings: {samplesToStop: 200, testEvery: 0}}
"""


def test_rollouts_left_uses_each_steps_own_acceptance_and_counts_test_points():
    plan = compile_source(load_text(STRUCTURE, "s.yaml"))
    run1 = SimpleNamespace(rollouts=60, new_samples=40, searched=0, confirm=None)  # 1.5 rollouts per accepted sample
    left = rollouts_left(plan, set(), {"1": run1})
    step1 = 60 * 1.5 + (2 + 1) * 3  # 90 rollouts, tests every 50 (2) and the last, 3 states (s_frontal)
    step2 = 200 * 1.5  # not started: the run's ratio; no tests
    assert left == pytest.approx(step1 + step2)
    assert rollouts_left(plan, {"1"}, {}) == pytest.approx(200)  # nothing seen yet: one rollout per sample
    assert rollouts_left(plan, {"1", "2"}, {}) == 0


def test_rollouts_left_counts_each_samples_walks():
    """sampleRepeats 3 in step 2: its samples cost 3 rollouts each, and step 1's ratio of samples
    drawn per accepted one carries over to it in samples, not in rollouts."""
    plan = compile_source(load_text(STRUCTURE.replace("testEvery: 0}", "testEvery: 0, sampleRepeats: 3}"), "s.yaml"))
    run1 = SimpleNamespace(rollouts=60, new_samples=40, searched=0, confirm=None)
    assert rollouts_left(plan, {"1"}, {"2": SimpleNamespace(rollouts=90, new_samples=20, searched=0, confirm=None)}) == \
        pytest.approx((200 - 20) * 1.5 * 3)  # 30 samples drawn for 20 accepted
    assert rollouts_left(plan, set(), {"1": run1}) == pytest.approx(60 * 1.5 + 3 * 3 + 200 * 1.5 * 3)


def test_rollouts_left_counts_what_is_left_of_a_confirmation():
    """confirm {states: 4, repeats: 2} in step 2: 16 walks, of which those told are not left, and
    which the ratio of samples drawn per accepted one leaves out."""
    plan = compile_source(load_text(STRUCTURE.replace("testEvery: 0}", "testEvery: 0, confirm: {states: 4, repeats: 2}}"),
                                    "s.yaml"))
    sampled = SimpleNamespace(rollouts=30 + 5, new_samples=20, searched=0, confirm=SimpleNamespace(costs=[0.1] * 5))
    assert rollouts_left(plan, {"1"}, {"2": sampled}) == pytest.approx((200 - 20) * 1.5 + 16 - 5)
    assert rollouts_left(plan, {"1"}, {}) == pytest.approx(200 + 16)


def test_the_runs_line_says_the_rate_and_the_time_left():
    progress = StepProgress(enabled=False)
    progress._started -= 100.0  # as if the session had run 100 s
    line = progress.overall(50, 450.0)
    assert "50 rollouts" in line and "(0.50/s)" in line and "~450 to go, ETA 15 min" in line


def test_a_steps_first_test_is_announced_before_any_rollout_ends(tmp_path):
    """One worker runs a batch to its end before the loop reports: the first test batch (a minute
    of robot episodes or more) would pass in silence."""
    import subprocess
    import sys
    (tmp_path / "s.yaml").write_text(STRUCTURE)
    proc = subprocess.run([sys.executable, "-m", "f3l_cli", "run", str(tmp_path / "s.yaml"), "--run-dir",
                           str(tmp_path / "run"), "--set", "steps.1.settings.samplesToStop=4",
                           "--set", "steps.2.settings.samplesToStop=4"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.splitlines()
    first = [i for i, line in enumerate(lines) if line.startswith("step 1: testing the policy at 3 states")]
    assert len(first) == 1 and first[0] < next(i for i, line in enumerate(lines) if line.startswith("step 1 done"))
    assert not any(line.startswith("step 2: testing") for line in lines)  # step 2 has no tests

