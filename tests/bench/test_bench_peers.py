"""`f3l bench crkr --learner` and `f3l bench contextual`: the learners side by side, one JSON contract."""

import json
from functools import partial

import numpy as np
import pytest
from f3l_process import f3l as run_f3l

from f3l_cli.bench.chapter3 import PROBLEMS as CHAPTER3
from f3l_cli.bench.contextual import PROBLEMS as CONTEXTUAL
from f3l_cli.bench.plots import write_plots
from f3l_cli.bench.protocol import run_benchmark, summary_rows
from f3l_cli.commands.bench import parse_overrides
from f3l_cli.errors import InputError, SettingsError
from f3l_cli.tasks.contextual import ContextualRosenbrock, ContextualSphere, rosenbrock, sphere

f3l = partial(run_f3l, timeout=120)  # this module's limit per CLI call, in seconds


def test_bench_crkr_runs_the_learners_side_by_side(tmp_path):
    out = f3l("bench", "crkr", "--problem", "bivariate", "--rollouts", "120", "--learner", "crkr++", "--learner", "creps",
              "--learner", "ccmaes", "--repeats", "2", "--set", "creps.epsilon=0.9", "--json", tmp_path / "r.json")
    assert out.returncode == 0, out.stderr
    report = json.loads((tmp_path / "r.json").read_text())
    assert [(r["learner"], r["split"], r["repeat"]) for r in report["runs"]] == [
        ("crkr++", 300, 0), ("crkr++", 300, 1), ("creps", None, 0), ("creps", None, 1), ("ccmaes", None, 0), ("ccmaes", None, 1)]
    for run in report["runs"]:
        assert {"final_mean_cost", "final_mean_abs_error", "curve", "ms_per_iteration", "policy"} <= set(run)
        assert [x for x, _ in run["curve"]] == [0, 60, 120] and run["curve"][0] == report["runs"][0]["curve"][0]
    settings = report["settings"]
    assert settings["learners"] == ["crkr++", "creps", "ccmaes"] and settings["learner_settings"]["creps"]["epsilon"] == 0.9
    assert "creps" in out.stdout and "[" in out.stdout  # the table: median [IQR]


def test_contextual_report_and_the_comparison_plot(tmp_path):
    report = run_benchmark(CONTEXTUAL, "rosenbrock", 120, [300], 1, 0, learners=["creps", "ccmaes"])
    assert report["problem"] == "rosenbrock" and np.shape(report["runs"][0]["policy"]) == (21, 20)
    paths = write_plots(report, tmp_path)
    assert [p.name for p in paths] == ["rosenbrock_curves.png", "rosenbrock_compare.png", "rosenbrock_ms_per_iteration.png"]
    assert all(p.stat().st_size > 1000 for p in paths)


def test_bench_refuses_bad_options_with_one_line():
    out = f3l("bench", "contextual", "--problem", "ackley")
    assert out.returncode == 2 and "unknown problem 'ackley'" in out.stderr and "Traceback" not in out.stderr


@pytest.mark.parametrize("learners,overrides,error,message", [
    (["reps"], None, InputError, "unknown learner 'reps'"),
    (["crkr++"], None, InputError, "use --learner crkr"),
    (["creps"], {"creps": {"epsilom": 1}}, SettingsError, "epsilom"),
    (["creps"], {"ccmaes": {"populationSize": 4}}, InputError, "learner 'ccmaes' is not run here"),
])
def test_bad_learners_and_settings_are_refused_before_running(learners, overrides, error, message):
    with pytest.raises(error, match=message):
        run_benchmark(CHAPTER3, "triangular", 60, [None] if learners == ["crkr++"] else [300], 1, 0,
                      learners=learners, overrides=overrides)


def test_set_takes_learner_dot_key():
    assert parse_overrides(["creps.epsilon=0.5", "creps.features=rbf", "crkr++.lambda=1e3"]) == {
        "creps": {"epsilon": 0.5, "features": "rbf"}, "crkr++": {"lambda": 1000.0}}
    with pytest.raises(InputError, match="expected LEARNER.KEY=VALUE"):
        parse_overrides(["epsilon=1"])


@pytest.mark.parametrize("cls,dims", [(ContextualSphere, 2), (ContextualRosenbrock, 1)])
def test_contextual_functions_are_the_papers(cls, dims):
    task = cls(seed=4)
    assert len(task.state_space) == dims and len(task.parameters) == 20
    assert task.state_space[next(iter(task.state_space))] == (1.0, 2.0)
    S = np.random.default_rng(0).uniform(1, 2, (5, dims))
    np.testing.assert_allclose(task.costs(S, task.optimum(S)), 0.0, atol=1e-20)
    assert (task.costs(S, task.optimum(S) + 0.1) > 0).all()
    np.testing.assert_array_equal(cls(seed=4).G, task.G)
    assert not np.array_equal(cls(seed=5).G, task.G)


def test_sphere_and_rosenbrock_values():
    assert sphere(np.array([[1.0, -2.0]]))[0] == 5.0 and rosenbrock(np.ones((1, 20)))[0] == 0.0
    assert rosenbrock(np.array([[0.0, 0.0, 0.0]]))[0] == 2.0 and rosenbrock(np.array([[-1.0, 1.0]]))[0] == 4.0


def test_each_repeat_draws_its_own_problem_and_the_learners_share_it():
    report = run_benchmark(CONTEXTUAL, "sphere", 60, [300], 2, seed=1, learners=["creps", "ccmaes"])
    first = {r["repeat"]: r["curve"][0][1] for r in report["runs"] if r["learner"] == "creps"}
    assert first[0] != first[1]  # a new G and θ₀ per repeat
    assert all(r["curve"][0][1] == first[r["repeat"]] for r in report["runs"])  # the same for every learner
    rows = summary_rows(report)
    assert [r["label"] for r in rows] == ["creps", "ccmaes"] and rows[0]["cost"][1] <= rows[0]["cost"][0]


@pytest.mark.slow
@pytest.mark.parametrize("problems,name,rollouts,learner,at_most", [
    (CHAPTER3, "triangular", 12000, "creps", 0.0125),  # docs/peers.md: median 0.0097 (5 repeats)
    (CHAPTER3, "triangular", 12000, "ccmaes", 0.02),
    (CONTEXTUAL, "sphere", 10000, "ccmaes", 1e-6),  # regret
    (CONTEXTUAL, "rosenbrock", 42500, "creps", 100.0),
])
def test_peers_reach_the_documented_errors(problems, name, rollouts, learner, at_most):
    run = run_benchmark(problems, name, rollouts, [300], 1, 0, learners=[learner])["runs"][0]
    error = run["final_mean_abs_error"] if problems is CHAPTER3 else run["final_mean_cost"]
    assert error < at_most
