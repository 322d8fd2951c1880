"""The run directory: everything needed to understand, resume and reproduce a run.

Layout::

    RUN/
      run.json            status (RUNNING, INTERRUPTED, FAILED, COMPLETED), times, host, seed,
                          versions, git revision, command lines, resumes
      structure.yaml      the structure as given (byte for byte; provenance, not read back)
      resolved.json       the structure with every default filled in
      plan.json           the plan as data, which resume and every report read (f3l.plan_file)
      recording.mcap      rollouts, learning-curve points, step events, final primitives
      steps/ID/checkpoint.npz        the step's units and counters (latest; atomic)
      steps/ID/result/step.json      written last: the step is COMPLETED when result/ exists
      steps/ID/result/NAME.npz       the primitives the step produced
      reports/            what ``f3l evaluate`` writes (a new folder per evaluation)
      console.log         what every session said on stderr, timestamped (f3l_cli.runs.console)
      lock                held (flock) while a process works in the directory

Every file is written to a temporary name and renamed, so a kill at any moment leaves either
the old or the new version. Nothing is pickled.
"""

# No `from __future__ import annotations` here: the API reference (pdoc) reads a NamedTuple's
# field types from its generated __new__, which cannot resolve them as strings.
import datetime as _dt
import fcntl
import hashlib
import json
import os
import secrets
import shutil
from dataclasses import replace
from pathlib import Path
from typing import NamedTuple

import numpy as np

from f3l_cli.errors import InputError, RunDirError, StoredFileError
from f3l_cli.f3l.curve import CurvePoint, curve_points
from f3l_cli.f3l.primitive import Primitive
from f3l_cli.runs.provenance import provenance
from f3l_cli.runs.records import RunInfo, StepResult
from f3l_cli.storage import read_npz, replacing, write_npz

PLAN_FILE = "plan.json"  # the plan as data (f3l.plan_file), the run's truth


def utc_now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def write_json(path: Path, data: dict) -> None:
    with replacing(path) as tmp:
        tmp.write_text(json.dumps(data, indent=2, sort_keys=False, default=str) + "\n", encoding="utf-8")


