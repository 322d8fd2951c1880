"""The CLI as a user runs it: their own task and structure in a folder outside the package."""

import csv
import json
import os
import sys
from functools import partial

import pytest
from f3l_process import ENV
from f3l_process import f3l as run_f3l

f3l = partial(run_f3l, timeout=120)  # this module's limit per CLI call, in seconds

TASK = '''
import math
import numpy as np

class Reach:
    """Reach a target that moves with the state; cost 0.05 + squared error."""
    state_space = {"s": (-1.0, 1.0), "w": (0.0, 2.0)}
    parameters = {"a": 0.5, "b": -0.2}

    def __init__(self, scale=1.0):
        self.scale = scale

    def cost(self, state, params):
        s, w = state
        target = np.array([0.5 + math.sin(2.0 * s) * w, -0.2 + 0.6 * s * s])
        return 0.05 + self.scale * float(np.sum((params - target) ** 2))


class Faulty(Reach):
    """Raises for some states, returns NaN, a negative cost or exactly 0 for others."""
    def cost(self, state, params):
        if state[0] > 0.9:
            raise RuntimeError("simulator exploded")
        if state[0] < -0.9:
            return float("nan")
        if -0.85 < state[0] < -0.8:
            return -1.0
        if 0.8 < state[0] < 0.85:
            return 0.0
        return super().cost(state, params)
'''

STRUCTURE = '''
name: reach
seed: 5
task: {performer: "mytask:Reach", options: {scale: 1.0}}
defaults: {lambda: 2.0, kernelStdDev: 0.3, varianceMultiplier: 0.3, minimumVariance: 1e-3,
           agingFactor: 1e-3, rolloutsPerRun: 100, testEvery: 100}
primitives:
  amplitude: {states: [s, w], parameters: [a]}
  bowl: {states: [s], parameters: [b]}
steps:
  "1": {learn: [amplitude, bowl], settings: {samplesToStop: 600}}
'''


@pytest.fixture
def project(tmp_path):
    folder = tmp_path / "my_project"
    folder.mkdir()
    (folder / "mytask.py").write_text(TASK)
    (folder / "reach.yaml").write_text(STRUCTURE)
    elsewhere = tmp_path / "somewhere_else"  # run from another folder: the import must still work
    elsewhere.mkdir()
    return folder, elsewhere


def test_user_task_learns_and_evaluate_shows_it(project):
    folder, cwd = project
    run = f3l("run", folder / "reach.yaml", "--out", cwd / "runs", cwd=cwd, check=True)
    run_dir = run.stdout.strip().splitlines()[-1]
    assert "Traceback" not in run.stderr
    ev = f3l("evaluate", run_dir, "--grid", "s=-1:1:9", "--grid", "w=0:2:5", "--json", cwd / "e.json", cwd=cwd, check=True)
    report = json.loads((cwd / "e.json").read_text())
    assert len(report["cells"]) == 45
    assert set(report["cells"][0]) >= {"state", "cost", "default_cost"}
    assert report["mean_cost"] <= 0.5 * report["default_mean_cost"], report
    folder_out = ev.stdout.strip()
    for name in ("grid.json", "grid.csv", "heatmap.png", "curves.png", "report.html"):
        assert (os.path.getsize(os.path.join(folder_out, name)) > 0)
    with open(os.path.join(folder_out, "grid.csv")) as f:
        assert len(list(csv.reader(f))) == 46
    html = open(os.path.join(folder_out, "report.html")).read()
    assert "data:image/png;base64," in html and "<script src" not in html  # self-contained
    assert "mean cost" in ev.stderr  # the terminal table
    assert report["curves"]["1"][0][0] == 0 and len(report["curves"]["1"]) >= 6
    # grid cells in two worker processes give the same numbers
    f3l("evaluate", run_dir, "--grid", "s=-1:1:9", "--grid", "w=0:2:5", "--workers", 2, "--json", cwd / "e2.json",
        "--out", cwd / "report2", cwd=cwd, check=True)
    assert json.loads((cwd / "e2.json").read_text())["cells"] == report["cells"]


