"""What the simulation-speed benchmarks share (``benchmarks/sim_speed.py``, ``sim_batch_speed.py``,
``sim_ceiling.py``): both clocks read together, the process held to one core, and the report
written where the docs quote it from (``runs/NAME.json`` and ``runs/NAME.md``)."""

from __future__ import annotations

import json
import os
import platform
import time
from pathlib import Path


def clock() -> tuple[float, float]:
    """Wall and CPU seconds, read together: on a shared machine the two part where others ran."""
    return time.perf_counter(), time.process_time()


def one_core() -> None:
    """Hold this process to the first core it may use, so that a speed is one core's on any machine."""
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})


def write_report(name: str, record: dict, table: str) -> None:
    """``runs/NAME.json`` (the machine and Python first: a speed is theirs, then ``record``) and
    ``runs/NAME.md`` (``table``, which is printed too), under the working directory."""
    Path("runs").mkdir(exist_ok=True)
    Path(f"runs/{name}.json").write_text(json.dumps(
        {"machine": platform.processor() or platform.machine(), "python": platform.python_version(), **record},
        indent=1))
    Path(f"runs/{name}.md").write_text(table + "\n")
    print(table)
