"""Interrupting real `f3l run` processes (SIGINT, SIGTERM, kill -9) at many moments, then
`f3l resume`: the final primitives are bit-identical to an uninterrupted run. And the worker
count never changes a result."""

import json
import os
import random
import signal
import subprocess
import time
from functools import partial
from pathlib import Path

import pytest
from f3l_process import ENV, F3L
from f3l_process import f3l as run_f3l

f3l = partial(run_f3l, timeout=120)  # this module's limit per CLI call, in seconds

HERE = Path(__file__).parent
STRUCTURE = HERE / "structure_small.yaml"
LONGER = ["--set", "defaults.samplesToStop=900", "--set", "steps.6.settings.samplesToStop=300"]


def prints(run_dir):
    info = json.loads(f3l("inspect", run_dir, "--json", check=True).stdout)
    return {name: p["sha256"] for name, p in info["primitives"].items()}, info


@pytest.fixture(scope="module")
def timed_reference(tmp_path_factory):
    """The uninterrupted run's primitives, and its wall time (so that kills can land inside a run
    on a fast machine as on a slow one)."""
    run_dir = tmp_path_factory.mktemp("ref") / "run"
    started = time.perf_counter()
    f3l("run", STRUCTURE, "--run-dir", run_dir, *LONGER, check=True)
    seconds = time.perf_counter() - started
    fingerprints, info = prints(run_dir)
    assert info["status"] == "COMPLETED" and len(fingerprints) == 3
    return fingerprints, seconds


@pytest.fixture(scope="module")
def reference(timed_reference):
    return timed_reference[0]


def _wait_for(predicate, proc, timeout=60):
    end = time.time() + timeout
    while time.time() < end:
        if predicate():
            return True
        if proc.poll() is not None:
            return False
        time.sleep(0.01)
    raise AssertionError("timed out waiting for the run")


def _moment(run_dir: Path, which: str):
    """Predicates for moments in a run's life."""
    steps = run_dir / "steps"
    return {
        "start": lambda: (run_dir / "recording.mcap").exists(),
        "first checkpoint": lambda: any(steps.glob("*/checkpoint.npz")),
        "step done": lambda: any(steps.glob("*/result/step.json")),
        "step 3": lambda: (steps / "3" / "checkpoint.npz").exists(),
        "step 6": lambda: (steps / "6").exists(),
    }[which]


