"""The JSON schemas of `f3l walk`'s telemetry topics, and the JSON forms of their small types.

Foxglove's well-known schemas (FrameTransforms, SceneUpdate, PoseInFrame) are written out here
with the fields the recorder fills, so that Foxglove reads them as JSON and `f3l inspect`, its
salvage and the tests read them back with the JSON reader of every other recording
(`recording.mcap_io`); the ``f3l.*`` schemas are ours. The Foxglove SDK's typed (protobuf)
messages would make a 30 s walk's file 28 % smaller and the recorder about twice as fast
(`benchmarks/research/telemetry_schemas.py`), but the SDK only encodes: reading the file back
would take a second package and a second encoding in `mcap_io`, a change of the stored format.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

_TIME = {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}
_VEC3 = {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}}
_QUAT = {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}}
_COLOR = {"type": "object", "properties": {k: {"type": "number"} for k in "rgba"}}
_POSE = {"type": "object", "properties": {"position": _VEC3, "orientation": _QUAT}}
_SHAPE = {"type": "object", "properties": {"pose": _POSE, "size": _VEC3, "color": _COLOR}}
_CYLINDER = {"type": "object", "properties": {"pose": _POSE, "size": _VEC3, "bottom_scale": {"type": "number"},
                                              "top_scale": {"type": "number"}, "color": _COLOR}}
_LINE = {"type": "object", "properties": {
    "type": {"type": "integer", "description": "0 strip, 1 loop, 2 list"}, "pose": _POSE,
    "thickness": {"type": "number"}, "scale_invariant": {"type": "boolean"},
    "points": {"type": "array", "items": _VEC3}, "color": _COLOR,
    "colors": {"type": "array", "items": _COLOR}, "indices": {"type": "array", "items": {"type": "integer"}}}}
_ANY = {"type": "array", "items": {"type": "object"}}

FRAME_TRANSFORMS = {
    "type": "object",
    "properties": {"transforms": {"type": "array", "items": {
        "type": "object",
        "properties": {"timestamp": _TIME, "parent_frame_id": {"type": "string"},
                       "child_frame_id": {"type": "string"}, "translation": _VEC3, "rotation": _QUAT}}}},
}
SCENE_UPDATE = {"type": "object", "properties": {
    "deletions": _ANY,
    "entities": {"type": "array", "items": {"type": "object", "properties": {
        "timestamp": _TIME, "frame_id": {"type": "string"}, "id": {"type": "string"}, "lifetime": _TIME,
        "frame_locked": {"type": "boolean"}, "metadata": _ANY, "arrows": _ANY,
        "cubes": {"type": "array", "items": _SHAPE}, "spheres": {"type": "array", "items": _SHAPE},
        "cylinders": {"type": "array", "items": _CYLINDER}, "lines": {"type": "array", "items": _LINE},
        "triangles": _ANY, "texts": _ANY, "models": _ANY}}}}}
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
    "a_turn_deg": {"type": "number"}, "torso_height": {"type": "number"},
    "s_frontal": {"type": "number"}, "s_lateral": {"type": "number"}}}
WALK_RESULT = {"type": "object", "properties": {
    "timestamp": _TIME, "fell": {"type": "boolean"}, "fall_time": {"type": ["number", "null"]},
    "cost": {"type": "number", "description": "the thesis' C_final (defined on its 100 s episode)"},
    "normalized_cost": {"type": "number", "description": "C_final with ΣR scaled to 100 s"},
    "distance_forward": {"type": "number"}, "sim_seconds": {"type": "number"}}}

TOPICS = {"/tf": ("foxglove.FrameTransforms", FRAME_TRANSFORMS),
          "/robot": ("foxglove.SceneUpdate", SCENE_UPDATE),
          "/ground": ("foxglove.SceneUpdate", SCENE_UPDATE),
          "/torso_pose": ("foxglove.PoseInFrame", POSE_IN_FRAME),
          "/joint_states": ("f3l.JointStates", JOINT_STATES),
          "/foot_pads": ("f3l.FootPads", FOOT_PADS),
          "/walk_state": ("f3l.WalkState", WALK_STATE),
          "/walk_result": ("f3l.WalkResult", WALK_RESULT)}


def vector3(v: Sequence[float] | np.ndarray) -> dict[str, float]:
    """Foxglove's Vector3 (and Point3) from (x, y, z)."""
    return {"x": float(v[0]), "y": float(v[1]), "z": float(v[2])}


def quaternion(q: Sequence[float] | np.ndarray) -> dict[str, float]:
    """Foxglove's Quaternion from scalar-last (x, y, z, w), the order of the simulation's
    readings and of scipy's Rotation.as_quat."""
    return {"x": float(q[0]), "y": float(q[1]), "z": float(q[2]), "w": float(q[3])}


def color(r: float, g: float, b: float, a: float = 1.0) -> dict[str, float]:
    """Foxglove's Color (each channel 0 to 1)."""
    return {"r": r, "g": g, "b": b, "a": a}
