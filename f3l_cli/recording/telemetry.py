"""`f3l walk` telemetry in MCAP, readable by Foxglove.

Topics (one message per 8 ms control step):

- `/tf` — foxglove.FrameTransforms: every link in its parent's frame and world → torso, so
  Foxglove's 3D panel can place the attached URDF;
- `/torso_pose` — foxglove.PoseInFrame: the torso link frame in the world (ground) frame;
- `/joint_states` — f3l.JointStates: servo joint names and angles (rad); Foxglove has no
  well-known joint-state schema, the Plot panel plots `position[i]`;
- `/foot_pads` — f3l.FootPads: the eight pad forces (N) and their sums;
- `/walk_state` — f3l.WalkState: heading, goal and A_turn (deg).

The URDF is attached (`robots/...urdf`) and the episode settings are stored as metadata.
"""

from __future__ import annotations

import math
from pathlib import Path

from f3l_cli.recording.mcap_io import McapLog, foxglove_time

_TIME = {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}
_VEC3 = {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}}
_QUAT = {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}}
_POSE = {"type": "object", "properties": {"position": _VEC3, "orientation": _QUAT}}

FRAME_TRANSFORMS = {
    "type": "object",
    "properties": {"transforms": {"type": "array", "items": {
        "type": "object",
        "properties": {"timestamp": _TIME, "parent_frame_id": {"type": "string"},
                       "child_frame_id": {"type": "string"}, "translation": _VEC3, "rotation": _QUAT}}}},
}
POSE_IN_FRAME = {"type": "object", "properties": {"timestamp": _TIME, "frame_id": {"type": "string"},
                                                   "pose": _POSE}}
JOINT_STATES = {"type": "object", "properties": {
    "timestamp": _TIME, "name": {"type": "array", "items": {"type": "string"}},
    "position": {"type": "array", "items": {"type": "number"}}}}
PAD_NAMES = [f"{leg}_{side}_{fore}" for leg in ("left", "right") for side in ("left", "right")
             for fore in ("front", "back")]
FOOT_PADS = {"type": "object", "properties": {
    "timestamp": _TIME, "unit": {"type": "string"},
    **{name: {"type": "number"} for name in PAD_NAMES},
    "front_minus_back": {"type": "number"}, "left_minus_right": {"type": "number"}}}
WALK_STATE = {"type": "object", "properties": {
    "timestamp": _TIME, "heading_deg": {"type": "number"}, "heading_goal_deg": {"type": "number"},
    "a_turn_deg": {"type": "number"}, "torso_height": {"type": "number"}}}

TOPICS = {"/tf": ("foxglove.FrameTransforms", FRAME_TRANSFORMS),
          "/torso_pose": ("foxglove.PoseInFrame", POSE_IN_FRAME),
          "/joint_states": ("f3l.JointStates", JOINT_STATES),
          "/foot_pads": ("f3l.FootPads", FOOT_PADS),
          "/walk_state": ("f3l.WalkState", WALK_STATE)}


def _xyz(v) -> dict:
    return {"x": float(v[0]), "y": float(v[1]), "z": float(v[2])}


def _xyzw(q) -> dict:
    return {"x": float(q[0]), "y": float(q[1]), "z": float(q[2]), "w": float(q[3])}


class WalkRecorder:
    """Writes one walk to an MCAP file; pass `record` as the episode's on_step callback."""

    def __init__(self, path: str | Path, *, urdf: Path, settings: dict[str, str]):
        self.log = McapLog(path)
        for topic, (schema_name, schema) in TOPICS.items():
            self.log.channel(topic, schema_name, schema)
        self.log.metadata("f3l.walk", {k: str(v) for k, v in settings.items()})
        self.log.attachment(urdf.name, "application/xml", urdf.read_bytes())

    def record(self, sample) -> None:
        t_ns = int(round(sample.t * 1e9))
        stamp = foxglove_time(t_ns)
        self.log.write("/tf", t_ns, {"transforms": [
            {"timestamp": stamp, "parent_frame_id": parent, "child_frame_id": child,
             "translation": _xyz(pos), "rotation": _xyzw(orn)} for parent, child, pos, orn in sample.frames]})
        self.log.write("/torso_pose", t_ns, {"timestamp": stamp, "frame_id": "world", "pose": {
            "position": _xyz(sample.torso_pos), "orientation": _xyzw(sample.torso_orn)}})
        self.log.write("/joint_states", t_ns, {"timestamp": stamp, "name": list(sample.joint_names),
                                               "position": [float(a) for a in sample.joint_angles]})
        pads = sample.pads
        self.log.write("/foot_pads", t_ns, {
            "timestamp": stamp, "unit": "N",
            **{name: float(v) for name, v in zip(PAD_NAMES, pads.values.ravel())},
            "front_minus_back": pads.front_minus_back(), "left_minus_right": pads.left_minus_right()})
        self.log.write("/walk_state", t_ns, {
            "timestamp": stamp, "heading_deg": math.degrees(sample.heading),
            "heading_goal_deg": math.degrees(sample.heading_goal), "a_turn_deg": float(sample.a_turn),
            "torso_height": float(sample.torso_pos[2])})

    def close(self) -> None:
        self.log.close()
