"""Starting and resuming runs: the glue between a plan, its run directory, the recording, the
executor and the signals. ``f3l run`` and ``f3l resume`` are thin wrappers around these.

What a session says on stderr is kept in the run's ``console.log`` too
(:mod:`f3l_cli.runs.console`), how it ended included."""

from __future__ import annotations

import json
import shlex
from pathlib import Path

from f3l_cli.errors import F3lError, Interrupted, RunDirError, StructureError, TaskError
from f3l_cli.execution.executor import make_executor
from f3l_cli.f3l.compiler import compile_file, compile_source
from f3l_cli.f3l.plan import Plan
from f3l_cli.f3l.plan_file import plan_from_data, plan_to_data
from f3l_cli.f3l.yaml_source import key_path, load_text
from f3l_cli.runs.console import NAME as CONSOLE_LOG
from f3l_cli.runs.console import ConsoleLog
from f3l_cli.runs.progress import StepProgress
from f3l_cli.runs.records import RunInfo
from f3l_cli.runs.results import fingerprints
from f3l_cli.runs.run_log import RunRecorder, missing_rollouts, recorded
from f3l_cli.runs.rundir import PLAN_FILE, RunDir, read_json, utc_now
from f3l_cli.runs.runner import Runner, keep_for_resume
from f3l_cli.runs.signals import StopSignals
from f3l_cli.tasks.registry import TaskRef


def start(structure: Path, *, out: Path | None, run_dir: Path | None, seed: int | None, workers: int | None,
          overrides: list[str], argv: list[str], progress: bool | None = None, executor: str = "local",
          address: str | None = None, reuse: Path | None = None) -> RunDir:
    """A new run; with ``reuse``, another run's recorded rollouts stand in for walks wherever this
    run asks for the very same ones (:func:`reusable_rollouts`)."""
    plan = compile_file(structure, overrides, seed)
    check_before_running(plan)
    reused, source = reusable_rollouts(plan, reuse) if reuse is not None else ({}, None)
    workers = workers if workers is not None or executor == "ray" else 1
    rd = RunDir.create(plan.name, out=out, run_dir=run_dir)
    log = ConsoleLog(rd.path / CONSOLE_LOG)
    try:
        rd.start(Path(structure).read_text(encoding="utf-8"), str(structure), plan.resolved(), plan_to_data(plan),
                 list(overrides), argv, workers)
        log.keep(f"$ {shlex.join(argv)}")
        log.say(f"run directory: {rd.path}")
        if source is not None:
            rd.update_info(reused=source)
            log.say(f"reusing the {len(reused)} rollouts recorded by {source['run']} (git {source['git']}) "
                    "wherever this run asks for the same step, index, state and parameters; tests are walked anew")
        recorder = RunRecorder.create(rd.recording)
        recorder.log.metadata("run", {"structure": str(structure), "seed": str(plan.seed),
                                      "resolved": json.dumps(plan.resolved())})
    except BaseException:
        rd.unlock()  # _execute owns the lock from here on; before it, release it ourselves
        log.close()
        raise
    _execute(plan, rd, (executor, workers, address), recorder, (reused, {}), progress, log)
    return rd


def reusable_rollouts(plan: Plan, path: Path) -> tuple[dict, dict]:
    """Another run's recorded rollouts, by (step, index), and where they came from. A rollout's
    cost is a function of the task, its state and parameters and its generator, which the root
    seed, the step and the index fix: so the other run must have this run's performer, task
    options and seed, and the runner takes a rollout only where the step asks for its state and
    parameters bit for bit. Test points are not taken (a step that learns differently has other
    mixes at the same rollout counts). The costs are the other run's, walked by its code: reuse
    a run recorded by the same task code (its git revision is kept in run.json)."""
    other = RunDir.open(path, lock=False)
    info, theirs = other.info(), load_plan(other)
    what = {"performer": (theirs.performer, plan.performer), "task options": (theirs.task_options, plan.task_options),
            "seed": (theirs.seed, plan.seed)}
    differ = [f"{name} ({a!r} there, {b!r} here)" for name, (a, b) in what.items() if a != b]
    if differ:
        raise StructureError(f"--reuse {path}: its {'; '.join(differ)} differ from this run's; its costs "
                             "would not be this run's (give a run of the same task and seed)")
    git = (info.provenance.get("git") or {}).get("commit") or "unknown"
    return recorded(other.recording)[0], {"run": str(Path(path).resolve()), "run_id": info.run_id, "git": git}


