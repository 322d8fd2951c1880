"""Hints that make the omni steps of a quick structure walk one chosen gait at each cell of the
evaluation grid (docs/darwin_learning.md, section 11).

Each ``--candidate NAME=JSON`` is one gait measured by `darwin_perturb.py` (nudged walks at some
cells): the defaults when the JSON names no policy, else ``--policy``'s gait (only the primitives
the JSON names, if it names any), with the values it held fixed (``--base``). At each cell, of the
candidates that measured it, the gait with the fewest falls wins, then the one with the lowest
median cost; a cell none measured takes ``--otherwise``. An omni unit's hint at a cell is the
winner's value of the unit's parameters minus what the fixed primitives give there, so that the
whole mix at the cell is the winning gait.

    .venv/bin/python benchmarks/cell_hints.py --policy P --fixed frontalA,frontalB,lateralA,lateralB \\
        --units omniA,omniB,omniC,omniD --candidate learned=A.json --candidate defaults=B.json \\
        --otherwise learned --cost 0.0001 --out hints.yaml

Prints the choice at each measured cell (a markdown table); writes the hints, one YAML block per
unit, to paste under the steps' ``hints:``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from f3l_cli.f3l.policy import Policy  # noqa: E402


def grid_axis(text: str) -> list[float]:
    low, high, n = text.split(":")
    return [round(v, 6) for v in np.linspace(float(low), float(high), int(n))]


def candidate_gait(policy: Policy, record: dict):
    """The gait a perturbation record nudged, as a function state -> offsets from the defaults: the
    defaults or the policy's primitives (those the record names), with the record's fixed values."""
    fixed = record.get("base") or {}
    unknown = set(fixed) - set(policy.parameters)
    if unknown:
        sys.exit(f"{', '.join(sorted(unknown))}: not a parameter the omni units can hint")
    names = record.get("primitives")
    chosen = None if record.get("policy") is None else policy if names is None else replace(
        policy, primitives=tuple(p for p in policy.primitives if p.name in names.split(",")))

    def offsets(state):
        out = np.zeros(len(policy.parameters)) if chosen is None else chosen.offsets(np.array([state]))[0]
        for name, value in fixed.items():
            j = policy.parameters.index(name)
            out[j] = value - policy.defaults[j]
        return out
    return offsets


def verdicts(record: dict) -> dict[tuple[float, float], tuple[int, float]]:
    """(falls, median cost) of the nudged walks at each measured cell."""
    episode = record["episodes"][0]
    out: dict[tuple[float, float], list] = {}
    for case in record["cases"]:
        walk = case["episodes"][episode]
        out.setdefault(tuple(round(v, 6) for v in case["state"]), []).append(walk)
    return {cell: (sum(w["fell"] for w in walks), statistics.median(w["normalized"] for w in walks))
            for cell, walks in out.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--policy", type=Path, required=True)
    ap.add_argument("--fixed", required=True, help="A,B,...: the primitives learned before the omni steps")
    ap.add_argument("--units", required=True, help="A,B,...: the omni units to hint")
    ap.add_argument("--candidate", action="append", required=True, help="NAME=darwin_perturb.py JSON")
    ap.add_argument("--otherwise", required=True, help="the candidate for cells not measured")
    ap.add_argument("--grid", default="-0.16:0.16:9", help="LOW:HIGH:N for both states")
    ap.add_argument("--cost", type=float, required=True, help="every hint's cost")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    policy = Policy.load(args.policy)
    by_name = {p.name: p for p in policy.primitives}
    unknown = [n for n in args.fixed.split(",") + args.units.split(",") if n not in by_name]
    if unknown:
        sys.exit(f"{args.policy} has no primitive {', '.join(unknown)} (it has {', '.join(by_name)})")
    fixed = [by_name[n] for n in args.fixed.split(",")]
    units = [by_name[n] for n in args.units.split(",")]
    hinted = [p for u in units for p in u.parameters]
    if len(hinted) != len(set(hinted)):
        sys.exit("--units must map disjoint parameters: each parameter's hint is the whole change there")
    gaits, measured = {}, {}
    for item in args.candidate:
        name, _, path = item.partition("=")
        record = json.loads(Path(path).read_text())
        gaits[name], measured[name] = candidate_gait(policy, record), verdicts(record)
    if args.otherwise not in gaits:
        sys.exit(f"--otherwise {args.otherwise} is not a candidate ({', '.join(gaits)})")
    base = replace(policy, primitives=tuple(fixed))
    axis = grid_axis(args.grid)
    hints: dict[str, list[str]] = {u.name: [] for u in units}
    print("| s_frontal \\ s_lateral | " + " | ".join(f"{v:+.2f}" for v in axis) + " |")
    print("|---|" + "---|" * len(axis))
    for f in axis:
        row = []
        for lat in axis:
            cell = (f, lat)
            here = [n for n in gaits if cell in measured[n]]
            if here:
                winner = min(here, key=lambda n: measured[n][cell])
                rest = sorted((measured[n][cell], n) for n in here if n != winner)
                row.append(f"{winner} {measured[winner][cell][0]}"
                           + (f" ({rest[0][1]} {rest[0][0][0]})" if rest else ""))
            else:
                winner = args.otherwise
            target = gaits[winner](cell) - base.offsets(np.array([cell]))[0]
            for u in units:
                values = ", ".join(f"{p}: {target[policy.parameters.index(p)]:.2f}" for p in u.parameters)
                hints[u.name].append(f"- {{state: {{s_frontal: {f:+.2f}, s_lateral: {lat:+.2f}}}, "
                                     f"parameters: {{{values}}}, cost: {args.cost:g}}}")
        if row:
            print(f"| {f:+.2f} | " + " | ".join(row) + " |")
    print("(the winner and its falls in the nudged walks; in brackets the runner-up and its falls)")
    args.out.write_text("".join(f"{name}:\n" + "".join(f"  {line}\n" for line in lines)
                                for name, lines in hints.items()))


if __name__ == "__main__":
    main()
