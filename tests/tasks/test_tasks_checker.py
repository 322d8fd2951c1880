"""`f3l check-task` passes a good task and names the check, and why, for each kind of bad one;
`f3l run` refuses a task that fails the cheap checks before it starts."""

import subprocess
import textwrap
import time
from functools import partial

import pytest
from f3l_process import ENV, F3L
from f3l_process import f3l as run_f3l

from f3l_cli.tasks.checker import check_task

f3l = partial(run_f3l, timeout=120)  # this module's limit per CLI call, in seconds

TASKS = textwrap.dedent('''
    import os
    import threading
    import time
    import numpy as np

    class Good:
        state_space = {"s": (-1.0, 1.0), "w": (0.0, 2.0)}
        parameters = {"a": 0.5}
        def __init__(self, noise=0.01):
            self.noise = noise
        def cost(self, state, params, *, rng):
            return 0.1 + float((params[0] - state[0]) ** 2) + self.noise * rng.random()

    class Deterministic(Good):
        def cost(self, state, params):
            return 0.1 + float(state[1])

    class Negative(Good):
        def cost(self, state, params, *, rng):
            return -1.0

    class NotANumber(Good):
        def cost(self, state, params, *, rng):
            return float("nan")

    class Text(Good):
        def cost(self, state, params, *, rng):
            return "0.5"

    class Raises(Good):
        def cost(self, state, params, *, rng):
            raise RuntimeError("simulator exploded")

    class IgnoresItsRng(Good):
        def cost(self, state, params, *, rng):
            return 0.1 + np.random.random()   # the global stream, not the rng it is given

    class UnseededNoise(Good):
        def cost(self, state, params):
            return 0.1 + np.random.random()

    class Unpicklable(Good):
        def __init__(self):
            super().__init__()
            self.lock = threading.Lock()

    class EndsItsProcess(Good):
        def cost(self, state, params, *, rng):
            os._exit(3)   # a simulator that aborts

    class Hangs(Good):
        def cost(self, state, params, *, rng):
            time.sleep(3600)

    class Batched(Good):
        def summary_many(self, states, params, rngs):
            return [{"cost": self.cost(s, p, rng=r)} for s, p, r in zip(states, params, rngs)]

    class BatchSharesOneStream(Good):
        def summary_many(self, states, params, rngs):
            rng = rngs[0]   # one generator for the whole batch: each rollout's noise depends on the batch
            return [{"cost": self.cost(s, p, rng=rng)} for s, p in zip(states, params)]

    class NoCost:
        state_space = {"s": (-1.0, 1.0)}
        parameters = {"a": 0.5}
''')


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    path = tmp_path_factory.mktemp("user")
    (path / "mytasks.py").write_text(TASKS)
    return path


def _failed(folder, name):
    checks = check_task(f"mytasks:{name}", {}, (str(folder),))
    return {c.name: c.detail for c in checks if c.ok is False}


def test_a_good_task_passes_every_check(folder):
    for name in ("Good", "Deterministic"):
        checks = check_task(f"mytasks:{name}", {}, (str(folder),))
        assert [c.name for c in checks] == ["protocol", "options", "picklable", "rng", "cost", "reproducible", "time"]
        assert all(c.ok for c in checks), [c.line() for c in checks]
    batched = check_task("mytasks:Batched", {}, (str(folder),))  # a batch entry point adds its check
    assert [c.name for c in batched][5:] == ["reproducible", "batch", "time"]
    assert all(c.ok for c in batched), [c.line() for c in batched]


@pytest.mark.parametrize("name,check,why", [
    ("Negative", "cost", "negative cost (-1.0)"),
    ("NotANumber", "cost", "non-finite cost (nan)"),
    ("Text", "cost", "returned str '0.5', not a number"),
    ("Raises", "cost", "raised RuntimeError: simulator exploded"),
    ("IgnoresItsRng", "reproducible", "the same rng seed gave"),
    ("UnseededNoise", "reproducible", "accept a keyword rng"),
    ("Unpicklable", "picklable", "cannot be pickled"),
    ("BatchSharesOneStream", "batch", "at state (-1, 0) the rollout alone cost"),
    ("NoCost", "protocol", "needs a method cost"),
    ("EndsItsProcess", "cost", "at state (0, 1): the task ended its process (exit status 3)"),
    ("Hangs", "cost", "at state (0, 1): no cost after 1 s (the time limit, --timeout)"),
])
def test_each_kind_of_bad_task_fails_the_check_that_says_why(folder, name, check, why):
    # a short limit only where a call hangs: it counts the child's start too, which a loaded machine slows
    limit = 1 if name == "Hangs" else 120
    failed = {c.name: c.detail for c in check_task(f"mytasks:{name}", {}, (str(folder),), timeout=limit)
              if c.ok is False}
    assert list(failed) == [check] and why in failed[check]


def test_the_command_exits_0_only_when_all_pass(folder):
    good = f3l("check-task", "mytasks:Good", "--option", "noise=0.02", cwd=folder)
    assert good.returncode == 0, good.stderr
    assert len(good.stdout.splitlines()) == 7 and all(line.startswith("PASS ") for line in good.stdout.splitlines())
    bad = f3l("check-task", "mytasks:NotANumber", cwd=folder)
    assert bad.returncode == 1 and "Traceback" not in bad.stderr
    assert "FAIL cost: at state (0, 1): task returned a non-finite cost (nan)" in bad.stdout
    assert "SKIP reproducible" in bad.stdout and "1 of 7 checks failed (cost)" in bad.stderr


def test_a_task_that_ends_its_process_or_hangs_is_reported_line_by_line(folder, tmp_path, one_error_line):
    """check-task printed nothing for either: the task ran in its own process, its lines were held back."""
    ends = f3l("check-task", "mytasks:EndsItsProcess", cwd=folder)
    one_error_line(ends, "1 of 7 checks failed (cost)")
    assert "FAIL cost: at state (0, 1): the task ended its process (exit status 3)" in ends.stdout
    hangs = f3l("check-task", "mytasks:Hangs", "--timeout", "1", cwd=folder)
    one_error_line(hangs, "1 of 7 checks failed (cost)")
    assert "FAIL cost: at state (0, 1): no cost after 1 s" in hangs.stdout
    with open(tmp_path / "out", "w") as out:  # a pipe to a file, not a terminal: lines still come one by one
        waiting = subprocess.Popen([*F3L, "check-task", "mytasks:Hangs"], stdout=out,
                                   stderr=subprocess.DEVNULL, cwd=folder, env=ENV)
    try:
        end = time.time() + 60
        while len((tmp_path / "out").read_text().splitlines()) < 4 and time.time() < end:
            time.sleep(0.1)
        assert waiting.poll() is None  # still waiting for the call, within its 120 s
    finally:
        waiting.kill()
        waiting.wait(timeout=30)
    assert [line.split(":")[0] for line in (tmp_path / "out").read_text().splitlines()] == [
        "PASS protocol", "PASS options", "PASS picklable", "PASS rng"]


def test_run_refuses_a_task_that_fails_the_cheap_checks(folder):
    (folder / "s.yaml").write_text('task: {performer: "mytasks:Unpicklable"}\n'
                                   'primitives: {p: {states: [s], parameters: [a]}}\n'
                                   'steps: {"1": {learn: [p], settings: {samplesToStop: 5}}}\n')
    proc = f3l("run", "s.yaml", "--run-dir", "never", cwd=folder)
    assert proc.returncode == 1 and "FAIL picklable: the task cannot be pickled" in proc.stderr
    assert not (folder / "never").exists()
