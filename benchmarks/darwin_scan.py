"""A grid scan of gait parameters at given slopes: is there a gait that walks there, and which
parameters matter? (docs/notebook/, experiment 4.)

Every combination of the ``--grid NAME=v1,v2,...`` values (absolute targets; the other
parameters at their defaults, or at ``--base NAME=VALUE``) is walked at every ``--state`` for
every ``--episode`` length. NAME is any controller parameter (sim/defaults.py): one of the 12
that the learning adapts, or a constant it does not touch (A_compass, eta_beta_direction, ...).
Prints one row per combination: per state and episode the normalized cost, F and the fall time
when it fell, and the final heading.

    .venv/bin/python benchmarks/darwin_scan.py --state=-0.12,0 --episode 10+20 \\
        --grid O_hPitch=-25,-35 --grid O_aPitch=20,30

With ``--policy POLICY`` the base at each state is what the policy gives there, and
``--scale NAME,NAME=f1,f2,...`` multiplies the policy's offsets from the defaults for the named
parameters by each factor (how much of a primitive's change a slope wants):

    .venv/bin/python benchmarks/darwin_scan.py --policy benchmarks/oracle/darwin_slopes_quick.npz \\
        --state=-0.12,0.08 --episode 33.5+16.5 --scale O_hPitch,O_kPitch,O_aPitch=0,0.5,1

``--primitives A,B,...`` walks only those of the policy's primitives (the mix a later step of its
structure starts from, say; also in darwin_perturb.py):

    .venv/bin/python benchmarks/darwin_scan.py --policy benchmarks/oracle/darwin_slopes_quick.npz \
        --primitives frontalA,frontalB,lateralA,lateralB --state=-0.16,0.08 --episode 33.5+16.5 \
        --scale O_hPitch,O_kPitch,O_aPitch=0,1

Writes runs/bench/darwin_scan.json (or --out).
"""

from __future__ import annotations

import argparse
import itertools
import json
import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[1]

from f3l_cli.bench.walks import base_parameters, parse_episode, parse_primitives, parse_values, walk  # noqa: E402
from f3l_cli.sim.defaults import DEFAULTS  # noqa: E402


def parse_scale(items: list[str]) -> tuple[list[str], list[float]]:
    """``NAME,NAME=f1,f2`` (one --scale at most): the parameters and the factors."""
    if not items:
        return [], []
    if len(items) > 1:
        raise SystemExit("give --scale once")
    names, _, factors = items[0].partition("=")
    names = names.split(",")
    unknown = [n for n in names if n not in DEFAULTS]
    if unknown or not factors:
        raise SystemExit(f"--scale wants NAME,NAME=f1,f2,...; unknown parameters: {unknown}")
    return names, [float(v) for v in factors.split(",")]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--state", action="append", required=True, help="s_frontal,s_lateral (repeatable)")
    ap.add_argument("--episode", action="append", default=None, help="FADE+HOLD seconds (repeatable)")
    ap.add_argument("--grid", action="append", default=[], help="NAME=v1,v2,... (absolute values)")
    ap.add_argument("--base", action="append", default=[], help="NAME=VALUE held for every combination")
    ap.add_argument("--policy", type=Path, default=None, help="the base at each state is this policy's")
    ap.add_argument("--scale", action="append", default=[], help="NAME,NAME=f1,f2,... (needs --policy)")
    ap.add_argument("--primitives", default=None, help="A,B,...: only these of the policy's primitives")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "bench" / "darwin_scan.json")
    args = ap.parse_args()
    states = [tuple(float(v) for v in s.split(",")) for s in args.state]
    episodes = [parse_episode(e) for e in (args.episode or ["67+33"])]
    grid = parse_values(args.grid)
    scaled, factors = parse_scale(args.scale)
    if scaled and args.policy is None:
        raise SystemExit("--scale needs --policy")
    fixed = {k: v[0] for k, v in parse_values(args.base).items()}
    primitives = parse_primitives(args.primitives, args.policy)
    bases = {s: {**base_parameters(args.policy, s, primitives), **fixed} for s in states}
    base = (bases[states[0]] if args.policy is None
            else {"policy": str(args.policy), "primitives": args.primitives, **fixed})
    if scaled:
        grid["scale"] = factors
    combos = [dict(zip(grid, values)) for values in itertools.product(*grid.values())] or [{}]

    def parameters(combo: dict, state: tuple) -> dict:
        out = {**bases[state], **{k: v for k, v in combo.items() if k != "scale"}}
        for name in scaled:
            out[name] = DEFAULTS[name] + combo["scale"] * (bases[state][name] - DEFAULTS[name])
        return out

    jobs = [(c, s, e) for c in range(len(combos)) for s in states for e in episodes]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(args.workers, mp_context=multiprocessing.get_context("forkserver")) as pool:
        results = list(pool.map(walk, [(e[0], e[1], s, parameters(combos[c], s)) for c, s, e in jobs]))
    wall = time.perf_counter() - t0
    rows = [{"combination": combos[c], "state": list(s), "episode": f"{e[0]:g}+{e[1]:g}", **r}
            for (c, s, e), r in zip(jobs, results)]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"base": base, "grid": grid, "wall_s": wall, "rows": rows}, indent=1))
    cols = [(s, f"{e[0]:g}+{e[1]:g}") for s in states for e in episodes]
    print("| " + " | ".join(grid) + " | " + " | ".join(f"({s[0]:+.2f}, {s[1]:+.2f}) {e}" for s, e in cols) + " |")
    print("|" + "---|" * (len(grid) + len(cols)))
    for combo in combos:
        cells = []
        for s, e in cols:
            r = next(r for r in rows if r["combination"] == combo and tuple(r["state"]) == s and r["episode"] == e)
            fall = f" F{r['fall_time']:.0f}s" if r["fell"] else ""
            cells.append(f"{r['normalized']:.3g}{fall} {r['heading_error']:+.0f}°")
        print("| " + " | ".join(f"{v:g}" for v in combo.values()) + " | " + " | ".join(cells) + " |")
    print(f"\n{len(jobs)} episodes in {wall:.0f} s; {args.out}")


if __name__ == "__main__":
    main()
