"""The shipped learning structures and robot models as a user meets them (issue 10, item 6): named
instead of a path, listed by `f3l structures`, found through the installed package (here the
editable install, which points at the top-level folders). `.ci/wheel_check` runs the same from
a wheel."""

import json
import tomllib
from pathlib import Path

from f3l_process import f3l

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = sorted(p.stem for p in (ROOT / "learning_structures").glob("*.yaml"))


def test_structures_lists_every_shipped_structure_with_a_description(tmp_path):
    done = f3l("structures", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    listing, _, learned = done.stdout.partition("\n\n")
    rows = [line.split(maxsplit=1) for line in listing.splitlines()]
    assert [row[0] for row in rows] == SHIPPED
    assert all(len(row) == 2 and len(row[1]) > 20 for row in rows), done.stdout
    assert learned.startswith("shipped policies") and learned.rstrip().endswith(": darwin_slopes_mujoco")


def test_a_shipped_policy_is_named_instead_of_a_path(tmp_path):
    by_name = f3l("policy", "show", "darwin_slopes_mujoco", "--state", "s_frontal=-0.12,s_lateral=0", "--json",
                  cwd=tmp_path)
    by_path = f3l("policy", "show", ROOT / "learning_structures" / "policies" / "darwin_slopes_mujoco.npz",
                  "--state", "s_frontal=-0.12,s_lateral=0", "--json", cwd=tmp_path)
    assert by_name.returncode == 0, by_name.stderr
    assert by_name.stdout == by_path.stdout and "O_hPitch" in by_name.stdout
    walked = f3l("walk", "--policy", "darwin_slopes_mujoco", "--duration", "1", "--fade", "0", cwd=tmp_path)
    assert walked.returncode == 0, walked.stderr
    assert json.loads(walked.stdout)["engine"] == "mujoco"  # the engine the policy learned on
    told = f3l("walk", "--policy", "darwin_slopes_mujoco", "--duration", "1", "--fade", "0", "--engine", "pybullet",
               cwd=tmp_path)
    assert json.loads(told.stdout)["engine"] == "pybullet"  # unless told otherwise
    unknown = f3l("walk", "--policy", "darwin_slopes_mujoc", "--duration", "1", cwd=tmp_path)
    assert unknown.returncode != 0 and "nor a shipped policy (darwin_slopes_mujoco)" in unknown.stderr
    assert list(tmp_path.iterdir()) == []
    # evaluated by name, its report goes to reports/NAME in the working folder (not into the package)
    done = f3l("evaluate", "darwin_slopes_mujoco", "--grid", "s_frontal=0:0:1", "--grid", "s_lateral=0:0:1",
               "--option", "fade_s=1", "--option", "hold_s=1", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "reports" / "darwin_slopes_mujoco" / "grid.json").is_file()


def test_a_shipped_name_works_outside_the_checkout(tmp_path):
    done = f3l("validate", "synthetic_robot", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith(f"{ROOT / 'learning_structures' / 'synthetic_robot.yaml'}: ok")
    graph = f3l("graph", "darwin_slopes_mujoco", cwd=tmp_path)
    assert graph.returncode == 0 and graph.stdout.startswith("structure darwin-slopes-mujoco"), graph.stderr


def test_a_path_that_exists_wins_over_a_name(tmp_path):
    (tmp_path / "synthetic_robot").write_text((ROOT / "learning_structures" / "triangular.yaml").read_text())
    done = f3l("validate", "synthetic_robot", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("synthetic_robot: ok") and "task triangular" in done.stdout


def test_an_unknown_name_is_one_error_line_that_lists_the_shipped_names(tmp_path, one_error_line):
    done = f3l("run", "synthetic_robto", cwd=tmp_path)
    line = one_error_line(done, "synthetic_robto: no such file, nor a shipped structure", *SHIPPED)
    assert done.returncode == 2 and done.stderr.splitlines() == [line]
    assert list(tmp_path.iterdir()) == []  # no run directory


def test_a_description_field_wins_over_the_opening_comment(tmp_path):
    from f3l_cli.runs.shipped import description
    path = tmp_path / "s.yaml"
    path.write_text("# The opening comment. More of it.\nname: s\n")
    assert description(path) == "The opening comment"
    path.write_text("# The opening comment.\ndescription: >\n  What it learns,\n  in words.\n")
    assert description(path) == "What it learns, in words."


def test_the_robot_models_are_found_through_the_package():
    from f3l_cli.sim import model
    assert model.URDF_FULL == ROOT / "robots" / "darwin_op.urdf"  # the editable install: the top-level folder
    assert all(p.is_file() for p in (model.URDF_FULL, model.URDF_RIGID_UPPER, model.MJCF_FULL,
                                     model.MJCF_RIGID_UPPER))


def test_the_wheel_lists_every_subpackage():
    """pyproject.toml names the packages by hand (the data folders are mapped into f3l_cli), so a new
    subpackage must be added there or the wheel goes without it."""
    tool = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    packages = {".".join(p.parent.relative_to(ROOT).parts) for p in (ROOT / "f3l_cli").rglob("__init__.py")}
    for name, folder in tool["package-dir"].items():  # a data package and each of its subfolders
        for path in (ROOT / folder).rglob("*"):
            if path.is_file() and "__pycache__" not in path.parts:
                packages.add(".".join([name, *path.parent.relative_to(ROOT / folder).parts]))
    assert set(tool["packages"]) == packages
