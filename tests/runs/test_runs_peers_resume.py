"""A structure learned by C-REPS and C-CMA-ES units, killed with -9 in a real `f3l run`, resumes
to primitives bit-identical to an uninterrupted run, and evaluates."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.thorough  # make test-thorough (and .ci/run): the kill/resume check of test_runs_resume, for peers

STRUCTURE = Path(__file__).parent / "structure_peers.yaml"
F3L = [sys.executable, "-m", "f3l_cli"]
ENV = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}


def f3l(*args):
    proc = subprocess.run([*F3L, *map(str, args)], capture_output=True, text=True, env=ENV, timeout=120)
    assert proc.returncode == 0, f"f3l {' '.join(map(str, args))} exited {proc.returncode}:\n{proc.stderr}"
    return proc


def prints(run_dir):
    return {n: p["sha256"] for n, p in json.loads(f3l("inspect", run_dir, "--json").stdout)["primitives"].items()}


def test_peer_run_killed_mid_mutual_step_resumes_bit_identically_and_evaluates(tmp_path):
    reference = tmp_path / "ref"
    f3l("run", STRUCTURE, "--run-dir", reference)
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
    f3l("resume", run_dir)
    assert prints(run_dir) == prints(reference)
    out = tmp_path / "eval.json"
    f3l("evaluate", run_dir, "--grid", "s_frontal=-0.16:0.16:3", "--grid", "s_lateral=-0.16:0.16:3", "--json", out)
    report = json.loads(out.read_text())
    assert len(report["cells"]) == 9 and np.isfinite(report["mean_cost"])
