"""The command line at its edges (issue 11), as a user meets it: `f3l` subprocesses given
mistaken options, outputs that cannot be written, tasks that return something that is not a
cost, and the conveniences (`--version`, completion, plain help)."""

import subprocess
from pathlib import Path

import pytest
from f3l_process import ENV, f3l

HERE = Path(__file__).parent
STRUCTURE = HERE.parent / "runs" / "structure_small.yaml"


# -- 4. `f3l walk` checks every output before it simulates ----------------------------------------
@pytest.mark.parametrize("flag", ["--json", "--plot", "--record"])
def test_walk_refuses_an_output_it_cannot_write_before_walking(flag, tmp_path, one_error_line):
    name = {"--json": "x.json", "--plot": "x.png", "--record": "x.mcap"}[flag]
    (tmp_path / "a_file").write_text("")
    (tmp_path / name).mkdir()
    inside_a_file = f3l("walk", "--duration", "1", flag, f"a_file/{name}", cwd=tmp_path)
    one_error_line(inside_a_file, flag, "a_file is not a folder")
    a_folder = f3l("walk", "--duration", "1", flag, name, cwd=tmp_path)
    one_error_line(a_folder, flag, "is a folder; name a file")
    for done in (inside_a_file, a_folder):
        assert "walking" not in done.stderr and done.stdout == ""  # refused before the episode
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["a_file", name])


def test_walk_refuses_two_outputs_in_one_file(tmp_path, one_error_line):
    one_error_line(f3l("walk", "--duration", "1", "--json", "w.json", "--record", "w.json", cwd=tmp_path),
                   "must name different files")


