"""Random moves of the five frontal parameters at one slope, or one gait across slopes: MuJoCo,
the thesis' 67 + 33 s episode, 0.5° of servo and IMU noise, noise seeds 1, 2 (and 3 for a gait).

What a wide search of the frontal offsets and amplitudes can find uphill (notebook section 17):

    python benchmarks/research/frontal_moves.py moves --s-frontal -0.135 --moves 48 --seed 7
    python benchmarks/research/frontal_moves.py moves --s-frontal -0.135 --center '{"O_hPitch": -57.3, ...}' --half 8
    python benchmarks/research/frontal_moves.py gait '{"O_hPitch": -57.3, ...}' --slopes -0.18,-0.135,0

and what rounds that narrow around the best so far find (notebook section 18):

    python benchmarks/research/frontal_moves.py narrow --s-frontal -0.135 --rounds 24,16,16,16 --seed 11
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from f3l_cli.sim.batch import walk_batch
from f3l_cli.sim.defaults import DEFAULTS
from f3l_cli.sim.episode_config import EpisodeConfig, Noise

# half-widths (degrees) of the uniform draw around the defaults
HALF = {"O_hPitch": 40.0, "O_kPitch": 25.0, "O_aPitch": 20.0, "A_flexHip": 12.0, "A_flexKnee": 20.0}
NOISE = 0.0087  # 0.5° on each servo target and on the IMU heading


def walks(params: dict, s_frontal: float, s_lateral: float, seeds) -> list[EpisodeConfig]:
    return [EpisodeConfig(s_frontal=s_frontal, s_lateral=s_lateral, params=params, engine="mujoco",
                          noise=Noise(imu_rad=NOISE, servo_rad=NOISE, seed=s)) for s in seeds]


def summary(result) -> str:
    fell = f"fell at {result.fall_time:.0f} s" if result.fell else "no fall"
    return f"{fell}, {result.distance_forward:.2f} m, cost {result.cost:.3f}"


def moves(s_frontal: float, n: int, seed: int, center: dict, half: float | None) -> None:
    """n moves drawn around `center` (the defaults where it names no value), each parameter in
    +-`half` (else in +-HALF's)."""
    rng = np.random.default_rng(seed)
    drawn = [{k: center.get(k, DEFAULTS[k]) + rng.uniform(-(half or h), half or h) for k, h in HALF.items()}
             for _ in range(n)]
    results = walk_batch([c for m in drawn for c in walks(m, s_frontal, 0.0, (1, 2))])
    both = 0
    for j, m in enumerate(drawn):
        pair = results[2 * j: 2 * j + 2]
        both += not any(r.fell for r in pair)
        if not all(r.fell for r in pair):
            print(json.dumps({k: round(v, 1) for k, v in m.items()}), "|", "; ".join(summary(r) for r in pair))
    print(f"{both} of {n} moves walked at s_frontal {s_frontal} without a fall in both noisy walks")


def narrow(s_frontal: float, sizes: list[int], seed: int, shrink: float) -> None:
    """Rounds of moves (sizes[r] of them), round r drawn in +-HALF * shrink^r around the move with
    the lowest mean cost so far over its two noisy walks, a fall adding 20 (the runs' ranking)."""
    rng = np.random.default_rng(seed)
    best = (float("inf"), {k: DEFAULTS[k] for k in HALF})
    for r, n in enumerate(sizes):
        w = shrink ** r
        drawn = [{k: best[1][k] + rng.uniform(-h * w, h * w) for k, h in HALF.items()} for _ in range(n)]
        results = walk_batch([c for m in drawn for c in walks(m, s_frontal, 0.0, (1, 2))])
        both = 0
        for j, m in enumerate(drawn):
            pair = results[2 * j: 2 * j + 2]
            both += not any(p.fell for p in pair)
            mean = float(np.mean([p.cost + 20.0 * p.fell for p in pair]))
            if mean < best[0]:
                best = (mean, m)
        print(f"round {r} (spread x {w:.3f}): {both} of {n} moves walked both; best mean {best[0]:.3f}",
              json.dumps({k: round(v, 1) for k, v in best[1].items()}), flush=True)


def gait(params: dict, slopes: list[float], s_lateral: float) -> None:
    results = walk_batch([c for sf in slopes for c in walks(params, sf, s_lateral, (1, 2, 3))])
    for i, sf in enumerate(slopes):
        print(f"s_frontal {sf:+.3f}:", "; ".join(summary(r) for r in results[3 * i: 3 * i + 3]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="what", required=True)
    m = sub.add_parser("moves")
    m.add_argument("--s-frontal", type=float, required=True)
    m.add_argument("--moves", type=int, default=48)
    m.add_argument("--seed", type=int, default=7)
    m.add_argument("--center", default="{}", help="JSON object: the gait the moves are drawn around")
    m.add_argument("--half", type=float, help="one half-width for all five parameters (degrees)")
    n = sub.add_parser("narrow")
    n.add_argument("--s-frontal", type=float, required=True)
    n.add_argument("--rounds", default="24,16,16,16", help="moves per round, comma-separated")
    n.add_argument("--seed", type=int, default=11)
    n.add_argument("--shrink", type=float, default=0.5, help="each round's spread over the previous one's")
    g = sub.add_parser("gait")
    g.add_argument("params", help="JSON object of parameter targets")
    g.add_argument("--slopes", default="-0.18,-0.135,-0.09,-0.045,0,0.09,0.18")
    g.add_argument("--s-lateral", type=float, default=0.0)
    args = parser.parse_args()
    if args.what == "moves":
        moves(args.s_frontal, args.moves, args.seed, json.loads(args.center), args.half)
    elif args.what == "narrow":
        narrow(args.s_frontal, [int(x) for x in args.rounds.split(",")], args.seed, args.shrink)
    else:
        gait(json.loads(args.params), [float(x) for x in args.slopes.split(",")], args.s_lateral)


if __name__ == "__main__":
    main()
