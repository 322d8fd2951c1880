"""How the DARwIn-OP's cost answers to perturbed gait parameters: repeatability, exploration and
episode length (docs/notebook/, experiments 1-3).

For each state and each standard deviation σ (degrees), draws ``--samples`` Gaussian
perturbations of one parameter group (a thesis primitive's parameters) around the defaults (or a
policy's parameters at that state; with ``--primitives A,B``, only those primitives' sum; with
``--base NAME=VALUE``, that value in place of the base's) and walks each perturbation once per
episode length. Reports per (state, σ, episode): the fall rate, the median and spread of the
cost, and how well the costs of the short episodes rank the same perturbations as the thesis'
100 s episode does.

    .venv/bin/python benchmarks/darwin_perturb.py --group frontalA --sigma 0.1 2 4 \\
        --state -0.16,0 --state 0,0 --episode 67+33 --episode 10+20 --samples 6 --workers 2

Costs: ``thesis`` is section 5.3.3 as printed; ``normalized`` scales ΣR to the 100 s episode
(sim/cost.py). Writes runs/bench/darwin_perturb-<group>.json (every rollout) and prints tables.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[1]

import numpy as np  # noqa: E402
from scipy.stats import spearmanr  # noqa: E402

from f3l_cli.bench.walks import base_parameters, parse_episode, parse_primitives, parse_values, walk  # noqa: E402
from f3l_cli.sim.defaults import GAIT_PARAMETERS  # noqa: E402

GROUPS = {  # the thesis' primitives (section 5.3.5)
    "frontalA": ["O_hPitch", "O_kPitch", "O_aPitch"],
    "frontalB": ["A_flexHip", "A_flexKnee"],
    "lateralA": ["C_left_hPitch", "C_left_kPitch", "C_right_hPitch", "C_right_kPitch", "O_aRoll"],
    "lateralB": ["A_balancingLeft", "A_balancingRight"],
    "all": list(GAIT_PARAMETERS),
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--group", choices=sorted(GROUPS), default="frontalA")
    ap.add_argument("--sigma", type=float, nargs="+", default=[0.1, 2.0, 4.0], help="degrees")
    ap.add_argument("--state", action="append", default=None, help="s_frontal,s_lateral (repeatable)")
    ap.add_argument("--episode", action="append", default=None, help="FADE+HOLD seconds (repeatable)")
    ap.add_argument("--samples", type=int, default=6)
    ap.add_argument("--policy", type=Path, default=None, help="perturb around this policy instead of the defaults")
    ap.add_argument("--primitives", default=None, help="A,B,...: only these of the policy's primitives")
    ap.add_argument("--base", action="append", default=[], help="NAME=VALUE held in place of the base's value")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    primitives = parse_primitives(args.primitives, args.policy)
    fixed = {k: v[0] for k, v in parse_values(args.base).items()}
    states = [tuple(float(v) for v in s.split(",")) for s in (args.state or ["-0.16,0", "0,0"])]
    episodes = [parse_episode(e) for e in (args.episode or ["67+33", "10+20"])]
    names = GROUPS[args.group]
    rng = np.random.default_rng(args.seed)
    cases, jobs = [], []
    for state in states:
        base = {**base_parameters(args.policy, state, primitives), **fixed}
        for sigma in args.sigma:
            for k in range(args.samples):
                delta = rng.normal(0.0, sigma, len(names))
                params = dict(base)
                for name, d in zip(names, delta):
                    params[name] += float(d)
                cases.append({"state": list(state), "sigma": sigma, "sample": k,
                              "delta": dict(zip(names, delta.tolist())), "episodes": {}})
                for fade, hold in episodes:
                    jobs.append((len(cases) - 1, f"{fade:g}+{hold:g}", (fade, hold, state, params)))
    t0 = time.perf_counter()
    ctx = multiprocessing.get_context("forkserver")
    with ProcessPoolExecutor(args.workers, mp_context=ctx) as pool:
        # longest episodes first, so the pool ends together
        order = sorted(range(len(jobs)), key=lambda j: -sum(jobs[j][2][:2]))
        results = dict(zip(order, pool.map(walk, [jobs[j][2] for j in order])))
    wall = time.perf_counter() - t0
    for j, (case, label, _) in enumerate(jobs):
        cases[case]["episodes"][label] = results[j]
    labels = [f"{f:g}+{h:g}" for f, h in episodes]
    out = args.out or ROOT / "runs" / "bench" / f"darwin_perturb-{args.group}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"group": args.group, "parameters": names, "sigma": args.sigma, "states": states,
                               "episodes": labels, "samples": args.samples, "seed": args.seed,
                               "policy": str(args.policy) if args.policy else None,
                               "primitives": args.primitives, "base": fixed,
                               "wall_s": wall, "workers": args.workers, "cases": cases}, indent=1))
    report(cases, labels, args.sigma, states, args.group)
    print(f"\n{len(jobs)} episodes in {wall:.0f} s with {args.workers} workers; {out}")


def report(cases: list[dict], labels: list[str], sigmas: list[float], states: list, group: str) -> None:
    ref = labels[0]
    print(f"group {group}; cost = normalized (equal to the thesis' cost on 100 s episodes); F = falls\n")
    head = ["state", "σ (deg)"] + [f"{lab}: falls, median, IQR, min" for lab in labels]
    if len(labels) > 1:
        head += [f"Spearman {lab} vs {ref}" for lab in labels[1:]]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for state in states:
        for sigma in sigmas:
            sel = [c for c in cases if tuple(c["state"]) == tuple(state) and c["sigma"] == sigma]
            row = [f"({state[0]:+.2f}, {state[1]:+.2f})", f"{sigma:g}"]
            for lab in labels:
                costs = np.array([c["episodes"][lab]["normalized"] for c in sel])
                falls = sum(c["episodes"][lab]["fell"] for c in sel)
                q1, med, q3 = np.percentile(costs, [25, 50, 75])
                row.append(f"{falls}/{len(sel)}, {med:.3g}, {q1:.3g}-{q3:.3g}, {costs.min():.3g}")
            for lab in labels[1:]:
                a = [c["episodes"][lab]["normalized"] for c in sel]
                b = [c["episodes"][ref]["normalized"] for c in sel]
                rho = spearmanr(a, b).statistic if len(sel) > 2 and np.ptp(a) and np.ptp(b) else float("nan")
                row.append(f"{rho:+.2f}")
            print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
