"""Policies as products, as a user runs them: export a finished run, show it, evaluate the file
with other task options, walk the robot with it."""

import json
from pathlib import Path

import numpy as np
import pytest
from f3l_process import f3l

from f3l_cli.f3l.policy import Policy
from f3l_cli.runs.export import run_policy

ROOT = Path(__file__).parents[2]

STRUCTURE = '''
name: tiny-robot
seed: 3
task: {performer: synthetic_robot}
evaluation:
  options: {}
  grid: {s_frontal: "-0.16:0.16:3", s_lateral: "0:0:1"}
defaults: {lambda: 2.0, kernelStdDev: 0.1, varianceMultiplier: 1.0, minimumVariance: 1e-3,
           rolloutsPerRun: 50, testEvery: 50, testStates: 3, batchSize: 5}
primitives:
  front: {states: [s_frontal], parameters: [O_hPitch, O_kPitch, O_aPitch, A_flexHip, A_flexKnee]}
  side: {states: [s_lateral], parameters: [C_left_hPitch, C_left_kPitch, C_right_hPitch, C_right_kPitch,
                                           O_aRoll, A_balancingLeft, A_balancingRight]}
steps:
  "1": {learn: [front], fixed: [], ranges: {s_frontal: [-0.18, 0.18], s_lateral: 0}, settings: {samplesToStop: 100}}
  "2": {learn: [side], ranges: {s_frontal: 0, s_lateral: [-0.18, 0.18]}, settings: {samplesToStop: 100}}
result: [front, side]
'''


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    work = tmp_path_factory.mktemp("policy")
    (work / "tiny.yaml").write_text(STRUCTURE)
    run = f3l("run", "tiny.yaml", "--out", "runs", cwd=work, check=True).stdout.strip()
    return work, work / run


def test_export_round_trips_the_final_policy_without_the_run_directory(finished, tmp_path):
    import shutil

    from f3l_cli.f3l.mix import combine_outputs
    from f3l_cli.runs.results import policy as run_primitives
    work, run = finished
    copy = tmp_path / "run"
    shutil.copytree(run, copy)
    f3l("export", copy, "-o", tmp_path / "p.npz", cwd=work, check=True)
    policy, plan, rd = run_policy(run)
    states = np.array([[-0.15, 0.1], [0.0, 0.0], [0.12, -0.17]])
    primitives = run_primitives(plan, rd)  # the run's own primitives, mixed here by hand
    expected = combine_outputs(plan.combine, [p(states, plan.states) for p in primitives],
                               [p.parameters for p in primitives], plan.parameters)
    shutil.rmtree(copy)  # the file stands alone
    loaded = Policy.load(tmp_path / "p.npz")
    np.testing.assert_array_equal(loaded.offsets(states), expected)
    assert loaded.fingerprints == {p.name: p.fingerprint() for p in loaded.primitives}
    assert loaded.source["structure"] == STRUCTURE
    assert loaded.task_options == {} and loaded.performer == "synthetic_robot"
    with np.load(tmp_path / "p.npz", allow_pickle=False) as data:  # plain arrays: no pickle needed
        assert "__meta__" in data.files


def test_policy_show_prints_the_parameters_at_a_state(finished, tmp_path):
    work, run = finished
    f3l("export", run, "-o", tmp_path / "p.npz", cwd=work, check=True)
    shown = json.loads(f3l("policy", "show", tmp_path / "p.npz", "--state", "s_frontal=-0.1,s_lateral=0.05",
                           "--json", cwd=work, check=True).stdout)
    expected = Policy.load(tmp_path / "p.npz").parameters_at({"s_frontal": -0.1, "s_lateral": 0.05})
    assert shown["parameters"] == pytest.approx(expected, abs=0, rel=0)
    table = f3l("policy", "show", tmp_path / "p.npz", "--state", "s_frontal=-0.1,s_lateral=0.05", cwd=work, check=True).stdout
    assert "O_hPitch" in table and "offset" in table
    bad = f3l("policy", "show", tmp_path / "p.npz", "--state", "s_frontal=-0.1", cwd=work, check=False)
    assert bad.returncode != 0 and "missing: s_lateral" in bad.stderr and "Traceback" not in bad.stderr
    far = f3l("policy", "show", tmp_path / "p.npz", "--state", "s_frontal=3,s_lateral=0", cwd=work, check=False)
    assert far.returncode != 0 and "outside" in far.stderr