def read_json(path: Path) -> dict:
    """One of the run directory's JSON records (each an object)."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RunDirError(f"{path}: missing; is {path.parent} an f3l run directory?") from None
    except (OSError, ValueError) as exc:
        raise RunDirError(f"{path}: damaged ({exc})") from None
    if not isinstance(data, dict):
        raise RunDirError(f"{path}: damaged (valid JSON, but {type(data).__name__} where an object of "
                          "keys belongs)")
    return data


def run_dir_holding(path: Path) -> Path | None:
    """The run directory that ``path`` lies in (the nearest folder above it with a run.json), or None."""
    for folder in Path(path).resolve().parents:
        if (folder / "run.json").is_file():
            return folder
    return None


def check_output(path: Path, flag: str, *, folder: bool = False, parents: bool = False) -> None:
    """Refuse, before any work, an output the user named as ``flag`` that cannot be written: a
    folder where a file belongs (with ``folder``, a file where a folder belongs), a parent that is
    a file or missing (unless the writer makes its ``parents``), an existing file of a run
    directory (its recording, run.json, a result; a new file there is fine), or a place that
    refuses writing. The write is tried (a new file is removed again): that is what it will need,
    whoever runs f3l."""
    path = Path(path)
    parent = path.parent
    while parents and not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise InputError(f"{flag} {path}: folder {parent} {'is not a folder' if parent.exists() else 'does not exist'}")
    if folder:
        if path.exists() and not path.is_dir():
            raise InputError(f"{flag} {path}: is a file; name a folder")
        return
    if path.is_dir():
        raise InputError(f"{flag} {path}: is a folder; name a file")
    run = run_dir_holding(path) if path.exists() else None
    if run is not None:
        raise RunDirError(f"{flag} {path}: would replace a file of the run directory {run}; name a new "
                          "file, or one outside the run directory")
    if parent != path.parent:
        return  # its folders are made when it is written
    existed = path.exists()
    try:
        with open(path, "ab"):
            pass
    except OSError as exc:
        raise InputError(f"{flag} {path}: cannot be written ({exc.strerror or exc}); choose another place") from None
    if not existed:
        os.unlink(path)


class Checkpoint(NamedTuple):
    """A step's stored state: the units' arrays and the meta (JSON) its rollout loop restores from."""

    arrays: dict[str, np.ndarray]
    meta: dict

    @property
    def rollouts(self) -> int:
        return int(self.meta["rollouts"])

    @property
    def curve(self) -> list[CurvePoint]:
        return curve_points(self.meta.get("curve", []))


class RunDir:
    """An open run directory; holds its lock while open."""

    def __init__(self, path: Path):
        self._run_id: str | None = None
        self.path = Path(path)
        self._lock_file = None

    # -- paths -------------------------------------------------------------------------------
    @property
    def recording(self) -> Path:
        return self.path / "recording.mcap"

    def step_dir(self, step_id: str) -> Path:
        return self.path / "steps" / step_id

    def checkpoint_path(self, step_id: str) -> Path:
        return self.step_dir(step_id) / "checkpoint.npz"

    def result_dir(self, step_id: str) -> Path:
        return self.step_dir(step_id) / "result"

    @property
    def reports(self) -> Path:
        return self.path / "reports"

    # -- creation and locking ----------------------------------------------------------------
    @classmethod
    def create(cls, name: str, *, out: Path | None = None, run_dir: Path | None = None) -> "RunDir":
        """A new directory: ``run_dir`` if given (must be new or empty), else a fresh sortable
        name under ``out``."""
        if run_dir is not None:
            path = Path(run_dir)
            if path.exists() and not path.is_dir():
                raise RunDirError(f"{path} exists and is not a directory")
            if (path / "run.json").exists():
                rd = cls(path)
                rd.lock()  # refuses if a live process holds it
                rd.unlock()
                raise RunDirError(f"{path} already holds a run; continue it with `f3l resume {path}` "
                                  "or choose another --run-dir")
            # a run killed before it wrote run.json leaves only these behind: reuse them
            leftovers = {"lock", "steps", "structure.yaml", "resolved.json", PLAN_FILE, "console.log"}
            if path.exists() and any(p.name not in leftovers or (p.is_dir() and any(p.iterdir()))
                                     for p in path.iterdir()):
                raise RunDirError(f"{path} is not empty; choose a new or empty --run-dir")
        else:
            stamp = _dt.datetime.now(_dt.timezone.utc).strftime("%Y%m%d-%H%M%S")
            path = Path(out or "runs") / f"{name}-{stamp}-{secrets.token_hex(2)}"
        try:
            path.mkdir(parents=True, exist_ok=True)
            (path / "steps").mkdir(exist_ok=True)
        except OSError as exc:
            raise RunDirError(f"cannot create {path}: {exc.strerror or exc}") from None
        rd = cls(path)
        rd.lock()
        return rd

    @classmethod
    def open(cls, path: str | Path, lock: bool = True) -> "RunDir":
        path = Path(path)
        if not (path / "run.json").exists():
            started = path.is_dir() and (path / "lock").exists()
            raise RunDirError(f"{path} is not an f3l run directory (no run.json)"
                              + ("; its run was stopped before it began: start it again with "
                                 f"`f3l run STRUCTURE --run-dir {path}`" if started else ""))
        rd = cls(path)
        rd.info()  # refused here, with its path, if it is not a run.json this f3l reads
        if lock:
            rd.lock()
        return rd

    def lock(self) -> None:
        handle = open(self.path / "lock", "a+")
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.seek(0)
            holder = handle.read().strip() or "?"
            handle.close()
            raise RunDirError(f"{self.path} is busy: another f3l process (pid {holder}) is working in it") from None
        handle.seek(0)
        handle.truncate()
        handle.write(str(os.getpid()))
        handle.flush()
        self._lock_file = handle

    def is_live(self) -> bool:
        """Whether some process holds the lock (a RUNNING status without one was killed)."""
        try:
            handle = open(self.path / "lock", "a+")
        except OSError:
            return False
        with handle:
            try:
                fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                return True
            fcntl.flock(handle, fcntl.LOCK_UN)
            return False

    def unlock(self) -> None:
        if self._lock_file is not None:
            fcntl.flock(self._lock_file, fcntl.LOCK_UN)
            self._lock_file.close()
            self._lock_file = None

    # -- records -----------------------------------------------------------------------------
    def info(self) -> RunInfo:
        return RunInfo.read(read_json(self.path / "run.json"), f"{self.path}/run.json")

    @property
    def run_id(self) -> str | None:
        """The run's own id (run.json), which its checkpoints and step results carry so that one
        copied from another run is refused; None for a run from before ids were kept."""
        if self._run_id is None:
            self._run_id = self.info().run_id or ""
        return self._run_id or None

    def update_info(self, **changes) -> RunInfo:
        info = self.info().changed(**changes)
        write_json(self.path / "run.json", info.to_json())
        return info

    def start(self, structure_text: str, structure_name: str, resolved: dict, plan: dict, overrides: list[str],
              argv: list[str], workers: int) -> None:
        """The run's records: the structure's copy (provenance), its resolved form (to read), the
        plan as data (what resume and every report read back) and run.json."""
        (self.path / "structure.yaml").write_text(structure_text, encoding="utf-8")
        write_json(self.path / "resolved.json", resolved)
        write_json(self.path / PLAN_FILE, plan)
        write_json(self.path / "run.json", RunInfo(
            name=resolved["name"], status="RUNNING", structure=structure_name, seed=plan["seed"], overrides=overrides,
            search_path=plan["search_path"], started=utc_now(), stopped=None,
            sessions=[{"argv": argv, "started": utc_now(), "workers": workers, "pid": os.getpid()}],
            provenance=provenance(), run_id=secrets.token_hex(8),
            structure_sha256=hashlib.sha256(structure_text.encode()).hexdigest()).to_json())

    def structure_copy(self, info: RunInfo) -> str:
        """Whether structure.yaml (provenance only) is as the run started: unchanged, EDITED,
        deleted, or kept (a run from before its hash was stored)."""
        copy = self.path / "structure.yaml"
        if not copy.exists():
            return "deleted"
        if info.structure_sha256 is None:
            return "kept"
        same = hashlib.sha256(copy.read_bytes()).hexdigest() == info.structure_sha256
        return "unchanged" if same else "EDITED since the run started (the run follows plan.json)"

    def completed_steps(self) -> list[str]:
        steps = self.path / "steps"
        return sorted(p.name for p in steps.iterdir() if (p / "result" / "step.json").exists()) if steps.exists() else []

    def write_result(self, step_id: str, primitives: dict[str, Primitive], result: StepResult) -> None:
        """Write a step's primitives, then rename the folder into place: completion is atomic.
        A ``result/`` without its ``step.json`` (which is written last, so only a hand can take
        it away) is not a result: it is replaced."""
        final = self.result_dir(step_id)
        tmp = self.step_dir(step_id) / "result.tmp"
        if tmp.exists():
            shutil.rmtree(tmp)
        tmp.mkdir(parents=True)
        for name, prim in primitives.items():
            prim.save(tmp / f"{name}.npz")
        result = replace(result, run_id=self.run_id, primitives={n: p.fingerprint() for n, p in primitives.items()})
        write_json(tmp / "step.json", result.to_json())
        swap_in(tmp, final)
        _fsync_dir(final.parent)

    def step_result(self, step_id: str) -> StepResult:
        """A completed step's step.json, refused if it is another step's or another run's."""
        path = self.result_dir(step_id) / "step.json"
        result = StepResult.read(read_json(path), str(path))
        self._check_owner(path, result.step, result.run_id, step_id)
        return result

    def _check_owner(self, path: Path, step: object, run_id: object, step_id: str) -> None:
        """Refuse a stored file that names another step, or another run (where both runs keep ids)."""
        other_run = run_id is not None and self.run_id is not None and run_id != self.run_id
        if step != step_id or other_run:
            whose = f"step {step}" + (f" of another run ({run_id})" if other_run else "")
            raise RunDirError(f"{path} is {whose}'s, not step {step_id}'s of this run: it was copied here; "
                              f"delete it and `f3l resume {self.path}` redoes the step from what is its own")

    def test_curve(self, step_id: str) -> list[CurvePoint]:
        """A learning step's curve so far: from its result once complete, else from its
        checkpoint (none before the first)."""
        if (self.result_dir(step_id) / "step.json").exists():
            return curve_points(self.step_result(step_id).curve or [])
        ck = self.load_checkpoint(step_id)
        return ck.curve if ck else []

    def primitive(self, step_id: str, name: str) -> Primitive:
        """A step's result primitive, checked against the SHA-256 its step.json keeps."""
        path = self.result_dir(step_id) / f"{name}.npz"
        redo = (f"delete {self.result_dir(step_id)} and `f3l resume {self.path}` redoes step {step_id} "
                "(its recorded rollouts are replayed, not re-run)")
        try:
            prim = Primitive.load(path)
        except StoredFileError as exc:
            raise RunDirError(f"{exc}; {redo}") from None
        expected = self.step_result(step_id).primitives.get(name)
        if prim.fingerprint() != expected:
            raise RunDirError(f"{path} is not the primitive step {step_id} wrote (its SHA-256 differs from the "
                              f"one step.json keeps): it was replaced or copied here; {redo}")
        return prim

    def save_checkpoint(self, step_id: str, arrays: dict, meta: dict) -> None:
        self.step_dir(step_id).mkdir(parents=True, exist_ok=True)
        write_npz(self.checkpoint_path(step_id), arrays, {**meta, "run_id": self.run_id})

    def load_checkpoint(self, step_id: str) -> Checkpoint | None:
        path = self.checkpoint_path(step_id)
        if not path.exists():
            return None
        try:
            ck = Checkpoint(*read_npz(path))
        except StoredFileError as exc:
            raise RunDirError(f"{exc}; delete it and `f3l resume {self.path}` starts step {step_id} again, "
                              "replaying the rollouts the recording holds instead of re-running them") from None
        self._check_owner(path, ck.meta.get("step"), ck.meta.get("run_id"), step_id)
        return ck

    def rollout_counts(self, learn_steps) -> dict[str, int]:
        """Rollouts each learning step has told its units so far, by the run directory: a
        completed step's result, else its checkpoint (steps with neither, or a damaged one,
        are left out). What the recording should hold."""
        completed = set(self.completed_steps())
        out = {}
        for sid in learn_steps:
            try:
                if sid in completed:
                    out[sid] = self.step_result(sid).rollouts or 0
                elif (ck := self.load_checkpoint(sid)) is not None:
                    out[sid] = ck.rollouts
            except (RunDirError, KeyError, TypeError, ValueError):
                continue
        return out


def swap_in(tmp: Path, final: Path) -> None:
    """Put the finished folder TMP in FINAL's place; an earlier FINAL is moved aside first and
    deleted only once TMP stands, so at every moment one whole version exists."""
    if final.exists():
        stale = final.with_name(final.name + ".stale")
        shutil.rmtree(stale, ignore_errors=True)
        os.replace(final, stale)
        os.replace(tmp, final)
        shutil.rmtree(stale)
    else:
        os.replace(tmp, final)


def _fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
