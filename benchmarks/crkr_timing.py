"""Time per CrKR++ learning iteration against n, and the unsplit algorithm against it (Fig. 3.10).

One process, one run: the landscape problem (as the thesis timed), 8 repeats of 900 rollouts
with the unsplit algorithm refactorised every iteration (``--naive``) and with splits of 300,
then one 12000-rollout CrKR++ run. Writes runs/bench/crkr_timing.json and prints a table.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/crkr_timing.py
"""

import json
import platform
from pathlib import Path

import numpy as np

from f3l_cli.bench.chapter3 import run_benchmark


def window_ms(report, split, n):
    """Mean over repeats of the ms/iteration window ending at rollout n."""
    return float(np.mean([dict(map(tuple, r["ms_per_iteration"]))[n] for r in report["runs"] if r["split"] == split]))


def main() -> None:
    short = run_benchmark("landscape", 900, [None, 300], repeats=8, seed=0, naive=True)
    exact = run_benchmark("landscape", 900, [None], repeats=8, seed=0, naive=False)
    long = run_benchmark("landscape", 12000, [300], repeats=3, seed=0)
    rows = {
        "naive_unsplit_ms_at_900": window_ms(short, "none", 900),
        "exact_incremental_unsplit_ms_at_900": window_ms(exact, "none", 900),
        "crkrpp_r300_ms_at_900": window_ms(short, 300, 900),
        "crkrpp_r300_ms_at_12000": window_ms(long, 300, 12000),
        "crkrpp_r300_ms_max_window_to_12000": float(max(y for r in long["runs"] for _, y in r["ms_per_iteration"])),
    }
    rows["naive_over_crkrpp_at_900"] = rows["naive_unsplit_ms_at_900"] / rows["crkrpp_r300_ms_at_900"]
    rows["machine"] = f"{platform.processor() or platform.machine()}, python {platform.python_version()}"
    out = Path("runs/bench/crkr_timing.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"summary": rows, "naive_900": short, "exact_900": exact, "crkrpp_12000": long}))
    for k, v in rows.items():
        print(f"{k:40s} {v:.4g}" if isinstance(v, float) else f"{k:40s} {v}")
    print(out)


if __name__ == "__main__":
    main()
