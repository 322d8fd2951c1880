"""rolloutTimeout: a rollout that hangs is stopped, its worker replaced, and it is recorded as a
failed rollout with the reason; the run goes on. (On Ray: test_execution_ray.py.)"""

import json

HANG = "{hang_above: 0.85}"  # the task sleeps for 10 minutes when s > 0.85


def check_timed_out_run(tools, run_dir) -> None:
    """Exactly the rollouts that hang failed, each for its time-out; the others ran to the end."""
    recorded = tools.rollouts(run_dir).values()
    hung = [m for m in recorded if m["state"]["s"] > 0.85]
    assert hung and all(m["status"] == "failed" for m in hung)
    assert all("exceeded rolloutTimeout=0.4 s" in m["error"] for m in hung)
    assert all(m["status"] != "failed" for m in recorded if m["state"]["s"] <= 0.85)


def test_a_hanging_rollout_is_stopped_and_recorded_as_failed(tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user", samples=30, options=HANG)
    for workers in (1, 2):  # one worker runs in its own process too, so that it can be stopped
        tools.f3l("run", structure, "--run-dir", tmp_path / f"w{workers}", "--workers", workers,
                  "--set", "defaults.rolloutTimeout=0.4", "--set", "defaults.batchSize=4",
                  "--set", "defaults.testEvery=0", check=True, timeout=120)
        check_timed_out_run(tools, tmp_path / f"w{workers}")
    # the rollouts in flight beside a stopped one ran again, unharmed: the result is the workers' choice
    assert tools.fingerprints(tmp_path / "w1") == tools.fingerprints(tmp_path / "w2")


def test_a_time_out_is_a_setting_of_the_step(tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user", samples=50)
    bad = tools.f3l("validate", structure, "--set", "defaults.rolloutTimeout=-1", check=False)
    assert bad.returncode == 2 and "rolloutTimeout" in bad.stderr and "greater than 0" in bad.stderr
    resolved = tools.f3l("validate", structure, "--resolved", "--set", "steps.2.settings.rolloutTimeout=30",
                         check=True).stdout
    timeouts = {sid: step["settings"]["rolloutTimeout"] for sid, step in json.loads(resolved)["steps"].items()}
    assert timeouts == {"1": None, "2": 30}  # a step's own setting, no other's
