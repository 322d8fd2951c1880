"""darwin_slopes draws its servo and IMU noise per rollout from the generator f3l hands it, and
`f3l evaluate --repeats` averages seeded episodes: two cells see different noise, repeats
differ, and the same evaluation again matches bit for bit. Episodes are 1.5 s long (3 s when
evaluated: shorter ones all get the cost's ceiling)."""

import csv
import json

import numpy as np

from f3l_cli.reports.evaluate import evaluate
from f3l_cli.reports.evaluation import cell_seed
from f3l_cli.runs.session import start
from f3l_cli.tasks.darwin_slopes import DarwinSlopes
from f3l_cli.tasks.rollout import generator

SHORT = dict(fade_s=1.0, hold_s=0.5)
NOISE = dict(servo_noise=0.03, imu_noise=0.01)
DEFAULTS = np.array(list(DarwinSlopes.parameters.values()))

STRUCTURE = """
name: darwin-noise
seed: 2
task: {performer: darwin_slopes, options: {fade_s: 1.0, hold_s: 0.5, servo_noise: 0.03, imu_noise: 0.01}}
parameters: [O_hPitch]
evaluation: {options: {fade_s: 2.0, hold_s: 1.0}}
defaults: {lambda: 150, kernelStdDev: 0.05, rolloutsPerRun: 10, testEvery: 0}
primitives:
  frontal: {states: [s_frontal], parameters: [O_hPitch]}
steps:
  "1": {learn: [frontal], ranges: {s_frontal: [-0.1, 0.1], s_lateral: 0},
        settings: {samplesToStop: 2, maxRollouts: 2}}
"""


def test_noise_comes_from_the_rollouts_generator():
    task = DarwinSlopes(**SHORT, **NOISE)
    first = task.summary([0.0, 0.0], DEFAULTS, rng=generator((1, 2, 3)))
    assert task.summary([0.0, 0.0], DEFAULTS, rng=generator((1, 2, 3))) == first
    assert task.summary([0.0, 0.0], DEFAULTS, rng=generator((1, 2, 4))) != first
    offset = DarwinSlopes(**SHORT, **NOISE, seed=1)  # the seed option shifts every rollout's noise
    assert offset.noise_seed(generator((1, 2, 3))) == task.noise_seed(generator((1, 2, 3))) + 1
    quiet = DarwinSlopes(**SHORT)  # without noise the generator changes nothing
    assert quiet.summary([0.0, 0.0], DEFAULTS, rng=generator((1, 2, 3))) == quiet.summary([0.0, 0.0], DEFAULTS)


def test_a_noisy_evaluation_with_repeats_is_reproducible(tmp_path):
    (tmp_path / "s.yaml").write_text(STRUCTURE)
    run = start(tmp_path / "s.yaml", out=None, run_dir=tmp_path / "run", seed=None, workers=1, overrides=[],
                argv=["test"], progress=False).path
    grid = ["s_frontal=-0.05:0.05:2", "s_lateral=0:0:1"]
    reports = []
    for name in ("a", "b"):
        folder = evaluate(run, grid=grid, repeats=2, out=tmp_path / name, show=False)
        reports.append(json.loads((folder / "grid.json").read_text()))
    cells = reports[0]["cells"]
    assert cells == reports[1]["cells"]  # the same evaluation again: bit for bit
    assert reports[0]["repeats"] == 2 and len(reports[0]["repeat_mean_costs"]) == 2
    for c in cells:  # each repeat draws its own noise; the mean and spread are over them
        costs = [r["cost"] for r in c["repeats"]]
        assert costs[0] != costs[1] and c["cost"] == np.mean(costs) and c["cost_std"] > 0
    # two cells, two noise draws (the seed depends on the cell's state and the repeat)
    task = DarwinSlopes(**SHORT, **NOISE)
    seeds = [task.noise_seed(generator(cell_seed(2, np.array(list(c["state"].values())), 0))) for c in cells]
    assert seeds[0] != seeds[1]
    with open(tmp_path / "a" / "grid.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4 and [r["repeat"] for r in rows] == ["0", "1", "0", "1"]
    assert [float(r["cost"]) for r in rows[:2]] == [r["cost"] for r in cells[0]["repeats"]]
