"""A darwin_slopes structure on MuJoCo, as a user runs it: `f3l run` killed with SIGKILL at its
first checkpoint, `f3l resume`, the same primitives as an uninterrupted run, then `f3l evaluate`."""

import json
import signal
import subprocess
import time

import numpy as np
import pytest
from f3l_process import ENV, F3L, f3l

from f3l_cli.tasks.darwin_slopes import DarwinSlopes

pytestmark = pytest.mark.thorough  # make test-thorough (and .ci/run): a robot run killed and resumed (test_sim_mujoco: the engine itself)

STRUCTURE = """\
name: darwin-mujoco-small
seed: 3
task: {performer: darwin_slopes, options: {fade_s: 1.0, hold_s: 1.0, engine: mujoco, servo_noise: 0.01}}
states: [s_frontal, s_lateral]
parameters: [O_hPitch, O_aPitch]
defaults: {lambda: 150, kernelStdDev: 0.06, varianceMultiplier: 9, minimumVariance: 0.25,
           maximumCost: 1.0e+60, rolloutsPerRun: 8, standardizePoolSize: 0, samplesToStop: 24,
           checkpointEvery: 4, testEvery: 8, testStates: 2}
primitives:
  frontal: {states: [s_frontal], parameters: [O_hPitch, O_aPitch]}
steps:
  "1": {learn: [frontal], ranges: {s_frontal: [-0.1, 0.1], s_lateral: 0}}
"""


def fingerprints(run_dir):
    info = json.loads(f3l("inspect", run_dir, "--json", check=True).stdout)
    assert info["status"] == "COMPLETED"
    return {name: p["sha256"] for name, p in info["primitives"].items()}


def test_a_mujoco_structure_resumes_bit_identically_after_kill_9_and_evaluates(tmp_path):
    structure = tmp_path / "mujoco.yaml"
    structure.write_text(STRUCTURE)
    f3l("run", structure, "--run-dir", tmp_path / "reference", check=True)
    reference = fingerprints(tmp_path / "reference")

    run_dir = tmp_path / "killed"
    proc = subprocess.Popen([*F3L, "run", str(structure), "--run-dir", str(run_dir)], env=ENV,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while not any((run_dir / "steps").glob("*/checkpoint.npz")) and proc.poll() is None:
        assert time.time() < deadline, "no checkpoint within 120 s"
        time.sleep(0.01)
    assert proc.poll() is None, "the run ended before it could be killed"
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    f3l("resume", run_dir, check=True)
    assert fingerprints(run_dir) == reference

    out = tmp_path / "report"
    f3l("evaluate", run_dir, "--grid", "s_frontal=-0.1:0.1:2", "--grid", "s_lateral=-0.05:0.05:2",
        "--out", out, "--json", tmp_path / "evaluation.json", check=True)
    report = json.loads((tmp_path / "evaluation.json").read_text())
    assert report["task"]["options"]["engine"] == "mujoco" and len(report["cells"]) == 4
    # the evaluation ran MuJoCo: a cell's default cost is this process's MuJoCo rollout, to the bit
    cell = report["cells"][0]
    task = DarwinSlopes(**report["task"]["options"])
    state = [cell["state"]["s_frontal"], cell["state"]["s_lateral"]]
    assert task.cost(state, np.array(list(DarwinSlopes.parameters.values()))) == cell["default_cost"]
