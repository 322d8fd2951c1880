"""Batched MuJoCo episodes against one at a time: simulated seconds per CPU second per robot for
batches of N flat-ground episodes (`sim.batch`), and where the time goes, at the default physics
(500 Hz, 50 solver iterations) and at 250 Hz.

Usage: python benchmarks/sim_batch_speed.py [--seconds 100] [--sizes 1 4 16 32] [--rates 500 250]
Writes runs/sim_batch_speed.json and runs/sim_batch_speed.md (the Markdown table is also printed).

Each batch races one single `episode.walk` episode of the same config in the same process, on one
core, the two taking turns every TURN control steps, so that the machine's load falls on both
alike; each one's time counts its setup and its result. Every batched robot's cost is checked
against the single episode's (they are the same to the bit, tests/sim/test_sim_batch.py). The
physics-only ceiling is `mj_step` alone replaying the episode's recorded commands from its start
(the same states: MuJoCo is deterministic), so "physics" in the profiles less the ceiling is the
Python around the steps.
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from f3l_cli.bench.mujoco_replay import RecordingMujoco, replay  # noqa: E402
from f3l_cli.bench.speed import clock, one_core, write_report  # noqa: E402
from f3l_cli.sim import episode, mujoco_sim  # noqa: E402
from f3l_cli.sim.batch import EpisodeBatch  # noqa: E402

TURN = 25  # control steps per turn


def ceiling(config: episode.EpisodeConfig) -> float:
    """Simulated seconds per CPU second of `mj_step` alone, replaying the episode's commands (the
    benchmark walks on flat ground, as the replay does)."""
    sim = RecordingMujoco()
    episode.walk(config, sim=sim)
    return len(sim.commands) * episode.CONTROL_DT / replay(config, sim.commands)[0]


def race(config: episode.EpisodeConfig, n: int) -> dict[str, dict]:
    """A batch of n episodes of `config` and one single episode of it, taking turns; the wall and
    CPU seconds of each, and their results."""
    runners, spent = {}, {}
    for name, make in (("batch", lambda: EpisodeBatch([config] * n)), ("single", lambda: episode.Episode(config))):
        w0, c0 = clock()
        runners[name] = make()
        w1, c1 = clock()
        spent[name] = {"setup_wall": w1 - w0, "wall": w1 - w0, "cpu": c1 - c0}
    running = dict(runners)
    while running:
        for name, runner in list(running.items()):
            w0, c0 = clock()
            for _ in range(TURN):
                if not runner.step():
                    del running[name]
                    break
            w1, c1 = clock()
            spent[name]["wall"] += w1 - w0
            spent[name]["cpu"] += c1 - c0
    for name, runner in runners.items():
        w0, c0 = clock()
        spent[name]["results"] = runner.results() if name == "batch" else [runner.result()]
        w1, c1 = clock()
        spent[name]["wall"] += w1 - w0
        spent[name]["cpu"] += c1 - c0
        spent[name]["profile"] = dict(runner.profile)
    return spent


def row(label: str, n: int, kind: str, m: dict) -> dict:
    results = m["results"]
    sim_seconds = sum(r.sim_seconds for r in results)
    shares = {k: v / m["wall"] for k, v in m["profile"].items()}
    shares["other"] = 1.0 - sum(shares.values())
    return {"physics": label, "n": n, "runs": kind, "sim_seconds": sim_seconds, "wall_seconds": m["wall"],
            "cpu_seconds": m["cpu"], "setup_seconds": m["setup_wall"],
            "per_robot_cpu_speed": sim_seconds / m["cpu"], "per_robot_wall_speed": sim_seconds / m["wall"],
            "fell": [r.fell for r in results], "cost": results[0].cost, "shares": shares}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=100.0)
    ap.add_argument("--sizes", type=int, nargs="+", default=[1, 4, 16, 32])
    ap.add_argument("--rates", type=float, nargs="+", default=[500.0, 250.0])
    args = ap.parse_args()
    one_core()
    mujoco_sim.model(True)  # the one-time compilation, outside every timing
    rows, ceilings = [], {}
    for hz in args.rates:
        label = f"{hz:g} Hz, 50 iterations"
        config = episode.EpisodeConfig(duration_s=args.seconds, fade_s=0.0, physics_hz=hz, solver_iterations=50,
                                       engine="mujoco")
        ceilings[label] = ceiling(config)
        print(f"{label}: mj_step alone {ceilings[label]:.1f}x per CPU s", flush=True)
        for n in args.sizes:
            m = race(config, n)
            same = all(r.cost == m["single"]["results"][0].cost for r in m["batch"]["results"])
            rows += [row(label, n, "batch", m["batch"]), row(label, n, "single", m["single"])]
            rows[-2]["same_cost_as_single"] = same
            print(f"{label}, N = {n}: batch {rows[-2]['per_robot_cpu_speed']:.1f}x per robot per CPU s, single "
                  f"{rows[-1]['per_robot_cpu_speed']:.1f}x; same costs: {same}", flush=True)
    lines = ["| physics | N | batch: sim s / CPU s per robot | single (racing it) | batch / single | mj_step alone "
             "| batch / ceiling | batch: physics | sensing | controller | other | single: physics | sensing "
             "| controller | other |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for b, s in zip(rows[::2], rows[1::2]):
        fb, fs, top = b["shares"], s["shares"], ceilings[b["physics"]]
        lines.append(f"| {b['physics']} | {b['n']} | {b['per_robot_cpu_speed']:.1f} | {s['per_robot_cpu_speed']:.1f} "
                     f"| {b['per_robot_cpu_speed'] / s['per_robot_cpu_speed']:.2f}x | {top:.1f} "
                     f"| {b['per_robot_cpu_speed'] / top:.0%} "
                     f"| {fb['physics']:.0%} | {fb['sensing']:.0%} | {fb['controller']:.0%} | {fb['other']:.0%} "
                     f"| {fs['physics']:.0%} | {fs['sensing']:.0%} | {fs['controller']:.0%} | {fs['other']:.0%} |")
    write_report("sim_batch_speed", {"seconds": args.seconds, "turn_steps": TURN, "mj_step_alone": ceilings,
                                     "rows": rows}, "\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