def _interrupt(run_dir, sig, moment, delay, resume=False, settings=tuple(LONGER)):
    args = ["resume", run_dir] if resume else ["run", STRUCTURE, "--run-dir", run_dir, *settings]
    proc = subprocess.Popen([*F3L, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
    if _wait_for(_moment(run_dir, moment), proc):
        time.sleep(delay)
        proc.send_signal(sig)
    out, err = proc.communicate(timeout=60)
    return proc.returncode, err


# The default suite kills one run with -9 and stops one with Ctrl-C; the other moments, the random
# kills and the worker counts run in `make test-thorough` (and .ci/run). In process, with fake
# executors and without signals, the runner's side of all this: test_runs_runner.py.
THOROUGH = pytest.mark.thorough


@pytest.mark.parametrize("sig,moment,delay", [
    pytest.param(signal.SIGKILL, "start", 0.0, marks=THOROUGH),
    (signal.SIGKILL, "first checkpoint", 0.013),
    pytest.param(signal.SIGKILL, "step done", 0.0, marks=THOROUGH),
    (signal.SIGINT, "first checkpoint", 0.05),
    pytest.param(signal.SIGTERM, "step 3", 0.0, marks=THOROUGH),
], ids=["kill9-at-start", "kill9-after-checkpoint", "kill9-after-a-step", "sigint", "sigterm-in-mutual-step"])
def test_interrupt_then_resume_is_bit_identical(reference, tmp_path, sig, moment, delay):
    run_dir = tmp_path / "run"
    rc, err = _interrupt(run_dir, sig, moment, delay)
    if rc == 0:
        pytest.skip("the run finished before the signal arrived")  # the machine was too fast
    if sig == signal.SIGKILL:
        assert rc == -9
    else:
        assert rc == 130, err
        assert f"f3l resume {run_dir}" in err and "Traceback" not in err
        assert json.loads((run_dir / "run.json").read_text())["status"] == "INTERRUPTED"
    f3l("resume", run_dir, "--workers", 2 if sig == signal.SIGTERM else 1, check=True)  # the worker count is free
    fingerprints, info = prints(run_dir)
    assert fingerprints == reference
    assert info["status"] == "COMPLETED" and info["recording"]["complete"]
    # the recording holds each rollout exactly once, whatever was replayed
    from f3l_cli.recording.mcap_io import read_messages
    keys = [(m["step"], m["index"]) for t, _, m in read_messages(run_dir / "recording.mcap", ["/f3l/rollout"])]
    assert len(keys) == len(set(keys))
    assert sum(s.get("rollouts", 0) for s in info["steps"].values()) == len(keys)


@THOROUGH
def test_a_run_whose_samples_are_walked_twice_resumes_bit_for_bit(tmp_path):
    """sampleRepeats 2 in batches of 3 samples (6 walks a batch): killed with -9 after its first
    checkpoint and resumed, it ends with the uninterrupted run's primitives."""
    repeats = ("--set", "defaults.sampleRepeats=2", "--set", "defaults.batchSize=3")
    f3l("run", STRUCTURE, "--run-dir", tmp_path / "reference", *repeats, check=True)
    run_dir = tmp_path / "run"
    rc, err = _interrupt(run_dir, signal.SIGKILL, "first checkpoint", 0.013, settings=repeats)
    assert rc == -9, err
    f3l("resume", run_dir, "--workers", 2, check=True)
    assert prints(run_dir)[0] == prints(tmp_path / "reference")[0]


@THOROUGH
def test_repeated_kills_at_random_moments(timed_reference, tmp_path):
    """kill -9 the run and then each resume at random moments until one finishes: the moments are
    fractions of the uninterrupted run's wall time, so that they fall inside the run however fast
    the machine is (at fixed 0.2-1.5 s a fast machine finished before the first kill); a run that
    still ended before its second kill (the load fell after the reference was timed: CI beside a
    learning run) starts over with its moments half as far."""
    reference, seconds = timed_reference
    rng = random.Random(1234)
    for trial in range(3):  # a machine whose load fell after the reference can outrun the kills: again, sooner
        scale = seconds / 2 ** trial
        run_dir = tmp_path / f"run{trial}"
        rc, _ = _interrupt(run_dir, signal.SIGKILL, "start", rng.uniform(0.05, 0.4) * scale)
        kills = int(rc == -9)
        attempt = 0
        while rc != 0:  # each try waits a little longer, so a slow (loaded) start still gets somewhere
            attempt += 1
            delay = (rng.uniform(0.1, 0.3) + 0.1 * attempt) * scale
            rc, err = _interrupt(run_dir, signal.SIGKILL, "start", delay, resume=True)
            assert rc in (0, -9), err
            kills += rc == -9
        assert prints(run_dir)[0] == reference
        if kills >= 2:
            break
    assert kills >= 2


@THOROUGH
def test_workers_and_batches(tmp_path):
    """--workers 1 and --workers 2 with batchSize 4 give identical primitives."""
    got = []
    for workers in (1, 2):
        run_dir = tmp_path / f"w{workers}"
        f3l("run", STRUCTURE, "--run-dir", run_dir, "--workers", workers, "--set", "defaults.batchSize=4", check=True)
        got.append(prints(run_dir)[0])
    assert got[0] == got[1]
    serial = tmp_path / "b1"
    f3l("run", STRUCTURE, "--run-dir", serial, check=True)
    assert prints(serial)[0] != got[0]  # batchSize is part of the config: it does change results


def test_second_run_into_a_run_directory_is_refused(tmp_path):
    run_dir = tmp_path / "run"
    proc = subprocess.Popen([*F3L, "run", str(STRUCTURE), "--run-dir", str(run_dir), *LONGER],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
    try:
        _wait_for(_moment(run_dir, "first checkpoint"), proc)
        second = f3l("run", STRUCTURE, "--run-dir", run_dir, check=False)
        assert second.returncode != 0 and "busy" in second.stderr and "Traceback" not in second.stderr
        resume = f3l("resume", run_dir, check=False)
        assert resume.returncode != 0 and "busy" in resume.stderr
    finally:
        proc.send_signal(signal.SIGINT)  # the first run was not disturbed: it stops as asked, not before
        proc.wait(timeout=60)
    assert proc.returncode == 130
    again = f3l("run", STRUCTURE, "--run-dir", run_dir, check=False)
    assert again.returncode != 0 and "already holds a run" in again.stderr


def _descendants(pid):
    table = [line.split() for line in subprocess.run(["ps", "-eo", "pid=,ppid="], capture_output=True,
                                                       text=True).stdout.splitlines()]
    children, frontier = set(), {pid}
    while frontier:
        frontier = {int(p) for p, pp in table if int(pp) in frontier} - children
        children |= frontier
    return children


@THOROUGH
def test_kill9_with_workers_leaves_no_processes_and_resumes(reference, tmp_path):
    run_dir = tmp_path / "run"
    proc = subprocess.Popen([*F3L, "run", str(STRUCTURE), "--run-dir", str(run_dir), "--workers", "2", *LONGER],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV)
    assert _wait_for(_moment(run_dir, "first checkpoint"), proc)
    workers = _descendants(proc.pid)
    assert workers  # the forkserver and its workers
    proc.kill()
    proc.wait()
    end = time.time() + 10
    while time.time() < end and any(os.path.exists(f"/proc/{p}") for p in workers):
        time.sleep(0.1)
    assert not [p for p in workers if os.path.exists(f"/proc/{p}")], "worker processes outlived a kill -9"
    f3l("resume", run_dir, "--workers", 2, check=True)
    assert prints(run_dir)[0] == reference


def test_a_run_whose_structure_copy_is_deleted_resumes_and_reports_from_its_stored_plan(tmp_path, reference):
    """plan.json is the run's truth: with structure.yaml gone, resume finishes the run
    bit-identically, and inspect, export and evaluate read the plan the run ran."""
    run_dir = tmp_path / "run"
    code, _ = _interrupt(run_dir, signal.SIGKILL, "step 3", 0.0)
    assert code != 0 and (run_dir / "plan.json").exists()
    (run_dir / "structure.yaml").unlink()
    shown = f3l("inspect", run_dir, check=True).stdout
    assert "plan from plan.json" in shown and "structure.yaml copy deleted" in shown
    assert "learns omni2 (from 5); fixed frontal@1, lateral@2" in shown
    f3l("resume", run_dir, check=True)
    assert prints(run_dir)[0] == reference
    f3l("export", run_dir, "-o", tmp_path / "policy.npz", check=True)
    f3l("evaluate", run_dir, "--grid", "s_frontal=-0.1:0.1:2", "--grid", "s_lateral=0:0:1", check=True)
    from f3l_cli.f3l.policy import Policy
    assert Policy.load(tmp_path / "policy.npz").source["structure"] is None


def test_a_run_from_before_plan_json_is_recompiled_and_an_edited_copy_is_refused(tmp_path):
    """A run directory without plan.json (an earlier f3l's) is read by compiling its copy of the
    structure: a setting added since (absent from its resolved.json) is no difference, an edit is."""
    run_dir = tmp_path / "run"
    f3l("run", STRUCTURE, "--run-dir", run_dir, "--set", "defaults.samplesToStop=30",
        "--set", "steps.6.settings.samplesToStop=30", check=True)
    expected = prints(run_dir)[0]
    (run_dir / "plan.json").unlink()
    resolved = json.loads((run_dir / "resolved.json").read_text())
    for step in resolved["steps"].values():
        step.get("settings", {}).pop("rolloutTimeout", None)  # as an f3l from before rolloutTimeout wrote it
    (run_dir / "resolved.json").write_text(json.dumps(resolved))
    fingerprints, info = prints(run_dir)
    assert fingerprints == expected and info["plan"]["read_from"].startswith("structure.yaml, recompiled")
    copy = run_dir / "structure.yaml"
    copy.write_text(copy.read_text().replace("lambda: 150", "lambda: 140"))
    refused = f3l("inspect", run_dir, check=False)
    assert refused.returncode != 0 and "no longer compiles to the stored resolved.json" in refused.stderr
    assert "differs at steps.1.learn.frontal.settings.lambda" in refused.stderr


def test_an_edited_structure_copy_is_reported_not_read_and_a_plan_of_another_version_is_refused(tmp_path):
    run_dir = tmp_path / "run"
    f3l("run", STRUCTURE, "--run-dir", run_dir, "--set", "defaults.samplesToStop=30",
        "--set", "steps.6.settings.samplesToStop=30", check=True)
    expected = prints(run_dir)[0]
    copy = run_dir / "structure.yaml"
    copy.write_text(copy.read_text().replace("lambda: 150", "lambda: 140"))
    fingerprints, info = prints(run_dir)
    assert fingerprints == expected and info["plan"]["structure_copy"].startswith("EDITED since the run started")
    assert info["plan"]["resolved"]["steps"]["1"]["learn"]["frontal"]["settings"]["lambda"] == 150
    plan = json.loads((run_dir / "plan.json").read_text())
    (run_dir / "plan.json").write_text(json.dumps({**plan, "version": 99}))
    refused = f3l("resume", run_dir, check=False)
    assert refused.returncode != 0
    assert f"{run_dir}/plan.json: plan version 99; this f3l reads version 1" in refused.stderr
