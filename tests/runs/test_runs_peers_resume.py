"""A structure learned by C-REPS and C-CMA-ES units, killed with -9 in a real `f3l run`, resumes
to primitives bit-identical to an uninterrupted run, and evaluates."""

import json
import signal
import subprocess
import time
from functools import partial
from pathlib import Path

import numpy as np
import pytest
from f3l_process import ENV, F3L
from f3l_process import f3l as run_f3l

f3l = partial(run_f3l, timeout=120)  # this module's limit per CLI call, in seconds

pytestmark = pytest.mark.thorough  # make test-thorough (and .ci/run): the kill/resume check of test_runs_resume, for peers

STRUCTURE = Path(__file__).parent / "structure_peers.yaml"


def prints(run_dir):
    info = json.loads(f3l("inspect", run_dir, "--json", check=True).stdout)
    return {n: p["sha256"] for n, p in info["primitives"].items()}


def test_peer_run_killed_mid_mutual_step_resumes_bit_identically_and_evaluates(tmp_path):
    reference = tmp_path / "ref"
    f3l("run", STRUCTURE, "--run-dir", reference, check=True)
    run_dir = tmp_path / "run"
    proc = subprocess.Popen([*F3L, "run", str(STRUCTURE), "--run-dir", str(run_dir)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV)
    step2 = run_dir / "steps" / "2" / "checkpoint.npz"  # C-REPS and C-CMA-ES, mid-window, mid-generation
    end = time.time() + 60
    while not step2.exists() and proc.poll() is None and time.time() < end:
        time.sleep(0.005)
    proc.send_signal(signal.SIGKILL)
    assert proc.wait(timeout=60) == -9, "the run finished before the signal (machine too fast)"
    assert not (run_dir / "steps" / "3" / "result").exists()
    f3l("resume", run_dir, check=True)
    assert prints(run_dir) == prints(reference)
    out = tmp_path / "eval.json"
    f3l("evaluate", run_dir, "--grid", "s_frontal=-0.16:0.16:3", "--grid", "s_lateral=-0.16:0.16:3", "--json", out,
        check=True)
    report = json.loads(out.read_text())
    assert len(report["cells"]) == 9 and np.isfinite(report["mean_cost"])
