"""`f3l walk` as a user runs it: a subprocess writing real JSON, PNG and MCAP files."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from f3l_cli.recording.mcap_io import read_attachments, read_messages

F3L = [sys.executable, "-m", "f3l_cli"]
ENV = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}


def f3l(*args, cwd):
    return subprocess.run([*F3L, *args], capture_output=True, text=True, timeout=300, cwd=cwd, env=ENV)


@pytest.fixture(scope="module")
def walked(tmp_path_factory):
    out = tmp_path_factory.mktemp("walk")
    done = f3l("walk", "--duration", "2", "--heading-goal", "0:0,1:10", "--json", "w.json",
               "--plot", "w.png", "--record", "w.mcap", cwd=out)
    return out, done


def test_walk_prints_its_summary_json_on_stdout_and_writes_the_files(walked):
    out, done = walked
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    assert summary == json.loads((out / "w.json").read_text())
    for key in ("fell", "fall_time", "distance_forward", "final_heading_error_deg", "cost", "sim_seconds",
                "wall_seconds"):
        assert key in summary
    assert summary["sim_seconds"] == pytest.approx(2.0)
    assert summary["fell"] is False
    assert (out / "w.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "walking" in done.stderr  # progress goes to stderr


def test_the_telemetry_reads_back_at_the_control_rate(walked):
    out, _ = walked
    by_topic = {}
    for topic, t_ns, message in read_messages(out / "w.mcap"):
        by_topic.setdefault(topic, []).append((t_ns, message))
    assert set(by_topic) == {"/tf", "/torso_pose", "/joint_states", "/foot_pads", "/walk_state"}
    assert all(len(v) == 251 for v in by_topic.values())  # 2 s at 8 ms, both ends
    t0, tf = by_topic["/tf"][1]
    assert t0 == 8_000_000 and tf["transforms"][0]["child_frame_id"] == "torso"
    assert len(tf["transforms"]) == 29  # world → torso and every other link in its parent
    joints = by_topic["/joint_states"][-1][1]
    assert len(joints["name"]) == 12 == len(joints["position"])
    goal = by_topic["/walk_state"][-1][1]["heading_goal_deg"]
    assert goal == pytest.approx(10.0)
    assert by_topic["/torso_pose"][0][1]["pose"]["position"]["z"] > 0.3
    pads = [m for _, m in by_topic["/foot_pads"][-125:]]
    assert pads[-1]["unit"] == "N"
    carried = [sum(m[k] for k in m if k.count("_") == 2) for m in pads]
    assert sum(carried) / len(carried) == pytest.approx(2.925 * 9.81, rel=0.2)  # the weight, on average
    assert [name for name, _, _ in read_attachments(out / "w.mcap")] == ["darwin_op_rigid_upper.urdf"]


@pytest.mark.parametrize("args, message", [
    (["--param", "nope=1"], "unknown parameter"), (["--param", "O_hPitch"], "NAME=VALUE"),
    (["--s-frontal", "2"], "within ±1"), (["--heading-goal", "a:b"], "--heading-goal"),
    (["--physics-hz", "300"], "multiple of 125"), (["--json", "missing/dir/x.json"], "does not exist"),
    (["--servo-noise", "-0.1"], "standard deviation")])
def test_user_mistakes_give_one_error_line_and_no_traceback(args, message, tmp_path):
    done = f3l("walk", "--duration", "1", *args, cwd=tmp_path)
    assert done.returncode != 0
    assert message in done.stderr and "Traceback" not in done.stderr
    assert done.stdout == ""
