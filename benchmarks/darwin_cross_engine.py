"""A walking policy across physics engines: the learned policy and the defaults on a 9×9 slope grid
on each engine, side by side (how a policy learned in one simulator does in another).

Usage: python benchmarks/darwin_cross_engine.py POLICY.npz [--engines pybullet mujoco] [--n 9]
       [--limit 0.16] [--defaults ENGINE=GRID.json ...]
POLICY is a policy file (`f3l export`) or a run directory. The task runs with the policy's own
task options, the engine replaced. `--defaults` reuses a finished `darwin_baseline_grid.py` grid
for an engine instead of rerunning the defaults (its task options must match). Writes
runs/darwin_cross_engine.json (rewritten after every cell) and prints one table per engine.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from f3l_cli.bench.grid_table import markdown  # noqa: E402
from f3l_cli.runs.export import open_policy  # noqa: E402
from f3l_cli.sim.simulation import ENGINES  # noqa: E402
from f3l_cli.tasks.darwin_slopes import DarwinSlopes  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policy", type=Path)
    ap.add_argument("--engines", nargs="+", choices=ENGINES, default=list(ENGINES))
    ap.add_argument("--n", type=int, default=9)
    ap.add_argument("--limit", type=float, default=0.16)
    ap.add_argument("--defaults", nargs="*", default=[], metavar="ENGINE=GRID.json")
    ap.add_argument("--out", type=Path, default=Path("runs/darwin_cross_engine.json"))
    args = ap.parse_args()
    policy = open_policy(args.policy)
    if policy.performer != "darwin_slopes":
        ap.error(f"{args.policy}: a policy of {policy.performer}, not darwin_slopes")
    options = {k: v for k, v in policy.task_options.items() if k != "engine"}
    learned_on = policy.task_options.get("engine", "pybullet")
    reused = {}
    for item in args.defaults:
        engine, _, path = item.partition("=")
        grid = json.loads(Path(path).read_text())
        reused[engine] = {(round(c["s_frontal"], 6), round(c["s_lateral"], 6)): c for c in grid["cells"]}
    values = np.linspace(-args.limit, args.limit, args.n)
    defaults = dict(DarwinSlopes.parameters)
    out = {"policy": str(args.policy), "learned_on": learned_on, "task_options": options, "engines": {}}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    for engine in args.engines:
        task = DarwinSlopes(**{**options, "engine": engine})
        cells = out["engines"][engine] = []
        for f in values:
            for s in values:
                state = {"s_frontal": float(f), "s_lateral": float(s)}
                learned = {**defaults, **policy.parameters_at(state)}
                row = {**state}
                for label, params in (("policy", learned), ("defaults", defaults)):
                    known = reused.get(engine, {}).get((round(f, 6), round(s, 6)))
                    if label == "defaults" and known is not None:
                        row.update(defaults_cost=known["cost"], defaults_fell=known["fell"])
                        continue
                    r = task.rollout([f, s], np.array([params[n] for n in DarwinSlopes.parameters]))
                    row.update({f"{label}_cost": r.cost, f"{label}_fell": r.fell})
                cells.append(row)
                print(f"{engine} ({f:+.2f}, {s:+.2f}): policy {row['policy_cost']:.4g}, "
                      f"defaults {row['defaults_cost']:.4g}", file=sys.stderr, flush=True)
                args.out.write_text(json.dumps(out, indent=1))
    for engine, cells in out["engines"].items():
        policy_costs = np.array([c["policy_cost"] for c in cells])
        default_costs = np.array([c["defaults_cost"] for c in cells])
        print(f"\n{engine} (policy learned on {learned_on}): policy mean cost {policy_costs.mean():.4g} "
              f"({sum(c['policy_fell'] for c in cells)} falls), defaults {default_costs.mean():.4g} "
              f"({sum(c['defaults_fell'] for c in cells)} falls); the policy is cheaper on "
              f"{int((policy_costs < default_costs).sum())}/{len(cells)} cells\n")
        print(markdown([{"s_frontal": c["s_frontal"], "s_lateral": c["s_lateral"], "cost": c["policy_cost"],
                         "fell": c["policy_fell"]} for c in cells], values, values))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
