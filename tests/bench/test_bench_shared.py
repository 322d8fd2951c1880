"""What the benchmark scripts share (f3l_cli/bench/): the MuJoCo replay that reproduces a walk, the
gait walks' base and command-line values, the grid table, and where a speed report goes."""

import json
from pathlib import Path

import numpy as np
import pytest

from f3l_cli.bench.grid_table import markdown
from f3l_cli.bench.mujoco_replay import RecordingMujoco, replay
from f3l_cli.bench.speed import write_report
from f3l_cli.bench.walks import base_parameters, parse_episode, parse_primitives, parse_values
from f3l_cli.sim import episode
from f3l_cli.sim.defaults import DEFAULTS, GAIT_PARAMETERS

ORACLE = Path(__file__).resolve().parents[2] / "benchmarks" / "oracle" / "darwin_slopes_quick.npz"


@pytest.mark.parametrize("ls, feet", [(None, False), (5, True)])
def test_a_replay_of_the_recorded_commands_ends_where_the_walk_did(ls, feet):
    config = episode.EpisodeConfig(duration_s=1.0, fade_s=0.0, engine="mujoco")
    sim = RecordingMujoco(ls, feet)
    result = episode.walk(config, sim=sim)
    assert len(sim.commands) == round(1.0 / episode.CONTROL_DT)
    if ls is not None:
        assert sim.model.opt.ls_iterations == ls
    for sensing in (False, True):
        _, end = replay(config, sim.commands, ls_iterations=ls, feet_only=feet, sensing=sensing)
        assert np.array_equal(end[:2], result.track[-1])  # bit for bit: the same motion


def test_the_base_gait_is_the_defaults_or_the_policy_s_chosen_primitives():
    assert base_parameters(None, (-0.12, 0.0)) == {name: DEFAULTS[name] for name in GAIT_PARAMETERS}
    whole, fixed = base_parameters(ORACLE, (-0.12, 0.0)), base_parameters(ORACLE, (-0.12, 0.0), ["frontalA"])
    assert set(whole) == set(fixed) and whole != fixed
    with pytest.raises(SystemExit, match="has no primitive omniZ"):
        base_parameters(ORACLE, (0.0, 0.0), ["omniZ"])


def test_the_scripts_values_are_read_or_refused_with_what_to_fix():
    assert parse_episode("67+33") == (67.0, 33.0)
    assert parse_values(["O_hPitch=-25,-35", "A_compass=15"]) == {"O_hPitch": [-25.0, -35.0], "A_compass": [15.0]}
    with pytest.raises(SystemExit, match="unknown parameter 'O_nose'"):
        parse_values(["O_nose=1"])
    assert parse_primitives(None, None) is None and parse_primitives("frontalA,lateralA,", ORACLE) == ["frontalA", "lateralA"]
    with pytest.raises(SystemExit, match="--primitives needs --policy"):
        parse_primitives("frontalA", None)


def test_the_grid_table_marks_falls_and_leaves_cells_not_walked_blank():
    cells = [{"s_frontal": -0.1, "s_lateral": 0.0, "cost": 0.25, "fell": False},
             {"s_frontal": 0.1, "s_lateral": 0.1, "cost": 2.0, "fell": True}]
    assert markdown(cells, [-0.1, 0.1], [0.0, 0.1]).splitlines() == [
        "| s_frontal \\ s_lateral | +0.00 | +0.10 |", "|---|---|---|", "| -0.10 | 0.25 |  |", "| +0.10 |  | 2 F |"]


def test_a_speed_report_names_its_machine_first(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    write_report("speed", {"rows": [1]}, "| a |")
    assert list(json.loads((tmp_path / "runs" / "speed.json").read_text())) == ["machine", "python", "rows"]
    assert (tmp_path / "runs" / "speed.md").read_text() == "| a |\n" == capsys.readouterr().out
