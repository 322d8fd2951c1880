"""The benchmark protocol every learner is measured with (thesis 3.4.1, used for the peers too).

γ starts at 0; each rollout's state is drawn uniformly in the problem's range; every 60
rollouts the deterministic policy ``mean`` is evaluated as the mean cost over a fixed set of
evenly spread states. Within a repeat every learner (and split) sees the same states: the state
stream and the learner's generator come from ``SeedSequence([seed, repeat])``, and a problem
drawn per repeat (the contextual functions) from its third child. Time per iteration is the
query, draw and train of one rollout (the cost and the evaluations excluded), averaged over
windows of 60 rollouts; for the peers it includes their updates, amortised.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from f3l_cli.crkr import CrKR, CrKRPlusPlus, UnitSettings, learner_class
from f3l_cli.crkr.learners import LEARNERS, SETTINGS
from f3l_cli.crkr.settings import MAX_ROLLOUTS_PER_RUN
from f3l_cli.errors import InputError

EVAL_EVERY = 60
TIMING_WINDOW = 60
#: the most rollouts of one benchmark run (the thesis' runs have 900 to 12 000): a run shows no
#: result before it ends, and a billion would run for days
MAX_ROLLOUTS = 1_000_000


@dataclass(frozen=True)
class Problem:
    """A benchmark problem: its task, each learner's settings on it, and the evaluation states.

    ``settings`` are the CrKR / CrKR++ unit settings, ``peers`` the C-REPS / C-CMA-ES ones; the
    dimensions and the state box are added here. ``instance``, if given, draws the task of each
    repeat from a seed (``task`` then only names its spaces).
    """

    name: str
    task: object
    settings: dict
    eval_states: np.ndarray = field(repr=False)
    peers: dict = field(default_factory=dict)
    instance: Callable[[np.random.SeedSequence], object] | None = None

    @property
    def dims(self) -> tuple[int, int]:
        return len(self.task.state_space), len(self.task.parameters)

    def box(self) -> tuple[np.ndarray, np.ndarray]:
        lows, highs = zip(*self.task.state_space.values())
        return np.array(lows), np.array(highs)

    def learner_settings(self, learner: str, overrides: dict | None = None) -> dict:
        """The camelCase settings a learner runs with here (without dimensions and box)."""
        base = self.settings if learner in ("crkr", "crkr++") else self.peers.get(learner, {})
        return {**base, **(overrides or {}).get(learner, {})}


def grid_2d(lo: float, hi: float, n: int) -> np.ndarray:
    """n × n evenly spread states of a square, (n², 2)."""
    x = np.linspace(lo, hi, n)
    return np.stack(np.meshgrid(x, x, indexing="ij"), axis=-1).reshape(-1, 2)


def make_unit(problem: Problem, learner: str, split: int | None, rollouts: int, seed, naive: bool,
              overrides: dict | None = None):
    d, g = problem.dims
    settings = dict(problem.learner_settings(learner, overrides), numberStateVariables=d, numberMetaParameters=g)
    rng = np.random.default_rng(seed)
    if learner == "crkr":
        return CrKR(UnitSettings(**settings, rolloutsPerRun=max(rollouts, 1)), rng=rng, naive=naive)
    if learner == "crkr++":
        return CrKRPlusPlus(UnitSettings(**settings, rolloutsPerRun=split), rng=rng)
    lo, hi = problem.box()
    return learner_class(learner)(SETTINGS[learner](**settings, minStateValues=lo.tolist(),
                                                    maxStateValues=hi.tolist()), rng=rng)


def policy_cost(problem: Problem, task, unit) -> tuple[float, float | None]:
    """Mean cost of the deterministic policy over the evaluation states, and its mean |error|."""
    gamma = unit.mean(problem.eval_states)
    cost = float(np.mean(task.costs(problem.eval_states, gamma)))
    optimum = getattr(task, "optimum", None)
    mae = None if optimum is None else float(np.mean(np.abs(optimum(problem.eval_states) - gamma)))
    return cost, mae


def start_run(problem: Problem, learner: str, rollouts: int, split: int | None, repeat: int, seed: int,
              naive: bool = False, overrides: dict | None = None) -> tuple[Any, Any, np.random.Generator]:
    """A run's task, learner and state stream, each from its child of ``SeedSequence([seed, repeat])``:
    the same states for every learner within a repeat."""
    state_seed, unit_seed, task_seed = np.random.SeedSequence([seed, repeat]).spawn(3)
    task = problem.task if problem.instance is None else problem.instance(task_seed)
    unit = make_unit(problem, learner, split, rollouts, unit_seed, naive, overrides)
    return task, unit, np.random.default_rng(state_seed)


def learn_once(unit, task, states_rng: np.random.Generator, lo: np.ndarray, hi: np.ndarray,
               clock: Callable[[], float] = time.perf_counter) -> float:
    """One rollout: a state drawn in [lo, hi], the learner's query and draw, the cost, the training;
    the seconds of the learner's part by ``clock`` (the cost excluded: it is the problem's)."""
    t0 = clock()
    s = states_rng.uniform(lo, hi)
    residual = unit.sample(s)
    params = unit.accumulated_mean(s)[0] + residual
    t1 = clock()
    cost = float(task.costs(s[None], params[None])[0])
    t2 = clock()
    unit.train(s, residual, cost)
    return (t1 - t0) + (clock() - t2)


def run_once(problem: Problem, learner: str, rollouts: int, split: int | None, repeat: int, seed: int,
             naive: bool = False, on_rollout: Callable[[], None] | None = None, overrides: dict | None = None) -> dict:
    """One learning run; returns its record (curve, final costs, ms per iteration, final policy)."""
    task, unit, states_rng = start_run(problem, learner, rollouts, split, repeat, seed, naive, overrides)
    lo, hi = problem.box()
    curve = [[0, policy_cost(problem, task, unit)[0]]]
    timings, window = [], 0.0
    for i in range(1, rollouts + 1):
        window += learn_once(unit, task, states_rng, lo, hi)
        if i % TIMING_WINDOW == 0:
            timings.append([i, 1e3 * window / TIMING_WINDOW])
            window = 0.0
        if i % EVAL_EVERY == 0:
            curve.append([i, policy_cost(problem, task, unit)[0]])
        if on_rollout:
            on_rollout()
    final_cost, final_mae = policy_cost(problem, task, unit)
    return {
        "learner": learner, "split": "none" if learner == "crkr" else split, "repeat": repeat,
        "final_mean_cost": final_cost, "final_mean_abs_error": final_mae,
        "curve": curve, "ms_per_iteration": timings,
        "policy": unit.mean(problem.eval_states).tolist(),
    }


def plan_runs(learners: Iterable[str] | None, splits: Iterable[int | None]) -> list[tuple[str, int | None]]:
    """(learner, split) pairs. Without learners, the thesis' comparison: 'none' is exact CrKR and R
    is CrKR++ with rounds of R. With learners, CrKR++ runs once per split R, the others once."""
    splits = list(splits)
    if learners is None:
        return [("crkr" if s is None else "crkr++", s) for s in splits]
    out = []
    for name in learners:
        if name not in LEARNERS:
            raise InputError(f"unknown learner {name!r}; choose one of {', '.join(LEARNERS)}")
        if name == "crkr++":
            if None in splits:
                raise InputError("split 'none' is exact CrKR: use --learner crkr (crkr++ takes --split R)")
            out += [(name, s) for s in splits]
        else:
            out.append((name, None))
    return out


def run_benchmark(problems: dict[str, Problem], problem_name: str, rollouts: int, splits: Iterable[int | None],
                  repeats: int, seed: int, naive: bool = False, on_rollout: Callable[[], None] | None = None,
                  learners: Iterable[str] | None = None, overrides: dict | None = None) -> dict:
    """Every (learner, split, repeat) run of one problem, in the JSON shape `f3l bench --json` writes."""
    if problem_name not in problems:
        raise InputError(f"unknown problem {problem_name!r}; choose one of {sorted(problems)}")
    if rollouts < 1 or repeats < 1:
        raise InputError("--rollouts and --repeats must be at least 1")
    if rollouts > MAX_ROLLOUTS:
        raise InputError(f"--rollouts {rollouts}: at most {MAX_ROLLOUTS} rollouts per run")
    if seed < 0:
        raise InputError(f"--seed {seed}: a seed is an integer ≥ 0")
    problem = problems[problem_name]
    splits = list(splits)
    plan = plan_runs(learners, splits)
    if rollouts > MAX_ROLLOUTS_PER_RUN and any(name == "crkr" for name, _ in plan):
        raise InputError(f"--rollouts {rollouts}: exact CrKR keeps every rollout in one system, which holds "
                         f"at most {MAX_ROLLOUTS_PER_RUN} (memory); leave out split 'none' / --learner crkr, "
                         "or give fewer rollouts")
    for name in (overrides or {}):
        if name not in {n for n, _ in plan}:
            raise InputError(f"--set {name}.…: learner {name!r} is not run here")
    used = list(dict.fromkeys(n for n, _ in plan))
    for name in used:  # bad settings are refused before anything runs
        make_unit(problem, name, 1 if name == "crkr++" else None, 1, 0, naive, overrides)
    runs = [run_once(problem, name, rollouts, split, rep, seed, naive, on_rollout, overrides)
            for name, split in plan for rep in range(repeats)]
    lo, hi = problem.box()
    settings = {
        "unit": problem.learner_settings("crkr++", overrides), "rollouts": rollouts,
        "splits": ["none" if s is None else s for s in splits], "repeats": repeats, "seed": seed, "naive": naive,
        "state_range": [lo.tolist(), hi.tolist()], "eval_states": len(problem.eval_states), "eval_every": EVAL_EVERY,
        "timing_window": TIMING_WINDOW,
        "unsplit_algorithm": "CrKR refactorised every iteration" if naive else "CrKR, incremental Cholesky",
        "learners": used, "learner_settings": {n: problem.learner_settings(n, overrides) for n in used},
    }
    return {"problem": problem_name, "settings": settings, "runs": runs}


def label(run: dict) -> str:
    """How a run's configuration is named in tables and plots."""
    return f"crkr++ split {run['split']}" if run["learner"] == "crkr++" else run["learner"]


def _quartiles(values: list[float]) -> tuple[float, float, float] | None:
    if not values:
        return None
    q1, med, q3 = np.percentile(values, [25, 50, 75])
    return float(med), float(q1), float(q3)


def summary_rows(report: dict) -> list[dict]:
    """Per configuration: median and interquartile range of the final mean cost and mean |error|,
    median ms per iteration over the whole run and in its last window."""
    rows = []
    for name in dict.fromkeys(label(r) for r in report["runs"]):
        runs = [r for r in report["runs"] if label(r) == name]
        rows.append({
            "label": name, "runs": len(runs),
            "cost": _quartiles([r["final_mean_cost"] for r in runs]),
            "error": _quartiles([r["final_mean_abs_error"] for r in runs if r["final_mean_abs_error"] is not None]),
            "ms": _quartiles([float(np.mean([y for _, y in r["ms_per_iteration"]])) for r in runs
                              if r["ms_per_iteration"]]),
            "ms_last": _quartiles([r["ms_per_iteration"][-1][1] for r in runs if r["ms_per_iteration"]]),
        })
    return rows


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

