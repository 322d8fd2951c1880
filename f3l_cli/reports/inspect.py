"""`f3l inspect`: a run directory summarised, as data and as text."""

from __future__ import annotations

from pathlib import Path

from f3l_cli.errors import F3lError
from f3l_cli.recording.mcap_io import scan_report
from f3l_cli.runs.rundir import RunDir


def describe(path: str | Path) -> dict:
    rd = RunDir.open(path, lock=False)
    info = rd.info()
    from f3l_cli.f3l.runner import fingerprints
    from f3l_cli.runs.session import load_plan
    plan = load_plan(rd)
    completed = set(rd.completed_steps())
    steps = {}
    for step in plan.steps:
        entry = {"kind": step.kind, "after": list(step.after), "status": "PENDING"}
        ck = rd.load_checkpoint(step.id) if step.kind == "learn" else None
        if ck is not None:
            meta = ck[1]
            entry.update(status="IN PROGRESS", checkpoint={"rollouts": meta["rollouts"], "failed": meta["failed"],
                                                           "rejected": meta["rejected"]})
        if step.id in completed:
            summary = rd.step_summary(step.id)
            entry["status"] = "COMPLETED"
            entry["primitives"] = {n: {"sha256": h} for n, h in summary["primitives"].items()}
            for key in ("rollouts", "failed", "rejected", "samples", "curve"):
                if key in summary:
                    entry[key] = summary[key]
        steps[step.id] = entry
    status = info["status"]
    if status == "RUNNING" and not rd.is_live():
        status = "KILLED"  # marked running, but no process holds the directory: resume it
    out = {"run_dir": str(rd.path), "name": info["name"], "status": status, "seed": info["seed"],
           "started": info["started"], "stopped": info["stopped"], "error": info.get("error"),
           "sessions": len(info.get("sessions", [])), "provenance": info["provenance"], "steps": steps}
    out["primitives"] = fingerprints(plan, rd)
    try:
        rec = scan_report(rd.recording)
        out["recording"] = {"path": str(rd.recording), "complete": rec.complete, "messages": rec.topics,
                            "attachments": rec.attachments}
    except F3lError as exc:
        out["recording"] = {"path": str(rd.recording), "error": str(exc)}
    return out


def render(info: dict) -> str:
    lines = [f"run {info['name']} [{info['status']}] seed {info['seed']}  {info['run_dir']}",
             f"  started {info['started']}, stopped {info['stopped']}, {info['sessions']} session(s)"]
    if info.get("error"):
        lines.append(f"  last error: {info['error']}")
    git = info["provenance"].get("git", {})
    lines.append(f"  f3l {info['provenance']['packages'].get('f3l-cli')}, git {str(git.get('commit'))[:12]}"
                 f"{' (dirty)' if git.get('dirty') else ''}, python {info['provenance']['python']}")
    for sid, s in info["steps"].items():
        detail = ""
        if "rollouts" in s:
            detail = f" {s['rollouts']} rollouts, {s.get('rejected', 0)} rejected, {s.get('failed', 0)} failed"
            if s.get("curve"):
                detail += f", test cost {s['curve'][0][1]:.4g} -> {s['curve'][-1][1]:.4g}"
        elif "checkpoint" in s:
            detail = f" checkpoint at rollout {s['checkpoint']['rollouts']}"
        lines.append(f"  step {sid:<6} {s['kind']:<6} {s['status']:<11}{detail}")
    for name, p in info["primitives"].items():
        lines.append(f"  primitive {name:<12} sha256 {p['sha256']}  (step {p['step']})")
    rec = info.get("recording", {})
    if "messages" in rec:
        counts = ", ".join(f"{k} {v}" for k, v in sorted(rec["messages"].items()))
        lines.append(f"  recording {'complete' if rec['complete'] else 'TRUNCATED (salvaged)'}: {counts}; "
                     f"{rec['attachments']} attachments")
    elif rec:
        lines.append(f"  recording: {rec.get('error')}")
    return "\n".join(lines)
