"""`f3l walk` telemetry in MCAP, laid out the way Foxglove's 3D panel reads it, and read back.

Frames: ``level`` (gravity straight down) → ``world`` (the ground, tilted by the slopes as they
fade in) → ``torso`` → every other link in its parent. The simulation keeps the ground flat and
tilts gravity instead; the ``level`` → ``world`` transform turns that back into a tilted ground,
so in the 3D panel (display frame ``level``) the robot walks up or across a visibly sloped plane.

Topics (one message per 8 ms control step unless said otherwise; log times are the episode's
wall-clock start plus its simulated time):

- `/tf` — foxglove.FrameTransforms: level → world, world → torso and every link in its parent;
- `/robot` — foxglove.SceneUpdate: the model, one entity per link, made of the URDF's visual
  boxes and capsules (cylinder and two spheres), locked to the link's frame, so the 3D panel
  draws the robot moving without loading anything (every second, so a seek finds it);
- `/ground` — foxglove.SceneUpdate: the ground plane and a 0.5 m grid in the ``world`` frame
  (every second);
- `/torso_pose` — foxglove.PoseInFrame: the torso link frame in the world (ground) frame;
- `/joint_states` — f3l.JointStates: servo joint names and angles (rad); Foxglove has no
  well-known joint-state schema, the Plot panel plots `position[i]`;
- `/foot_pads` — f3l.FootPads: the eight pad forces (N) and their sums;
- `/walk_state` — f3l.WalkState: heading, goal and A_turn (deg), the slopes in effect (rad);
- `/walk_result` — f3l.WalkResult, once at the end: fall, costs, distance (absent from a
  recording whose walk was killed).

The URDF is attached too (`robots/...urdf`, for Foxglove's URDF layer or any other viewer) and
the episode settings are metadata (``f3l.walk``). The file is flushed every simulated second,
so a walk killed mid-way loses at most that; :func:`describe_recording` reads a torn file up to
its last complete chunk (``f3l inspect FILE``), and ``f3l inspect FILE --salvage OUT`` writes
an indexed copy.
"""

from __future__ import annotations

import datetime as _dt
import math
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from f3l_cli.errors import RecordingError
from f3l_cli.recording.mcap_io import McapLog, foxglove_time, read_messages, read_metadata, scan_report

CONTROL_DT = 0.008
FLUSH_STEPS = 125  # a simulated second
ROOT, GROUND = "level", "world"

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


def _xyz(v) -> dict:
    return {"x": float(v[0]), "y": float(v[1]), "z": float(v[2])}


def _xyzw(q) -> dict:
    return {"x": float(q[0]), "y": float(q[1]), "z": float(q[2]), "w": float(q[3])}


def _rgba(r, g, b, a=1.0) -> dict:
    return {"r": r, "g": g, "b": b, "a": a}


def _quat_mul(a, b) -> np.ndarray:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz])