def test_evaluate_a_policy_file_uses_the_structures_evaluation_block_and_matches_the_run(finished, tmp_path):
    work, run = finished
    f3l("export", run, "-o", tmp_path / "p.npz", cwd=work, check=True)
    f3l("evaluate", tmp_path / "p.npz", "--out", tmp_path / "from_file", cwd=work, check=True)
    f3l("evaluate", run, "--out", tmp_path / "from_run", cwd=work, check=True)
    a = json.loads((tmp_path / "from_file" / "grid.json").read_text())
    b = json.loads((tmp_path / "from_run" / "grid.json").read_text())
    assert a["grid"] == {"s_frontal": [-0.16, 0.16, 3], "s_lateral": [0.0, 0.0, 1]}  # the structure's block
    assert [c["cost"] for c in a["cells"]] == [c["cost"] for c in b["cells"]]
    assert {"cells_worse", "tolerance", "evaluated", "structure"} <= set(a)


def test_a_bad_policy_file_is_a_clear_error(tmp_path):
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    out = f3l("evaluate", tmp_path / "junk.npz", cwd=tmp_path, check=False)
    assert out.returncode != 0 and "damaged or not an f3l file" in out.stderr and "Traceback" not in out.stderr
    np.savez(tmp_path / "other.npz", x=np.zeros(2))
    out = f3l("policy", "show", tmp_path / "other.npz", cwd=tmp_path, check=False)
    assert out.returncode != 0 and "Traceback" not in out.stderr


def test_walk_with_a_policy_runs_its_parameters_at_the_slopes(finished, tmp_path):
    work, run = finished
    f3l("export", run, "-o", tmp_path / "p.npz", cwd=work, check=True)
    out = json.loads(f3l("walk", "--policy", tmp_path / "p.npz", "--s-frontal", "-0.1", "--fade", "1", "--hold", "1",
                         "--param", "A_balancingLeft=12", cwd=work, check=True).stdout)
    expected = Policy.load(tmp_path / "p.npz").parameters_at({"s_frontal": -0.1, "s_lateral": 0.0})
    expected["A_balancingLeft"] = 12.0  # --param wins
    assert out["params"] == pytest.approx(expected, rel=0, abs=0)
    assert out["policy"] == str(tmp_path / "p.npz") and out["adapt"] is False
    bad = f3l("walk", "--adapt", "--duration", "1", cwd=work, check=False)
    assert bad.returncode != 0 and "--adapt needs --policy" in bad.stderr


def test_the_summary_counts_cells_worse_by_each_cost_and_falls():
    from f3l_cli.reports.aggregate import summarize
    from f3l_cli.reports.grid_report import Cell
    from f3l_cli.tasks.darwin_slopes import DarwinSlopes
    from f3l_cli.tasks.reporting import TOLERANCE
    cell = lambda c, d, t, dt, fell=False, dfell=False: Cell.from_json({  # noqa: E731
        "state": {}, "parameters": {}, "cost": c, "default_cost": d, "thesis_cost": t, "default_thesis_cost": dt,
        "fell": fell, "default_fell": dfell})
    cells = (cell(0.1, 0.3, 0.1, 0.3),                        # better by both costs
             cell(2.2, 0.9, 0.2, 0.9, fell=True),             # worse by the penalized cost, better by the thesis'
             cell(0.2, 0.2 - TOLERANCE / 2, 0.2, 0.1),        # within the tolerance; worse by the thesis'
             cell(0.1, 2.5, 0.1, 0.5, dfell=True))
    assert DarwinSlopes.reporting.tolerance == TOLERANCE == 0.05  # the robot's reports judge as they always did
    s = summarize(cells, DarwinSlopes.reporting).to_json()  # the keys every report of the robot has carried
    assert (s["cells_worse"], s["cells_better"]) == (1, 2)
    assert (s["thesis_cells_worse"], s["thesis_cells_better"]) == (1, 3)
    assert (s["falls"], s["default_falls"]) == (1, 1)
    assert s["mean_thesis_cost"] == pytest.approx(0.15) and s["default_mean_thesis_cost"] == pytest.approx(0.45)


