"""The MuJoCo servo's velocity gain against servo noise: how often the default gait falls on a slope.

Usage: python benchmarks/mujoco_servo_noise.py [--kv 30 25 20 15 10] [--noise-deg 0.5] [--walks 10]
       [--slope S_FRONTAL S_LATERAL] [--seconds 50]

Each walk is the training episode of darwin_slopes_mujoco.yaml (fade 67 %, hold 33 % of
--seconds) with --noise-deg of servo and IMU noise, noise seeds 1..--walks. The gain is set on the
compiled model (robots/make_mjcf.py's VELOCITY_GAIN is the committed one), so one process measures
every gain. Two worker processes; prints one line per gain. Measured 2026-12-19 (make_mjcf.py's
comment has the numbers): at 0.5 deg the gait falls in 6 of 6 walks at kv 30, 9 of 10 at 25 and in
none at 20, 15 or 10; at 0.74 deg 20 falls in 6 of 6 and 15 in none.
"""

from __future__ import annotations

import argparse
import math
import os
from concurrent.futures import ProcessPoolExecutor

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402


def walk(job: tuple) -> tuple:
    kv, noise, seed, s_frontal, s_lateral, seconds = job
    from f3l_cli.sim import episode, mujoco_sim, simulation
    from f3l_cli.tasks.darwin_slopes import DarwinSlopes

    template = mujoco_sim.model(True)  # a new simulation steps a copy of it, made at its first reset
    template.actuator_gainprm[:, 0] = kv
    template.actuator_biasprm[:, 2] = -kv
    task = DarwinSlopes(engine="mujoco", fade_s=seconds * 0.67, hold_s=seconds * 0.33, servo_noise=noise,
                        imu_noise=noise, seed=seed)
    config = task.config([s_frontal, s_lateral], np.array(list(task.parameters.values())))
    r = episode.walk(config, sim=simulation.create("mujoco"))
    return kv, r.fell, r.fall_time, r.cost, r.distance_forward


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kv", type=float, nargs="+", default=[30.0, 25.0, 20.0, 15.0, 10.0])
    ap.add_argument("--noise-deg", type=float, default=0.5)
    ap.add_argument("--walks", type=int, default=10)
    ap.add_argument("--slope", type=float, nargs=2, default=[0.0, 0.0], metavar=("S_FRONTAL", "S_LATERAL"))
    ap.add_argument("--seconds", type=float, default=50.0)
    args = ap.parse_args()
    noise = math.radians(args.noise_deg)
    jobs = [(kv, noise, seed, *args.slope, args.seconds) for kv in args.kv for seed in range(1, args.walks + 1)]
    with ProcessPoolExecutor(2) as pool:
        results = list(pool.map(walk, jobs))
    print(f"servo and IMU noise {args.noise_deg} deg, slope {tuple(args.slope)}, {args.seconds:g} s walks")
    for kv in args.kv:
        mine = [r for r in results if r[0] == kv]
        falls = [round(r[2], 1) for r in mine if r[1]]
        print(f"kv {kv:g}: falls {len(falls)}/{len(mine)} at {falls} s; median cost {np.median([r[3] for r in mine]):.3f}, "
              f"median distance {np.median([r[4] for r in mine]):.2f} m")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
