"""How far the MuJoCo walking episode is from its physics ceiling: simulated seconds per CPU
second of the whole episode, of its physics and sensing alone, and of its physics alone, at the
physics rates and solver settings the anchors use (issue 25, item 1).

Usage: python benchmarks/sim_ceiling.py [--seconds 100] [--repeats 3]
Writes runs/sim_ceiling.json and runs/sim_ceiling.md (the table is also printed).

For each setting the whole episode is walked once (a 100 s flat walk of the default gait) while
its servo commands are recorded; then the same commands are replayed open-loop on a fresh copy
of the robot: `mj_step` alone (physics), and `mj_step` with the episode's sensing each control
step (physics + sensing). The replay reproduces the walk bit for bit (checked: the torso ends
where the episode's did), so the three times are of the same motion. One core, CPU time; the
fastest of `--repeats` per measure (the machine is shared: the minimum is the least disturbed).
"""

from __future__ import annotations

import argparse
import os
import time
from functools import partial

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from f3l_cli.bench.mujoco_replay import RecordingMujoco, replay  # noqa: E402
from f3l_cli.bench.speed import one_core, write_report  # noqa: E402
from f3l_cli.sim import episode, mujoco_sim  # noqa: E402
from f3l_cli.sim.cost import physics_substeps  # noqa: E402

#: label, physics Hz, solver iterations, line-search iterations, contacts on the foot pads only
SETTINGS = [
    ("default: 500 Hz, 50 iterations", 500.0, 50, None, False),
    ("250 Hz, 50 iterations", 250.0, 50, None, False),
    ("500 Hz, 1 iteration, 5 line search (Playground's OP3)", 500.0, 1, 5, False),
    ("250 Hz, 1 iteration, 5 line search", 250.0, 1, 5, False),
    ("250 Hz, 1 iteration, 5 line search, foot-pad contacts only", 250.0, 1, 5, True),
]


def whole_episode(config: episode.EpisodeConfig, ls: int | None, feet: bool):
    sim = RecordingMujoco(ls, feet)
    c0 = time.process_time()
    ep = episode.Episode(config, sim=sim)
    result = ep.result()
    return time.process_time() - c0, result, sim


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=100.0)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    one_core()
    mujoco_sim.model(True)  # the one-time compilation, outside every timing
    rows = []
    for label, hz, iterations, ls, feet in SETTINGS:
        config = episode.EpisodeConfig(duration_s=args.seconds, fade_s=0.0, physics_hz=hz,
                                       solver_iterations=iterations, engine="mujoco")
        runs = [whole_episode(config, ls, feet) for _ in range(args.repeats)]
        whole, result, sim = min(runs, key=lambda r: r[0])
        commands = sim.commands
        again = partial(replay, config, commands, ls_iterations=ls, feet_only=feet)
        physics = min(again()[0] for _ in range(args.repeats))
        sensed, end = again(sensing=True)
        sensed = min([sensed] + [again(sensing=True)[0] for _ in range(args.repeats - 1)])
        same = bool(np.array_equal(end[:2], result.track[-1]))
        sim_s = len(commands) * episode.CONTROL_DT
        rows.append({"setting": label, "physics_hz": hz, "solver_iterations": iterations, "ls_iterations": ls,
                     "feet_only": feet, "sim_seconds": sim_s, "fell": result.fell, "fall_time": result.fall_time,
                     "distance_forward": result.distance_forward, "replay_reproduces_the_walk": same,
                     "whole_cpu_s": whole, "physics_sensing_cpu_s": sensed, "physics_cpu_s": physics,
                     "physics_steps_per_s": len(commands) * physics_substeps(hz) / physics})
        print(f"{label}: whole {sim_s / whole:.1f}x, physics+sensing {sim_s / sensed:.1f}x, "
              f"physics {sim_s / physics:.1f}x per CPU s", flush=True)
    lines = ["| setting | whole episode, sim s / CPU s | physics + sensing | physics alone | physics steps / s "
             f"| whole / ceiling | {args.seconds:g} s flat walk |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        walk = f"fell at {r['fall_time']:.1f} s" if r["fell"] else f"{r['distance_forward']:.2f} m, no fall"
        s = r["sim_seconds"]
        lines.append(f"| {r['setting']} | {s / r['whole_cpu_s']:.1f} | {s / r['physics_sensing_cpu_s']:.1f} "
                     f"| {s / r['physics_cpu_s']:.1f} | {r['physics_steps_per_s']:,.0f} "
                     f"| {r['physics_cpu_s'] / r['whole_cpu_s']:.0%} | {walk} |")
    if not all(r["replay_reproduces_the_walk"] for r in rows):
        lines.append("\nnote: a replay did not end where its episode did (see the JSON)")
    write_report("sim_ceiling", {"mujoco": mujoco.__version__, "repeats": args.repeats, "rows": rows},
                 "\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
