"""`f3l walk` as a user runs it: a subprocess writing real JSON, PNG and MCAP files."""

import json
import math
import os
import signal
import subprocess
import time
from types import SimpleNamespace

import pytest
from f3l_process import ENV, F3L, f3l

from f3l_cli.recording.mcap_io import read_attachments, read_messages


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
    # the thesis' cost is defined on 100 s: a 2 s walk says so and gives the comparable one beside it
    assert summary["normalized_cost"] < summary["cost"] and "100 s" in summary["cost_note"]
    assert "assumes 100 s" in done.stderr and "normalized cost" in done.stderr
    assert (out / "w.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "walking" in done.stderr  # progress goes to stderr


def test_the_telemetry_reads_back_at_the_control_rate(walked):
    out, _ = walked
    by_topic = {}
    for topic, t_ns, message in read_messages(out / "w.mcap"):
        by_topic.setdefault(topic, []).append((t_ns, message))
    per_step = {"/tf", "/torso_pose", "/joint_states", "/foot_pads", "/walk_state"}
    assert set(by_topic) == per_step | {"/robot", "/ground", "/walk_result"}  # the model and ground: every second
    assert all(len(by_topic[t]) == 251 for t in per_step)  # 2 s at 8 ms, both ends
    (t0, _), (t1, tf) = by_topic["/tf"][:2]
    assert t1 - t0 == 8_000_000 and tf["transforms"][1]["child_frame_id"] == "torso"
    assert len(tf["transforms"]) == 30  # level → world (the slope), world → torso, every other link in its parent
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


@pytest.fixture(scope="module")
def uphill(tmp_path_factory):
    out = tmp_path_factory.mktemp("uphill")
    before = time.time_ns()
    done = f3l("walk", "--s-frontal", "-0.1", "--fade", "0", "--duration", "1.2", "--record", "up.mcap", cwd=out)
    assert done.returncode == 0, done.stderr
    return out / "up.mcap", before, time.time_ns()


def test_foxglove_sees_the_model_on_a_tilted_ground_at_wall_clock_times(uphill):
    path, before, after = uphill
    by_topic = {}
    for topic, t_ns, message in read_messages(path):
        by_topic.setdefault(topic, []).append((t_ns, message))
    assert before <= by_topic["/tf"][0][0] <= after  # stamped from the walk's wall-clock start, not 1970
    (_, robot), = by_topic["/robot"][:1]
    placed = {t["child_frame_id"] for t in by_topic["/tf"][0][1]["transforms"]}
    links = {e["frame_id"] for e in robot["entities"]}
    assert len(links) >= 20 and links <= placed  # a shape per link, in a frame /tf places
    assert all(e["frame_locked"] and (e["cubes"] or e["cylinders"] or e["spheres"]) for e in robot["entities"])
    assert "torso" in links
    (_, ground), = by_topic["/ground"][:1]
    assert [e["frame_id"] for e in ground["entities"]] == ["world"]
    tilt = by_topic["/tf"][-1][1]["transforms"][0]
    assert (tilt["parent_frame_id"], tilt["child_frame_id"]) == ("level", "world")
    q = tilt["rotation"]
    rises = 2 * (q["x"] * q["z"] - q["w"] * q["y"])  # the ground's forward axis, seen from the level frame
    assert rises == pytest.approx(math.sin(0.1), abs=1e-9)  # uphill ahead, by the slope
    assert by_topic["/walk_state"][-1][1]["s_frontal"] == pytest.approx(-0.1)
    assert len(by_topic["/walk_result"]) == 1


def test_inspect_reads_a_walk_recording_and_salvages_a_torn_one(uphill, tmp_path):
    path, _, _ = uphill
    whole = f3l("inspect", path, cwd=tmp_path)
    assert whole.returncode == 0, whole.stderr
    assert "walk recording" in whole.stdout and ": complete" in whole.stdout and "no fall" in whole.stdout
    torn = tmp_path / "torn.mcap"
    torn.write_bytes(path.read_bytes()[: int(path.stat().st_size * 0.6)])
    shown = f3l("inspect", torn, cwd=tmp_path)
    assert shown.returncode == 0 and "Traceback" not in shown.stderr
    assert "TRUNCATED" in shown.stdout and "of the 1.2 s walk recorded; no result" in shown.stdout
    assert "--salvage" in shown.stdout
    salvaged = f3l("inspect", torn, "--salvage", "fixed.mcap", "--json", cwd=tmp_path)
    assert salvaged.returncode == 0, salvaged.stderr
    info = json.loads(f3l("inspect", tmp_path / "fixed.mcap", "--json", cwd=tmp_path).stdout)
    assert info["complete"] is True and info["recording_of"] == "walk"
    assert 0 < info["walk"]["steps"] == json.loads(salvaged.stdout)["walk"]["steps"] < 151
    again = f3l("inspect", torn, "--salvage", "fixed.mcap", cwd=tmp_path)
    assert again.returncode == 2 and "name a new file" in again.stderr  # never overwrites
    (tmp_path / "empty.mcap").write_bytes(b"")  # a walk killed before its first record
    empty = f3l("inspect", "empty.mcap", cwd=tmp_path)
    assert empty.returncode == 1 and empty.stderr.startswith("error: empty.mcap holds no records")


def test_a_walk_killed_mid_way_keeps_a_readable_recording(tmp_path):
    path = tmp_path / "k.mcap"

    def steps_on_disk():
        return sum(1 for _ in read_messages(path, "/walk_state")) if path.exists() else 0
    proc = subprocess.Popen([*F3L, "walk", "--duration", "10", "--record", path.name], cwd=tmp_path, env=ENV,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    end = time.time() + 240
    while proc.poll() is None and steps_on_disk() == 0 and time.time() < end:
        time.sleep(0.2)
    proc.send_signal(signal.SIGKILL)  # as soon as the first simulated second is on disk
    proc.wait(timeout=30)
    shown = f3l("inspect", path, cwd=tmp_path)
    assert shown.returncode == 0 and "TRUNCATED" in shown.stdout and "no result" in shown.stdout
    info = json.loads(f3l("inspect", path, "--json", cwd=tmp_path).stdout)
    assert info["complete"] is False and info["walk"]["result"] is None and info["walk"]["steps"] > 0


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_a_stop_signal_waits_for_the_recorders_write_to_return(signum):
    """A stop that arrives during a write is raised once the write has returned (a SIGTERM in a
    loaded CI run left a recording without its end, most likely from inside the MCAP writer)."""
    from f3l_cli.commands.walk import _Stops, _Terminated
    stops, written = _Stops(), []

    def write(sample):
        os.kill(os.getpid(), signum)  # delivered here, in the middle of the write
        written.append(sample)

    previous = signal.signal(signum, stops.handler)
    try:
        with pytest.raises(KeyboardInterrupt) as stop:
            stops.guarded(write)("step 1")
        assert written == ["step 1"]  # the write ran to its end before the stop
        assert isinstance(stop.value, _Terminated) == (signum == signal.SIGTERM)
        with pytest.raises(KeyboardInterrupt):  # outside a write the stop is raised at once
            os.kill(os.getpid(), signum)
            time.sleep(1)
    finally:
        signal.signal(signum, previous)


def test_sigterm_closes_a_walks_recording_as_ctrl_c_does(tmp_path, one_error_line):
    """It left a torn recording (SIGINT closed it)."""
    path = tmp_path / "t.mcap"
    proc = subprocess.Popen([*F3L, "walk", "--duration", "600", "--record", path.name], cwd=tmp_path, env=ENV,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    end = time.time() + 240
    while proc.poll() is None and not (path.exists() and sum(1 for _ in read_messages(path, "/walk_state"))) \
            and time.time() < end:
        time.sleep(0.2)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    one_error_line(SimpleNamespace(returncode=proc.returncode, stderr=err), "walk stopped by SIGTERM",
                   f"{path.name} holds the walk up to the stop")
    info = json.loads(f3l("inspect", path, "--json", cwd=tmp_path).stdout)
    assert info["complete"] is True and info["walk"]["result"] is None and info["walk"]["steps"] > 0


@pytest.mark.parametrize("args, message", [
    (["--param", "nope=1"], "unknown parameter"), (["--param", "O_hPitch"], "NAME=VALUE"),
    (["--s-frontal", "2"], "within ±1"), (["--heading-goal", "a:b"], "--heading-goal"),
    (["--physics-hz", "300"], "multiple of 125"), (["--json", "missing/dir/x.json"], "does not exist"),
    (["--servo-noise", "-0.1"], "standard deviation"),
    (["--heading-goal", "nan"], "--heading-goal 'nan': degrees must be finite"),  # blamed on PyBullet's state
    (["--heading-goal", "inf"], "--heading-goal 'inf': degrees must be finite")])
def test_user_mistakes_give_one_error_line_and_no_traceback(args, message, tmp_path, one_error_line):
    done = f3l("walk", "--duration", "1", *args, cwd=tmp_path)
    one_error_line(done, message)
    assert done.stdout == ""


@pytest.mark.parametrize("args, said", [(["--duration", "1e9"], ["--duration", "at most 3600"]),
                                        (["--fade", "1e9"], ["--fade", "at most 3600"]),
                                        (["--fade", "3000", "--hold", "3000"], ["--duration", "(3600 s)"])])
def test_an_absurd_walk_duration_is_refused_with_its_bound(args, said, tmp_path, one_error_line):
    done = f3l("walk", *args, "--record", "w.mcap", cwd=tmp_path)  # ran silently for ever
    one_error_line(done, *said)
    assert done.stdout == "" and "walking" not in done.stderr and not (tmp_path / "w.mcap").exists()


def test_a_walk_that_ends_before_its_fade_says_how_far_the_slope_got(tmp_path):
    done = f3l("walk", "--s-frontal", "0.1", "--fade", "50", "--duration", "2", "--json", "w.json", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "warning: the episode ends at 2 s, before the 50 s fade does" in done.stderr and "4%" in done.stderr
    summary = json.loads((tmp_path / "w.json").read_text())
    assert (summary["fade_s"], summary["faded_fraction"]) == (50.0, pytest.approx(0.04))
    whole = f3l("walk", "--fade", "1", "--duration", "2", cwd=tmp_path)
    assert "warning" not in whole.stderr and json.loads(whole.stdout)["faded_fraction"] == 1.0
    flat = f3l("walk", "--duration", "2", cwd=tmp_path)  # nothing fades on flat ground with the defaults
    assert flat.returncode == 0 and "warning" not in flat.stderr