def check_before_running(plan: Plan) -> None:
    """The cheap part of `f3l check-task` (nothing is simulated): refuse a task that fails it."""
    from f3l_cli.tasks.checker import check_task
    failed = [c for c in check_task(plan.performer, plan.task_options, plan.search_path, call=False) if c.ok is False]
    if failed:
        raise TaskError(f"task {plan.performer}: " + "; ".join(c.line() for c in failed))


def load_plan(rd: RunDir) -> Plan:
    """The plan the run ran: its stored plan.json, read back as data (the YAML is never compiled
    again, and its copy may be gone). A run started before plan.json existed is recompiled from
    its copy of the structure, refused if that no longer compiles to its resolved.json."""
    info = rd.info()
    path = rd.path / PLAN_FILE
    if path.exists():
        try:
            plan = plan_from_data(read_json(path), str(path))
        except StructureError as exc:
            raise RunDirError(str(exc)) from None
    else:
        plan = _recompiled(rd, info)
    if plan.seed != info.seed:
        raise RunDirError(f"{rd.path}/run.json: seed {info.seed}, but the run's plan has seed {plan.seed}: "
                          "run.json was edited; put its seed back")
    return plan


def _recompiled(rd: RunDir, info: RunInfo) -> Plan:
    text = (rd.path / "structure.yaml").read_text(encoding="utf-8")
    plan = compile_source(load_text(text, info.structure), info.overrides, info.seed,
                          search_path=tuple(info.search_path))
    stored = read_json(rd.path / "resolved.json")
    differ = differences(json.loads(json.dumps(plan.resolved(), default=str)), json.loads(json.dumps(stored, default=str)))
    if differ:
        raise RunDirError(f"{rd.path}: structure.yaml with run.json's overrides no longer compiles to the "
                          f"stored resolved.json (it differs at {', '.join(differ[:4])}"
                          f"{', ...' if len(differ) > 4 else ''}); if structure.yaml or run.json was edited, "
                          "undo the edit; otherwise this f3l or the task changed since the run started, "
                          "and the two are not mixed")
    return plan


def differences(now, stored, path: tuple = ()) -> list[str]:
    """Key paths at which a structure resolved today differs from one stored by an earlier f3l. A
    setting only today's has is one added since, at its default (the earlier f3l refused a
    structure that named it), and no difference; any other key counts both ways."""
    if isinstance(now, dict) and isinstance(stored, dict):
        added_since = "settings" in path
        out = []
        for k in dict.fromkeys([*stored, *now]):
            if k not in stored and added_since:
                continue
            out += [key_path(path + (k,))] if k not in now or k not in stored else differences(now[k], stored[k], path + (k,))
        return out
    return [] if now == stored else [key_path(path) or "(top level)"]


def resume(path: Path, *, workers: int | None, argv: list[str], progress: bool | None = None,
           executor: str = "local", address: str | None = None) -> RunDir:
    workers = workers if workers is not None or executor == "ray" else 1
    rd = RunDir.open(path)
    log = ConsoleLog(rd.path / CONSOLE_LOG)
    try:
        info = rd.info()
        plan = load_plan(rd)
        completed = rd.completed_steps()
        for sid in completed:  # every result read and hashed before anything runs
            for name in rd.step_result(sid).primitives:
                rd.primitive(sid, name)
        if info.status == "COMPLETED" and set(completed) >= {s.id for s in plan.steps}:
            log.say(f"{rd.path}: already complete; nothing to resume")
            rd.unlock()
            log.close()
            return rd
        check_before_running(plan)
        replay = recorded(rd.recording)
        told = rd.rollout_counts([s.id for s in plan.learn_steps])
        lost = missing_rollouts(replay[0], told)  # from the run's own recording, before any reuse
        if info.reused is not None:
            replay = ({**_still_reusable(plan, info.reused, log), **replay[0]}, replay[1])
        recorder = RunRecorder.reopen(rd.recording, keep_for_resume(rd))
        sessions = info.sessions + [{"argv": argv, "started": utc_now(), "workers": workers,
                                     "executor": executor, "resumed_from": info.status}]
        changes = {"status": "RUNNING", "sessions": sessions, "error": None}
        if lost:
            gone = info.recording_lost or {}
            changes["recording_lost"] = {sid: max(n, gone.get(sid, 0)) for sid, n in {**gone, **lost}.items()}
        rd.update_info(**changes)
    except BaseException:
        rd.unlock()  # _execute owns the lock from here on; before it, release it ourselves
        log.close()
        raise
    log.keep(f"$ {shlex.join(argv)}")
    log.say(f"resuming {rd.path} (was {info.status}; completed steps: {', '.join(completed) or 'none'})")
    if rd.structure_copy(info).startswith("EDITED"):
        log.say(f"note: {rd.path}/structure.yaml was edited since the run started; the run follows its "
                f"{PLAN_FILE}, as it began (start a new run to learn the edited structure)")
    if lost:
        log.say(f"warning: {rd.recording.name} lacks {sum(lost.values())} of the {sum(told.values())} rollouts "
                f"the checkpoints and results account for ({', '.join(f'step {k}: {v}' for k, v in lost.items())}); "
                "the learning goes on unharmed from the run directory, but those rollouts' records are lost "
                "(`f3l inspect` will say so)")
    _execute(plan, rd, (executor, workers, address), recorder, replay, progress, log)
    return rd


