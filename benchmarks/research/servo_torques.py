"""How hard the leg servos work on a slope that is there from the start (MuJoCo, no fade, no
noise): for each actuated joint the share of control steps at the servo model's torque cap and
the peak force, until the episode ends or the robot falls (notebook section 18).

    python benchmarks/research/servo_torques.py --s-frontal -0.08 [--param O_hPitch=-45 ...]
"""

from __future__ import annotations

import argparse

import mujoco
import numpy as np

from f3l_cli.sim.defaults import DEFAULTS
from f3l_cli.sim.episode import Episode
from f3l_cli.sim.episode_config import EpisodeConfig


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--s-frontal", type=float, required=True)
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--param", action="append", default=[], metavar="NAME=VALUE")
    args = ap.parse_args()
    params = dict(DEFAULTS)
    for item in args.param:
        name, value = item.split("=")
        params[name] = float(value)
    episode = Episode(EpisodeConfig(s_frontal=args.s_frontal, s_lateral=0.0, params=params, engine="mujoco",
                                    fade_s=0.0, hold_s=args.seconds))
    m, d = episode.sim.model, episode.sim.data
    names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, int(m.actuator_trnid[a][0])) for a in range(m.nu)]
    cap = episode.config.servo.max_torque
    at_cap, peak, steps = np.zeros(m.nu), np.zeros(m.nu), 0
    while episode.step():
        force = np.abs(d.actuator_force)
        at_cap += force >= 0.98 * cap
        peak = np.maximum(peak, force)
        steps += 1
    result = episode.result()
    print(f"s_frontal {args.s_frontal}: {'fell at %.2f s' % result.fall_time if result.fell else 'no fall'}, "
          f"{result.distance_forward:.2f} m; servo torque cap {cap} N m")
    for name, share, most in sorted(zip(names, at_cap / max(steps, 1), peak), key=lambda t: -t[2]):
        print(f"  {name:16s} at the cap in {100 * share:5.1f} % of control steps, peak {most:.2f} N m")


if __name__ == "__main__":
    main()