def test_walk_gui_without_a_display_says_so(tmp_path, one_error_line):
    env = {k: v for k, v in ENV.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    done = f3l("walk", "--gui", "--duration", "1", cwd=tmp_path, env=env)
    assert done.returncode == 2
    one_error_line(done, "--gui needs a display", "--record")


FLAT = '''
class Flat:
    state_space = {"s": (-1.0, 1.0)}
    parameters = {"g": 0.0}
    def cost(self, state, params):
        return 0.5 + float(params[0]) ** 2
'''
FLAT_STRUCTURE = '''
task: {performer: "flat:Flat"}
defaults: {rolloutsPerRun: 20, testEvery: 20}
primitives: {p: {states: [s], parameters: [g]}}
steps: {"1": {learn: [p], settings: {samplesToStop: 20}}}
'''


@pytest.fixture(scope="module")
def flat_run(tmp_path_factory):
    """A finished run of a task that costs nothing to call, for the commands that read one."""
    folder = tmp_path_factory.mktemp("flat")
    (folder / "flat.py").write_text(FLAT)
    (folder / "flat.yaml").write_text(FLAT_STRUCTURE)
    assert f3l("run", "flat.yaml", "--run-dir", "run", cwd=folder).returncode == 0
    return folder / "run"


@pytest.mark.parametrize("command, flag", [(["evaluate", "RUN"], "--json"), (["evaluate", "RUN"], "--out"),
                                           (["export", "RUN"], "-o"), (["bench", "crkr"], "--json"),
                                           (["bench", "crkr"], "--plots")])
def test_every_output_is_checked_before_the_work_naming_the_users_path(command, flag, flat_run, tmp_path,
                                                                       one_error_line):
    """They failed after the work, naming a `.tmp` path the user never gave."""
    (tmp_path / "a_file").write_text("")
    (tmp_path / "a_folder").mkdir()
    args = [str(flat_run) if a == "RUN" else a for a in command]
    if command[0] == "bench":
        args += ["--rollouts", "60", "--split", "60"]
    wrong = ("a_file", "is a file; name a folder") if flag in ("--out", "--plots") else \
        ("a_folder", "is a folder; name a file")
    for target, said in (wrong, ("a_file/x", "folder a_file is not a folder")):
        done = f3l(*args, flag, target, cwd=tmp_path)
        line = one_error_line(done, f"{flag} {target}: {said}")
        assert ".tmp" not in line and done.stdout == "" and "mean cost" not in done.stderr  # before the work
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file", "a_folder"]


# -- 9. messages that name the right culprit -------------------------------------------------------
def test_setting_a_key_of_a_step_the_file_lacks_is_refused_naming_the_option(one_error_line):
    line = one_error_line(f3l("validate", STRUCTURE, "--set", "steps.9.settings.samplesToStop=3"),
                          "--set steps.9.settings.samplesToStop=3", "no step '9'", "steps: 1, 2, 3, 4, 5, 6")
    assert ".yaml:" not in line  # not the file's line 8


def test_a_bad_seed_is_blamed_on_the_option_not_the_yaml(tmp_path, one_error_line):
    line = one_error_line(f3l("run", STRUCTURE, "--seed", "-1", "--run-dir", tmp_path / "run"),
                          "--seed -1", "greater than or equal to 0")
    assert ".yaml" not in line and not (tmp_path / "run").exists()


@pytest.mark.parametrize("how", ["file", "--set"])
def test_a_yaml_boolean_where_a_number_belongs_says_how_it_was_read(how, tmp_path, one_error_line):
    if how == "file":
        path = tmp_path / "s.yaml"
        path.write_text(STRUCTURE.read_text().replace("samplesToStop: 240", "samplesToStop: no"))
        done = f3l("validate", path)
    else:
        done = f3l("validate", STRUCTURE, "--set", "defaults.samplesToStop=off")
    one_error_line(done, "samplesToStop", "got false", "YAML reads yes/no/on/off")


@pytest.mark.parametrize("edit, said", [
    (("task: {performer: synthetic_robot}", "task: synthetic_robot"),
     ["task: must be a mapping with performer (optional: options), got 'synthetic_robot'"]),
    (('"2": {learn: [lateral], ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}}', '"2":'),
     ["steps.2: must be a mapping of after, learn, fixed", "got nothing"]),
])
def test_a_value_where_a_mapping_belongs_is_said_in_the_yamls_words(edit, said, tmp_path, one_error_line):
    path = tmp_path / "s.yaml"
    path.write_text(STRUCTURE.read_text().replace(*edit))
    line = one_error_line(f3l("validate", path), *said)
    assert "Spec" not in line  # not pydantic's TaskSpec, StepSpec


TASKS = '''
import numpy as np

class Text:
    state_space = {"s": (-1.0, 1.0)}
    parameters = {"g": 0.0}
    def cost(self, state, params):
        return np.array("0.5")  # a 0-d array of text: float() would take it

class Negative:
    state_space = {"s": (-1.0, 1.0)}
    parameters = {"g": 0.0}
    def cost(self, state, params):
        return -0.5
'''


@pytest.mark.parametrize("task, message", [("Text", "task returned ndarray array('0.5'"),
                                           ("Negative", "costs must be > 0 to learn from")])
def test_a_task_returning_no_usable_cost_is_refused_with_why(task, message, tmp_path, one_error_line):
    (tmp_path / "tasks.py").write_text(TASKS)
    done = f3l("check-task", f"tasks:{task}", cwd=tmp_path)
    one_error_line(done, "checks failed (cost)")
    failed = [line for line in done.stdout.splitlines() + done.stderr.splitlines() if line.startswith("FAIL cost")]
    assert failed and message in failed[0], done.stdout + done.stderr


# -- 10. --version, completion, help that shows no value for a flag -------------------------------
def test_version_names_the_package_and_its_revision():
    done = f3l("--version")
    assert done.returncode == 0 and done.stdout.startswith("f3l 0.")
    assert "git " in done.stdout


def test_help_offers_shell_completion_and_flags_take_no_value():
    root = f3l("--help")
    assert root.returncode == 0 and "--install-completion" in root.stdout and "runs" in root.stdout
    for command in ("run", "inspect", "evaluate", "walk"):
        text = f3l(command, "--help").stdout
        assert "<bool>" not in text and "BOOLEAN" not in text, text
    assert "--set KEY=VALUE" in f3l("run", "--help").stdout
    # the shell named, not detected: detection reads the parent processes, and finds none under nohup or CI
    completion = f3l("--show-completion", "bash", env={**ENV, "_TYPER_COMPLETE_TEST_DISABLE_SHELL_DETECTION": "1"})
    assert completion.returncode == 0 and "complete" in completion.stdout


def test_an_installed_package_inside_another_repository_names_no_revision(tmp_path):
    """`--version` and run.json name the package's own checkout only: a wheel installed into a
    venv that lies inside some other git repository does not report that repository's commit."""
    from f3l_cli.runs.provenance import _checkout_revision
    subprocess.run(["git", "init", "-q", str(tmp_path)], check=True)
    subprocess.run(["git", "-C", str(tmp_path), "-c", "user.name=someone", "-c", "user.email=someone@example.org",
                    "commit", "-q", "--allow-empty", "-m", "their project"], check=True)
    assert _checkout_revision(tmp_path) == {"commit": None, "dirty": None}
    assert _checkout_revision(Path(__file__).resolve().parents[2])["commit"]  # this checkout
