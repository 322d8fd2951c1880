"""What a user meets at the edges of a run (issue 11), as they meet it: `f3l` subprocesses on
real run directories that lost part of their recording, have a damaged checkpoint, get two
Ctrl-Cs, run off a terminal, fail in a user task, or are listed side by side."""

import io
import json
import os
import shutil
import signal
import subprocess
import time
from functools import partial
from pathlib import Path
from types import SimpleNamespace

import pytest
from f3l_process import ENV, F3L
from f3l_process import f3l as run_f3l

from f3l_cli.recording.mcap_io import read_messages

f3l = partial(run_f3l, timeout=120)  # this module's limit per CLI call, in seconds

HERE = Path(__file__).parent
STRUCTURE = HERE / "structure_small.yaml"
QUICK = ["--set", "defaults.samplesToStop=40", "--set", "steps.6.settings.samplesToStop=20"]


def inspect(run_dir) -> dict:
    proc = f3l("inspect", run_dir, "--json")
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("done") / "run"
    proc = f3l("run", STRUCTURE, "--run-dir", run_dir, *QUICK)
    assert proc.returncode == 0, proc.stderr
    return run_dir


def interrupted_copy(finished, tmp_path, redo="6"):
    """The finished run as an interrupted one that still has step `redo` to do."""
    run_dir = tmp_path / "run"
    shutil.copytree(finished, run_dir)
    info = json.loads((run_dir / "run.json").read_text())
    info["status"] = "INTERRUPTED"
    (run_dir / "run.json").write_text(json.dumps(info))
    shutil.rmtree(run_dir / "steps" / redo)
    return run_dir


def cut(path: Path, fraction: float) -> None:
    os.truncate(path, int(path.stat().st_size * fraction))


# -- 1. evaluation grids: bounded, each state once, one point means one value ---------------------
GRIDS = [
    (["s_frontal=-0.1:0.1:100000000"], "at most 40000"),
    (["s_frontal=-0.1:0.1:300", "s_lateral=-0.1:0.1:300"], "300 x 300 cells = 90000"),
    (["s_frontal=0:0.1:2", "s_frontal=0:0.1:3"], "s_frontal is given twice"),
    (["s_frontal=-0.1:0.1:1"], "N=1 is a single point, but LO and HI differ")]


@pytest.mark.parametrize("grid, message", GRIDS)
def test_an_evaluation_grid_that_cannot_be_meant_is_refused_at_once(finished, grid, message):
    from f3l_cli.errors import StructureError
    from f3l_cli.reports.evaluate import evaluate
    with pytest.raises(StructureError, match=message):
        evaluate(finished, grid=grid, show=False)
    assert not (finished / "reports").exists()


def test_a_refused_grid_is_one_error_line_from_the_command(finished, one_error_line):
    grid, message = GRIDS[1]
    proc = f3l("evaluate", finished, *[a for g in grid for a in ("--grid", g)])
    assert proc.returncode == 2
    one_error_line(proc, message)
    assert not (finished / "reports").exists()


# -- 2. a recording that lost rollouts is not reported complete ------------------------------------
@pytest.mark.parametrize("damage", ["truncate", pytest.param("delete", marks=pytest.mark.thorough)])
def test_a_recording_that_lost_rollouts_before_a_resume_says_so(finished, tmp_path, damage):
    run_dir = interrupted_copy(finished, tmp_path)
    told = sum(s["rollouts"] for s in inspect(finished)["steps"].values() if s["kind"] == "learn")
    if damage == "truncate":
        cut(run_dir / "recording.mcap", 0.5)
    else:
        (run_dir / "recording.mcap").unlink()
    proc = f3l("resume", run_dir)
    assert proc.returncode == 0, proc.stderr
    assert "warning: recording.mcap lacks" in proc.stderr
    info = inspect(run_dir)
    held = sum(1 for _ in read_messages(run_dir / "recording.mcap", "/f3l/rollout"))
    rec = info["recording"]
    assert rec["complete"] is True and rec["rollouts_told"] == told  # an indexed file again ...
    assert rec["rollouts_missing"] == told - held > 0  # ... that holds fewer rollouts, and says so
    text = f3l("inspect", run_dir).stdout
    assert f"recording INCOMPLETE: holds {held} of the {told} rollouts" in text
    assert json.loads((run_dir / "run.json").read_text())["recording_lost"]


