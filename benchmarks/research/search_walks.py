"""What a run's searches walked: per step and search point, the walks, how many did not fall,
the lowest and the median cost, and the latest fall (from the run's recording); with
``--rounds STEP``, per point and round of that step's first walks (the rounds of its `search`
in the run's plan): walks without a fall of walks, and the lowest cost.

Usage: python benchmarks/research/search_walks.py RUN_DIR [--rounds STEP]
"""

from __future__ import annotations

import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

from f3l_cli.recording.mcap_io import read_messages


def by_round(run: Path, step: str) -> int:
    """Each search point's first walks, round by round (the step's `SearchSettings.round_of`)."""
    from f3l_cli.runs.rundir import RunDir
    from f3l_cli.runs.session import load_plan

    search = load_plan(RunDir.open(run, lock=False)).step(step).settings.search
    rounds = search.rounds
    walks: dict[tuple, list[tuple[float, bool]]] = defaultdict(list)
    for _, _, m in read_messages(run / "recording.mcap", ["/f3l/rollout"]):
        if m["step"] == step and m["status"] == "searched" and m["cost"] is not None and m["index"] < search.rollouts:
            point = tuple(round(v, 3) for v in m["state"].values())
            walks[(point, search.round_of(m["index"]))].append((m["cost"], bool((m["info"] or {}).get("fell"))))
    print("| search point | " + " | ".join(f"round {r}" for r in range(rounds)) + " |")
    print("|---|" + "---|" * rounds)
    for point in sorted({p for p, _ in walks}):
        cells = [walks.get((point, r), []) for r in range(rounds)]
        print(f"| {point} | " + " | ".join(
            f"{sum(not f for _, f in w)}/{len(w)}, best {min(c for c, _ in w):.3g}" if w else "" for w in cells) + " |")
    return 0


def main(run: Path) -> int:
    from f3l_cli.f3l.step import test_grid
    from f3l_cli.runs.rundir import RunDir
    from f3l_cli.runs.session import load_plan

    plan = load_plan(RunDir.open(run, lock=False))
    grids = {step.id: test_grid(plan, step, step.settings.search.states)  # each step's search points
             for step in plan.learn_steps if step.settings.search is not None}
    walks: dict[tuple, list[tuple[float, bool, float | None]]] = defaultdict(list)
    for _, _, m in read_messages(run / "recording.mcap", ["/f3l/rollout"]):
        if m["status"] == "searched" and m["cost"] is not None:
            info = m["info"] or {}
            points = grids[m["step"]]
            state = np.array(list(m["state"].values()))  # a recheck with recheckWithin: near its point
            point = tuple(round(float(v), 3) for v in points[np.argmin(np.abs(points - state).sum(axis=1))])
            walks[(m["step"], point)].append((m["cost"], bool(info.get("fell")), info.get("fall_time")))
    print("| step | search point | walks | without a fall | lowest cost | median cost | latest fall (s) |")
    print("|---|---|---|---|---|---|---|")
    for (step, point), w in sorted(walks.items()):
        costs = np.array([c for c, _, _ in w])
        falls = [t for _, fell, t in w if fell and t is not None]
        latest = f"{max(falls):.1f}" if falls else ""
        print(f"| {step} | {point} | {len(w)} | {sum(not fell for _, fell, _ in w)} | {costs.min():.3g} "
              f"| {np.median(costs):.3g} | {latest} |")
    return 0


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[2] == "--rounds":
        raise SystemExit(by_round(Path(sys.argv[1]), sys.argv[3]))
    if len(sys.argv) != 2:
        sys.exit(__doc__.strip().splitlines()[-1])
    raise SystemExit(main(Path(sys.argv[1])))
