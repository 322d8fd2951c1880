"""The thesis' section 3.4 comparison: effectiveness with and without splits, and time per iteration.

Protocol (thesis 3.4.1): γ starts at 0; rollouts at states drawn uniformly in the problem's
range; every 60 rollouts the deterministic policy is evaluated as the mean cost over a fixed set
of evenly spread states. "split none" is exact CrKR (one regression over every sample); split R
is CrKR++ with rounds of R samples. Within a repeat every split setting sees the same states.

The state ranges and settings are not stated in the thesis; ours are in ``PROBLEMS`` below.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import numpy as np

from f3l_cli.crkr import CrKR, CrKRPlusPlus, UnitSettings
from f3l_cli.errors import InputError
from f3l_cli.tasks.chapter3 import ArtificialLandscape, Bivariate, TriangularWave

EVAL_EVERY = 60
TIMING_WINDOW = 60


@dataclass(frozen=True)
class Problem:
    """A benchmark problem: the task, the unit settings used on it, and the evaluation states."""

    name: str
    task: object
    settings: dict
    eval_states: np.ndarray = field(repr=False)

    @property
    def dims(self) -> tuple[int, int]:
        return len(self.task.state_space), len(self.task.parameters)

    def box(self) -> tuple[np.ndarray, np.ndarray]:
        lows, highs = zip(*self.task.state_space.values())
        return np.array(lows), np.array(highs)


def _grid_2d(lo: float, hi: float, n: int) -> np.ndarray:
    x = np.linspace(lo, hi, n)
    return np.stack(np.meshgrid(x, x, indexing="ij"), axis=-1).reshape(-1, 2)


PROBLEMS: dict[str, Problem] = {
    # Large costs (1e2..1e6): a tiny λ lets low-cost samples pull the policy; wide kernel.
    "landscape": Problem(
        "landscape", ArtificialLandscape(),
        {"lambda": 1e-4, "kernelStdDev": 20.0, "varianceMultiplier": 10.0, "agingFactor": 0.0, "minimumVariance": 1e-2},
        np.linspace(-50, 50, 101)[:, None]),
    # Squared errors (≤ 2.5): a large λ averages many samples before the policy moves.
    "triangular": Problem(
        "triangular", TriangularWave(),
        {"lambda": 300.0, "kernelStdDev": 0.3, "varianceMultiplier": 1.0, "agingFactor": 1e-3, "minimumVariance": 3e-3},
        np.linspace(-2 * np.pi, 2 * np.pi, 201)[:, None]),
    "bivariate": Problem(
        "bivariate", Bivariate(),
        {"lambda": 1000.0, "kernelStdDev": 0.4, "varianceMultiplier": 0.3, "agingFactor": 1e-3, "minimumVariance": 1e-3},
        _grid_2d(-2.0, 2.0, 21)),
}


def make_unit(problem: Problem, split: int | None, rollouts: int, seed, naive: bool) -> CrKRPlusPlus:
    d, g = problem.dims
    base = dict(problem.settings, numberStateVariables=d, numberMetaParameters=g)
    if split is None:
        return CrKR(UnitSettings(**base, rolloutsPerRun=max(rollouts, 1)), rng=np.random.default_rng(seed), naive=naive)
    return CrKRPlusPlus(UnitSettings(**base, rolloutsPerRun=split), rng=np.random.default_rng(seed))


def policy_cost(problem: Problem, unit: CrKRPlusPlus) -> tuple[float, float | None]:
    """Mean cost of the deterministic policy over the evaluation states, and its mean |error|."""
    gamma = unit.mean(problem.eval_states)
    cost = float(np.mean(problem.task.costs(problem.eval_states, gamma)))
    optimum = getattr(problem.task, "optimum", None)
    mae = None if optimum is None else float(np.mean(np.abs(optimum(problem.eval_states) - gamma)))
    return cost, mae


def run_once(problem: Problem, rollouts: int, split: int | None, repeat: int, seed: int,
             naive: bool = False, on_rollout: Callable[[], None] | None = None) -> dict:
    """One learning run; returns its record (curve, final costs, ms per iteration, final policy)."""
    state_seed, unit_seed = np.random.SeedSequence([seed, repeat]).spawn(2)
    states_rng = np.random.default_rng(state_seed)
    unit = make_unit(problem, split, rollouts, unit_seed, naive)
    lo, hi = problem.box()
    curve = [[0, policy_cost(problem, unit)[0]]]
    timings, window = [], 0.0
    clock = time.perf_counter
    for i in range(1, rollouts + 1):
        t0 = clock()
        s = states_rng.uniform(lo, hi)
        residual = unit.sample(s)
        params = unit.accumulated_mean(s)[0] + residual
        t1 = clock()
        cost = float(problem.task.costs(s[None], params[None])[0])
        t2 = clock()
        unit.train(s, residual, cost)
        window += (t1 - t0) + (clock() - t2)
        if i % TIMING_WINDOW == 0:
            timings.append([i, 1e3 * window / TIMING_WINDOW])
            window = 0.0
        if i % EVAL_EVERY == 0:
            curve.append([i, policy_cost(problem, unit)[0]])
        if on_rollout:
            on_rollout()
    final_cost, final_mae = policy_cost(problem, unit)
    return {
        "split": "none" if split is None else split, "repeat": repeat,
        "final_mean_cost": final_cost, "final_mean_abs_error": final_mae,
        "curve": curve, "ms_per_iteration": timings,
        "policy": unit.mean(problem.eval_states).tolist(),
    }


def parse_split(text: str) -> int | None:
    if text.strip().lower() == "none":
        return None
    try:
        r = int(text)
    except ValueError:
        r = 0
    if r < 1:
        raise InputError(f"--split takes 'none' or a positive number of rollouts per round, got {text!r}")
    return r


def run_benchmark(problem_name: str, rollouts: int, splits: Iterable[int | None], repeats: int, seed: int,
                  naive: bool = False, on_rollout: Callable[[], None] | None = None) -> dict:
    """Every (split, repeat) run of one problem, in the JSON shape `f3l bench crkr --json` writes."""
    if problem_name not in PROBLEMS:
        raise InputError(f"unknown problem {problem_name!r}; choose one of {sorted(PROBLEMS)}")
    if rollouts < 1 or repeats < 1:
        raise InputError("--rollouts and --repeats must be at least 1")
    problem = PROBLEMS[problem_name]
    splits = list(splits)
    runs = [run_once(problem, rollouts, split, rep, seed, naive, on_rollout) for split in splits for rep in range(repeats)]
    lo, hi = problem.box()
    return {
        "problem": problem_name,
        "settings": {
            "unit": problem.settings, "rollouts": rollouts, "splits": ["none" if s is None else s for s in splits],
            "repeats": repeats, "seed": seed, "naive": naive, "state_range": [lo.tolist(), hi.tolist()],
            "eval_states": len(problem.eval_states), "eval_every": EVAL_EVERY, "timing_window": TIMING_WINDOW,
            "unsplit_algorithm": "CrKR refactorised every iteration" if naive else "CrKR, incremental Cholesky",
        },
        "runs": runs,
    }


def summary_rows(report: dict) -> list[tuple[str, float, float | None, float | None]]:
    """Per split: median final cost, median final mean |error|, median ms/iteration of the last window."""
    rows = []
    for split in report["settings"]["splits"]:
        runs = [r for r in report["runs"] if r["split"] == split]
        costs = [r["final_mean_cost"] for r in runs]
        maes = [r["final_mean_abs_error"] for r in runs if r["final_mean_abs_error"] is not None]
        last_ms = [r["ms_per_iteration"][-1][1] for r in runs if r["ms_per_iteration"]]
        rows.append((str(split), float(np.median(costs)),
                     float(np.median(maes)) if maes else None, float(np.median(last_ms)) if last_ms else None))
    return rows
