"""`f3l inspect`: a run directory, or a recording file, summarised as data and as text.

A run directory is described from its files, and a damaged one too: a checkpoint or result
that cannot be read is named with what to do, not raised. The recording is checked against
the run directory: it should hold every rollout the checkpoints and results account for, and
a recording that lost some (truncated or deleted before a resume) says how many.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

from f3l_cli.errors import F3lError, RecordingError, RunDirError, StoredFileError
from f3l_cli.f3l.confirm import verdict
from f3l_cli.f3l.plan import LearnStep
from f3l_cli.f3l.policy import FORMAT as POLICY_FORMAT
from f3l_cli.recording.mcap_io import scan_report
from f3l_cli.reports.inspect_recording import describe_recording, render_recording
from f3l_cli.runs.console import NAME as CONSOLE_LOG
from f3l_cli.runs.records import RunInfo
from f3l_cli.runs.run_log import missing_rollouts, recorded
from f3l_cli.runs.rundir import RunDir
from f3l_cli.storage import read_npz


def describe(path: str | Path) -> dict:
    if Path(path).is_file() and zipfile.is_zipfile(path):
        _stored_file(path)
    if Path(path).is_file():
        return describe_recording(path)
    rd = RunDir.open(path, lock=False)
    info = rd.info()
    from f3l_cli.runs.results import fingerprints
    from f3l_cli.runs.session import load_plan
    plan = load_plan(rd)
    completed = set(rd.completed_steps())
    steps = {}
    for step in plan.steps:
        entry = {"kind": step.kind, "after": list(step.after), "status": "PENDING"}
        try:
            ck = rd.load_checkpoint(step.id) if isinstance(step, LearnStep) else None
        except RunDirError as exc:
            ck = None
            entry.update(status="DAMAGED", problem=str(exc))
        if ck is not None:
            meta = ck.meta
            entry.update(status="IN PROGRESS", checkpoint={"rollouts": meta["rollouts"], "failed": meta["failed"],
                                                           "rejected": meta["rejected"]})
            search = meta.get("search")
            if search is not None and not search["over"]:  # how far the search is
                entry["checkpoint"].update(searched=search["told"],
                                           search_round=step.settings.search.round_of(search["told"]))
            if (meta.get("confirm") or {}).get("costs"):  # begun
                entry["confirm"] = _confirm(step.settings.confirm, meta["confirm"]["costs"])
        if step.id in completed:
            _completed(rd, step.id, entry)
        elif rd.result_dir(step.id).exists():
            entry["problem"] = (f"{rd.result_dir(step.id)} has no step.json, so the step is not complete; "
                                f"`f3l resume {rd.path}` redoes it")
        steps[step.id] = entry
    status = info.status
    if status == "RUNNING" and not rd.is_live():
        status = "KILLED"  # marked running, but no process holds the directory: resume it
    out = {"run_dir": str(rd.path), "name": info.name, "status": status, "seed": info.seed,
           "structure": info.structure, "overrides": info.overrides, "started": info.started,
           "stopped": info.stopped, "error": info.error, "sessions": len(info.sessions),
           "provenance": info.provenance, "steps": steps}
    if info.reused is not None:
        out["reused"] = info.reused
    if (rd.path / CONSOLE_LOG).exists():
        out["console_log"] = str(rd.path / CONSOLE_LOG)
    out["plan"] = _plan(rd, plan, info)
    out["primitives"] = fingerprints(plan, rd)
    out["recording"] = _recording(rd, [s.id for s in plan.learn_steps], info)
    return out


def _search(step) -> dict | None:
    """A step's search as inspect tells it: first walks, their rounds, and the rechecks at most."""
    search = step.settings.search
    if search is None:
        return None
    return {"walks": search.rollouts, "rounds": search.rounds, "rechecks": search.rechecks(search.points(step.ranges)),
            "checks": search.checks(step.ranges)}


def _confirm(settings, costs: list) -> dict:
    """How far a step's confirmation is, and once it is over, each mix's mean and the one kept."""
    out = {"walked": len(costs), "walks": settings.walks}
    if len(costs) >= settings.walks:
        end, start, keeps_start = verdict(settings, costs)
        out.update(end=end, start=start, kept="start" if keeps_start else "end")
    return out


