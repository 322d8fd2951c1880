"""A noisy user task and its structure, and how the execution tests run and read runs."""

import json
import signal
import subprocess
import time
from functools import partial
from pathlib import Path
from types import SimpleNamespace

import pytest
from f3l_process import ENV, F3L
from f3l_process import f3l as run_f3l

f3l = partial(run_f3l, timeout=180)  # this module's limit per CLI call, in seconds

HERE = Path(__file__).parent

STRUCTURE = """
name: noisy
seed: 3
task: {performer: "noisy_task:NoisyReach", options: OPTIONS}
defaults: {lambda: 2.0, kernelStdDev: 0.3, varianceMultiplier: 0.3, minimumVariance: 1e-3,
           agingFactor: 1e-3, rolloutsPerRun: 60, testEvery: 60, testStates: 3, checkpointEvery: 20}
primitives:
  amplitude: {states: [s], parameters: [a]}
  bowl: {states: [s], parameters: [b]}
steps:
  "1": {learn: [amplitude], settings: {samplesToStop: SAMPLES}}
  "2": {after: ["1"], learn: [bowl], fixed: [amplitude], settings: {samplesToStop: SAMPLES}}
"""


def write_structure(folder: Path, samples: int = 150, options: str = "{}") -> Path:
    """The structure file next to a copy of the task module, as a user keeps them."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "noisy_task.py").write_text((HERE / "noisy_task.py").read_text())
    path = folder / "noisy.yaml"
    path.write_text(STRUCTURE.replace("SAMPLES", str(samples)).replace("OPTIONS", options))
    return path


def kill_when(args, path: Path, delay: float = 0.0) -> tuple[int, str]:
    """`f3l ARGS` as a subprocess, killed with -9 ``delay`` s after ``path`` appears (or at once if
    it has not within 60 s, or the process ended first); its return code and stderr."""
    proc = subprocess.Popen([*F3L, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=ENV)
    end = time.time() + 60
    while not path.exists() and proc.poll() is None and time.time() < end:
        time.sleep(0.005)
    time.sleep(delay)
    proc.send_signal(signal.SIGKILL)
    _, err = proc.communicate(timeout=60)
    return proc.returncode, err


def fingerprints(run_dir: Path) -> dict:
    info = json.loads(f3l("inspect", run_dir, "--json", check=True).stdout)
    assert info["status"] == "COMPLETED", info["status"]
    return {name: p["sha256"] for name, p in info["primitives"].items()}


def rollouts(run_dir: Path) -> dict:
    """(step, index) -> the recorded rollout message."""
    from f3l_cli.recording.mcap_io import read_messages
    return {(m["step"], m["index"]): m for _, _, m in read_messages(run_dir / "recording.mcap", ["/f3l/rollout"])}


@pytest.fixture(scope="session")
def tools():
    """The helpers above, for the test modules (which cannot import a conftest by name)."""
    return SimpleNamespace(write_structure=write_structure, f3l=f3l, kill_when=kill_when, fingerprints=fingerprints,
                           rollouts=rollouts,
                           F3L=F3L, ENV=ENV)
