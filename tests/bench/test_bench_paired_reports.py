"""benchmarks/paired_reports.py: two held-out reports of the same episodes compared slope by slope."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np

SCRIPT = Path(__file__).parents[2] / "benchmarks" / "paired_reports.py"


def report(path, costs, defaults, falls=0, states=None):
    states = states or [{"s_frontal": 0.01 * i, "s_lateral": 0.0} for i in range(len(costs))]
    cells = [{"state": s, "cost": c, "default_cost": d} for s, c, d in zip(states, costs, defaults)]
    path.write_text(json.dumps({"cells": cells, "held_out": {"seed": 4049}, "tolerance": 0.05,
                                "falls": falls, "repeats": 3}))
    return path


def paired(a, b):
    done = subprocess.run([sys.executable, str(SCRIPT), str(a), str(b), "--json"],
                          capture_output=True, text=True, timeout=60)
    return done


def test_difference_and_interval_over_the_states(tmp_path):
    defaults = [0.3, 0.2, 0.25, 0.4, 0.1]
    a = [0.10, 0.20, 0.30, 0.40, 0.50]
    b = [0.12, 0.10, 0.31, 0.52, 0.47]
    done = paired(report(tmp_path / "a.json", a, defaults, falls=1), report(tmp_path / "b.json", b, defaults))
    assert done.returncode == 0, done.stderr
    r = json.loads(done.stdout)
    d = np.array(b) - np.array(a)  # 0.02, -0.10, 0.01, 0.12, -0.03
    # the 95 % t quantile for 4 degrees of freedom is 2.7764 (a printed table's value)
    half = 2.7764 * d.std(ddof=1) / np.sqrt(5)
    assert abs(r["difference"] - d.mean()) < 1e-12
    assert abs(r["interval"][1] - (d.mean() + half)) < 1e-4
    assert (r["b_worse"], r["b_better"]) == (1, 1)  # +0.12 worse, -0.10 better; the rest within 0.05
    assert (r["falls_a"], r["falls_b"], r["walks"]) == (1, 0, 15)
    assert r["largest"][0][0] == d[3]


def test_refuses_reports_of_other_episodes(tmp_path):
    a = report(tmp_path / "a.json", [0.1, 0.2], [0.3, 0.3])
    other_defaults = report(tmp_path / "b.json", [0.1, 0.2], [0.3, 0.31])
    done = paired(a, other_defaults)
    assert done.returncode != 0 and "not the same episodes" in done.stderr
    other_states = report(tmp_path / "c.json", [0.1, 0.2], [0.3, 0.3],
                          states=[{"s_frontal": 0.5, "s_lateral": 0.0}, {"s_frontal": 0.6, "s_lateral": 0.0}])
    done = paired(a, other_states)
    assert done.returncode != 0 and "different states" in done.stderr