def _confirm_line(confirm: dict) -> str:
    if "kept" not in confirm:
        return f", confirming: {confirm['walked']} of {confirm['walks']} walks"
    kept = "the sampling's start" if confirm["kept"] == "start" else "the sampling's end"
    return f", confirmed: kept {kept} (mean cost {confirm['end']:.4g} at the end, {confirm['start']:.4g} at the start)"


def _search_line(search: dict) -> str:
    rounds = f" in {search['rounds']} rounds" if search["rounds"] > 1 else ""
    checks = f" and at most {search['checks']} checks between its points" if search["checks"] else ""
    return f"; a search of {search['walks']} walks{rounds} and {search['rechecks']} rechecks{checks} first"


def _search_progress(checkpoint: dict, search: dict) -> str:
    """Where a step's search stands: its round, or its rechecks (and checks between its points)."""
    told, walks, rounds = checkpoint["searched"], search["walks"], search["rounds"]
    if told >= walks:
        what = "rechecks and checks" if search["checks"] else "rechecks"
        return f", searching: {told - walks} of at most {search['rechecks'] + search['checks']} {what}"
    where = f"round {checkpoint['search_round'] + 1} of {rounds}, " if rounds > 1 else ""
    return f", searching: {where}{told} of {walks} first walks"


def _plan(rd: RunDir, plan, info: RunInfo) -> dict:
    """The plan the run follows, where it was read from, and whether the structure's copy (kept
    for provenance, never read back) is as the run started."""
    from f3l_cli.runs.rundir import PLAN_FILE
    stored = (rd.path / PLAN_FILE).exists()
    mix = {}
    for step in plan.learn_steps:
        mix[step.id] = {"learn": {u.primitive: u.source or "zero" for u in step.learn}, "fixed": dict(step.fixed),
                        "hints": sum(0 if u.hints is None else len(u.hints[2]) for u in step.learn),
                        "search": _search(step),
                        "confirm": step.settings.confirm.walks if step.settings.confirm else None}
    return {"read_from": PLAN_FILE if stored else "structure.yaml, recompiled (a run from before plan.json)",
            "structure_copy": rd.structure_copy(info), "task": plan.performer, "task_options": plan.task_options,
            "states": list(plan.states), "parameters": len(plan.parameters), "learn_steps": mix,
            "resolved": plan.resolved()}


def _stored_file(path: str | Path) -> None:
    """An f3l .npz is no recording: say what it is, and which command reads it."""
    fmt = read_npz(path)[1].get("format")
    if fmt == POLICY_FORMAT:
        raise RecordingError(f"{path} is a policy file, not a recording or a run directory; "
                             f"`f3l policy show {path}` reads it")
    raise RecordingError(f"{path} is an f3l file ({fmt}), not a recording; inspect the run directory it "
                         "belongs to")


def _completed(rd: RunDir, step_id: str, entry: dict) -> None:
    try:
        result = rd.step_result(step_id)
        for name in result.primitives:
            rd.primitive(step_id, name)  # read and hashed against step.json
    except (RunDirError, StoredFileError) as exc:
        entry.update(status="DAMAGED", problem=f"{exc}; delete {rd.result_dir(step_id)} and "
                                               f"`f3l resume {rd.path}` redoes the step")
        return
    entry["status"] = "COMPLETED"
    entry["primitives"] = {n: {"sha256": h} for n, h in result.primitives.items()}
    for key in ("rollouts", "failed", "rejected", "samples", "curve"):
        if getattr(result, key) is not None:
            entry[key] = getattr(result, key)


def _recording(rd: RunDir, learn_steps: list[str], info: RunInfo) -> dict:
    out = {"path": str(rd.recording)}
    if not rd.recording.exists():
        out["error"] = "missing"
    else:
        try:
            rec = scan_report(rd.recording)
            out.update(complete=rec.complete, messages=rec.topics, attachments=rec.attachments)
        except F3lError as exc:
            out["error"] = str(exc)
    told = rd.rollout_counts(learn_steps)
    try:
        held = recorded(rd.recording)[0] if "error" not in out else {}
    except F3lError:
        held = {}
    missing = missing_rollouts(held, told)
    out.update(rollouts_told=sum(told.values()), rollouts_missing=sum(missing.values()), missing=missing)
    if info.recording_lost:
        out["lost_before_resume"] = info.recording_lost
    return out


