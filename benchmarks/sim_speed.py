"""Simulated seconds per wall second on one core for a 100 s flat-ground episode, and where the
time goes (physics step, sensing, controller), for the default settings and the speed levers, on
PyBullet, MuJoCo or both.

Usage: python benchmarks/sim_speed.py [--engine pybullet|mujoco|both] [--seconds 100] [--quick]
Writes runs/sim_speed.json and runs/sim_speed.md (the Markdown table is also printed).
--quick runs only the default configuration.

With --engine both, the two engines' episodes of each configuration run in one process on one
core, taking turns every 25 control steps, so that the shared machine's load falls on both
alike (docs: sequential timings on this machine are not evidence). Each episode's time counts
its setup (world reset, model load, placing the robot) and its result; the process's one-time
model compilation is timed apart.
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from f3l_cli.bench.speed import clock, one_core, write_report  # noqa: E402
from f3l_cli.sim import episode  # noqa: E402
from f3l_cli.sim.simulation import ENGINES  # noqa: E402

CONFIGS = [  # label, rigid upper body, physics Hz, solver iterations
    ("default: arms/head welded, 500 Hz, 50 iterations", True, 500.0, 50),
    ("20 servoed joints, 500 Hz, 50 iterations", False, 500.0, 50),
    ("welded, 500 Hz, 30 iterations", True, 500.0, 30),
    ("welded, 375 Hz, 50 iterations", True, 375.0, 50),
    ("welded, 250 Hz, 50 iterations", True, 250.0, 50),
]
TURN = 25  # control steps per turn when engines alternate


def race(configs: dict[str, episode.EpisodeConfig]) -> dict[str, dict]:
    """Run the episodes taking turns every TURN control steps; wall and CPU seconds of each."""
    spent = {}
    running = {}
    for engine, config in configs.items():
        w0, c0 = clock()
        running[engine] = episode.Episode(config)
        w1, c1 = clock()
        spent[engine] = {"setup_wall": w1 - w0, "wall": w1 - w0, "cpu": c1 - c0}
    results = {}
    while running:
        for engine, ep in list(running.items()):
            w0, c0 = clock()
            for _ in range(TURN):
                if not ep.step():
                    results[engine] = ep.result()
                    del running[engine]
                    break
            w1, c1 = clock()
            spent[engine]["wall"] += w1 - w0
            spent[engine]["cpu"] += c1 - c0
    return {engine: {**spent[engine], "result": results[engine]} for engine in configs}


def compile_seconds(engine: str) -> float:
    """The one-time cost of loading the engine and its model in a process."""
    w0, _ = clock()
    if engine == "mujoco":
        from f3l_cli.sim import mujoco_sim

        mujoco_sim.model(True)
    else:
        from f3l_cli.sim import world

        world.connect()
    return clock()[0] - w0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--engine", choices=(*ENGINES, "both"), default="pybullet")
    ap.add_argument("--seconds", type=float, default=100.0)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    engines = list(ENGINES) if args.engine == "both" else [args.engine]
    one_core()
    compile_s = {engine: compile_seconds(engine) for engine in engines}
    rows = []
    for label, rigid, hz, iterations in CONFIGS[:1] if args.quick else CONFIGS:
        configs = {engine: episode.EpisodeConfig(duration_s=args.seconds, fade_s=0.0, rigid_upper=rigid,
                                                 physics_hz=hz, solver_iterations=iterations, engine=engine)
                   for engine in engines}
        for engine, m in race(configs).items():
            r = m["result"]
            other = m["wall"] - sum(r.profile.values()) - m["setup_wall"]
            rows.append({"config": label, "engine": engine, "rigid_upper": rigid, "physics_hz": hz,
                         "solver_iterations": iterations, "sim_seconds": r.sim_seconds,
                         "wall_seconds": m["wall"], "cpu_seconds": m["cpu"], "setup_seconds": m["setup_wall"],
                         "speed_factor": r.sim_seconds / m["wall"], "cpu_speed_factor": r.sim_seconds / m["cpu"],
                         "fell": r.fell, "fall_time": r.fall_time, "distance_forward": r.distance_forward,
                         "profile_fraction": {**{k: v / m["wall"] for k, v in r.profile.items()},
                                              "setup": m["setup_wall"] / m["wall"],
                                              "bookkeeping": other / m["wall"]}})
            print(f"{label}, {engine}: {rows[-1]['speed_factor']:.2f}x wall, "
                  f"{rows[-1]['cpu_speed_factor']:.2f}x CPU", flush=True)
    lines = ["| configuration | engine | sim s / wall s | sim s / CPU s | fell | physics | sensing | controller "
             "| setup | other |", "|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        f = row["profile_fraction"]
        fell = f"at {row['fall_time']:.1f} s" if row["fell"] else "no"
        lines.append(f"| {row['config']} | {row['engine']} | {row['speed_factor']:.2f} | {row['cpu_speed_factor']:.2f} "
                     f"| {fell} | {f['physics']:.0%} | {f['sensing']:.0%} | {f['controller']:.0%} | {f['setup']:.1%} "
                     f"| {f['bookkeeping']:.0%} |")
    if len(engines) == 2:
        lines += ["", "| configuration | MuJoCo / PyBullet, sim s per wall s | per CPU s |", "|---|---|---|"]
        for a, b in zip(rows[::2], rows[1::2]):
            lines.append(f"| {a['config']} | {b['speed_factor'] / a['speed_factor']:.2f}x | "
                         f"{b['cpu_speed_factor'] / a['cpu_speed_factor']:.2f}x |")
    lines += ["", "one-time load per process (s): " + ", ".join(f"{e} {s:.3f}" for e, s in compile_s.items())]
    write_report("sim_speed", {"seconds": args.seconds, "turn_steps": TURN if len(engines) == 2 else None,
                               "load_seconds": compile_s, "rows": rows}, "\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
