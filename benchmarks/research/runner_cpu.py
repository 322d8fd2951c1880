"""The parent process's CPU share while its workers run robot episodes (issue: the runner
busy-waited while one rollout of a batch was done and the other still ran).

Runs a short darwin_slopes structure with ``--workers 2`` as a subprocess of the f3l found on
``--pythonpath`` (a checkout; default this one) and reports the parent's CPU seconds (user +
system, from /proc) over its wall time. Compare two checkouts in one invocation:

    .venv/bin/python benchmarks/research/runner_cpu.py --checkout . --checkout /path/to/old/checkout

Rollouts are 10 s episodes (7 s fade + 3 s hold) over the uphill range, where falls make the
two rollouts of a batch end at different times.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
STRUCTURE = """
name: runner-cpu
seed: 4
task: {performer: darwin_slopes, options: {fade_s: 7, hold_s: 3}}
parameters: [O_hPitch, O_kPitch, O_aPitch]
defaults: {lambda: 150, kernelStdDev: 0.05, varianceMultiplier: 16, minimumVariance: 0.25,
           rolloutsPerRun: 40, batchSize: 2, testEvery: 0, checkpointEvery: 20}
primitives:
  frontalA: {states: [s_frontal], parameters: [O_hPitch, O_kPitch, O_aPitch]}
steps:
  "1": {learn: [frontalA], ranges: {s_frontal: [-0.16, 0.0], s_lateral: 0}, settings: {samplesToStop: %d}}
"""


def cpu_seconds(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")  # utime + stime


def measure(checkout: Path, samples: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "s.yaml"
        path.write_text(STRUCTURE % samples)
        env = {**os.environ, "PYTHONPATH": str(checkout), "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
        t0 = time.perf_counter()
        proc = subprocess.Popen([sys.executable, "-m", "f3l_cli", "run", str(path), "--workers", "2",
                                 "--out", tmp], env=env, cwd=tmp, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        cpu = 0.0
        while proc.poll() is None:
            try:
                cpu = cpu_seconds(proc.pid)
            except (FileNotFoundError, ProcessLookupError):
                break
            time.sleep(0.2)
        wall = time.perf_counter() - t0
    return {"checkout": str(checkout), "wall_s": wall, "parent_cpu_s": cpu, "share": cpu / wall,
            "returncode": proc.returncode}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkout", type=Path, action="append", help="repeatable; default: this checkout")
    ap.add_argument("--samples", type=int, default=60)
    args = ap.parse_args()
    print("| checkout | wall (s) | parent CPU (s) | parent's share of a core |")
    print("|---|---|---|---|")
    for checkout in args.checkout or [ROOT]:
        r = measure(checkout.resolve(), args.samples)
        print(f"| {r['checkout']} | {r['wall_s']:.1f} | {r['parent_cpu_s']:.2f} | {100 * r['share']:.1f} % |"
              + ("" if r["returncode"] == 0 else f" (exit {r['returncode']})"), flush=True)


if __name__ == "__main__":
    main()
