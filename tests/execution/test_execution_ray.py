"""--executor ray: the local pool's fingerprints and draws, a batching task's chunks, an actor
killed mid-run replaced without changing them, rollout time-outs, and Ctrl-C as with the local
pool.

`make test` installs the `ray` extra, so these run in CI; elsewhere they are skipped without Ray.
"""

import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.thorough  # make test-thorough (and .ci/run): Ray starts a cluster per module (~20 s)

ray = pytest.importorskip("ray", reason="the ray extra is not installed (pip install -e '.[ray]')")

from f3l_cli.runs.session import start  # noqa: E402


@pytest.fixture(scope="module")
def local_ray():
    """One local Ray for the in-process runs of this module (the executor joins it)."""
    ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False,
             object_store_memory=128 * 2**20)
    yield
    ray.shutdown()


def _run(structure, run_dir, executor, workers=2, overrides=("defaults.batchSize=4",)):
    start(structure, out=None, run_dir=run_dir, seed=None, workers=workers, overrides=list(overrides),
          argv=["test"], progress=False, executor=executor)


def _actor_pids() -> list[int]:
    """Rollout actors of the Ray this process started (descendants of this process)."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            if not (entry / "cmdline").read_bytes().startswith(b"ray::RolloutActor"):
                continue
            pid = int(entry.name)
            while pid > 1 and pid != os.getpid():
                pid = int((Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[1])
            if pid == os.getpid():
                found.append(int(entry.name))
        except (OSError, ValueError, IndexError):
            continue  # gone meanwhile
    return found


def test_ray_gives_the_local_pools_fingerprints_and_draws(local_ray, tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user")
    _run(structure, tmp_path / "local", "local")
    _run(structure, tmp_path / "ray", "ray")
    assert tools.fingerprints(tmp_path / "ray") == tools.fingerprints(tmp_path / "local")
    draws = {name: {k: m["info"]["draw"] for k, m in tools.rollouts(tmp_path / name).items()}
             for name in ("local", "ray")}
    assert draws["ray"] == draws["local"]


def test_ray_hands_an_actor_a_chunk_of_a_batching_task(local_ray, tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user", samples=60)
    structure.write_text(structure.read_text().replace("NoisyReach", "BatchedNoisyReach"))
    _run(structure, tmp_path / "local", "local")
    _run(structure, tmp_path / "ray", "ray")
    assert tools.fingerprints(tmp_path / "ray") == tools.fingerprints(tmp_path / "local")
    recorded = {name: tools.rollouts(tmp_path / name) for name in ("local", "ray")}
    assert max(m["info"]["chunk"] for m in recorded["ray"].values()) == 2  # batchSize 4, two actors
    assert {k: m["cost"] for k, m in recorded["ray"].items()} == {k: m["cost"] for k, m in recorded["local"].items()}


def test_an_actor_killed_mid_run_is_replaced_and_changes_nothing(local_ray, tmp_path, tools):
    _run(tools.write_structure(tmp_path / "fast", samples=100), tmp_path / "local", "local")
    structure = tools.write_structure(tmp_path / "user", samples=100, options="{sleep_s: 0.01}")  # same costs
    killed = []

    def kill_one():
        end = time.time() + 30
        while time.time() < end and not (tmp_path / "ray" / "steps" / "1" / "checkpoint.npz").exists():
            time.sleep(0.02)
        pids = _actor_pids()
        if pids:
            os.kill(pids[0], signal.SIGKILL)
            killed.append(pids[0])

    killer = threading.Thread(target=kill_one)
    killer.start()
    _run(structure, tmp_path / "ray", "ray")
    killer.join()
    assert killed, "no actor was found to kill"
    recorded = tools.rollouts(tmp_path / "ray").values()
    assert all(m["status"] != "failed" for m in recorded)  # the lost rollout ran again on a fresh actor
    assert tools.fingerprints(tmp_path / "ray") == tools.fingerprints(tmp_path / "local")


def test_a_hanging_rollout_on_ray_is_stopped(local_ray, tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user", samples=30, options="{hang_above: 0.85}")
    # 2 s: far beyond a normal rollout even on a loaded machine (0.4 s failed them under load)
    _run(structure, tmp_path / "ray", "ray",
         overrides=("defaults.batchSize=4", "defaults.rolloutTimeout=2", "defaults.testEvery=0"))
    recorded = tools.rollouts(tmp_path / "ray").values()
    hung = [m for m in recorded if m["state"]["s"] > 0.85]
    assert hung and all(m["status"] == "failed" and "exceeded rolloutTimeout=2 s" in m["error"] for m in hung)
    assert all(m["status"] != "failed" for m in recorded if m["state"]["s"] <= 0.85)


@pytest.mark.slow
def test_ctrl_c_under_ray_checkpoints_and_resumes_locally(tmp_path, tools):
    """The command line end to end, in its own process with its own local Ray."""
    structure = tools.write_structure(tmp_path / "user", options="{sleep_s: 0.01}")
    tools.f3l("run", structure, "--run-dir", tmp_path / "reference", "--workers", 2, "--set", "defaults.batchSize=4",
              check=True)
    run_dir = tmp_path / "ray"
    proc = subprocess.Popen([*tools.F3L, "run", str(structure), "--run-dir", str(run_dir), "--executor", "ray",
                             "--workers", "2", "--set", "defaults.batchSize=4"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=tools.ENV)
    end = time.time() + 120
    while not (run_dir / "steps" / "1" / "checkpoint.npz").exists() and proc.poll() is None and time.time() < end:
        time.sleep(0.02)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert f"f3l resume {run_dir}" in err and "Traceback" not in err and out == ""
    tools.f3l("resume", run_dir, "--workers", 1, check=True)
    assert tools.fingerprints(run_dir) == tools.fingerprints(tmp_path / "reference")
