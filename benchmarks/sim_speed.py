"""Simulated seconds per wall second on one core for a 100 s flat-ground episode, and where the
time goes (physics step, sensing, controller), for the default settings and the speed levers.

Usage: python benchmarks/sim_speed.py [--seconds 100] [--quick]
Writes runs/sim_speed.json and runs/sim_speed.md (the Markdown table is also printed).
--quick runs only the default configuration.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from f3l_cli.sim import episode  # noqa: E402

CONFIGS = [  # label, rigid upper body, physics Hz, solver iterations
    ("default: arms/head welded, 500 Hz, 50 iterations", True, 500.0, 50),
    ("20 servoed joints, 500 Hz, 50 iterations", False, 500.0, 50),
    ("welded, 500 Hz, 30 iterations", True, 500.0, 30),
    ("welded, 375 Hz, 50 iterations", True, 375.0, 50),
    ("welded, 250 Hz, 50 iterations", True, 250.0, 50),
]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=100.0)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})  # one core
    rows = []
    for label, rigid, hz, iterations in CONFIGS[:1] if args.quick else CONFIGS:
        r = episode.run(episode.EpisodeConfig(duration_s=args.seconds, fade_s=0.0, rigid_upper=rigid,
                                              physics_hz=hz, solver_iterations=iterations))
        other = r.wall_seconds - sum(r.profile.values())
        rows.append({"config": label, "rigid_upper": rigid, "physics_hz": hz, "solver_iterations": iterations,
                     "sim_seconds": r.sim_seconds, "wall_seconds": r.wall_seconds,
                     "speed_factor": r.sim_seconds / r.wall_seconds, "fell": r.fell, "fall_time": r.fall_time,
                     "distance_forward": r.distance_forward,
                     "profile_fraction": {**{k: v / r.wall_seconds for k, v in r.profile.items()},
                                          "setup_and_bookkeeping": other / r.wall_seconds}})
        print(f"{label}: {rows[-1]['speed_factor']:.2f}x", flush=True)
    lines = ["| configuration | sim s / wall s | fell | physics | sensing | controller | other |",
             "|---|---|---|---|---|---|---|"]
    for row in rows:
        f = row["profile_fraction"]
        fell = f"at {row['fall_time']:.1f} s" if row["fell"] else "no"
        lines.append(f"| {row['config']} | {row['speed_factor']:.2f} | {fell} | {f['physics']:.0%} | "
                     f"{f['sensing']:.0%} | {f['controller']:.0%} | {f['setup_and_bookkeeping']:.0%} |")
    table = "\n".join(lines)
    Path("runs").mkdir(exist_ok=True)
    Path("runs/sim_speed.json").write_text(json.dumps(
        {"machine": platform.processor() or platform.machine(), "python": platform.python_version(),
         "seconds": args.seconds, "rows": rows}, indent=1))
    Path("runs/sim_speed.md").write_text(table + "\n")
    print(table)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