def test_a_whole_recording_says_it_holds_every_rollout(finished):
    assert "recording holds all" in f3l("inspect", finished).stdout
    assert inspect(finished)["recording"]["rollouts_missing"] == 0


# -- 3. damaged checkpoints and results: named, with what to do ------------------------------------
def test_a_damaged_checkpoint_is_named_with_what_to_do(finished, tmp_path, one_error_line):
    run_dir = interrupted_copy(finished, tmp_path, redo="3")
    (run_dir / "steps" / "3").mkdir()  # step 3 in progress: its checkpoint, torn
    shutil.copy(finished / "steps" / "3" / "checkpoint.npz", run_dir / "steps" / "3" / "checkpoint.npz")
    for later in ("4", "5", "6"):
        shutil.rmtree(run_dir / "steps" / later)
    cut(run_dir / "steps" / "3" / "checkpoint.npz", 0.5)
    shown = f3l("inspect", run_dir)
    assert shown.returncode == 0 and "Traceback" not in shown.stderr
    assert "DAMAGED" in shown.stdout and "delete it" in shown.stdout
    one_error_line(f3l("resume", run_dir), "checkpoint.npz: damaged", "delete it")
    (run_dir / "steps" / "3" / "checkpoint.npz").unlink()  # as the message says
    proc = f3l("resume", run_dir)
    assert proc.returncode == 0, proc.stderr
    assert inspect(run_dir)["primitives"] == inspect(finished)["primitives"]


def test_a_result_that_lost_its_step_json_is_redone(finished, tmp_path):
    run_dir = interrupted_copy(finished, tmp_path)
    (run_dir / "steps" / "2" / "result" / "step.json").unlink()
    assert "has no step.json" in f3l("inspect", run_dir).stdout
    proc = f3l("resume", run_dir)
    assert proc.returncode == 0, proc.stderr
    assert inspect(run_dir)["primitives"] == inspect(finished)["primitives"]


def test_a_damaged_result_is_named_by_evaluate_and_inspect(finished, tmp_path, one_error_line):
    run_dir = tmp_path / "run"
    shutil.copytree(finished, run_dir)
    cut(run_dir / "steps" / "1" / "result" / "frontal.npz", 0.5)
    assert "DAMAGED" in f3l("inspect", run_dir).stdout
    one_error_line(f3l("evaluate", run_dir, "--grid", "s_frontal=0:0.1:2", "--grid", "s_lateral=0:0:1"),
                   "frontal.npz: damaged", "redoes step 1")


def test_an_edited_run_json_is_named_not_the_package(finished, tmp_path, one_error_line):
    run_dir = interrupted_copy(finished, tmp_path)
    info = json.loads((run_dir / "run.json").read_text())
    (run_dir / "run.json").write_text(json.dumps({**info, "seed": 8}))
    one_error_line(f3l("resume", run_dir), "run.json: seed 8", "run.json was edited")
    # the overrides in run.json are provenance: the run follows its plan.json, as it began
    (run_dir / "run.json").write_text(json.dumps({**info, "overrides": ["defaults.samplesToStop=41"]}))
    proc = f3l("resume", run_dir)
    assert proc.returncode == 0, proc.stderr
    assert inspect(run_dir)["primitives"] == inspect(finished)["primitives"]


