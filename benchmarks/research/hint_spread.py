"""How far a step's hints alone put each hinted cell from its own value: kernel ridge regression
of the hints, γ̄(s) = k(s, S)ᵀ (K(S) + λ diag(c))⁻¹ Γ (the CrKR mean before any rollout), at
several kernel widths and hint costs (docs/notebook/, section 9).

    .venv/bin/python benchmarks/research/hint_spread.py benchmarks/oracle/darwin_slopes_quick.yaml \\
        --step 5.1 --primitive omniA --kernel 0.02 0.06 --cost 0.0005 0.002

Prints, per (kernel, cost), the largest error over the hinted cells of each parameter as a share
of that parameter's largest hinted value, and the largest error of all in degrees; with
``--policy POLICY`` (`f3l export`), the same for the primitive as the run learned it (hints and
rollouts).
"""

from __future__ import annotations

import argparse
import itertools
import sys
from pathlib import Path

import numpy as np
import yaml


def errors(diff: np.ndarray, scale: np.ndarray) -> str:
    """A table row's cells: each parameter's largest error as a share of its scale, then the
    largest error of all in degrees."""
    err = np.abs(diff)
    return " | ".join(f"{v:.2f}" for v in err.max(axis=0) / scale) + f" | {err.max():.2f} |"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("structure", type=Path)
    ap.add_argument("--step", required=True)
    ap.add_argument("--primitive", required=True)
    ap.add_argument("--kernel", type=float, nargs="+", required=True, help="kernelStdDev values")
    ap.add_argument("--cost", type=float, nargs="+", required=True, help="hint costs")
    ap.add_argument("--lambda", dest="lam", type=float, default=150.0)
    ap.add_argument("--policy", type=Path, default=None, help="also the primitive as this policy holds it")
    args = ap.parse_args()
    doc = yaml.safe_load(args.structure.read_text())
    try:
        hints = doc["steps"][args.step]["hints"][args.primitive]
        spec = doc["primitives"][args.primitive]
    except (KeyError, TypeError):
        sys.exit(f"{args.structure}: step {args.step} has no hints for {args.primitive}")
    S = np.array([[h["state"][s] for s in spec["states"]] for h in hints], dtype=float)
    Y = np.array([[h["parameters"][p] for p in spec["parameters"]] for h in hints], dtype=float)
    scale = np.abs(Y).max(axis=0)
    scale[scale == 0] = 1.0
    print(f"{len(hints)} hints of {args.primitive} in step {args.step}; largest error at a hinted cell, "
          f"as a share of the parameter's largest hinted value (lambda {args.lam:g})")
    print("| kernelStdDev | hint cost | " + " | ".join(spec["parameters"]) + " | largest error (deg) |")
    print("|---|---|" + "---|" * (len(spec["parameters"]) + 1))
    d2 = ((S[:, None, :] - S[None, :, :]) ** 2).sum(-1)
    for sd, c in itertools.product(args.kernel, args.cost):
        K = np.exp(-d2 / (2 * sd * sd))
        mean = K @ np.linalg.solve(K + args.lam * c * np.eye(len(S)), Y)
        print(f"| {sd:g} | {c:g} | " + errors(mean - Y, scale))
    if args.policy is not None:
        from f3l_cli.f3l.policy import Policy
        policy = Policy.load(args.policy)
        learned = next((p for p in policy.primitives if p.name == args.primitive), None)
        if learned is None:
            sys.exit(f"{args.policy} has no primitive {args.primitive}")
        full = np.zeros((len(S), len(policy.states)))
        for j, name in enumerate(spec["states"]):
            full[:, policy.states.index(name)] = S[:, j]
        print(f"| learned ({args.policy}) | | " + errors(learned(full, policy.states) - Y, scale))


if __name__ == "__main__":
    main()
