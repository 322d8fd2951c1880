"""Damaged or foreign run directories and recordings are refused by name; nothing is lost."""

import json
from functools import partial
from pathlib import Path

import numpy as np
import pytest
from f3l_process import f3l as run_f3l

from f3l_cli.errors import RunDirError
from f3l_cli.runs.rundir import RunDir
from f3l_cli.storage import read_npz, write_npz

f3l = partial(run_f3l, timeout=120)  # this module's limit per CLI call, in seconds

STRUCTURE = Path(__file__).parent / "structure_small.yaml"


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("done") / "run"
    assert f3l("run", STRUCTURE, "--run-dir", run_dir).returncode == 0
    return run_dir


def test_not_a_run_directory(tmp_path):
    for command in ("resume", "inspect", "evaluate"):
        proc = f3l(command, tmp_path)
        assert proc.returncode == 1 and "not an f3l run directory" in proc.stderr and "Traceback" not in proc.stderr


def test_checkpoint_of_another_version_is_refused(finished, tmp_path):
    import shutil
    run_dir = tmp_path / "run"
    shutil.copytree(finished, run_dir)
    info = json.loads((run_dir / "run.json").read_text())
    info["status"] = "INTERRUPTED"
    (run_dir / "run.json").write_text(json.dumps(info))
    shutil.rmtree(run_dir / "steps" / "6" / "result")
    arrays, meta = read_npz(run_dir / "steps" / "6" / "checkpoint.npz")
    meta["version"] = 99
    write_npz(run_dir / "steps" / "6" / "checkpoint.npz", arrays, meta)
    proc = f3l("resume", run_dir)
    assert proc.returncode == 1 and "version 99" in proc.stderr and "Traceback" not in proc.stderr


def test_a_run_format_from_the_future_is_refused(finished, tmp_path):
    import shutil
    run_dir = tmp_path / "run"
    shutil.copytree(finished, run_dir)
    info = json.loads((run_dir / "run.json").read_text())
    info["version"] = 7
    (run_dir / "run.json").write_text(json.dumps(info))
    with pytest.raises(RunDirError, match="version 7"):
        RunDir.open(run_dir)


def test_foreign_recording_is_reported_by_inspect(finished, tmp_path):
    import shutil
    run_dir = tmp_path / "run"
    shutil.copytree(finished, run_dir)
    (run_dir / "recording.mcap").write_bytes(b"not an mcap file at all")
    info = json.loads(f3l("inspect", run_dir, "--json").stdout)
    assert "not an MCAP file" in info["recording"]["error"]
    assert len(info["primitives"]) == 3  # the primitives are in the run directory, not the recording


def test_resuming_a_completed_run_changes_nothing(finished):
    before = json.loads(f3l("inspect", finished, "--json").stdout)["primitives"]
    proc = f3l("resume", finished)
    assert proc.returncode == 0 and "already complete" in proc.stderr
    assert json.loads(f3l("inspect", finished, "--json").stdout)["primitives"] == before


def test_recording_holds_rollouts_tests_events_and_primitives(finished):
    from f3l_cli.recording.mcap_io import read_attachments, read_messages
    topics = {}
    for topic, _, m in read_messages(finished / "recording.mcap"):
        topics.setdefault(topic, []).append(m)
    r = topics["/f3l/rollout"][0]
    assert set(r) >= {"step", "index", "state", "parameters", "residuals", "cost", "status", "units", "wall_s", "time"}
    assert set(r["time"]) == {"sec", "nsec"}
    assert {m["event"] for m in topics["/f3l/step"]} == {"started", "completed"}
    names = [n for n, _, _ in read_attachments(finished / "recording.mcap")]
    assert "primitives/6/omni2.npz" in names
    on_disk = (finished / "steps" / "6" / "result" / "omni2.npz").read_bytes()
    assert dict((n, d) for n, _, d in read_attachments(finished / "recording.mcap"))["primitives/6/omni2.npz"] == on_disk
    with np.load(finished / "steps" / "6" / "result" / "omni2.npz", allow_pickle=False) as z:
        assert "__meta__" in z.files  # plain arrays + JSON, readable without pickle


def test_resume_replays_recorded_rollouts_instead_of_rerunning_them(finished, tmp_path):
    import shutil
    run_dir = tmp_path / "run"
    shutil.copytree(finished, run_dir)
    before = json.loads(f3l("inspect", finished, "--json").stdout)["primitives"]
    info = json.loads((run_dir / "run.json").read_text())
    info["status"] = "RUNNING"  # as a kill -9 leaves it
    (run_dir / "run.json").write_text(json.dumps(info))
    shutil.rmtree(run_dir / "steps" / "6")  # step 6 starts again from nothing ...
    assert json.loads(f3l("inspect", run_dir, "--json").stdout)["status"] == "KILLED"
    proc = f3l("resume", run_dir)
    assert proc.returncode == 0, proc.stderr
    assert "replayed 120 recorded rollouts" in proc.stderr  # ... but its rollouts are in the recording
    after = json.loads(f3l("inspect", run_dir, "--json").stdout)
    assert after["primitives"] == before and after["status"] == "COMPLETED"
