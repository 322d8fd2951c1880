"""The ankle pitch feedback's sign: where the defaults' weight stands on their soles, and how they
walk uphill, with η_pitch scaled by a gain (1 = `DEFAULTS`, negative = the other sign; notebook
section 19). MuJoCo unless told; the defaults' gait.

    python benchmarks/research/ankle_feedback.py balance --gains 1,0,-1,-3,-5,-10,-20,-40 [--engine pybullet]
    python benchmarks/research/ankle_feedback.py uphill --gains 1,0,-1,-3 --slopes=0,-0.04,-0.08,-0.135
    python benchmarks/research/ankle_feedback.py uphill --gains 1 --slopes=0,-0.04,-0.08 --kv 15,30,60,150
    python benchmarks/research/ankle_feedback.py uphill --gains 1 --slopes=0,-0.04,-0.08,-0.135 --cone elliptic --impratio 10
    python benchmarks/research/ankle_feedback.py sweep --gains 1,-3,-5,-8 --seeds 11,12,13
    python benchmarks/research/ankle_feedback.py basin --gains 1,-3,-5 --s-frontal=-0.135 --seed 21 --noise 0.0087

`balance`: 20 s on flat ground from the start, no noise: the mean Σ front − Σ back pad force and
(MuJoCo) the whole robot's centre of mass ahead of the pads' centre, over the last 18 s.
`uphill`: 20 s walks with the slope there from the start, no noise (`--kv`: the velocity servo's
gain; `--cone`, `--impratio`: MuJoCo's friction cone), to rule out the servo and the friction.
`sweep`: the thesis' 67 + 33 s episode with --noise rad of servo and IMU noise (default 0.5°) at
16 of the structures' training states (step 1's line, step 3's line, diagonals of step 5.1's
box; none a grid cell but the two axes), one walk per noise seed: falls, and each walk's fall
time and thesis cost.
`basin`: section 17's uphill lean and --moves random moves within ±--half° of it (the five frontal
parameters), one noisy walk each of the thesis' episode (noise seed 100 + the move's number,
the lean's 100): how many walk, at each gain.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import replace

import numpy as np

from f3l_cli.sim.batch import walk_batch
from f3l_cli.sim.defaults import DEFAULTS
from f3l_cli.sim.episode import Episode
from f3l_cli.sim.episode_config import EpisodeConfig, Noise
from f3l_cli.sim.model import PAD_ORDER

NOISE = math.radians(0.5)  # on each servo target and on the IMU heading (the structures round it to 0.0087)
TRAINING_STATES = [(-0.045, 0), (-0.09, 0), (-0.135, 0), (-0.18, 0), (0.045, 0), (0.09, 0), (0.135, 0), (0.18, 0),
                   (0, 0.09), (0, -0.09), (0, 0.18), (0, -0.18), (-0.09, 0.09), (0.09, -0.09), (-0.135, 0.135),
                   (0.135, 0.135)]


def gained(gain: float) -> dict:
    return {**DEFAULTS, "eta_pitch": DEFAULTS["eta_pitch"] * gain}


def floats(text: str) -> list[float]:
    return [float(v) for v in text.split(",")]


def balance(args) -> None:
    pads = list(np.ravel(PAD_ORDER))
    for gain in floats(args.gains):
        episode = Episode(EpisodeConfig(params=gained(gain), engine=args.engine, fade_s=0.0, hold_s=20.0))
        front_back, ahead, step = [], [], 0
        while episode.step():
            step += 1
            if step > 250:  # after the first 2 s
                front_back.append(episode.sim.sense().pads.front_minus_back())
                if args.engine == "mujoco":
                    feet = np.mean([episode.sim.link_position(p)[0] for p in pads])
                    ahead.append(episode.sim.data.subtree_com[1][0] - feet)
        r = episode.result()
        com = f"; centre of mass {100 * np.mean(ahead):+.2f} cm ahead of the pads' centre" if ahead else ""
        print(f"{args.engine} gain {gain:g}: {'fell at %.1f s' % r.fall_time if r.fell else 'walks'}; "
              f"front - back {np.mean(front_back):+.2f} N (sd {np.std(front_back):.2f}){com}", flush=True)


def uphill(args) -> None:
    from f3l_cli.sim import episode, mujoco_sim, simulation

    template = mujoco_sim.model(True)  # a new simulation steps a copy of it, made at its first reset
    for kv in floats(args.kv) if args.kv else [None]:
        if kv is not None:
            template.actuator_gainprm[:, 0] = kv
            template.actuator_biasprm[:, 2] = -kv
        template.opt.cone = 1 if args.cone == "elliptic" else 0
        template.opt.impratio = args.impratio
        for gain in floats(args.gains):
            for s in floats(args.slopes):
                config = EpisodeConfig(s_frontal=s, params=gained(gain), engine="mujoco", fade_s=0.0, hold_s=20.0)
                r = episode.walk(config, sim=simulation.create("mujoco"))  # a fresh copy of the template
                label = f"kv {kv:g}, " if kv is not None else ""
                print(f"{label}{args.cone} cone, impratio {args.impratio:g}, gain {gain:g}, s_frontal "
                      f"{config.s_frontal:+.3f}: {'fell at %.2f s' % r.fall_time if r.fell else 'walks'}, "
                      f"{r.distance_forward:+.2f} m", flush=True)


def sweep(args) -> None:
    seeds = [int(s) for s in args.seeds.split(",")]
    for gain in floats(args.gains):
        base = EpisodeConfig(params=gained(gain), engine="mujoco")
        noise = [Noise(imu_rad=args.noise, servo_rad=args.noise, seed=seed) for seed in seeds]
        configs = [replace(base, s_frontal=sf, s_lateral=sl, noise=n) for sf, sl in TRAINING_STATES for n in noise]
        results = walk_batch(configs)
        print(f"gain {gain:g} (eta_pitch {DEFAULTS['eta_pitch'] * gain:g}): "
              f"{sum(r.fell for r in results)} of {len(results)} walks fell", flush=True)
        for i, (sf, sl) in enumerate(TRAINING_STATES):
            mine = results[i * len(seeds):(i + 1) * len(seeds)]
            print(f"  ({sf:+.3f}, {sl:+.3f}): " + " ".join(
                f"{'fell %.0f s' % r.fall_time if r.fell else 'ok'}/{r.cost:.2f}" for r in mine), flush=True)


LEAN = {"O_hPitch": -57.3, "O_kPitch": 48.1, "O_aPitch": 25.3, "A_flexHip": 22.8, "A_flexKnee": 42.1}


def basin(args) -> None:
    rng = np.random.default_rng(args.seed)
    moves = [dict(LEAN)] + [{k: v + rng.uniform(-args.half, args.half) for k, v in LEAN.items()}
                            for _ in range(args.moves)]
    for gain in floats(args.gains):
        configs = [EpisodeConfig(s_frontal=args.s_frontal, params={**gained(gain), **move}, engine="mujoco",
                                 noise=Noise(imu_rad=args.noise, servo_rad=args.noise, seed=100 + i))
                   for i, move in enumerate(moves)]
        results = walk_batch(configs)
        lean = results[0]
        print(f"gain {gain:g} at s_frontal {args.s_frontal:+.3f}: the lean "
              f"{'fell at %.0f s' % lean.fall_time if lean.fell else 'walks'} (cost {lean.cost:.3f}); "
              f"{sum(not r.fell for r in results)} of {len(results)} walk", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="what", required=True)
    b = sub.add_parser("balance")
    b.add_argument("--gains", default="1,0,-1,-3,-5")
    b.add_argument("--engine", default="mujoco", choices=("mujoco", "pybullet"))
    u = sub.add_parser("uphill")
    u.add_argument("--gains", default="1")
    u.add_argument("--slopes", default="0,-0.04,-0.08,-0.135")
    u.add_argument("--kv", default="")
    u.add_argument("--cone", default="pyramidal", choices=("pyramidal", "elliptic"))
    u.add_argument("--impratio", type=float, default=1.0)
    s = sub.add_parser("sweep")
    s.add_argument("--gains", default="1,-3,-5,-8")
    s.add_argument("--seeds", default="11,12,13")
    s.add_argument("--noise", type=float, default=NOISE)
    n = sub.add_parser("basin")
    n.add_argument("--gains", default="1,-3,-5")
    n.add_argument("--s-frontal", type=float, default=-0.135)
    n.add_argument("--moves", type=int, default=24)
    n.add_argument("--half", type=float, default=8.0)
    n.add_argument("--seed", type=int, default=21)
    n.add_argument("--noise", type=float, default=NOISE)
    args = ap.parse_args()
    {"balance": balance, "uphill": uphill, "sweep": sweep, "basin": basin}[args.what](args)


if __name__ == "__main__":
    main()
