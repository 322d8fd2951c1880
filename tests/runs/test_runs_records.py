"""run.json and step.json as typed records: today's and an earlier f3l's files read back, and a
file that cannot be one is refused naming the file and what is wrong."""

import re

import pytest

from f3l_cli.errors import RunDirError
from f3l_cli.runs.records import RunInfo, StepResult

# run.json as the first run directories wrote it: no run id, no structure hash
EARLIER = {"format": "f3l-run", "version": 1, "status": "COMPLETED", "name": "small", "structure": "s.yaml",
           "seed": 7, "overrides": [], "search_path": [], "started": "2026-12-01T00:00:00+00:00",
           "stopped": "2026-12-01T00:01:00+00:00", "sessions": [{"argv": ["run"], "workers": 1}],
           "provenance": {"host": "h"}, "error": None}


def test_an_earlier_run_json_reads_and_writes_back_with_its_keys():
    info = RunInfo.read(EARLIER, "run.json")
    assert (info.seed, info.run_id, info.structure_sha256) == (7, None, None)
    again = info.to_json()
    assert {k: again[k] for k in EARLIER} == EARLIER
    assert RunInfo.read(again, "run.json") == info
    assert info.changed(status="RUNNING").status == "RUNNING" and info.status == "COMPLETED"


@pytest.mark.parametrize("data, fragment", [
    ([1, 2], "run.json: damaged (a JSON object is expected, got list)"),
    ({k: v for k, v in EARLIER.items() if k != "sessions"}, "run.json: damaged (no sessions)"),
    ({**EARLIER, "seed": True}, "run.json: damaged (seed True"),
    ({**EARLIER, "format": "f3l-plan"}, "run.json: not an f3l f3l-run file"),
    ({**EARLIER, "version": 9}, "run.json: f3l-run version 9 cannot be read by this f3l"),
])
def test_a_run_json_that_cannot_be_one_is_refused_by_name(data, fragment):
    with pytest.raises(RunDirError, match="^" + re.escape(fragment)):
        RunInfo.read(data, "run.json")


def test_a_step_result_keeps_what_its_kind_has():
    learn = StepResult(step="1", kind="learn", completed="t", primitives={"a": "00"}, rollouts=5, curve=[[0, 1.0]])
    data = learn.to_json()
    assert "inputs" not in data and data["rollouts"] == 5 and StepResult.read(data, "step.json") == learn
    merge = StepResult.read({"step": "5", "kind": "merge", "completed": "t", "primitives": {"m": "11"},
                             "inputs": {"x": "4"}}, "step.json")
    assert merge.rollouts is None and merge.inputs == {"x": "4"}
    with pytest.raises(RunDirError, match=r"^step.json: damaged \(no primitives\)"):
        StepResult.read({"step": "1", "kind": "learn", "completed": "t"}, "step.json")
    with pytest.raises(RunDirError, match=r"^step.json: damaged \(primitives \[\]\)"):
        StepResult.read({"step": "1", "kind": "learn", "completed": "t", "primitives": []}, "step.json")