def rpy_quaternion(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """URDF's fixed-axis roll, pitch, yaw as a quaternion (x, y, z, w): Rz(yaw) Ry(pitch) Rx(roll)."""
    def axis(i, angle):
        q = np.zeros(4)
        q[i], q[3] = math.sin(angle / 2), math.cos(angle / 2)
        return q
    return _quat_mul(axis(2, yaw), _quat_mul(axis(1, pitch), axis(0, roll)))


def level_rotation(s_frontal: float, s_lateral: float) -> np.ndarray:
    """The ground frame's orientation in the level frame (x, y, z, w): the rotation that takes
    the simulation's tilted gravity (in the flat ground's frame) to straight down."""
    from f3l_cli.sim.terrain import gravity

    u = gravity(s_frontal, s_lateral)
    u = u / np.linalg.norm(u)
    q = np.array([-u[1], u[0], 0.0, 1.0 - u[2]])  # u × (0, 0, −1), 1 + u · (0, 0, −1)
    return q / np.linalg.norm(q)


_COLORS = {"torso": _rgba(0.25, 0.27, 0.32), "pad": _rgba(0.1, 0.1, 0.1), "foot": _rgba(0.35, 0.35, 0.38)}
_LIMB = _rgba(0.72, 0.74, 0.78)


def model_entities(urdf: Path) -> list[dict]:
    """One SceneEntity per link with visuals, locked to the link's frame (its URDF frame)."""
    out = []
    for link in ET.parse(urdf).getroot().iter("link"):
        name = link.get("name")
        color = next((c for key, c in _COLORS.items() if key in name), _LIMB)
        cubes, spheres, cylinders = [], [], []
        for visual in link.iter("visual"):
            origin = visual.find("origin")
            xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
            rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
            quat = rpy_quaternion(*rpy)
            pose = {"position": _xyz(xyz), "orientation": _xyzw(quat)}
            geometry = visual.find("geometry")
            for shape in geometry:
                if shape.tag == "box":
                    cubes.append({"pose": pose, "size": _xyz([float(v) for v in shape.get("size").split()]),
                                  "color": color})
                elif shape.tag in ("capsule", "cylinder"):
                    r, length = float(shape.get("radius")), float(shape.get("length"))
                    cylinders.append({"pose": pose, "size": _xyz([2 * r, 2 * r, length]), "bottom_scale": 1.0,
                                      "top_scale": 1.0, "color": color})
                    if shape.tag == "capsule":  # the two caps: spheres at ±length/2 along the local z
                        axis = _rotate(quat, [0.0, 0.0, length / 2])
                        for sign in (1, -1):
                            centre = [xyz[k] + sign * axis[k] for k in range(3)]
                            spheres.append({"pose": {"position": _xyz(centre), "orientation": _xyzw(quat)},
                                            "size": _xyz([2 * r] * 3), "color": color})
                elif shape.tag == "sphere":
                    d = 2 * float(shape.get("radius"))
                    spheres.append({"pose": pose, "size": _xyz([d, d, d]), "color": color})
        if cubes or spheres or cylinders:
            out.append(_entity(name, f"link/{name}", cubes=cubes, spheres=spheres, cylinders=cylinders))
    return out


def _rotate(q, v) -> list[float]:
    w = np.array([*v, 0.0])
    conj = np.array([-q[0], -q[1], -q[2], q[3]])
    return list(_quat_mul(_quat_mul(q, w), conj)[:3])


def ground_entities(half: float = 10.0, spacing: float = 0.5) -> list[dict]:
    """The ground plane (its top at z = 0) and a grid on it, in the ground's frame."""
    plane = {"pose": {"position": _xyz([0, 0, -0.002]), "orientation": _xyzw([0, 0, 0, 1])},
             "size": _xyz([2 * half, 2 * half, 0.004]), "color": _rgba(0.55, 0.6, 0.5, 0.85)}
    points = []
    for k in np.arange(-half, half + 1e-9, spacing):
        points += [_xyz([k, -half, 0.001]), _xyz([k, half, 0.001]), _xyz([-half, k, 0.001]), _xyz([half, k, 0.001])]
    grid = {"type": 2, "pose": {"position": _xyz([0, 0, 0]), "orientation": _xyzw([0, 0, 0, 1])},
            "thickness": 0.004, "scale_invariant": False, "points": points, "color": _rgba(0.2, 0.22, 0.2, 1.0),
            "colors": [], "indices": []}
    return [_entity(GROUND, "ground", cubes=[plane], lines=[grid])]


def _entity(frame: str, entity_id: str, **primitives) -> dict:
    return {"frame_id": frame, "id": entity_id, "lifetime": {"sec": 0, "nsec": 0}, "frame_locked": True,
            "metadata": [], **{k: primitives.get(k, []) for k in ("arrows", "cubes", "spheres", "cylinders", "lines",
                                                                  "triangles", "texts", "models")}}


class WalkRecorder:
    """Writes one walk to an MCAP file; pass `record` as the episode's on_step callback."""

    def __init__(self, path: str | Path, *, urdf: Path, settings: dict[str, str], s_frontal: float = 0.0,
                 s_lateral: float = 0.0, fade_s: float = 0.0):
        self.log = McapLog(path)
        self.slopes, self.fade_s = (float(s_frontal), float(s_lateral)), float(fade_s)
        self.start_ns = time.time_ns()
        for topic, (schema_name, schema) in TOPICS.items():
            self.log.channel(topic, schema_name, schema)
        started = _dt.datetime.fromtimestamp(self.start_ns / 1e9, _dt.timezone.utc).isoformat(timespec="milliseconds")
        self.log.metadata("f3l.walk", {**{k: str(v) for k, v in settings.items()}, "wall_start": started})
        self.log.attachment(urdf.name, "application/xml", urdf.read_bytes(), self.start_ns)
        self._robot = model_entities(urdf)
        self._ground = ground_entities()
        self._steps = 0

    def slopes_at(self, t: float) -> tuple[float, float]:
        """The slopes in effect at simulated time t (faded in linearly, as the episode does)."""
        fraction = min(1.0, t / self.fade_s) if self.fade_s > 0 else 1.0
        return fraction * self.slopes[0], fraction * self.slopes[1]

    def record(self, sample) -> None:
        t_ns = self.start_ns + int(round(sample.t * 1e9))
        stamp = foxglove_time(t_ns)
        if self._steps % FLUSH_STEPS == 0:
            for topic, entities in (("/robot", self._robot), ("/ground", self._ground)):
                self.log.write(topic, t_ns, {"deletions": [], "entities": [{"timestamp": stamp, **e}
                                                                            for e in entities]})
        sf, sl = self.slopes_at(sample.t)
        tilt = {"timestamp": stamp, "parent_frame_id": ROOT, "child_frame_id": GROUND,
                "translation": _xyz([0, 0, 0]), "rotation": _xyzw(level_rotation(sf, sl))}
        self.log.write("/tf", t_ns, {"transforms": [tilt] + [
            {"timestamp": stamp, "parent_frame_id": parent, "child_frame_id": child,
             "translation": _xyz(pos), "rotation": _xyzw(orn)} for parent, child, pos, orn in sample.frames]})
        self.log.write("/torso_pose", t_ns, {"timestamp": stamp, "frame_id": GROUND, "pose": {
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
            "torso_height": float(sample.torso_pos[2]), "s_frontal": sf, "s_lateral": sl})
        self._steps += 1
        if self._steps % FLUSH_STEPS == 0:
            self.log.flush()

    def result(self, summary: dict) -> None:
        """The walk's outcome, once at its end."""
        t_ns = self.start_ns + int(round(summary["sim_seconds"] * 1e9))
        self.log.write("/walk_result", t_ns, {"timestamp": foxglove_time(t_ns), **{
            k: summary[k] for k in ("fell", "fall_time", "cost", "normalized_cost", "distance_forward",
                                    "sim_seconds")}})

    def close(self) -> None:
        self.log.close()


def describe_recording(path: str | Path) -> dict:
    """What a recording file holds, read by a linear scan (a torn file up to its last complete
    chunk): messages per topic and, for a walk, its settings, how much of it was recorded and
    its result."""
    report = scan_report(path)
    if not report.complete and not (report.messages or report.attachments or report.metadata):
        raise RecordingError(f"{path} holds no records: it is empty, or was cut before its first one")
    meta = read_metadata(path)
    out = {"recording_of": "walk" if "f3l.walk" in meta else "run" if "run" in meta else "unknown",
           "path": str(path), "complete": report.complete, "messages": report.topics,
           "attachments": report.attachments, "metadata": meta}
    if out["recording_of"] == "walk":
        settings = meta["f3l.walk"]
        states = [(t, m) for _, t, m in read_messages(path, "/walk_state")]
        result = [m for _, _, m in read_messages(path, "/walk_result")]
        out["walk"] = {"settings": settings, "steps": len(states),
                       "recorded_s": round((len(states) - 1) * CONTROL_DT, 3) if states else 0.0,
                       "duration_s": float(settings.get("duration_s", "nan")),
                       "final_torso_height": states[-1][1]["torso_height"] if states else None,
                       "result": result[-1] if result else None}
    return out


def render_recording(info: dict) -> str:
    counts = ", ".join(f"{k} {v}" for k, v in sorted(info["messages"].items()))
    state = "complete" if info["complete"] else "TRUNCATED (read up to its last complete chunk)"
    lines = [f"{info['recording_of']} recording {info['path']}: {state}", f"  {counts}; {info['attachments']} attachments"]
    walk = info.get("walk")
    if walk:
        s = walk["settings"]
        lines.insert(1, f"  slopes s_frontal {s.get('s_frontal')}, s_lateral {s.get('s_lateral')} rad; engine "
                        f"{s.get('engine')}; started {s.get('wall_start', '?')}")
        r = walk["result"]
        if r is not None:
            fall = f"fell at {r['fall_time']:.2f} s" if r["fell"] else "no fall"
            lines.append(f"  {walk['recorded_s']:g} s recorded; {fall}; {r['distance_forward']:.2f} m forward; "
                         f"cost {r['cost']:.4g} (the thesis'), normalized cost {r['normalized_cost']:.4g}")
        else:
            lines.append(f"  {walk['recorded_s']:g} s of the {walk['duration_s']:g} s walk recorded; no result "
                         "(the walk was stopped before it ended)")
        if not info["complete"]:
            lines.append("  `f3l inspect FILE --salvage OUT.mcap` writes an indexed copy for Foxglove")
    return "\n".join(lines)
