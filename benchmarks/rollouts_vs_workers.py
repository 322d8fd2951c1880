"""Rollouts per second against --workers and batchSize, through the whole framework.

Runs tests/runs/structure_small.yaml (6 steps, two independent branches at the start) on the
synthetic robot-shaped task with ``busy_ms`` of CPU per rollout standing in for a simulator,
for each (workers, batchSize), and checks that the primitives do not depend on the worker
count. Wall time includes process start-up.

    .venv/bin/python benchmarks/rollouts_vs_workers.py [--busy-ms 5] [--workers 1 2] [--batch 1 4]

Writes runs/bench/rollouts_vs_workers.json and prints a Markdown table.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[1]

from f3l_cli.runs.session import start  # noqa: E402

STRUCTURE = ROOT / "tests" / "runs" / "structure_small.yaml"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--busy-ms", type=float, default=5.0)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--batch", type=int, nargs="+", default=[1, 4])
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "bench")
    args = ap.parse_args()
    stamp = time.strftime("%Y%m%d-%H%M%S")
    rows, prints = [], {}
    for batch in args.batch:
        for workers in args.workers:
            run_dir = args.out / f"rvw-{stamp}" / f"b{batch}-w{workers}"
            t0 = time.perf_counter()
            rd = start(STRUCTURE, out=None, run_dir=run_dir, seed=None, workers=workers, progress=False,
                       overrides=[f"task.options.busy_ms={args.busy_ms}", f"defaults.batchSize={batch}",
                                  "defaults.testEvery=0"], argv=["bench"])
            wall = time.perf_counter() - t0
            n = sum(json.loads((d / "result" / "step.json").read_text()).get("rollouts", 0)
                    for d in (rd.path / "steps").iterdir())
            fingerprint = {p.name: json.loads((p / "result" / "step.json").read_text())["primitives"]
                           for p in (rd.path / "steps").iterdir()}
            prints.setdefault(batch, []).append(fingerprint)
            rows.append({"batchSize": batch, "workers": workers, "rollouts": n, "wall_s": wall, "rollouts_per_s": n / wall})
            print(f"batchSize {batch} workers {workers}: {n} rollouts in {wall:.2f}s = {n / wall:.0f}/s",
                  file=sys.stderr, flush=True)
    same = {b: all(p == ps[0] for p in ps) for b, ps in prints.items()}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "rollouts_vs_workers.json").write_text(json.dumps({"busy_ms": args.busy_ms, "rows": rows,
                                                                   "identical_across_workers": same}, indent=2))
    print(f"busy_ms {args.busy_ms} per rollout; cores: {os.cpu_count()}")
    print("| batchSize | workers | rollouts | wall s | rollouts/s | primitives identical across workers |")
    print("| --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| {r['batchSize']} | {r['workers']} | {r['rollouts']} | {r['wall_s']:.2f} | {r['rollouts_per_s']:.0f} | "
              f"{same[r['batchSize']]} |")


if __name__ == "__main__":
    main()
