"""Heading drift on flat ground with and without the direction feedback, under servo and IMU
noise (the model itself is symmetric and walks straight open-loop; a real robot is not).

Each seed walks 100 s twice, with the same noise, feedback off and on. Two processes at a time.

Usage: python benchmarks/darwin_drift.py [--seeds 1 2 3 4] [--servo-noise 0.02] [--imu-noise 0.002]
Writes runs/darwin_drift.json and prints a Markdown table.
"""

from __future__ import annotations

import argparse
import json
import os
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


def walk(args: tuple[int, bool, float, float]) -> dict:
    from f3l_cli.sim import episode
    from f3l_cli.sim.feedback import FeedbackSwitches

    seed, direction, servo, imu = args
    result = episode.walk(episode.EpisodeConfig(
        duration_s=100.0, fade_s=0.0, switches=FeedbackSwitches(direction=direction),
        noise=episode.Noise(servo_rad=servo, imu_rad=imu, seed=seed)))
    return {"seed": seed, "direction_feedback": direction, **result.summary()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4])
    ap.add_argument("--servo-noise", type=float, default=0.02)
    ap.add_argument("--imu-noise", type=float, default=0.002)
    args = ap.parse_args()
    jobs = [(s, d, args.servo_noise, args.imu_noise) for s in args.seeds for d in (False, True)]
    with ProcessPoolExecutor(2) as pool:
        rows = list(pool.map(walk, jobs))
    out = Path("runs/darwin_drift.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"servo_noise": args.servo_noise, "imu_noise": args.imu_noise, "runs": rows}, indent=1))
    print(f"servo noise {args.servo_noise} rad, IMU noise {args.imu_noise} rad, 100 s flat\n")
    print("| seed | direction feedback | fell | distance (m) | final heading error (deg) |\n|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['seed']} | {'on' if r['direction_feedback'] else 'off'} | {'yes' if r['fell'] else 'no'} "
              f"| {r['distance_forward']:.2f} | {r['final_heading_error_deg']:+.1f} |")
    for d in (False, True):
        errs = [abs(r["final_heading_error_deg"]) for r in rows if r["direction_feedback"] == d]
        print(f"\nmean |final heading error|, feedback {'on' if d else 'off'}: {sum(errs) / len(errs):.1f} deg")
    print(out)


if __name__ == "__main__":
    main()