def test_faulty_task_records_failures_and_keeps_learning(project):
    folder, cwd = project
    (folder / "faulty.yaml").write_text(STRUCTURE.replace("mytask:Reach", "mytask:Faulty")
                                        .replace("{learn: [amplitude, bowl],", "{learn: [amplitude, bowl], ranges: {s: [-1, 1]},"))
    run = f3l("run", folder / "faulty.yaml", "--run-dir", cwd / "run", "--set", "defaults.maxFailedRollouts=1000", cwd=cwd,
              check=True)
    info = json.loads(f3l("inspect", cwd / "run", "--json", cwd=cwd, check=True).stdout)
    step = info["steps"]["1"]
    assert step["failed"] > 0 and step["status"] == "COMPLETED"
    from f3l_cli.recording.mcap_io import read_messages
    failed = [m for _, _, m in read_messages(cwd / "run" / "recording.mcap", ["/f3l/rollout"]) if m["status"] == "failed"]
    assert len(failed) == step["failed"]
    assert {m["error"].split(";")[0].split(":")[0] for m in failed} == {
        "task raised RuntimeError", "task returned a non-finite cost (nan)", "task returned a negative cost (-1.0)",
        "task returned a cost of 0"}
    assert all(m["cost"] is None for m in failed if "cost of 0" not in m["error"])
    assert all(m["cost"] == 0.0 for m in failed if "cost of 0" in m["error"])
    assert "Traceback" not in run.stderr
    # too many failures stop the run with a message, keeping the checkpoint
    bad = f3l("run", folder / "faulty.yaml", "--run-dir", cwd / "run2", "--set", "defaults.maxFailedRollouts=3", cwd=cwd,
              check=False)
    assert bad.returncode == 1 and "maxFailedRollouts=3" in bad.stderr and "Traceback" not in bad.stderr
    assert json.loads((cwd / "run2" / "run.json").read_text())["status"] == "FAILED"


BROKEN = [
    (("samplesToStop: 600", "samplesToStop: 600, lambdaa: 1"), "steps.1.settings.lambdaa: unknown setting"),
    (("mytask:Reach", "mytask:Nope"), "has no 'Nope'"),
    (("mytask:Reach", "nosuchmodule:Reach"), "cannot import 'nosuchmodule'"),
    (("{scale: 1.0}", "{scael: 1.0}"), "options ['scael'] refused"),
    (("parameters: [b]", "parameters: [c]"), "primitives.bowl.parameters[0]: unknown parameter 'c'"),
    (('"1": {learn', '"1": {after: ["1"], learn'), "cannot come after itself"),
    (("samplesToStop: 600", "samplesToStop: 600.5"), "steps.1.settings.samplesToStop"),
    (("kernelStdDev: 0.3", "kernelStdDev: -0.3"), "defaults.kernelStdDev"),
    (("{learn: [amplitude, bowl],", "{learn: [amplitude, bowl], ranges: {w: [0, 3]},"), "outside the task's range"),
    (("seed: 5", "seed: 5\nseed: 6"), "duplicate key"),
    (("name: reach", "name: [reach"), "not valid YAML"),
]


@pytest.mark.parametrize("edit,fragment", BROKEN)
def test_broken_structures_are_refused_with_what_to_fix(project, edit, fragment, monkeypatch):
    """What the compiler says (in this process); the command line's side of it is the test below."""
    from f3l_cli.errors import F3lError
    from f3l_cli.f3l.compiler import compile_file
    folder, _ = project
    monkeypatch.delitem(sys.modules, "mytask", raising=False)  # this test's copy of the user module
    (folder / "broken.yaml").write_text(STRUCTURE.replace(*edit))
    with pytest.raises(F3lError) as refused:
        compile_file(folder / "broken.yaml")
    assert fragment in str(refused.value)
    monkeypatch.delitem(sys.modules, "mytask", raising=False)