def test_a_result_copied_from_another_step_or_run_is_refused_before_anything_runs(finished, tmp_path,
                                                                                  one_error_line):
    """Each stored unit names its step and run, and step.json keeps each primitive's SHA-256:
    a copy from elsewhere is named by inspect, and resume, export and evaluate refuse it."""
    run_dir = tmp_path / "run"
    shutil.copytree(finished, run_dir)
    result = run_dir / "steps" / "2" / "result"
    shutil.copy(finished / "steps" / "1" / "result" / "frontal.npz", result / "lateral.npz")
    shown = inspect(run_dir)["steps"]["2"]
    assert shown["status"] == "DAMAGED" and "lateral.npz is not the primitive step 2 wrote" in shown["problem"]
    for proc in (f3l("resume", run_dir), f3l("export", run_dir, "-o", tmp_path / "p.npz"),
                 f3l("evaluate", run_dir, "--grid", "s_frontal=0:0.1:2", "--grid", "s_lateral=0:0:1")):
        one_error_line(proc, "lateral.npz is not the primitive step 2 wrote", "redoes step 2")
    assert not (tmp_path / "p.npz").exists()
    # a whole result of the same step, from another run with its own step.json
    other = tmp_path / "other"
    assert f3l("run", STRUCTURE, "--run-dir", other, *QUICK, "--seed", "8").returncode == 0
    shutil.rmtree(result)
    shutil.copytree(other / "steps" / "2" / "result", result)
    one_error_line(f3l("resume", run_dir), "step.json is step 2 of another run", "delete it")
    # a checkpoint of another step
    run_dir = interrupted_copy(finished, tmp_path / "ck", redo="6")
    (run_dir / "steps" / "6").mkdir()
    shutil.copy(finished / "steps" / "3" / "checkpoint.npz", run_dir / "steps" / "6" / "checkpoint.npz")
    one_error_line(f3l("resume", run_dir), "checkpoint.npz is step 3's, not step 6's of this run")


