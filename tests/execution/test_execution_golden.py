"""Noiseless tasks give the policies they gave before per-rollout randomness existed.

The offsets below are the final mixes at five fixed states, recorded from the code that first
pinned these runs (commit 74cceec's fingerprints, reproduced here by this code on the recording
machine). They are compared with tolerances, not digests: the same code rounds differently on
other CPUs and BLAS kernels (OPENBLAS_CORETYPE=Prescott moves them by 2e-15 here), while any
change to how rollouts are seeded, packed or executed moves a noiseless run by far more. That
worker counts change nothing is checked bit for bit in one process (test_runs_resume.py).
"""

import json
from pathlib import Path

import numpy as np
import pytest

from f3l_cli.runs.export import run_policy
from f3l_cli.runs.session import start

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = json.loads((Path(__file__).parent / "golden_offsets.json").read_text())
# a millionfold above the spread measured between BLAS kernels; a seeding change moves these by ~0.1
TOLERANCE = 1e-9


def _offsets(tmp_path, structure, overrides, workers=1):
    rd = start(structure, out=None, run_dir=tmp_path / "run", seed=None, workers=workers,
               overrides=overrides, argv=["test"], progress=False)
    return run_policy(rd.path)[0].offsets(np.array(GOLDEN["states"]))


def test_small_structure_keeps_its_policy(tmp_path):
    got = _offsets(tmp_path, ROOT / "tests" / "runs" / "structure_small.yaml", [])
    np.testing.assert_allclose(got, GOLDEN["small"], rtol=TOLERANCE, atol=TOLERANCE)


@pytest.mark.parametrize("workers", [1, 2])
def test_short_synthetic_robot_run_keeps_its_policy(tmp_path, workers):
    got = _offsets(tmp_path, ROOT / "learning_structures" / "synthetic_robot.yaml",
                   ["defaults.maxRollouts=120", "defaults.batchSize=4"], workers)
    np.testing.assert_allclose(got, GOLDEN["synthetic_short"], rtol=TOLERANCE, atol=TOLERANCE)
