"""The issue's "Done when" walking checks, each a full episode with default parameters unless
said otherwise: flat ground with and without direction feedback (100 s), turning to a 30° goal
(60 s), gentle and steep slopes (fade 67 s + hold 33 s), and a hand-chosen parameter change on
a steep slope.

Usage: python benchmarks/darwin_checks.py [--engine pybullet|mujoco] [--only NAME ...] [--physics-hz 500]
       [--solver-iterations 50]
Writes runs/darwin_checks.json (runs/darwin_checks_mujoco.json for MuJoCo; or --out) and prints a
Markdown table.
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from f3l_cli.sim import episode  # noqa: E402
from f3l_cli.sim.feedback import FeedbackSwitches  # noqa: E402
from f3l_cli.sim.simulation import ENGINES  # noqa: E402

FLAT = dict(duration_s=100.0, fade_s=0.0)
CHECKS = {
    "flat, all feedback": dict(FLAT),
    "flat, no direction feedback": dict(FLAT, switches=FeedbackSwitches(direction=False)),
    "flat, heading goal 30 deg, 60 s": dict(duration_s=60.0, fade_s=0.0, heading_goal=episode.constant_heading(30)),
    "slope (+0.02, 0)": dict(s_frontal=0.02),
    "slope (-0.02, 0)": dict(s_frontal=-0.02),
    "slope (0, +0.02)": dict(s_lateral=0.02),
    "slope (0, -0.02)": dict(s_lateral=-0.02),
    "slope (-0.16, 0) uphill": dict(s_frontal=-0.16),
    "slope (0, +0.16) across": dict(s_lateral=0.16),
    "slope (0, -0.16) across": dict(s_lateral=-0.16),
}
# Direction feedback on a slope, where the open-loop heading turns downhill.
for _sl in (0.08, -0.08):
    CHECKS[f"slope (0, {_sl:+.2f}), no direction feedback"] = dict(s_lateral=_sl, switches=FeedbackSwitches(direction=False))
    CHECKS[f"slope (0, {_sl:+.2f}), all feedback"] = dict(s_lateral=_sl)
# Hand-chosen changes on steep slopes (absolute targets, faded in with the slope). Across the
# slope, flex the uphill knee and extend the downhill one (lean into the slope); uphill, more
# ankle dorsiflexion (lean forward).
HAND = {
    "slope (0, +0.16) across, C_left_kPitch +5, C_right_kPitch -5": dict(
        s_lateral=0.16, params={"C_left_kPitch": 5.0, "C_right_kPitch": -5.0}),
    "slope (0, -0.16) across, C_left_kPitch -5, C_right_kPitch +5": dict(
        s_lateral=-0.16, params={"C_left_kPitch": -5.0, "C_right_kPitch": 5.0}),
    "slope (-0.16, 0) uphill, O_aPitch 26": dict(s_frontal=-0.16, params={"O_aPitch": 26.0}),
}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="*", help="names (substring match) of the checks to run")
    ap.add_argument("--physics-hz", type=float, default=500.0)
    ap.add_argument("--solver-iterations", type=int, default=50)
    ap.add_argument("--engine", choices=ENGINES, default="pybullet")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    rows = []
    out = args.out or Path("runs") / ("darwin_checks.json" if args.engine == "pybullet" else
                                      f"darwin_checks_{args.engine}.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    for name, kwargs in {**CHECKS, **HAND}.items():
        if args.only and not any(o in name for o in args.only):
            continue
        r = episode.walk(episode.EpisodeConfig(**kwargs, physics_hz=args.physics_hz, engine=args.engine,
                                              solver_iterations=args.solver_iterations))
        s = r.summary()
        rows.append({"check": name, **{k: s[k] for k in ("fell", "fall_time", "distance_forward",
                                                         "final_heading_deg", "final_heading_error_deg",
                                                         "cost", "sim_seconds", "speed_factor")}})
        print(f"{name}: fell {s['fell']} cost {s['cost']:.4g}", flush=True)
        out.write_text(json.dumps(rows, indent=1))
    print("| check | fell | distance forward (m) | final heading (deg) | heading error (deg) | cost |")
    print("|---|---|---|---|---|---|")
    for row in rows:
        fell = f"at {row['fall_time']:.1f} s" if row["fell"] else "no"
        print(f"| {row['check']} | {fell} | {row['distance_forward']:.2f} | {row['final_heading_deg']:.1f} | "
              f"{row['final_heading_error_deg']:.1f} | {row['cost']:.4g} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