# -- 5. a second Ctrl-C: stopped at once, and INTERRUPTED ------------------------------------------
def test_a_second_ctrl_c_stops_at_once_and_leaves_the_run_resumable(tmp_path, one_error_line):
    run_dir = tmp_path / "run"
    slow = ["--set", "task.options.busy_ms=400", "--set", "defaults.checkpointEvery=2", *QUICK]
    proc = subprocess.Popen([*F3L, "run", str(STRUCTURE), "--run-dir", str(run_dir), *slow],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
    end = time.time() + 120
    while not any((run_dir / "steps").glob("*/checkpoint.npz")) and time.time() < end and proc.poll() is None:
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    time.sleep(0.1)  # inside the 0.4 s rollout: the first Ctrl-C waits for it, the second does not
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    done = SimpleNamespace(returncode=proc.returncode, stderr=err)
    assert done.returncode == 130
    one_error_line(done, "f3l resume")
    assert "Ctrl-C again stops at once" in err
    info = json.loads((run_dir / "run.json").read_text())
    assert info["status"] == "INTERRUPTED" and "KeyboardInterrupt" not in str(info["error"])
    assert "INTERRUPTED" in (run_dir / "console.log").read_text()
    # resumable: its checkpoints stand (resuming it to the end at 0.4 s a rollout would take a minute;
    # resumes after a Ctrl-C: test_runs_resume.py)
    assert inspect(run_dir)["status"] == "INTERRUPTED" and any((run_dir / "steps").glob("*/checkpoint.npz"))


# -- 6. progress off a terminal, and at 80 columns -------------------------------------------------
def test_off_a_terminal_each_running_step_reports_while_it_runs(tmp_path):
    run_dir = tmp_path / "run"
    env = {**ENV, "F3L_PROGRESS_EVERY": "0.2"}
    proc = f3l("run", STRUCTURE, "--run-dir", run_dir, *QUICK, "--set", "task.options.busy_ms=10", env=env)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.splitlines()
    done = lines.index(next(line for line in lines if line.startswith("step 1 done")))
    assert any(line.startswith("step 1 frontal: ") and "/40 samples" in line for line in lines[:done])
    assert any(line.startswith("run: ") and "to go, ETA" in line for line in lines)
    log = (run_dir / "console.log").read_text()
    assert "step 1 frontal: " in log and "step 1 done" in log and "COMPLETED" in log


def test_evaluate_reports_its_episodes_as_they_finish_off_a_terminal(finished, tmp_path):
    env = {**ENV, "F3L_PROGRESS_EVERY": "0.01"}
    proc = f3l("evaluate", finished, "--grid", "s_frontal=-0.1:0.1:3", "--grid", "s_lateral=0:0:1",
               "--option", "busy_ms=30", "--out", tmp_path / "report", env=env)
    assert proc.returncode == 0, proc.stderr
    seen = [line for line in proc.stderr.splitlines() if line.startswith("evaluate: ")]
    assert seen and all("/6 episodes in" in line and "ETA" in line for line in seen)
    assert seen[0].split()[1] != "6/6"  # while it runs, not only at the end


def test_the_bar_keeps_its_numbers_whole_at_80_columns():
    from rich.console import Console

    from f3l_cli.runs.progress import StepProgress
    buf = io.StringIO()
    console = Console(file=buf, width=80, force_terminal=True, color_system=None)
    bar = StepProgress(enabled=True, console=console)
    step = SimpleNamespace(id="5.1", learn=[SimpleNamespace(primitive="omniA"), SimpleNamespace(primitive="frontalB")],
                           settings=SimpleNamespace(samplesToStop=3200))
    run = SimpleNamespace(new_samples=1234, rollouts=40321, rejected=1200, failed=17, step=step,
                          settings=step.settings, curve=[])
    bar.add(step, run)
    bar.update(run, SimpleNamespace(recent=[0.3123, 0.5]))
    bar.overall(40321, 81234.0)
    console.print(bar._bar.get_renderable())
    row, run_line = buf.getvalue().splitlines()[:2]
    assert len(row) <= 80
    for field in ("1234/3200", "40321r", "c 0.406", "rej 1200", "fail 17"):
        assert field in row, row
    assert run_line.startswith("run: 40321 rollouts") and "~81234 to go" in run_line


# -- 10. a failing task's traceback, overrides in inspect, runs side by side -----------------------
FAULTY = '''
class Breaks:
    state_space = {"s": (-1.0, 1.0)}
    parameters = {"g": 0.0}
    def cost(self, state, params):
        return simulate(state)

def simulate(state):
    raise RuntimeError("the simulator diverged at s=%.2f" % state[0])
'''


def test_a_failing_tasks_traceback_is_kept(tmp_path, one_error_line):
    (tmp_path / "breaks.py").write_text(FAULTY)
    (tmp_path / "s.yaml").write_text('task: {performer: "breaks:Breaks"}\nprimitives: {p: {states: [s], '
                                     'parameters: [g]}}\ndefaults: {maxFailedRollouts: 2}\nsteps: {"1": {learn: [p]}}\n')
    proc = f3l("run", "s.yaml", "--run-dir", "run", cwd=tmp_path)
    assert proc.returncode == 1
    one_error_line(proc, "3 rollouts failed", "traceback is in run/console.log")
    log = (tmp_path / "run" / "console.log").read_text()
    assert "Traceback (most recent call last)" in log and "in simulate" in log and "diverged" in log
    rollouts = [m for _, _, m in read_messages(tmp_path / "run" / "recording.mcap", "/f3l/rollout")]
    assert len(rollouts) == 3 and all("in simulate" in m["traceback"] for m in rollouts)


def test_reading_an_unfinished_runs_policy_says_what_holds_it_back(tmp_path, one_error_line):
    """Both said "pending, resume first": a resume of the running run is refused as busy, and one
    of the FAILED run fails again unless its cause is fixed."""
    (tmp_path / "breaks.py").write_text(FAULTY)
    (tmp_path / "s.yaml").write_text('task: {performer: "breaks:Breaks"}\nprimitives: {p: {states: [s], '
                                     'parameters: [g]}}\ndefaults: {maxFailedRollouts: 2}\nsteps: {"1": {learn: [p]}}\n')
    assert f3l("run", "s.yaml", "--run-dir", "failed", cwd=tmp_path).returncode == 1
    running = subprocess.Popen([*F3L, "run", str(STRUCTURE), "--run-dir", str(tmp_path / "running"),
                                "--set", "task.options.busy_ms=400", *QUICK],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV)
    try:
        end = time.time() + 120
        while not (tmp_path / "running" / "run.json").exists() and time.time() < end:
            time.sleep(0.05)
        for run, said in (("failed", ["the run FAILED: step 1: 3 rollouts failed", "fix that, then `f3l resume failed`"]),
                          ("running", [f"the run is still running (pid {running.pid})", "wait for it"])):
            for command in (["evaluate", run], ["export", run, "-o", "p.npz"], ["policy", "show", run]):
                line = one_error_line(f3l(*command, cwd=tmp_path), *said)
                assert "resume` first" not in line
    finally:
        running.send_signal(signal.SIGINT)
        running.wait(timeout=60)
    assert not (tmp_path / "p.npz").exists()


def test_inspect_shows_the_overrides_and_runs_lists_runs_side_by_side(finished, tmp_path):
    shown = f3l("inspect", finished).stdout
    assert "overrides: defaults.samplesToStop=40 steps.6.settings.samplesToStop=20" in shown
    folder = tmp_path / "runs"
    shutil.copytree(finished, folder / "a")
    shutil.copytree(finished, folder / "b")
    shutil.rmtree(folder / "b" / "steps" / "6")
    (folder / "c").mkdir()
    (folder / "c" / "run.json").write_text("{ torn")
    proc = f3l("runs", folder, "--json")
    assert proc.returncode == 0, proc.stderr
    rows = {Path(r["run_dir"]).name: r for r in json.loads(proc.stdout)}
    assert rows["a"]["status"] == "COMPLETED" and rows["a"]["steps_completed"] == rows["a"]["steps"] == 6
    assert rows["b"]["steps_completed"] == 5 and rows["b"]["rollouts"] < rows["a"]["rollouts"]
    assert rows["a"]["overrides"] == QUICK[1::2] and rows["a"]["test_cost"]["step"] == "6"
    assert rows["c"]["status"] == "DAMAGED" and "damaged" in rows["c"]["problem"]
    text = f3l("runs", folder).stdout.splitlines()
    assert text[0].split()[:4] == ["run", "status", "steps", "rollouts"]
    assert any(line.startswith("a ") and "6/6" in line and "defaults.samplesToStop=40" in line for line in text)


# -- 8. reports: one folder per evaluation, units and context, never half written -----------------
GRID = ["--grid", "s_frontal=-0.1:0.1:3", "--grid", "s_lateral=0.05:0.05:1"]


def test_a_second_evaluation_keeps_the_first_and_reports_carry_units_and_context(finished, tmp_path):
    run_dir = tmp_path / "run"
    shutil.copytree(finished, run_dir)
    first = f3l("evaluate", run_dir, *GRID)
    assert first.returncode == 0, first.stderr
    kept = (run_dir / "reports" / "final" / "grid.json").read_bytes()
    second = f3l("evaluate", run_dir, "--grid", "s_frontal=0:0.1:2", "--grid", "s_lateral=0:0:1")
    assert second.returncode == 0, second.stderr
    assert second.stdout.strip() == str(run_dir / "reports" / "final-2")
    assert (run_dir / "reports" / "final" / "grid.json").read_bytes() == kept
    report = json.loads((run_dir / "reports" / "final-2" / "grid.json").read_text())
    assert report["units"] == {"s_frontal": "rad", "s_lateral": "rad"}
    page = (run_dir / "reports" / "final-2" / "report.html").read_text()
    for shown in ("s_frontal (rad)", "small", "defaults.samplesToStop=40", report["evaluated"]):
        assert shown in page


def test_a_full_disk_leaves_the_earlier_report_whole_and_no_torn_one(finished, tmp_path, one_error_line):
    import resource
    run_dir = tmp_path / "run"
    shutil.copytree(finished, run_dir)
    assert f3l("evaluate", run_dir, *GRID).returncode == 0
    folder = run_dir / "reports" / "final"
    before = {p.name: p.read_bytes() for p in folder.iterdir()}

    def small_files():  # files may grow to 20 kB: the plots cannot be written, as on a full disk
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (20_000, 20_000))
    proc = subprocess.run([*F3L, "evaluate", str(run_dir), *GRID, "--out", str(folder)], capture_output=True,
                          text=True, env=ENV, timeout=120, preexec_fn=small_files)
    one_error_line(proc, "File too large")
    assert {p.name: p.read_bytes() for p in folder.iterdir()} == before
    assert sorted(p.name for p in folder.parent.iterdir()) == ["final"]