def _still_reusable(plan: Plan, source: dict, log: ConsoleLog) -> dict:
    """On resume, the rollouts of the run a run was started to reuse, if it is still there."""
    try:
        rollouts, now = reusable_rollouts(plan, Path(source["run"]))
    except (RunDirError, StructureError) as exc:
        log.say(f"note: the run this one reuses cannot be read any more ({exc}); its rollouts are walked anew")
        return {}
    if now["run_id"] != source["run_id"]:
        log.say(f"note: {source['run']} is another run now (run id {now['run_id']}, was {source['run_id']}); "
                "its rollouts are walked anew")
        return {}
    return rollouts


def _execute(plan: Plan, rd: RunDir, where: tuple[str, int | None, str | None], recorder: RunRecorder, replay,
             progress, log: ConsoleLog) -> None:
    """Run the plan's remaining steps; ``where`` is (executor kind, workers, Ray address)."""
    kind, workers, address = where
    stoppable = any(s.settings.rolloutTimeout for s in plan.learn_steps)
    executor = runner = None
    status, error = "FAILED", None
    try:
        with StopSignals() as stop, StepProgress(progress, log=log) as bar:
            executor = make_executor(TaskRef(plan.performer, plan.task_options, plan.search_path), workers, kind,
                                     address=address, stoppable=stoppable)
            runner = Runner(plan, rd, executor, recorder, replay, bar, stop, log)
            runner.run()
        status = "COMPLETED"
        if runner.replayed:
            log.say(f"replayed {runner.replayed} recorded rollouts")
    except Interrupted as exc:
        status, error = "INTERRUPTED", str(exc)
        exc.args = (f"{exc}; continue with: f3l resume {rd.path}",)
        raise
    except KeyboardInterrupt:  # a second Ctrl-C: stopped where it was, without a checkpoint
        status = "INTERRUPTED"
        error = "stopped at once by a second Ctrl-C; the last checkpoint stands"
        raise Interrupted(f"{error}; continue with: f3l resume {rd.path}") from None
    except OSError as exc:  # a full disk, a vanished directory: say so, keep what is written
        error = f"{exc.strerror or exc} ({exc.filename or rd.path})"
        raise RunDirError(f"cannot write the run directory: {error}; fix it, then "
                          f"`f3l resume {rd.path}` continues from the last checkpoint") from None
    except TaskError as exc:
        if runner is not None and runner.tracebacks:
            exc.args = (f"{exc} (the task's traceback is in {log.path})",)
        error = str(exc)
        raise
    except BaseException as exc:
        error = f"{type(exc).__name__}: {exc}"
        raise
    finally:
        if executor is not None:
            executor.close()
        try:
            recorder.close()  # indexed even after an interruption; a resume rebuilds it anyway
            rd.update_info(status=status, stopped=utc_now(), error=error)
        except (OSError, F3lError):
            pass  # the disk is what failed; the run stays resumable from what is there
        finally:
            rd.unlock()
            log.keep(f"{status}" + (f": {error}" if error else ""))
            if status != "COMPLETED":
                log.close()
    prints = fingerprints(plan, rd)
    log.say(f"completed {len(plan.steps)} steps; final policy: "
            + ", ".join(f"{n} ({v['sha256'][:12]})" for n, v in prints.items()))
    log.close()
