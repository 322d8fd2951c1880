"""Two policies judged on the same held-out episodes, slope by slope.

`f3l evaluate --random N --seed S --repeats K` walks every policy on the same states with the same
noise streams (they come from the evaluation seed), so two reports of the same command differ by
their policies alone. Their means carry the spread of the slopes; the differences slope by slope
(common random numbers) do not, and say whether one policy is better by more than chance:

    python benchmarks/paired_reports.py A/random.json B/random.json

prints each report's mean cost and falls, the mean of B − A over the states with a 95 % interval
(Student's t over the states' differences), and the states where B is worse or better by more
than the reports' tolerance. The two reports must have walked the same states and the same
defaults' episodes (checked: the defaults' costs equal to the bit).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from scipy import stats


def load(path: Path) -> dict:
    report = json.loads(path.read_text())
    if "held_out" not in report or "cells" not in report:
        raise SystemExit(f"{path}: not a held-out report of `f3l evaluate --random` (no cells / held_out)")
    return report


def paired(a: dict, b: dict) -> dict:
    """B − A per state, after checking that both walked the same states and defaults' episodes."""
    states_a = [c["state"] for c in a["cells"]]
    if states_a != [c["state"] for c in b["cells"]]:
        raise SystemExit("the two reports walked different states: run both with the same --random, --seed")
    if [c["default_cost"] for c in a["cells"]] != [c["default_cost"] for c in b["cells"]]:
        raise SystemExit("the defaults walked differently in the two reports: not the same episodes "
                         "(same --repeats and --option noise?)")
    ca = np.array([c["cost"] for c in a["cells"]], dtype=float)
    cb = np.array([c["cost"] for c in b["cells"]], dtype=float)
    if not (np.all(np.isfinite(ca)) and np.all(np.isfinite(cb))):
        raise SystemExit("a cell without a cost (a failed walk): nothing to pair")
    d = cb - ca
    n = len(d)
    half = float(stats.t.ppf(0.975, n - 1) * d.std(ddof=1) / np.sqrt(n)) if n > 1 else float("nan")
    tol = float(a["tolerance"])
    return {"states": n, "mean_a": float(ca.mean()), "mean_b": float(cb.mean()),
            "falls_a": a["falls"], "falls_b": b["falls"], "walks": n * int(a.get("repeats", 1)),
            "difference": float(d.mean()), "interval": [float(d.mean()) - half, float(d.mean()) + half],
            "b_worse": int(np.sum(d > tol)), "b_better": int(np.sum(d < -tol)), "tolerance": tol,
            "largest": sorted(((float(x), s) for x, s in zip(d, states_a)), key=lambda t: -abs(t[0]))[:5]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("a", type=Path, help="the first report's random.json")
    parser.add_argument("b", type=Path, help="the second report's random.json")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args()
    r = paired(load(args.a), load(args.b))
    if args.json:
        print(json.dumps(r, indent=1))
        return
    print(f"A {args.a}: mean cost {r['mean_a']:.4g}, falls {r['falls_a']} of {r['walks']}")
    print(f"B {args.b}: mean cost {r['mean_b']:.4g}, falls {r['falls_b']} of {r['walks']}")
    lo, hi = r["interval"]
    print(f"B - A over {r['states']} states: {r['difference']:+.4g} (95 % interval {lo:+.4g} to {hi:+.4g}); "
          f"B worse at {r['b_worse']}, better at {r['b_better']} by > {r['tolerance']:g}")
    print("the largest differences, B - A:")
    for x, s in r["largest"]:
        print(f"  {', '.join(f'{k} {v:+.3f}' for k, v in s.items())}: {x:+.4g}")


if __name__ == "__main__":
    main()
