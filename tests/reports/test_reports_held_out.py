"""`f3l evaluate --random N`: held-out states drawn in the evaluation box with a seed of their own,
walked as a user runs it (subprocess, real run directories), with fall rates and their 95 %
intervals. MuJoCo episodes of 3 s with servo and IMU noise keep it quick."""

import json
import math

import numpy as np
import pytest
from f3l_process import f3l
from scipy.optimize import brentq

from f3l_cli.errors import StructureError
from f3l_cli.reports.held_out import Z95, draw_states, wilson

STRUCTURE = """
name: held-out
seed: 2
task: {performer: darwin_slopes, options: {engine: mujoco, fade_s: 1.0, hold_s: 0.5, servo_noise: 0.03,
                                           imu_noise: 0.01, normalized_cost: true}}
parameters: [O_hPitch]
evaluation:
  options: {fade_s: 2.0, hold_s: 1.0}
  grid: {s_frontal: "-0.12:0.12:5", s_lateral: "-0.08:0.04:3"}
defaults: {lambda: 150, kernelStdDev: 0.05, rolloutsPerRun: 10, testEvery: 0, maximumCost: 1.0e9}
primitives:
  frontal: {states: [s_frontal], parameters: [O_hPitch]}
steps:
  "1": {learn: [frontal], ranges: {s_frontal: [-0.1, 0.1], s_lateral: 0},
        settings: {samplesToStop: 2, maxRollouts: 2, varianceMultiplier: 400}}
"""


def test_held_out_states_lie_in_the_box_and_follow_their_own_seed():
    axes = [np.linspace(-0.12, 0.12, 5), np.linspace(-0.08, 0.04, 3), np.array([0.3])]
    states = draw_states(axes, 500, 11, training_seed=2)
    assert states.shape == (500, 3)
    assert states[:, 0].min() >= -0.12 and states[:, 0].max() <= 0.12 and np.ptp(states[:, 0]) > 0.2
    assert states[:, 1].min() >= -0.08 and states[:, 1].max() <= 0.04
    assert np.all(states[:, 2] == 0.3)  # a pinned state stays pinned
    np.testing.assert_array_equal(draw_states(axes, 500, 11, 2), states)
    assert not np.array_equal(draw_states(axes, 500, 12, 2), states)
    np.testing.assert_array_equal(draw_states(axes, 20, 11, 2), states[:20])  # a prefix: n changes no state
    with pytest.raises(StructureError, match="training seed"):
        draw_states(axes, 10, 2, training_seed=2)
    with pytest.raises(StructureError, match="between 1 and"):
        draw_states(axes, 0, 11, training_seed=2)


@pytest.mark.parametrize("k, n", [(0, 10), (1, 60), (7, 180), (30, 60), (60, 60)])
def test_the_fall_rate_interval_is_wilsons(k, n):
    """Wilson's bounds are the rates p at which k/n lies z standard errors away: solve that
    equation directly on each side of k/n."""
    lo, hi = wilson(k, n)
    p_hat = k / n
    gap = lambda p: (p_hat - p) ** 2 - Z95**2 * p * (1 - p) / n  # noqa: E731
    expect_lo = 0.0 if k == 0 else brentq(gap, 1e-15, p_hat - 1e-15)
    expect_hi = 1.0 if k == n else brentq(gap, p_hat + 1e-15, 1 - 1e-15)
    assert lo == pytest.approx(expect_lo, abs=1e-9) and hi == pytest.approx(expect_hi, abs=1e-9)
    assert math.isclose(Z95, 1.959964, rel_tol=1e-6)


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    """Two policies of one structure learned with different training seeds."""
    work = tmp_path_factory.mktemp("held_out")
    (work / "s.yaml").write_text(STRUCTURE)
    runs = []
    for seed in (2, 5):
        done = f3l("run", "s.yaml", "--out", "runs", "--seed", seed, cwd=work)
        assert done.returncode == 0, done.stderr
        runs.append(work / done.stdout.strip())
    return work, runs


def test_a_held_out_evaluation_reports_fall_rates_and_walks_the_same_episodes_for_every_policy(two_runs):
    work, runs = two_runs
    reports = []
    for run in runs:
        done = f3l("evaluate", run, "--random", 6, "--repeats", 2, "--seed", 9, cwd=work)
        assert done.returncode == 0, done.stderr
        folder = work / done.stdout.strip()
        assert folder.name == "final-random"
        assert {p.name for p in folder.iterdir()} == {"random.json", "random.csv", "scatter.png", "curves.png",
                                                      "report.html"}
        assert "held-out: 6 random states (seed 9) x 2 repeats" in " ".join(done.stderr.split())
        reports.append(json.loads((folder / "random.json").read_text()))
    a, b = reports
    assert a["random"] == {"states": 6, "seed": 9, "box": {"s_frontal": [-0.12, 0.12], "s_lateral": [-0.08, 0.04]}}
    assert [c["state"] for c in a["cells"]] == [c["state"] for c in b["cells"]]
    # the defaults beside each policy walk the very same episodes: the same noise, bit for bit
    assert [[r["default_cost"] for r in c["repeats"]] for c in a["cells"]] == \
        [[r["default_cost"] for r in c["repeats"]] for c in b["cells"]]
    assert [c["parameters"] for c in a["cells"]] != [c["parameters"] for c in b["cells"]]
    for report in reports:
        cells, stats = report["cells"], report["held_out"]
        episodes = [r for c in cells for r in c["repeats"]]
        assert len(episodes) == stats["episodes"] == 12
        assert any(r["cost"] != s["cost"] for c in cells for r, s in [c["repeats"]])  # repeats see other noise
        falls = sum(r["fell"] for r in episodes)
        assert stats["fall_rate"] == falls / 12 and stats["fall_rate_95"] == list(wilson(falls, 12))
        assert stats["default_fall_rate"] == sum(r["default_fell"] for r in episodes) / 12
        assert stats["median_cost"] == pytest.approx(np.median([c["cost"] for c in cells]))
        worse = sum(c["cost"] > c["default_cost"] + report["tolerance"] for c in cells)
        assert report["cells_worse"] == worse and stats["share_worse"] == worse / 6


def test_the_held_out_set_refuses_the_training_seed_and_a_stray_seed(two_runs, one_error_line):
    work, runs = two_runs
    one_error_line(f3l("evaluate", runs[0], "--random", 4, "--seed", 2, cwd=work), "training seed")
    one_error_line(f3l("evaluate", runs[0], "--seed", 4, cwd=work), "give --random too")