@pytest.mark.parametrize("edit,fragment", [BROKEN[0], BROKEN[2], BROKEN[-1]])  # a setting, a task module, YAML
def test_broken_structures_are_refused_without_traceback(project, edit, fragment):
    folder, cwd = project
    (folder / "broken.yaml").write_text(STRUCTURE.replace(*edit))
    for extra in ([], ["--out", cwd / "runs"]):
        command = "run" if extra else "validate"
        proc = f3l(command, folder / "broken.yaml", *extra, cwd=cwd, check=False)
        assert proc.returncode != 0 and fragment in proc.stderr, proc.stderr
        assert "Traceback" not in proc.stderr and proc.stderr.startswith("error: ")
    assert not (cwd / "runs").exists()  # nothing half-created


def test_graph_and_validate_outputs(project):
    folder, cwd = project
    assert "ok (1 steps" in f3l("validate", folder / "reach.yaml", cwd=cwd, check=True).stdout
    mermaid = f3l("graph", folder / "reach.yaml", "--format", "mermaid", cwd=cwd, check=True).stdout
    assert mermaid.startswith("flowchart TD") and "mutual learn amplitude + bowl" in mermaid
    resolved = json.loads(f3l("validate", folder / "reach.yaml", "--resolved", cwd=cwd, check=True).stdout)
    assert resolved["steps"]["1"]["learn"]["bowl"]["settings"]["lambda"] == 2.0


SLIPPERY = '''
import numpy as np
from mytask import Reach
from f3l_cli.tasks.reporting import Cost, Event, Reporting

class Slippery(Reach):
    """Reach with a summary: the hand slips where the error is large; the effort is another cost."""
    reporting = Reporting(events=(Event("slipped", noun="slip", mark="S"),), costs=(Cost("effort", name="effort"),),
                          tolerance=0.01)

    def summary(self, state, params):
        cost = self.cost(state, params)
        return {"cost": cost, "slipped": cost > 0.3, "effort": 0.1 + float(np.sum(np.asarray(params) ** 2))}
'''


def test_a_user_tasks_reporting_names_its_reports_fields_and_judges_by_its_tolerance(project):
    """What a task declares, its reports show, under its names: no robot's falls anywhere."""
    folder, cwd = project
    (folder / "slippery.py").write_text(SLIPPERY)
    (folder / "slippery.yaml").write_text(STRUCTURE.replace("mytask:Reach", "slippery:Slippery")
                                          .replace("samplesToStop: 600", "samplesToStop: 100"))
    run = f3l("run", folder / "slippery.yaml", "--run-dir", cwd / "run", cwd=cwd, check=True).stdout.strip().splitlines()[-1]
    ev = f3l("evaluate", run, "--grid", "s=-1:1:5", "--grid", "w=0:2:3", "--json", cwd / "e.json", cwd=cwd, check=True)
    report = json.loads((cwd / "e.json").read_text())
    cells = report["cells"]
    assert report["tolerance"] == 0.01
    assert report["cells_worse"] == sum(c["cost"] > c["default_cost"] + 0.01 for c in cells)
    assert report["slips"] == sum(c["slipped"] for c in cells) and report["default_slips"] > 0
    assert report["effort_cells_better"] == sum(c["effort"] < c["default_effort"] - 0.01 for c in cells)
    assert report["mean_effort"] > 0 and not any("fall" in key or "thesis" in key for key in report)
    with open(os.path.join(ev.stdout.strip(), "grid.csv")) as f:
        assert next(csv.reader(f))[-4:] == ["slipped", "default_slipped", "effort", "default_effort"]
    assert f"slips {report['slips']} vs {report['default_slips']} (S)" in " ".join(ev.stderr.split())
    held = f3l("evaluate", run, "--random", 8, "--json", cwd / "r.json", cwd=cwd, check=True)
    stats = json.loads((cwd / "r.json").read_text())["held_out"]
    assert {"slip_rate", "slip_rate_95", "states_with_a_slip", "default_slip_rate", "slip_ratio"} <= set(stats)
    assert "slip rate" in " ".join(held.stderr.split())