def test_learning_curves_continue_a_step_only_from_the_steps_it_comes_after(finished):
    from f3l_cli.reports.plots import curve_panels
    resolved = json.loads((finished / "resolved.json").read_text())
    after = {sid: s["after"] for sid, s in resolved["steps"].items()}
    curves = {sid: inspect(finished)["steps"][sid]["curve"] for sid in ("1", "2", "3", "6")}
    ranges = {"1": [[-0.18, 0.18], [0, 0]], "2": [[0, 0], [-0.18, 0.18]], "3": [[-0.2, 0.2]] * 2,
              "6": [[-0.2, 0.2]] * 2}
    panels = curve_panels(curves, ranges, after)
    end_of_3 = curves["3"][-1][0]
    assert panels == [[("1", 0)], [("2", 0)], [("3", 0), ("6", end_of_3)]]  # 6 continues 3 (via 4 and 5)
    independent = curve_panels(curves, {sid: [[-0.2, 0.2]] * 2 for sid in curves}, after)
    assert independent == [[("1", 0), ("2", 0), ("3", max(curves["1"][-1][0], curves["2"][-1][0])),
                            ("6", max(curves["1"][-1][0], curves["2"][-1][0]) + end_of_3)]]


# -- issue 26: a run.json that is JSON but not an object, outputs over a run's files ----------------
def test_a_run_json_that_is_not_an_object_is_named_damaged_and_runs_lists_the_others(finished, tmp_path,
                                                                                    one_error_line):
    folder = tmp_path / "runs"
    shutil.copytree(finished, folder / "a")
    shutil.copytree(finished, folder / "b")
    (folder / "b" / "run.json").write_text("[]\n")  # AttributeError in resume, inspect and the whole listing
    for command in ("resume", "inspect"):
        one_error_line(f3l(command, folder / "b"), "b/run.json: damaged", "list where an object")
    proc = f3l("runs", folder, "--json")
    assert proc.returncode == 0, proc.stderr
    rows = {Path(r["run_dir"]).name: r for r in json.loads(proc.stdout)}
    assert rows["a"]["status"] == "COMPLETED"
    assert rows["b"]["status"] == "DAMAGED" and "run.json: damaged" in rows["b"]["problem"]
    assert (folder / "b" / "run.json").read_text() == "[]\n"


@pytest.mark.parametrize("command, flag, target", [
    (["export", "{run}"], "-o", "{run}/recording.mcap"),  # replaced the recording, exit 0
    (["evaluate", "{run}", *GRID], "--json", "{run}/run.json"),  # replaced run.json, exit 0
    (["evaluate", "{run}", *GRID], "--json", "{run}/steps/1/result/step.json"),
    (["walk", "--duration", "1"], "--record", "{run}/recording.mcap")])
def test_an_output_over_a_file_of_the_run_directory_is_refused(command, flag, target, finished, tmp_path,
                                                               one_error_line):
    run_dir = tmp_path / "run"
    shutil.copytree(finished, run_dir)
    before = {p: p.read_bytes() for p in run_dir.rglob("*") if p.is_file() and p.name != "lock"}
    target = target.format(run=run_dir)
    done = f3l(*[a.format(run=run_dir) for a in command], flag, target)
    one_error_line(done, f"{flag} {target}", f"would replace a file of the run directory {run_dir}")
    assert {p: p.read_bytes() for p in run_dir.rglob("*") if p.is_file() and p.name != "lock"} == before
    assert f3l("export", run_dir, "-o", run_dir / "policy.npz").returncode == 0  # a new file there is fine