def render(info: dict) -> str:
    if "recording_of" in info:
        return render_recording(info)
    lines = [f"run {info['name']} [{info['status']}] seed {info['seed']}  {info['run_dir']}",
             f"  started {info['started']}, stopped {info['stopped']}, {info['sessions']} session(s)",
             f"  structure {info.get('structure')}; overrides: {' '.join(info.get('overrides') or []) or 'none'}"]
    if info.get("error"):
        lines.append(f"  last error: {info['error']}")
    git = info["provenance"].get("git", {})
    lines.append(f"  f3l {info['provenance']['packages'].get('f3l-cli')}, git {str(git.get('commit'))[:12]}"
                 f"{' (dirty)' if git.get('dirty') else ''}, python {info['provenance']['python']}")
    if info.get("reused"):
        lines.append(f"  reuses the rollouts of {info['reused']['run']} (git {str(info['reused']['git'])[:12]}) "
                     "where it asks for the same")
    plan = info["plan"]
    options = ", ".join(f"{k}={v}" for k, v in plan["task_options"].items())
    lines.append(f"  plan from {plan['read_from']}: task {plan['task']}{f' ({options})' if options else ''}, "
                 f"{', '.join(plan['states'])} -> {plan['parameters']} parameters; "
                 f"structure.yaml copy {plan['structure_copy']}")
    for sid, s in info["steps"].items():
        detail = ""
        if "rollouts" in s:
            detail = f" {s['rollouts']} rollouts, {s.get('rejected', 0)} rejected, {s.get('failed', 0)} failed"
            if s.get("curve"):
                detail += f", test cost {s['curve'][0][1]:.4g} -> {s['curve'][-1][1]:.4g}"
        elif "checkpoint" in s:
            detail = f" checkpoint at rollout {s['checkpoint']['rollouts']}"
            if "searched" in s["checkpoint"]:
                detail += _search_progress(s["checkpoint"], plan["learn_steps"][sid]["search"])
        if "confirm" in s:
            detail += _confirm_line(s["confirm"])
        lines.append(f"  step {sid:<6} {s['kind']:<6} {s['status']:<11}{detail}")
        unit = plan["learn_steps"].get(sid)
        if unit:
            fixed = ", ".join(f"{p}@{v}" for p, v in unit["fixed"].items())
            lines.append("    learns " + ", ".join(f"{p} (from {v})" for p, v in unit["learn"].items())
                         + (f"; fixed {fixed}" if fixed else "") + (f"; {unit['hints']} hints" if unit["hints"] else "")
                         + (_search_line(unit["search"]) if unit["search"] else "")
                         + (f"; a confirmation of {unit['confirm']} walks last" if unit.get("confirm") else ""))
        if s.get("problem"):
            lines.append(f"    {s['problem']}")
    for name, p in info["primitives"].items():
        lines.append(f"  primitive {name:<12} sha256 {p['sha256']}  (step {p['step']})")
    lines.append(_recording_line(info.get("recording", {})))
    if info.get("console_log"):
        lines.append(f"  console log {info['console_log']}")
    return "\n".join(lines)


def _recording_line(rec: dict) -> str:
    if "error" in rec:
        head = f"  recording: {rec['error']}"
    else:
        counts = ", ".join(f"{k} {v}" for k, v in sorted(rec["messages"].items()))
        head = (f"  recording {'file complete' if rec['complete'] else 'TRUNCATED (read up to its last complete chunk)'}"
                f": {counts}; {rec['attachments']} attachments")
    told, missing = rec.get("rollouts_told", 0), rec.get("rollouts_missing", 0)
    if missing:
        where = ", ".join(f"step {k}: {v}" for k, v in rec["missing"].items())
        head += (f"\n  recording INCOMPLETE: holds {told - missing} of the {told} rollouts the run directory "
                 f"accounts for ({missing} lost: {where})")
    elif told:
        head += f"\n  recording holds all {told} rollouts the run directory accounts for"
    return head
