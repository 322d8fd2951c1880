"""The F3L structure against a flat unit on the synthetic robot-shaped task, at equal rollout budgets.

For each budget factor f and seed: run learning_structures/synthetic_robot.yaml with every
step's samplesToStop multiplied by f; count its rollouts R (accepted or not); run
learning_structures/synthetic_robot_flat.yaml with the same seed, stopped after exactly R
rollouts; evaluate both policies on the same 9x9 grid of slopes in [-0.16, 0.16]^2 (the range
of the thesis' evaluation grids) beside the baseline. Neither the task nor the structures were
tuned for this comparison (see f3l_cli/tasks/synthetic_robot.py).

    .venv/bin/python benchmarks/structure_vs_flat.py [--factors 0.25 0.5 1 2] [--seeds 1 2 3]

Writes runs/bench/structure_vs_flat.json and prints a Markdown table.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[1]

from f3l_cli.f3l.yaml_source import load_file  # noqa: E402
from f3l_cli.reports.evaluate import evaluate  # noqa: E402
from f3l_cli.runs.session import start  # noqa: E402

STRUCTURE = ROOT / "learning_structures" / "synthetic_robot.yaml"
FLAT = ROOT / "learning_structures" / "synthetic_robot_flat.yaml"
GRID = ["s_frontal=-0.16:0.16:9", "s_lateral=-0.16:0.16:9"]


def run(structure: Path, out: Path, seed: int, overrides: list[str]) -> tuple[Path, float]:
    t0 = time.perf_counter()
    rd = start(structure, out=None, run_dir=out, seed=seed, workers=1, overrides=overrides, argv=["bench"],
               progress=False)
    return rd.path, time.perf_counter() - t0


def rollouts(run_dir: Path) -> int:
    total = 0
    for step in sorted((run_dir / "steps").iterdir()):
        summary = json.loads((step / "result" / "step.json").read_text())
        total += summary.get("rollouts", 0)
    return total


def grid_cost(run_dir: Path) -> tuple[float, float]:
    folder = evaluate(run_dir, grid=GRID, out=run_dir / "reports" / "bench", show=False)
    report = json.loads((folder / "grid.json").read_text())
    return report["mean_cost"], report["default_mean_cost"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--factors", type=float, nargs="+", default=[0.25, 0.5, 1.0, 2.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "bench")
    args = ap.parse_args()
    steps = load_file(STRUCTURE).data["steps"]
    rows = []
    stamp = time.strftime("%Y%m%d-%H%M%S")
    for factor in args.factors:
        for seed in args.seeds:
            sets = [f"steps.{sid}.settings.samplesToStop={max(1, round(s['settings']['samplesToStop'] * factor))}"
                    for sid, s in steps.items()]
            base = args.out / f"svf-{stamp}" / f"f{factor}-s{seed}"
            s_dir, s_wall = run(STRUCTURE, base / "structure", seed, sets)
            budget = rollouts(s_dir)
            f_dir, f_wall = run(FLAT, base / "flat", seed,
                                [f"steps.1.settings.samplesToStop={10 * budget}", f"steps.1.settings.maxRollouts={budget}"])
            assert rollouts(f_dir) == budget
            s_cost, baseline = grid_cost(s_dir)
            f_cost, _ = grid_cost(f_dir)
            rows.append({"factor": factor, "seed": seed, "rollouts": budget, "structure_cost": s_cost,
                         "flat_cost": f_cost, "baseline_cost": baseline, "structure_wall_s": s_wall,
                         "flat_wall_s": f_wall})
            print(f"f={factor} seed={seed} rollouts={budget}: structure {s_cost:.4f}, flat {f_cost:.4f}, "
                  f"baseline {baseline:.4f}", file=sys.stderr, flush=True)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "structure_vs_flat.json").write_text(json.dumps({"grid": GRID, "rows": rows}, indent=2))
    print("| budget factor | rollouts (mean) | structure grid cost | flat grid cost | baseline | structure lower in |")
    print("| --- | --- | --- | --- | --- | --- |")
    for factor in args.factors:
        sel = [r for r in rows if r["factor"] == factor]
        mean = lambda k, sel=sel: sum(r[k] for r in sel) / len(sel)  # noqa: E731
        wins = sum(r["structure_cost"] < r["flat_cost"] for r in sel)
        print(f"| {factor} | {mean('rollouts'):.0f} | {mean('structure_cost'):.4f} | {mean('flat_cost'):.4f} | "
              f"{mean('baseline_cost'):.4f} | {wins}/{len(sel)} seeds |")


if __name__ == "__main__":
    main()