def _damaged(tmp_path, how):
    """The shipped policy with its first primitive's first weights removed, cut or poisoned."""
    from f3l_cli.storage import read_npz, write_npz
    arrays, meta = read_npz(ROOT / "learning_structures" / "policies" / "darwin_slopes_mujoco.npz")
    key = "primitive0/expansion0_weights"
    if how == "missing":
        del arrays[key]
    elif how == "shape":
        arrays[key] = arrays[key][:, :-1]
    elif how == "rows":
        arrays["primitive0/expansion0_centres"] = arrays["primitive0/expansion0_centres"][:-1]
    else:
        arrays[key] = np.where(np.arange(arrays[key].size).reshape(arrays[key].shape) == 0, np.nan, arrays[key])
    path = tmp_path / f"{how}.npz"
    write_npz(path, arrays, meta)
    return path


@pytest.mark.parametrize("how, said", [("missing", "array expansion0_weights is missing"),
                                       ("shape", "expansion0_weights has shape"),
                                       ("rows", "kernel values but its weights have"),
                                       ("nan", "expansion0_weights holds NaN")])
def test_a_policy_file_with_a_missing_array_wrong_shapes_or_nan_weights_is_named(how, said, tmp_path,
                                                                                 one_error_line):
    path = _damaged(tmp_path, how)  # KeyError, ValueError, or NaN parameters before
    for command in (["policy", "show", path, "--state", "s_frontal=0.1,s_lateral=0"],
                    ["walk", "--policy", path, "--duration", "1"],
                    ["evaluate", path, "--out", tmp_path / "report"]):
        out = f3l(*command, cwd=tmp_path, check=False)
        one_error_line(out, f"{path}: primitive ", ": damaged (", said)
    assert not (tmp_path / "report").exists()


def test_a_state_given_twice_is_refused(one_error_line, tmp_path):
    out = f3l("policy", "show", "darwin_slopes_mujoco", "--state", "s_frontal=0.1,s_frontal=0.2", cwd=tmp_path,
              check=False)  # took the last one without a word
    one_error_line(out, "s_frontal given twice")


def test_a_structure_given_as_a_policy_is_named_a_structure(one_error_line, tmp_path):
    structure = ROOT / "learning_structures" / "synthetic_robot.yaml"  # was "pickled data ... load it unsafely"
    for command in (["policy", "show", structure], ["walk", "--policy", structure, "--duration", "1"],
                    ["evaluate", structure, "--out", tmp_path / "report"]):
        line = one_error_line(f3l(*command, cwd=tmp_path, check=False), "is a learning structure, not a policy",
                              "f3l run")
        assert "pickle" not in line
    (tmp_path / "notes.npz").write_text("text, not an archive\n")
    line = one_error_line(f3l("policy", "show", tmp_path / "notes.npz", cwd=tmp_path, check=False),
                          "not an .npz archive")
    assert "pickle" not in line and not (tmp_path / "report").exists()


def test_inspect_of_a_policy_file_says_which_command_reads_it(one_error_line, tmp_path):
    path = ROOT / "learning_structures" / "policies" / "darwin_slopes_mujoco.npz"
    line = one_error_line(f3l("inspect", path, cwd=tmp_path, check=False), "is a policy file",
                          f"`f3l policy show {path}`")
    assert "MCAP" not in line


def test_walk_with_a_policy_uses_its_tasks_controller_values_for_it_and_the_defaults(finished, tmp_path):
    from dataclasses import replace

    work, run = finished
    f3l("export", run, "-o", tmp_path / "p.npz", cwd=work, check=True)
    policy = Policy.load(tmp_path / "p.npz")
    replace(policy, task_options={"controller": {"eta_pitch": -0.2}}).save(tmp_path / "c.npz")
    args = ("walk", "--policy", tmp_path / "c.npz", "--s-frontal", "-0.1", "--fade", "1", "--hold", "1")
    out = json.loads(f3l(*args, "--compare", cwd=work, check=True).stdout)
    assert out["params"]["eta_pitch"] == -0.2
    plain = json.loads(f3l("walk", "--policy", tmp_path / "p.npz", "--s-frontal", "-0.1", "--fade", "1",
                           "--hold", "1", "--compare", cwd=work, check=True).stdout)
    assert "eta_pitch" not in plain["params"]
    assert out["defaults"] != plain["defaults"]  # the defaults walked with the gain too
    assert json.loads(f3l(*args, "--param", "eta_pitch=0.5", cwd=work, check=True).stdout)["params"]["eta_pitch"] == 0.5
