"""Rollouts per second through the whole framework: the local pool against Ray, 1 and 2 workers.

Two workloads: ``synthetic`` runs tests/runs/structure_small.yaml with ``busy_ms`` of CPU per
rollout standing in for a simulator; ``darwin`` runs learning_structures/darwin_slopes.yaml
(all eight steps, ``maxRollouts`` each) with episodes of ``--episode-s`` simulated seconds.
Every configuration runs in this process, one after another, with ``batchSize`` rollouts per
policy. Reported per configuration: the wall time of the whole run (start-up included: a
local Ray takes seconds to start), the steady rate (rollouts between the first and the last
recorded one, over the time between them), and whether the primitives are identical to the
first configuration's.

A third, ``batch``, is the executors alone on the robot task on MuJoCo, which has a batch
entry point: one submission of 2 × ``--robots`` noisy episodes of ``--episode-s`` simulated
seconds, after a warm-up submission of one episode per worker (the engine's start-up), handed
to each worker in chunks (one per worker: 1 worker walks all of them as one batch, 2 workers
half each) and, for comparison, one episode per worker call. Reported: the submission's wall
time and rollouts per second, and whether every outcome is the first configuration's.

    .venv/bin/python benchmarks/executors.py --task synthetic --busy-ms 20
    .venv/bin/python benchmarks/executors.py --task darwin --episode-s 10 --rollouts 8
    .venv/bin/python benchmarks/executors.py --task batch --episode-s 10 --robots 8 --executors local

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

from f3l_cli.execution.executor import make_executor  # noqa: E402
from f3l_cli.f3l.seeds import TASK_STREAM, task_seed  # noqa: E402
from f3l_cli.recording.mcap_io import read_messages  # noqa: E402
from f3l_cli.runs.results import fingerprints  # noqa: E402
from f3l_cli.runs.session import load_plan, start  # noqa: E402
from f3l_cli.tasks.darwin_slopes import DarwinSlopes  # noqa: E402
from f3l_cli.tasks.registry import TaskRef  # noqa: E402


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


def measure_batch(args, executor: str, workers: int, chunked: bool) -> dict:
    """One submission of 2 × ``robots`` episodes after a warm-up, in chunks or one per call."""
    half = args.episode_s / 2
    ref = TaskRef("darwin_slopes", {"engine": "mujoco", "fade_s": half, "hold_s": half, "servo_noise": 0.03,
                                    "imu_noise": 0.01})
    defaults = tuple(DarwinSlopes.parameters.values())
    states = [(0.15 * (i % 5 - 2) / 2, 0.05 * (i % 3 - 1)) for i in range(2 * args.robots)]
    jobs = [(state, defaults) for state in states]
    seeds = [task_seed(1, "bench", TASK_STREAM, i) for i in range(len(jobs))]
    pool = make_executor(ref, workers, executor, stoppable=True)  # a pool even for one worker
    try:
        pool.batches = pool.batches and chunked
        for warm_up in pool.submit(jobs[:workers], seeds[:workers]):  # the engine starts in every worker
            warm_up.result()
        t0 = time.perf_counter()
        outcomes = [f.result() for f in pool.submit(jobs, seeds)]
        wall = time.perf_counter() - t0
    finally:
        pool.close()
    return {"executor": executor, "workers": workers, "chunked": chunked, "rollouts": len(jobs), "wall_s": wall,
            "rollouts_per_s": len(jobs) / wall, "outcomes": [[o.cost, o.error, o.info] for o in outcomes]}


def main_batch(args) -> None:
    rows = []
    for executor in args.executors:
        for workers in args.workers:
            for chunked in (True, False):
                row = measure_batch(args, executor, workers, chunked)
                rows.append(row)
                print(f"{executor} workers {workers} {'chunks' if chunked else 'one per call'}: {row['rollouts']} "
                      f"episodes in {row['wall_s']:.1f}s ({row['rollouts_per_s']:.2f}/s)", file=sys.stderr, flush=True)
    for row in rows:
        row["identical"] = row["outcomes"] == rows[0]["outcomes"]
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "executors-batch.json").write_text(json.dumps(
        {"args": {k: str(v) for k, v in vars(args).items()}, "cpus": os.cpu_count(),
         "load_average": os.getloadavg(), "rows": rows}, indent=2))
    print(f"batch: {2 * args.robots} MuJoCo episodes of {args.episode_s:g} s with servo and IMU noise; "
          f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}")
    print("| executor | workers | chunks | worker calls | episodes | wall s | rollouts/s | same outcomes |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        calls = min(r["workers"], r["rollouts"]) if r["chunked"] else r["rollouts"]
        print(f"| {r['executor']} | {r['workers']} | {'yes' if r['chunked'] else 'no'} | {calls} | {r['rollouts']} | "
              f"{r['wall_s']:.1f} | {r['rollouts_per_s']:.2f} | {'yes' if r['identical'] else 'NO'} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--task", choices=["synthetic", "darwin", "batch"], default="synthetic")
    ap.add_argument("--busy-ms", type=float, default=20.0, help="synthetic: CPU ms per rollout")
    ap.add_argument("--episode-s", type=float, default=10.0, help="darwin: simulated seconds per episode")
    ap.add_argument("--rollouts", type=int, default=8, help="darwin: maxRollouts of every step")
    ap.add_argument("--robots", type=int, default=8, help="batch: the submission has twice as many episodes")
    ap.add_argument("--batch", type=int, default=4, help="batchSize")
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--executors", nargs="+", default=["local", "ray"])
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "bench")
    args = ap.parse_args()
    if args.task == "batch":
        main_batch(args)
        return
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
