"""The rng contract: a task whose cost takes `rng` gets, for every rollout, a generator that
depends on that rollout alone, whatever the worker count, the batch packing, or how often the
run was killed with -9 and resumed. (The Ray executor: test_execution_ray.py.)"""

import random

import numpy as np
import pytest

from f3l_cli.f3l.seeds import TASK_STREAM, TEST_STREAM, task_seed
from f3l_cli.runs.session import start
from f3l_cli.tasks.rollout import generator


def _draws(tools, run_dir):
    return {key: m["info"]["draw"] for key, m in tools.rollouts(run_dir).items()}


def test_a_rollout_draws_the_same_whatever_the_workers_and_batches(tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user")
    configs = {"w1-b4": (1, ["defaults.batchSize=4"]), "w2-b4": (2, ["defaults.batchSize=4"]), "w2-b1": (2, [])}
    for name, (workers, overrides) in configs.items():
        start(structure, out=None, run_dir=tmp_path / name, seed=None, workers=workers, overrides=overrides,
              argv=["test"], progress=False)
    assert tools.fingerprints(tmp_path / "w1-b4") == tools.fingerprints(tmp_path / "w2-b4")
    draws = {name: _draws(tools, tmp_path / name) for name in configs}
    assert draws["w1-b4"] == draws["w2-b4"]
    # batchSize changes the policy a rollout runs, never the rollout's own draws
    common = draws["w1-b4"].keys() & draws["w2-b1"].keys()
    assert len(common) > 250 and all(draws["w1-b4"][k] == draws["w2-b1"][k] for k in common)
    # the documented seed: SeedSequence(root, spawn_key=(step key, TASK_STREAM, index))
    assert draws["w2-b1"][("2", 7)] == generator(task_seed(3, "2", TASK_STREAM, 7)).random()
    assert len(set(draws["w2-b1"].values())) == len(draws["w2-b1"])  # every rollout draws anew


def test_test_grid_points_have_their_own_stream():
    rollout = generator(task_seed(3, "1", TASK_STREAM, 0)).random(4)
    test_point = generator(task_seed(3, "1", TEST_STREAM, 0)).random(4)
    assert not np.array_equal(rollout, test_point)


def test_test_repeats_walk_each_grid_point_again_with_generators_of_their_own(tmp_path, tools):
    """testRepeats 3: each curve point walks the test grid 3 times, repeat by repeat; the first
    repeat is the single walk of testRepeats 1, repeat r of point j draws from (TEST_STREAM, j, r),
    the curve is the mean of all of them, and the tests change nothing the run learns."""
    from f3l_cli.recording.mcap_io import read_messages
    structure = tools.write_structure(tmp_path / "user", samples=70)
    for name, overrides in {"one": [], "three": ["defaults.testRepeats=3"]}.items():
        start(structure, out=None, run_dir=tmp_path / name, seed=None, workers=1, overrides=overrides,
              argv=["test"], progress=False)
    assert tools.fingerprints(tmp_path / "one") == tools.fingerprints(tmp_path / "three")
    tests = {name: [m for _, _, m in read_messages(tmp_path / name / "recording.mcap", ["/f3l/test"])]
             for name in ("one", "three")}
    assert [(m["step"], m["rollouts"]) for m in tests["one"]] == [(m["step"], m["rollouts"]) for m in tests["three"]]
    for one, three in zip(tests["one"], tests["three"]):
        assert len(one["costs"]) == 3 and len(three["costs"]) == 9 and three["costs"][:3] == one["costs"]
        assert three["mean_cost"] == pytest.approx(np.mean(three["costs"]), rel=1e-12)
    first = tests["three"][0]  # the defaults at every point: the costs differ by the noise's draws alone
    for j in range(3):
        for r in (1, 2):
            drawn = generator(task_seed(3, "1", TEST_STREAM, j, r)).random() - \
                generator(task_seed(3, "1", TEST_STREAM, j)).random()
            assert first["costs"][3 * r + j] - first["costs"][j] == pytest.approx(0.05 * drawn, abs=1e-12)


def test_sample_repeats_walk_each_sample_with_generators_of_their_own(tmp_path, tools):
    """sampleRepeats 3 in a real run: a sample's three walks are three recorded rollouts with the
    same state and parameters, each drawing from its own index's generator, whatever the workers."""
    structure = tools.write_structure(tmp_path / "user", samples=40)
    repeats = ["defaults.sampleRepeats=3", "defaults.batchSize=2"]
    for workers in (1, 2):
        start(structure, out=None, run_dir=tmp_path / f"w{workers}", seed=None, workers=workers,
              overrides=repeats, argv=["test"], progress=False)
    assert tools.fingerprints(tmp_path / "w1") == tools.fingerprints(tmp_path / "w2")
    walks = tools.rollouts(tmp_path / "w2")
    assert _draws(tools, tmp_path / "w1") == _draws(tools, tmp_path / "w2")
    for step in ("1", "2"):
        indices = sorted(i for s, i in walks if s == step)
        assert len(indices) % 3 == 0 and len(indices) >= 3 * 40
        for first in indices[::3]:
            sample = [walks[(step, first + r)] for r in range(3)]
            assert all(w["state"] == sample[0]["state"] and w["parameters"] == sample[0]["parameters"] and
                       w["status"] == sample[0]["status"] for w in sample)
            assert [w["info"]["draw"] for w in sample] == \
                [generator(task_seed(3, step, TASK_STREAM, first + r)).random() for r in range(3)]


@pytest.mark.thorough  # the draws across one kill: test_runs_runner; across real kill -9 cycles: here
def test_three_kill9_and_resume_cycles_end_with_the_uninterrupted_result(tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user", samples=160, options="{sleep_s: 0.01}")
    batch = ["--set", "defaults.batchSize=4"]
    tools.f3l("run", structure, "--run-dir", tmp_path / "reference", "--workers", 2, *batch, check=True)
    rng = random.Random(9)
    run_dir = tmp_path / "killed"
    rc, err = tools.kill_when(["run", structure, "--run-dir", run_dir, "--workers", 1, *batch],
                              run_dir / "recording.mcap", rng.uniform(0.2, 0.6))
    kills = [rc]
    while len(kills) < 3 and rc != 0:
        rc, err = tools.kill_when(["resume", run_dir, "--workers", rng.choice([1, 2])], run_dir / "recording.mcap",
                                  rng.uniform(0.2, 0.6))
        kills.append(rc)
    assert kills == [-9, -9, -9], err  # each process was killed before it finished
    tools.f3l("resume", run_dir, "--workers", 2, check=True)
    assert tools.fingerprints(run_dir) == tools.fingerprints(tmp_path / "reference")
    assert _draws(tools, run_dir) == _draws(tools, tmp_path / "reference")
