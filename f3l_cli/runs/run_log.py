"""What a run records in its MCAP file, and how a resume reads it back.

Topics (JSON schemas, so Foxglove can plot any numeric field):
``/f3l/rollout`` one message per rollout; ``/f3l/test`` one learning-curve point;
``/f3l/step`` step events (started, resumed, completed); the final primitives of each step are
attachments (``primitives/STEP/NAME.npz``, the same bytes as in the run directory).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

from f3l_cli.f3l.primitive import Primitive
from f3l_cli.recording.mcap_io import McapLog, foxglove_time, read_messages

ROLLOUT, TEST, STEP = "/f3l/rollout", "/f3l/test", "/f3l/step"
_NUM = {"type": ["number", "null"]}
SCHEMAS = {
    ROLLOUT: ("f3l.Rollout", {
        "type": "object", "title": "One rollout of a learning step",
        "properties": {
            "time": {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}},
            "step": {"type": "string"}, "index": {"type": "integer"},
            "state": {"type": "object", "additionalProperties": {"type": "number"}},
            "parameters": {"type": "object", "additionalProperties": {"type": "number"},
                           "description": "absolute, as the task ran them"},
            "residuals": {"type": "object", "additionalProperties": {"type": "array", "items": {"type": "number"}}},
            "cost": _NUM, "status": {"enum": ["accepted", "rejected", "failed", "searched", "confirmed"]},
            "units": {"type": "object"}, "error": {"type": ["string", "null"]}, "wall_s": {"type": "number"},
            "info": {"type": "object", "description": "the task's summary beyond the cost (e.g. fell)"},
            "traceback": {"type": "string", "description": "where the task raised, for a failed rollout"}}}),
    TEST: ("f3l.TestPoint", {
        "type": "object", "title": "The mix's deterministic mean cost on the step's test grid",
        "properties": {"time": {"type": "object"}, "step": {"type": "string"},
                       "rollouts": {"type": "integer"}, "mean_cost": _NUM, "costs": {"type": "array"},
                       "failed": {"type": "integer"}}}),
    STEP: ("f3l.StepEvent", {
        "type": "object", "properties": {"time": {"type": "object"}, "step": {"type": "string"},
                                         "event": {"type": "string"}, "rollouts": {"type": "integer"}}}),
}


def _finite(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    return value


class RunRecorder:
    """Writes a run's messages; flushes after each batch so a kill loses nothing told."""

    def __init__(self, log: McapLog):
        self.log = log
        for topic, (name, schema) in SCHEMAS.items():
            log.channel(topic, name, schema)

    @classmethod
    def create(cls, path: Path) -> "RunRecorder":
        return cls(McapLog(path))

    @classmethod
    def reopen(cls, path: Path, keep) -> "RunRecorder":
        return cls(McapLog.rebuild(path, keep=keep, schemas=SCHEMAS))

    def write(self, topic: str, message: dict) -> None:
        now = time.time_ns()
        self.log.write(topic, now, _finite({"time": foxglove_time(now), **message}))

    def event(self, step_id: str, event: str, rollouts: int) -> None:
        self.write(STEP, {"step": step_id, "event": event, "rollouts": rollouts})
        self.log.flush()

    def primitives(self, step_id: str, primitives: dict[str, Primitive], directory: Path) -> None:
        for name in primitives:
            data = (directory / f"{name}.npz").read_bytes()
            self.log.attachment(f"primitives/{step_id}/{name}.npz", "application/x-npz", data, time.time_ns())

    def flush(self) -> None:
        self.log.flush()

    def close(self) -> None:
        self.log.close()


def recorded(path: Path) -> tuple[dict, dict]:
    """Rollouts by (step, index) and test points by (step, rollouts) from a possibly torn file."""
    rollouts: dict[tuple[str, int], dict] = {}
    tests: dict[tuple[str, int], dict] = {}
    if not Path(path).exists():
        return rollouts, tests
    for topic, _, m in read_messages(path, [ROLLOUT, TEST]):
        if topic == ROLLOUT:
            rollouts[(m["step"], m["index"])] = m
        else:
            tests[(m["step"], m["rollouts"])] = m
    return rollouts, tests


def missing_rollouts(rollouts: dict, told: dict[str, int]) -> dict[str, int]:
    """Per step, how many of the rollouts the run directory says its units were told (indices
    below ``told[step]``) the recording lacks; ``rollouts`` is keyed by (step, index) as
    :func:`recorded` gives them. Steps that lack none are left out."""
    held: dict[str, int] = {}
    for sid, index in rollouts:
        if index < told.get(sid, 0):
            held[sid] = held.get(sid, 0) + 1
    return {sid: n - held.get(sid, 0) for sid, n in told.items() if n > held.get(sid, 0)}
