"""Hints that make the omni steps of a quick structure walk one chosen gait at each cell of the
evaluation grid: the cell-search oracle of docs/darwin_learning.md (docs/notebook/, sections 11-14).

Each ``--candidate NAME=JSON`` is one gait measured by `darwin_perturb.py` (nudged walks at some
cells): the defaults when the JSON names no policy, else ``--policy``'s gait (only the primitives
the JSON names, if it names any), with the values it held fixed (``--base``). A ``--check
NAME=JSON`` is more nudged walks of candidate NAME's gait (in another episode: the evaluation's,
say), which join NAME's at the cells they walked. At each cell, of the candidates that measured
it, the winner is by ``--rule falls`` the gait with the fewest falls in all its walks, then the
lowest median cost of its own (section 11); by ``--rule fall-cost`` the lowest mean cost over all
its walks, a fall costing at least ``--fall-cost`` (section 13). A cell none measured takes
``--otherwise``. Where a check walked some candidate at a cell but the winner has no check there,
the table is followed by a line naming it: walk it too, and run this again. An omni unit's hint
at a cell is the winner's value of the unit's parameters minus what the fixed primitives give
there, so that the whole mix at the cell is the winning gait.

    .venv/bin/python benchmarks/research/cell_hints.py --policy P --fixed frontalA,frontalB,lateralA,lateralB \\
        --units omniA,omniB,omniC,omniD --candidate learned=A.json --candidate defaults=B.json \\
        --otherwise learned --cost 0.0001 --out hints.yaml [--check learned=C.json]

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

from f3l_cli.f3l.policy import Policy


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


def walks(record: dict) -> dict[tuple[float, float], list[tuple[bool, float]]]:
    """(fell, cost) of each nudged walk at each measured cell, in the record's first episode."""
    episode = record["episodes"][0]
    out: dict[tuple[float, float], list] = {}
    for case in record["cases"]:
        walk = case["episodes"][episode]
        out.setdefault(tuple(round(v, 6) for v in case["state"]), []).append((walk["fell"], walk["normalized"]))
    return out


def add_check(name: str, path: str, records: dict, checked: dict) -> None:
    """A check record's walks join candidate ``name``'s, where the check walked the same gait."""
    if name not in records:
        sys.exit(f"--check {name}: not a candidate ({', '.join(records)})")
    check = json.loads(Path(path).read_text())
    gait = ("policy", "primitives", "base")
    if any((check.get(k) or None) != (records[name].get(k) or None) for k in gait):
        sys.exit(f"--check {name}={path} walked another gait than candidate {name} (its policy, primitives or base differ)")
    for cell, more in walks(check).items():
        if cell not in checked[name]:
            sys.exit(f"--check {name}={path} walked {cell}, where candidate {name} has no walks")
        checked[name][cell] += more


def ranking(rule: str, fall_cost: float):
    """The key a cell's winner minimises, from a candidate's own walks and its checks' there."""
    def falls_first(own, checks):
        return sum(f for f, _ in own + checks), statistics.median(c for _, c in own)

    def with_fall_rule(own, checks):
        return (statistics.fmean(max(c, fall_cost) if f else c for f, c in own + checks),)
    return falls_first if rule == "falls" else with_fall_rule


def label(all_walks: list, score: tuple, rule: str) -> str:
    """What the table shows of a candidate at a cell: its falls (and, by the fall rule, its walks and mean)."""
    falls = sum(f for f, _ in all_walks)
    return f"{falls}" if rule == "falls" else f"{falls}/{len(all_walks)} {score[0]:.3f}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--policy", type=Path, required=True)
    ap.add_argument("--fixed", required=True, help="A,B,...: the primitives learned before the omni steps")
    ap.add_argument("--units", required=True, help="A,B,...: the omni units to hint")
    ap.add_argument("--candidate", action="append", required=True, help="NAME=darwin_perturb.py JSON")
    ap.add_argument("--check", action="append", default=[],
                    help="NAME=darwin_perturb.py JSON: more walks of candidate NAME's gait")
    ap.add_argument("--rule", choices=("falls", "fall-cost"), default="falls",
                    help="falls: fewest falls, then the lowest median cost of the candidate's own walks; "
                         "fall-cost: the lowest mean cost over all its walks, a fall costing at least --fall-cost")
    ap.add_argument("--fall-cost", type=float, default=2.0)
    ap.add_argument("--otherwise", required=True, help="the candidate for cells not measured")
    ap.add_argument("--grid", default="-0.16:0.16:9", help="LOW:HIGH:N for both states")
    ap.add_argument("--cost", type=float, required=True, help="every hint's cost")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    if not np.isfinite(args.fall_cost):
        sys.exit(f"--fall-cost {args.fall_cost}: give a finite cost")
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
    gaits, own, checked, records = {}, {}, {}, {}
    for item in args.candidate:
        name, _, path = item.partition("=")
        records[name] = json.loads(Path(path).read_text())
        gaits[name], own[name] = candidate_gait(policy, records[name]), walks(records[name])
        checked[name] = {cell: [] for cell in own[name]}
    for item in args.check:
        name, _, path = item.partition("=")
        add_check(name, path, records, checked)
    key = ranking(args.rule, args.fall_cost)
    if args.otherwise not in gaits:
        sys.exit(f"--otherwise {args.otherwise} is not a candidate ({', '.join(gaits)})")
    base = replace(policy, primitives=tuple(fixed))
    axis = grid_axis(args.grid)
    hints: dict[str, list[str]] = {u.name: [] for u in units}
    unconfirmed = []  # a cell some check walked, won by a candidate no check walked there
    print("| s_frontal \\ s_lateral | " + " | ".join(f"{v:+.2f}" for v in axis) + " |")
    print("|---|" + "---|" * len(axis))
    for f in axis:
        row = []
        for lat in axis:
            cell = (f, lat)
            here = [n for n in gaits if cell in own[n]]
            if here:
                score = {n: key(own[n][cell], checked[n][cell]) for n in here}
                winner = min(here, key=score.get)
                if any(checked[n][cell] for n in here) and not checked[winner][cell]:
                    unconfirmed.append(f"{winner} at ({f:+.2f}, {lat:+.2f})")
                runner = min((n for n in here if n != winner), key=lambda n: (score[n], n), default=None)
                shown = {n: label(own[n][cell] + checked[n][cell], score[n], args.rule) for n in (winner, runner) if n}
                row.append(f"{winner} {shown[winner]}" + (f" ({runner} {shown[runner]})" if runner else ""))
            else:
                winner = args.otherwise
            target = gaits[winner](cell) - base.offsets(np.array([cell]))[0]
            for u in units:
                values = ", ".join(f"{p}: {target[policy.parameters.index(p)]:.2f}" for p in u.parameters)
                hints[u.name].append(f"- {{state: {{s_frontal: {f:+.2f}, s_lateral: {lat:+.2f}}}, "
                                     f"parameters: {{{values}}}, cost: {args.cost:g}}}")
        if row:
            print(f"| {f:+.2f} | " + " | ".join(row) + " |")
    print("(the winner and its falls in the nudged walks; in brackets the runner-up and its falls)" if args.rule == "falls" else
          "(the winner: falls / walks, mean cost with the fall rule; in brackets the runner-up's)")
    if unconfirmed:
        print("not yet checked, and winning where others were: " + "; ".join(unconfirmed)
              + " (walk them in the checks' episode, then run this again)")
    args.out.write_text("".join(f"{name}:\n" + "".join(f"  {line}\n" for line in lines)
                                for name, lines in hints.items()))


if __name__ == "__main__":
    main()
