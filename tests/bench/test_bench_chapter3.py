"""The chapter-3 problems and `f3l bench crkr` as a user runs it."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from f3l_cli.bench.chapter3 import run_benchmark
from f3l_cli.tasks.chapter3 import (
    ArtificialLandscape,
    Bivariate,
    TriangularWave,
    beale,
    booth,
    goldstein_price,
    landscape_weights,
)


def test_landscape_functions_have_their_published_minima():
    assert beale(3.0, 0.5) == 0.0 and booth(1.0, 3.0) == 0.0 and goldstein_price(0.0, -1.0) == 3.0
    s = np.linspace(-50, 50, 41)
    np.testing.assert_allclose(sum(landscape_weights(s)), 1.0)
    task = ArtificialLandscape()
    assert task.cost([-50.0], [3.0, 0.5]) == 0.0
    assert task.cost([0.0], [0.0, -1.0]) == pytest.approx(30.0)
    assert task.cost([50.0], [1.0, 3.0]) == 0.0


def test_approximation_costs_are_squared_errors():
    assert TriangularWave().cost([np.pi / 2], [0.0]) == pytest.approx((np.pi / 2) ** 2)
    assert TriangularWave().cost([np.pi], [0.0]) == pytest.approx(0.0, abs=1e-30)
    assert Bivariate().cost([0.0, 0.0], [0.25]) == pytest.approx(0.75**2)


def test_learning_lowers_the_policy_cost_and_splits_keep_up():
    report = run_benchmark("triangular", 600, [None, 150], 1, seed=4)
    for run in report["runs"]:
        assert run["final_mean_cost"] < 0.2 * run["curve"][0][1]
        assert len(run["curve"]) == 11 and len(run["ms_per_iteration"]) == 10
    none, split = report["runs"]
    assert split["final_mean_abs_error"] < 2 * none["final_mean_abs_error"]


def test_bench_cli_writes_report_and_plots(tmp_path):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    out = subprocess.run(
        [sys.executable, "-m", "f3l_cli", "bench", "crkr", "--problem", "bivariate", "--rollouts", "120",
         "--split", "none", "--split", "60", "--repeats", "2", "--json", str(tmp_path / "r.json"),
         "--plots", str(tmp_path / "plots")],
        capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["problem"] == "bivariate"
    assert [(r["split"], r["repeat"]) for r in report["runs"]] == [("none", 0), ("none", 1), (60, 0), (60, 1)]
    run = report["runs"][0]
    assert {"final_mean_cost", "final_mean_abs_error", "curve", "ms_per_iteration"} <= set(run)
    assert [x for x, _ in run["curve"]] == [0, 60, 120]
    for name in ("bivariate_curves.png", "bivariate_ms_per_iteration.png", "bivariate_policy.png"):
        assert (tmp_path / "plots" / name).stat().st_size > 1000


def test_bench_cli_refuses_bad_options():
    out = subprocess.run([sys.executable, "-m", "f3l_cli", "bench", "crkr", "--problem", "moon"],
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and "unknown problem 'moon'" in out.stderr and "Traceback" not in out.stderr


def test_an_unwritable_output_path_is_an_error_line_not_a_traceback(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    out = subprocess.run([sys.executable, "-m", "f3l_cli", "bench", "crkr", "--rollouts", "60", "--split", "60",
                          "--json", str(blocker / "r.json")], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and out.stderr.startswith("error: --json ") and "Traceback" not in out.stderr


@pytest.mark.parametrize("args, said", [
    (["crkr", "--rollouts", "1000000000"], ["--rollouts 1000000000", "at most 1000000"]),  # ran for days
    (["crkr", "--rollouts", "20000", "--split", "none"], ["exact CrKR", "at most 10000"]),  # 1.6 GB and growing
    (["crkr", "--seed", "-1"], ["--seed -1", "≥ 0"]),  # a traceback from SeedSequence
    (["contextual", "--seed", "-1"], ["--seed -1", "≥ 0"]),
    (["contextual", "--rollouts", "0"], ["--rollouts", "at least 1"]),  # ran the paper's 10,000
])
def test_bench_refuses_absurd_rollouts_negative_seeds_and_zero_rollouts(args, said, one_error_line):
    out = subprocess.run([sys.executable, "-m", "f3l_cli", "bench", *args], capture_output=True, text=True,
                         timeout=60, env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
    one_error_line(out, *said)
    assert out.stdout == ""
