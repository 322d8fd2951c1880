"""CPU time per learning iteration of every learner on every problem of docs/peers.md.

The benchmark's own ms/iteration is wall time (perf_counter), which on a shared, loaded machine
counts the time other processes held the core. This measures the same iteration (draw the
state, sample, accumulated mean, train; the cost and the evaluations excluded) with the
process's CPU clock, one run of each learner with the comparison's settings and budget, and
writes runs/bench/peers/timing.json.

    OPENBLAS_NUM_THREADS=1 nice -n 19 .venv/bin/python benchmarks/peers_timing.py
"""

import json
import time
from pathlib import Path

from f3l_cli.bench import chapter3, contextual
from f3l_cli.bench.protocol import learn_once, start_run

BUDGET = {"triangular": 12000, "bivariate": 12000, "landscape": 12000, "sphere": 10000, "rosenbrock": 42500}


def cpu_ms_per_iteration(problem, learner: str, rollouts: int) -> float:
    task, unit, rng = start_run(problem, learner, rollouts, 300 if learner == "crkr++" else None, repeat=0, seed=0)
    lo, hi = problem.box()
    spent = sum(learn_once(unit, task, rng, lo, hi, time.process_time) for _ in range(rollouts))
    return 1e3 * spent / rollouts


def main() -> None:
    rows = {}
    for name, rollouts in BUDGET.items():
        problem = (chapter3.PROBLEMS | contextual.PROBLEMS)[name]
        for learner in ("crkr++", "creps", "ccmaes"):
            rows[f"{name}/{learner}"] = ms = cpu_ms_per_iteration(problem, learner, rollouts)
            print(f"{name:12s} {learner:8s} {ms:.3f} ms CPU per iteration", flush=True)
    out = Path("runs/bench/peers/timing.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(rows, indent=1))
    print(out)


if __name__ == "__main__":
    main()
