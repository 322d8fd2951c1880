"""`f3l runs`: run directories side by side, read from their files alone (nothing is compiled,
no task is imported), so a folder of a hundred runs lists in a moment and a damaged run is a
row that says so rather than an error.

Per run: name, status (KILLED when marked running but no process holds it), steps completed of
all, rollouts told so far, the final test cost (the last learning step's last learning-curve
point), the newest evaluation's mean cost against the defaults', seed, start and overrides.
"""

from __future__ import annotations

import json
from pathlib import Path

from f3l_cli.errors import RunDirError
from f3l_cli.runs.rundir import RunDir, read_json


def run_dirs(paths: list[Path]) -> list[Path]:
    """Run directories named, or found one level below the folders named."""
    out = []
    for path in paths:
        if (path / "run.json").exists():
            out.append(path)
        elif path.is_dir():
            out.extend(sorted(p for p in path.iterdir() if (p / "run.json").exists()))
        else:
            raise RunDirError(f"{path}: neither a run directory nor a folder of them")
    return out


def summary(path: Path) -> dict:
    """One run's row; a run that cannot be read gives a row with its problem."""
    row = {"run_dir": str(path), "name": path.name}
    try:
        rd = RunDir.open(path, lock=False)
        info = rd.info()
        resolved = read_json(path / "resolved.json")
    except RunDirError as exc:
        return {**row, "status": "DAMAGED", "problem": str(exc)}
    steps = resolved.get("steps", {})
    learn = [sid for sid, s in steps.items() if s.get("kind") == "learn"]
    completed = set(rd.completed_steps())
    status = info.status
    if status == "RUNNING" and not rd.is_live():
        status = "KILLED"
    row.update(name=info.name, status=status, seed=info.seed, started=info.started, overrides=info.overrides,
               steps_completed=len(completed & set(steps)), steps=len(steps),
               rollouts=sum(rd.rollout_counts(learn).values()), test_cost=_final_test_cost(rd, learn),
               evaluation=_newest_evaluation(path))
    return row


def _final_test_cost(rd: RunDir, learn: list[str]) -> dict | None:
    for sid in reversed(learn):
        try:
            curve = rd.test_curve(sid)
        except RunDirError:
            continue
        points = [c for c in curve if c.cost is not None and c.cost == c.cost]
        if points:
            return {"step": sid, "rollouts": points[-1].rollouts, "cost": points[-1].cost}
    return None


def _newest_evaluation(path: Path) -> dict | None:
    newest = None
    for grid in (path / "reports").glob("*/grid.json"):
        try:
            report = json.loads(grid.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        if newest is None or str(report.get("evaluated")) > str(newest["evaluated"]):
            # reports written before 2026-12-15 (74cceec) name the defaults' mean baseline_mean_cost
            default = report.get("default_mean_cost", report.get("baseline_mean_cost"))
            newest = {"folder": str(grid.parent), "evaluated": report.get("evaluated"),
                      "mean_cost": report.get("mean_cost"), "default_mean_cost": default}
    return newest


def table(rows: list[dict]) -> str:
    """The rows as aligned text, oldest first."""
    def cost(v):
        return "-" if v is None else f"{v:.4g}"
    lines = [("run", "status", "steps", "rollouts", "test cost", "evaluated (defaults)", "seed", "started",
              "overrides")]
    for r in rows:
        if r["status"] == "DAMAGED":
            lines.append((Path(r["run_dir"]).name, "DAMAGED", r["problem"], "", "", "", "", "", ""))
            continue
        tc, ev = r["test_cost"], r["evaluation"]
        lines.append((Path(r["run_dir"]).name, r["status"], f"{r['steps_completed']}/{r['steps']}", str(r["rollouts"]),
                      f"{cost(tc['cost'])} (step {tc['step']})" if tc else "-",
                      f"{cost(ev['mean_cost'])} ({cost(ev['default_mean_cost'])})" if ev else "-",
                      str(r["seed"]), str(r["started"] or "-").replace("+00:00", "Z"),
                      " ".join(r["overrides"]) or "-"))
    widths = [max(len(line[i]) for line in lines) for i in range(len(lines[0]) - 1)]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(line, widths)) + "  " + line[-1] for line in lines)
