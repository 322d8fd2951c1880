"""The baseline (no learning) 9×9 grid of Figs. 5.13 / 5.17 "before": default parameters on
every (s_frontal, s_lateral) cell over ±0.16 rad, with or without the ankle feedbacks.

Usage: python benchmarks/darwin_baseline_grid.py --ankle-feedback on|off [--engine pybullet|mujoco] [--n 9]
       [--limit 0.16] [--physics-hz 500]
       python benchmarks/darwin_baseline_grid.py --compare FIRST.json SECOND.json
Writes runs/darwin_baseline_grid_ankle_<on|off>[_<rate>hz][_mujoco].json (rewritten after every cell, so a
partial run keeps its cells) and prints a Markdown table of costs (F = fell) to stdout when done.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from f3l_cli.bench.grid_table import markdown  # noqa: E402
from f3l_cli.sim.simulation import ENGINES  # noqa: E402
from f3l_cli.tasks.darwin_slopes import DarwinSlopes  # noqa: E402


def compare(first: Path, second: Path) -> int:
    """Mean cost difference first − second over matching cells, and how many cells each wins."""
    a, b = (json.loads(p.read_text())["cells"] for p in (first, second))
    key = lambda c: (round(c["s_frontal"], 6), round(c["s_lateral"], 6))  # noqa: E731
    other = {key(c): c["cost"] for c in b}
    diff = np.array([c["cost"] - other[key(c)] for c in a if key(c) in other])
    print(f"{first} − {second}: mean {diff.mean():+.4g} over {diff.size} cells; "
          f"lower in {(diff < 0).sum()}, higher in {(diff > 0).sum()}")
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--compare", nargs=2, type=Path, metavar=("FIRST.json", "SECOND.json"),
                    help="compare two finished grids instead of running one")
    ap.add_argument("--ankle-feedback", choices=("on", "off"))
    ap.add_argument("--n", type=int, default=9)
    ap.add_argument("--limit", type=float, default=0.16)
    ap.add_argument("--physics-hz", type=float, default=500.0)
    ap.add_argument("--engine", choices=ENGINES, default="pybullet")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    if args.compare:
        return compare(*args.compare)
    if args.ankle_feedback is None:
        ap.error("--ankle-feedback on|off is required (or --compare)")
    rate = "" if args.physics_hz == 500.0 else f"_{args.physics_hz:g}hz"
    engine = "" if args.engine == "pybullet" else f"_{args.engine}"
    out = args.out or Path("runs") / f"darwin_baseline_grid_ankle_{args.ankle_feedback}{rate}{engine}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    task = DarwinSlopes(ankle_feedback=args.ankle_feedback == "on", physics_hz=args.physics_hz, engine=args.engine)
    values = np.linspace(-args.limit, args.limit, args.n)
    defaults = np.array(list(DarwinSlopes.parameters.values()))
    cells = []
    started = time.perf_counter()
    for f in values:
        for s in values:
            r = task.rollout([f, s], defaults)
            cells.append({"s_frontal": float(f), "s_lateral": float(s), "cost": r.cost, "fell": r.fell,
                          "fall_time": r.fall_time, "distance_forward": r.distance_forward,
                          "final_heading_deg": r.summary()["final_heading_deg"],
                          "wall_seconds": r.wall_seconds})
            print(f"({f:+.2f}, {s:+.2f}) cost {r.cost:.4g} fell {r.fell}", file=sys.stderr, flush=True)
            out.write_text(json.dumps({"ankle_feedback": args.ankle_feedback == "on",
                                       "task_options": task.options, "cells": cells,
                                       "wall_seconds": time.perf_counter() - started}, indent=1))
    costs = np.array([c["cost"] for c in cells])
    print(f"{args.engine}, ankle feedback {args.ankle_feedback}: mean cost {costs.mean():.4g}, "
          f"falls {sum(c['fell'] for c in cells)}/{len(cells)}, median {np.median(costs):.4g}\n")
    print(markdown(cells, values, values))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
