"""`f3l run --reuse RUN`: another run's recorded rollouts stand in for walks where this run asks for
the very same ones, and the run ends as a run that walked them all would."""

import json
import re
import subprocess

import pytest


def _wall(tools, run_dir) -> dict:
    """(step, index) -> the recorded wall time: a walk's own, or the one of the rollout reused."""
    return {key: m["wall_s"] for key, m in tools.rollouts(run_dir).items()}


def test_a_run_that_reuses_walks_only_what_it_asks_anew_and_learns_what_a_fresh_run_learns(tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user", samples=60)
    tools.f3l("run", structure, "--run-dir", tmp_path / "first", check=True)
    changed = ["--set", "steps.2.settings.varianceMultiplier=0.5", "--set", "defaults.testPlacement=centres"]
    tools.f3l("run", structure, "--run-dir", tmp_path / "fresh", *changed, check=True)
    reusing = tools.f3l("run", structure, "--run-dir", tmp_path / "reusing", "--reuse", tmp_path / "first", *changed,
                        check=True)
    assert tools.fingerprints(tmp_path / "reusing") == tools.fingerprints(tmp_path / "fresh")
    first, fresh, reused = (tools.rollouts(tmp_path / n) for n in ("first", "fresh", "reusing"))
    assert reused.keys() == fresh.keys()
    assert all(reused[k]["info"] == fresh[k]["info"] and reused[k]["cost"] == fresh[k]["cost"] for k in fresh)
    # a rollout asked for as the first run asked it is the first run's (its wall time and all);
    # the others were walked: all of step 1's, and step 2's from where it explores otherwise
    same = {k for k in reused if k in first and reused[k]["state"] == first[k]["state"]
            and reused[k]["parameters"] == first[k]["parameters"]}
    assert {k for k in reused if k[0] == "1"} <= same and any(k[0] == "2" for k in reused.keys() - same)
    assert all((reused[k]["wall_s"] == first[k]["wall_s"]) == (k in same) for k in reused if k in first)
    assert f"replayed {len(same)} recorded rollouts" in reusing.stderr
    info = json.loads(tools.f3l("inspect", tmp_path / "reusing", "--json", check=True).stdout)
    assert info["reused"]["run"] == str((tmp_path / "first").resolve())
    shown = tools.f3l("inspect", tmp_path / "reusing", check=True).stdout
    assert f"reuses the rollouts of {(tmp_path / 'first').resolve()}" in shown


def _first_left(run_dir) -> float:
    """The "~N to go" of the run's first progress line in its console log."""
    line = next(x for x in (run_dir / "console.log").read_text().splitlines() if " to go, ETA " in x)
    return float(re.search(r"~(\d+) to go", line).group(1))


def test_a_reusing_run_s_eta_counts_only_what_it_will_walk(tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user", samples=60)
    env = {**tools.ENV, "F3L_PROGRESS_EVERY": "0.001"}
    for name, extra in {"first": [], "tests-only": ["--reuse", tmp_path / "first", "--set",
                                                      "defaults.testPlacement=centres"]}.items():
        subprocess.run([*tools.F3L, "run", str(structure), "--run-dir", str(tmp_path / name), *map(str, extra)],
                       check=True, capture_output=True, env=env, timeout=180)
    walked = len(tools.rollouts(tmp_path / "first"))
    # the first run had every rollout to walk; the second only its tests (3 points per curve point)
    assert _first_left(tmp_path / "first") > walked / 2 > 4 * _first_left(tmp_path / "tests-only")


@pytest.mark.parametrize("option, named", [(["--seed", "4"], "seed"),
                                           (["--set", "task.options.noise=0.2"], "task options")])
def test_a_run_of_another_task_or_seed_is_refused_before_anything_is_written(tmp_path, tools, option, named):
    structure = tools.write_structure(tmp_path / "user", samples=40)
    tools.f3l("run", structure, "--run-dir", tmp_path / "first", check=True)
    done = tools.f3l("run", structure, "--run-dir", tmp_path / "other", "--reuse", tmp_path / "first", *option,
                     check=False)
    assert done.returncode != 0 and f"--reuse {tmp_path / 'first'}" in done.stderr and named in done.stderr
    assert not (tmp_path / "other").exists()


@pytest.mark.thorough  # a kill -9 while the reused rollouts are read back
def test_a_reusing_run_killed_before_it_took_all_resumes_and_still_takes_them(tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user", samples=150, options="{sleep_s: 0.02}")
    tools.f3l("run", structure, "--run-dir", tmp_path / "first", check=True)
    run_dir = tmp_path / "reusing"
    # the tests are walked anew (10 walks of 3 points every 60 rollouts): slow enough to be killed in
    rc, err = tools.kill_when(["run", structure, "--run-dir", run_dir, "--reuse", tmp_path / "first",
                               "--set", "defaults.testRepeats=10"], run_dir / "steps" / "1" / "checkpoint.npz")
    assert rc == -9, f"the run finished before the kill: {err}"
    tools.f3l("resume", run_dir, check=True)
    assert tools.fingerprints(run_dir) == tools.fingerprints(tmp_path / "first")
    assert _wall(tools, run_dir) == _wall(tools, tmp_path / "first")  # not one rollout walked again
