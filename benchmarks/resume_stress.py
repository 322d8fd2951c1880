"""Kill `f3l run` / `f3l resume` at random moments with random signals until the run finishes,
then compare its primitives with an uninterrupted run; repeat.

Each trial starts tests/runs/structure_small.yaml (longer settings, batchSize 3, a checkpoint
every 25 rollouts), sends SIGKILL (half the time), SIGTERM or SIGINT after a random 0-2 s, and
resumes with 1 or 2 workers until a process exits 0. A run killed before it wrote run.json is
started again with `f3l run --run-dir`, as its error message says.

    .venv/bin/python benchmarks/resume_stress.py [--trials 4] [--seed 4]
"""

from __future__ import annotations

import argparse
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
F3L = [sys.executable, "-m", "f3l_cli"]
STRUCTURE = str(ROOT / "tests" / "runs" / "structure_small.yaml")
SETS = ["--set", "defaults.samplesToStop=900", "--set", "steps.6.settings.samplesToStop=300",
        "--set", "defaults.batchSize=3", "--set", "defaults.checkpointEvery=25"]
ENV = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}


def fingerprints(run_dir: str) -> dict:
    out = subprocess.run([*F3L, "inspect", run_dir, "--json"], capture_output=True, text=True, env=ENV).stdout
    return json.loads(out)["primitives"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=4)
    ap.add_argument("--seed", type=int, default=4)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    work = Path(tempfile.mkdtemp(prefix="f3l-stress-"))
    reference = str(work / "reference")
    subprocess.run([*F3L, "run", STRUCTURE, "--run-dir", reference, *SETS], capture_output=True, check=True, env=ENV)
    expected = fingerprints(reference)
    identical = 0
    for trial in range(args.trials):
        run_dir = str(work / f"trial{trial}")
        command, signals = ["run", STRUCTURE, "--run-dir", run_dir, *SETS], []
        while True:
            with open(work / "stderr.txt", "w") as err:
                proc = subprocess.Popen([*F3L, *command, "--workers", str(rng.choice([1, 2]))],
                                        stdout=subprocess.DEVNULL, stderr=err, env=ENV)
                time.sleep(rng.uniform(0.0, 2.0))
                sig = rng.choice([signal.SIGKILL, signal.SIGKILL, signal.SIGTERM, signal.SIGINT])
                proc.send_signal(sig)
                proc.wait()
            if proc.returncode == 0:
                break
            signals.append(sig.name)
            text = (work / "stderr.txt").read_text()
            if proc.returncode not in (-9, -15, -2, 130) or "Traceback" in text:
                print(f"trial {trial}: exit {proc.returncode} after {sig.name}:\n{text[-2000:]}", file=sys.stderr)
            started = os.path.exists(os.path.join(run_dir, "run.json"))
            command = ["resume", run_dir] if started else ["run", STRUCTURE, "--run-dir", run_dir, *SETS]
        same = fingerprints(run_dir) == expected
        identical += same
        print(f"trial {trial}: {len(signals)} interruptions ({', '.join(signals) or 'none'}), "
              f"primitives identical: {same}", flush=True)
    print(f"{identical}/{args.trials} trials bit-identical to the uninterrupted run")
    shutil.rmtree(work)


if __name__ == "__main__":
    main()
