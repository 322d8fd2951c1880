"""The thesis' section 3.4 comparison: effectiveness with and without splits, and time per iteration,
and the same problems for the peers (C-REPS, C-CMA-ES) side by side with CrKR++.

Protocol (thesis 3.4.1, :mod:`f3l_cli.bench.protocol`): γ starts at 0; rollouts at states drawn
uniformly in the problem's range; every 60 rollouts the deterministic policy is evaluated as the
mean cost over a fixed set of evenly spread states. "split none" is exact CrKR (one regression
over every sample); split R is CrKR++ with rounds of R samples. Within a repeat every learner and
split setting sees the same states.

The state ranges and settings are not stated in the thesis; ours are in ``PROBLEMS`` below. The
peers' were chosen by ``benchmarks/peers_tuning.py`` (``docs/peers.md``): RBF centres spaced
about one CrKR++ kernel width apart, C-REPS starting at CrKR++'s initial exploration √V, then the
best of a 9-point grid per learner.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

import numpy as np

from f3l_cli.bench.protocol import Problem, grid_2d
from f3l_cli.bench.protocol import run_benchmark as run_problem
from f3l_cli.tasks.chapter3 import ArtificialLandscape, Bivariate, TriangularWave

PROBLEMS: dict[str, Problem] = {
    # Large costs (1e2..1e6): a tiny λ lets low-cost samples pull the policy; wide kernel.
    "landscape": Problem(
        "landscape", ArtificialLandscape(),
        {"lambda": 1e-4, "kernelStdDev": 20.0, "varianceMultiplier": 10.0, "agingFactor": 0.0, "minimumVariance": 1e-2},
        np.linspace(-50, 50, 101)[:, None],
        peers={"creps": {"features": "rbf", "rbfCentres": 17, "windowSize": 2000, "updateEvery": 200, "epsilon": 1.0,
                         "initialStdDev": math.sqrt(10.0)},
               "ccmaes": {"features": "rbf", "rbfCentres": 17, "populationSize": 136, "initialStdDev": 0.5 * math.sqrt(10.0)}}),
    # Squared errors (≤ 2.5): a large λ averages many samples before the policy moves.
    "triangular": Problem(
        "triangular", TriangularWave(),
        {"lambda": 300.0, "kernelStdDev": 0.3, "varianceMultiplier": 1.0, "agingFactor": 1e-3, "minimumVariance": 3e-3},
        np.linspace(-2 * np.pi, 2 * np.pi, 201)[:, None],
        peers={"creps": {"features": "rbf", "rbfCentres": 33, "windowSize": 2000, "updateEvery": 100, "epsilon": 0.5,
                         "initialStdDev": 1.0},
               "ccmaes": {"features": "rbf", "rbfCentres": 33, "populationSize": 264, "initialStdDev": 0.5}}),
    "bivariate": Problem(
        "bivariate", Bivariate(),
        {"lambda": 1000.0, "kernelStdDev": 0.4, "varianceMultiplier": 0.3, "agingFactor": 1e-3, "minimumVariance": 1e-3},
        grid_2d(-2.0, 2.0, 21),
        peers={"creps": {"features": "rbf", "rbfCentres": 11, "windowSize": 2000, "updateEvery": 200, "epsilon": 0.3,
                         "initialStdDev": math.sqrt(0.3)},
               "ccmaes": {"features": "rbf", "rbfCentres": 11, "populationSize": 968, "initialStdDev": 0.5 * math.sqrt(0.3)}}),
}


def run_benchmark(problem_name: str, rollouts: int, splits: Iterable[int | None], repeats: int, seed: int,
                  naive: bool = False, on_rollout: Callable[[], None] | None = None,
                  learners: Iterable[str] | None = None, overrides: dict | None = None) -> dict:
    """Every run of one chapter-3 problem, in the JSON shape `f3l bench crkr --json` writes."""
    return run_problem(PROBLEMS, problem_name, rollouts, splits, repeats, seed, naive, on_rollout, learners, overrides)
