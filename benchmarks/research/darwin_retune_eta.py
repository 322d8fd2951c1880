"""The ankle-feedback gain retune: Appendix A's η_pitch, η_roll times a scale per newton of pad
force, on five slopes (20 s fade + 10 s hold), against no ankle feedback.

Usage: python benchmarks/research/darwin_retune_eta.py
Writes runs/darwin_retune_eta.json and prints a Markdown table (cost; F = fell) with each
scale's mean front−back pad force (N) over the flat episode after its first 2 s.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from f3l_cli.sim import episode  # noqa: E402
from f3l_cli.sim.defaults import APPENDIX_A  # noqa: E402
from f3l_cli.sim.feedback import FeedbackSwitches  # noqa: E402

SLOPES = [(0.0, 0.0), (-0.04, 0.0), (0.08, 0.0), (0.0, 0.08), (0.0, -0.08)]
SCALES = [None, 1.0, 10.0, 30.0, 1000.0 / 9.81]  # None: ankle feedback off; 101.9: grams-force


def main() -> int:
    rows = []
    for scale in SCALES:
        params = {} if scale is None else {"eta_pitch": APPENDIX_A["eta_pitch"] * scale,
                                           "eta_roll": APPENDIX_A["eta_roll"] * scale}
        switches = FeedbackSwitches(ankle_pitch=scale is not None, ankle_roll=scale is not None)
        row = {"scale": scale, "cells": []}
        for sf, sl in SLOPES:
            front_back = []
            r = episode.walk(episode.EpisodeConfig(s_frontal=sf, s_lateral=sl, fade_s=20.0, hold_s=10.0,
                                                  params=params, switches=switches),
                            on_step=lambda s, fb=front_back: fb.append(s.pads.front_minus_back()))
            row["cells"].append({"s_frontal": sf, "s_lateral": sl, "cost": r.cost, "fell": r.fell,
                                 "fall_time": r.fall_time})
            if (sf, sl) == (0.0, 0.0):
                row["flat_front_minus_back_N"] = float(np.mean(front_back[250:]))
        rows.append(row)
        print(f"scale {scale}: done", flush=True)
    Path("runs").mkdir(exist_ok=True)
    Path("runs/darwin_retune_eta.json").write_text(json.dumps(rows, indent=1))
    print("| η scale per N | flat front−back (N) | " + " | ".join(f"({sf:+.2f}, {sl:+.2f})" for sf, sl in SLOPES) + " |")
    print("|---|---|" + "---|" * len(SLOPES))
    for row in rows:
        label = "ankle feedback off" if row["scale"] is None else f"{row['scale']:.4g}"
        cells = " | ".join(f"{c['cost']:.3g}" + (f" F {c['fall_time']:.0f} s" if c["fell"] else "") for c in row["cells"])
        print(f"| {label} | {row['flat_front_minus_back_N']:.1f} | {cells} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
