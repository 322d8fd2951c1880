"""Rollouts per second through the whole framework: the local pool against Ray, 1 and 2 workers.

Two workloads: ``synthetic`` runs tests/runs/structure_small.yaml with ``busy_ms`` of CPU per
rollout standing in for a simulator; ``darwin`` runs learning_structures/darwin_slopes.yaml
(all eight steps, ``maxRollouts`` each) with episodes of ``--episode-s`` simulated seconds.
Every configuration runs in this process, one after another, with ``batchSize`` rollouts per
policy. Reported per configuration: the wall time of the whole run (start-up included: a
local Ray takes seconds to start), the steady rate (rollouts between the first and the last
recorded one, over the time between them), and whether the primitives are identical to the
first configuration's.

    .venv/bin/python benchmarks/executors.py --task synthetic --busy-ms 20
    .venv/bin/python benchmarks/executors.py --task darwin --episode-s 10 --rollouts 8

Writes runs/bench/executors-TASK.json and prints a Markdown table.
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

from f3l_cli.recording.mcap_io import read_messages  # noqa: E402
from f3l_cli.runs.results import fingerprints  # noqa: E402
from f3l_cli.runs.session import load_plan, start  # noqa: E402


def workload(args) -> tuple[Path, list[str]]:
    if args.task == "synthetic":
        return ROOT / "tests" / "runs" / "structure_small.yaml", [f"task.options.busy_ms={args.busy_ms}",
                                                                   "defaults.testEvery=0"]
    half = args.episode_s / 2
    return ROOT / "learning_structures" / "darwin_slopes.yaml", [
        f"task.options.fade_s={half}", f"task.options.hold_s={half}", f"defaults.maxRollouts={args.rollouts}",
        "defaults.testEvery=0"]


def measure(structure: Path, overrides: list[str], executor: str, workers: int, run_dir: Path) -> dict:
    t0 = time.perf_counter()
    rd = start(structure, out=None, run_dir=run_dir, seed=None, workers=workers, overrides=overrides,
               argv=["bench"], progress=False, executor=executor)
    wall = time.perf_counter() - t0
    stamps = sorted(t for _, t, _ in read_messages(rd.recording, ["/f3l/rollout"]))
    steady = (len(stamps) - 1) / ((stamps[-1] - stamps[0]) / 1e9) if len(stamps) > 1 else float("nan")
    prints = {n: p["sha256"] for n, p in fingerprints(load_plan(rd), rd).items()}
    return {"executor": executor, "workers": workers, "rollouts": len(stamps), "wall_s": wall,
            "rollouts_per_s": len(stamps) / wall, "steady_rollouts_per_s": steady, "fingerprints": prints}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--task", choices=["synthetic", "darwin"], default="synthetic")
    ap.add_argument("--busy-ms", type=float, default=20.0, help="synthetic: CPU ms per rollout")
    ap.add_argument("--episode-s", type=float, default=10.0, help="darwin: simulated seconds per episode")
    ap.add_argument("--rollouts", type=int, default=8, help="darwin: maxRollouts of every step")
    ap.add_argument("--batch", type=int, default=4, help="batchSize")
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--executors", nargs="+", default=["local", "ray"])
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "bench")
    args = ap.parse_args()
    structure, overrides = workload(args)
    overrides.append(f"defaults.batchSize={args.batch}")
    stamp = time.strftime("%Y%m%d-%H%M%S")
    rows = []
    for executor in args.executors:
        for workers in args.workers:
            row = measure(structure, overrides, executor, workers, args.out / f"executors-{stamp}" / f"{executor}-w{workers}")
            rows.append(row)
            print(f"{executor} workers {workers}: {row['rollouts']} rollouts in {row['wall_s']:.1f}s "
                  f"({row['rollouts_per_s']:.2f}/s; steady {row['steady_rollouts_per_s']:.2f}/s)",
                  file=sys.stderr, flush=True)
    for row in rows:
        row["identical"] = row["fingerprints"] == rows[0]["fingerprints"]
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / f"executors-{args.task}.json").write_text(json.dumps(
        {"args": {k: str(v) for k, v in vars(args).items()}, "overrides": overrides, "cpus": os.cpu_count(),
         "load_average": os.getloadavg(), "rows": rows}, indent=2))
    print(f"{args.task}: {' '.join(overrides)}; {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}")
    print("| executor | workers | rollouts | wall s | rollouts/s (wall) | rollouts/s (steady) | same primitives |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| {r['executor']} | {r['workers']} | {r['rollouts']} | {r['wall_s']:.1f} | {r['rollouts_per_s']:.2f} | "
              f"{r['steady_rollouts_per_s']:.2f} | {'yes' if r['identical'] else 'NO'} |")


if __name__ == "__main__":
    main()
