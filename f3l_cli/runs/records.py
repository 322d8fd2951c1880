"""run.json and step.json as typed records: what a run and a completed step are, read and checked
once where they are stored, so that no module reaches into their dicts by key.

A record reads what earlier versions of the same format wrote (a key added later is optional)
and refuses, naming the file and the key, what it cannot be (a hand-edited type, a missing key).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields, replace
from typing import Any

from f3l_cli.errors import RunDirError, StoredFileError
from f3l_cli.storage import check_header

RUN_FORMAT = "f3l-run"
RUN_VERSION = 1


def _read(cls, data: Any, where: str, optional: frozenset[str]):
    """``cls`` from a JSON object: each field of ``cls`` present unless ``optional``, nothing checked
    beyond presence and the object's shape except by the caller."""
    if not isinstance(data, dict):
        raise RunDirError(f"{where}: damaged (a JSON object is expected, got {type(data).__name__})")
    names = [f.name for f in fields(cls)]
    missing = [n for n in names if n not in data and n not in optional]
    if missing:
        raise RunDirError(f"{where}: damaged (no {', '.join(missing)})")
    return cls(**{n: data[n] for n in names if n in data})


@dataclass(frozen=True)
class RunInfo:
    """A run's run.json: its status, times, seed, command lines and where it came from."""

    name: str
    status: str  # RUNNING, INTERRUPTED, FAILED or COMPLETED
    structure: str  # the structure file the run was started from (its copy: structure.yaml)
    seed: int
    overrides: list[str]  # the --set options it was started with (provenance: plan.json has them applied)
    search_path: list[str]
    started: str
    stopped: str | None
    sessions: list[dict]  # one per `run` / `resume`: argv, started, workers, ...
    provenance: dict  # host, Python, packages, git (runs.provenance)
    error: str | None = None
    run_id: str | None = None  # None: a run from before ids were kept
    structure_sha256: str | None = None
    recording_lost: dict[str, int] | None = None  # rollouts lost from the recording before a resume
    reused: dict | None = None  # `f3l run --reuse RUN`: that run's path, id and git revision
    format: str = RUN_FORMAT
    version: int = RUN_VERSION

    @classmethod
    def read(cls, data: Any, where: str) -> RunInfo:
        if isinstance(data, dict):
            try:
                check_header(data, RUN_FORMAT, RUN_VERSION, where)
            except StoredFileError as exc:
                raise RunDirError(str(exc)) from None
        info = _read(cls, data, where, frozenset({"error", "run_id", "structure_sha256", "recording_lost",
                                                  "search_path", "reused"}))
        if not (isinstance(info.seed, int) and not isinstance(info.seed, bool)) or not isinstance(info.status, str):
            raise RunDirError(f"{where}: damaged (seed {info.seed!r}, status {info.status!r})")
        return info

    def to_json(self) -> dict:
        out = asdict(self)
        return {"format": out.pop("format"), "version": out.pop("version"), **out}

    def changed(self, **changes) -> RunInfo:
        return replace(self, **changes)


@dataclass(frozen=True)
class StepResult:
    """A completed step's step.json: its counters and curve (learning steps) or inputs
    (manipulations), and the SHA-256 of each primitive it wrote."""

    step: str
    kind: str
    completed: str
    primitives: dict[str, str] = field(default_factory=dict)  # name -> SHA-256 (Primitive.fingerprint)
    run_id: str | None = None
    rollouts: int | None = None
    failed: int | None = None
    rejected: int | None = None
    samples: int | None = None
    curve: list | None = None  # [rollouts, cost, ...] points (f3l.curve)
    wall_s_last_session: float | None = None
    inputs: dict[str, str] | None = None  # a manipulation's (primitive -> version step)

    @classmethod
    def read(cls, data: Any, where: str) -> StepResult:
        result = _read(cls, data, where, frozenset(f.name for f in fields(cls)) - {"step", "kind", "completed", "primitives"})
        if not isinstance(result.primitives, dict):
            raise RunDirError(f"{where}: damaged (primitives {result.primitives!r})")
        return result

    def to_json(self) -> dict:
        return {k: v for k, v in asdict(self).items() if v is not None}