GLOBAL_NOISE = '''
import numpy as np
from mytask import Reach

class GlobalNoise(Reach):
    """Noise from numpy's global generator, which no seed of the run controls."""
    def cost(self, state, params):
        return super().cost(state, params) + 0.01 * np.random.rand()
'''


def test_a_task_drawing_from_numpys_global_generator_is_warned_about_once(project):
    """It ran to COMPLETED without a word, and no two runs agree."""
    folder, cwd = project
    (folder / "noisy.py").write_text(GLOBAL_NOISE)
    (folder / "noisy.yaml").write_text(STRUCTURE.replace("mytask:Reach", "noisy:GlobalNoise"))
    short = ["--set", "steps.1.settings.samplesToStop=50"]
    noisy = f3l("run", folder / "noisy.yaml", "--run-dir", cwd / "noisy", *short, cwd=cwd, check=True)
    assert noisy.stderr.count("warning: the task draws from numpy's global random state") == 1, noisy.stderr
    assert "give cost() a keyword rng" in (cwd / "noisy" / "console.log").read_text()
    quiet = f3l("run", folder / "reach.yaml", "--run-dir", cwd / "quiet", *short, cwd=cwd, check=True)
    assert "global random state" not in quiet.stderr


CRASHY = '''
import os
from mytask import Reach

class Crashy(Reach):
    """Kills its worker process on the first rollout it sees (a simulator segfault)."""
    def cost(self, state, params):
        marker = os.environ["CRASH_MARKER"]
        if not os.path.exists(marker):
            open(marker, "w").close()
            os._exit(11)
        return super().cost(state, params)
'''


def test_a_worker_that_dies_is_replaced_and_its_rollout_retried(project):
    folder, cwd = project
    (folder / "crashy.py").write_text(CRASHY)
    (folder / "crashy.yaml").write_text(STRUCTURE.replace("mytask:Reach", "crashy:Crashy")
                                        .replace("samplesToStop: 600", "samplesToStop: 100, batchSize: 2"))
    env = {**ENV, "CRASH_MARKER": str(cwd / "crashed")}
    proc = f3l("run", folder / "crashy.yaml", "--run-dir", cwd / "run", "--workers", "2", env=env, cwd=cwd)
    assert proc.returncode == 0, proc.stderr
    assert (cwd / "crashed").exists()  # it did crash once
    info = json.loads(f3l("inspect", cwd / "run", "--json", cwd=cwd, check=True).stdout)
    assert info["steps"]["1"]["failed"] == 0  # and the rollout was retried, not lost
    serial = f3l("run", folder / "crashy.yaml", "--run-dir", cwd / "serial", env=env, cwd=cwd)
    assert serial.returncode == 0, serial.stderr
    serial_info = json.loads(f3l("inspect", cwd / "serial", "--json", cwd=cwd, check=True).stdout)
    assert serial_info["primitives"] == info["primitives"]


def test_user_modules_are_found_in_the_working_directory_too(tmp_path):
    (tmp_path / "mytask.py").write_text(TASK)
    (tmp_path / "structures").mkdir()
    (tmp_path / "structures" / "reach.yaml").write_text(STRUCTURE.replace("samplesToStop: 600", "samplesToStop: 50"))
    proc = f3l("run", "structures/reach.yaml", "--run-dir", "run", cwd=tmp_path, check=True)
    assert proc.stdout.strip().endswith("run")
    assert json.loads(f3l("inspect", "run", "--json", cwd=tmp_path, check=True).stdout)["status"] == "COMPLETED"
