"""`f3l walk --record`: one walk's telemetry written to MCAP, laid out the way Foxglove reads it.

Topics (one message per 8 ms control step unless said otherwise; log times are the episode's
wall-clock start plus its simulated time; the schemas are `telemetry_schemas`', the frames and
the model `telemetry_scene`'s):

- `/tf` — foxglove.FrameTransforms: level → world, world → torso and every link in its parent;
- `/robot` — foxglove.SceneUpdate: the model, one entity per link, made of the URDF's visual
  boxes and capsules (cylinder and two spheres), locked to the link's frame, so the 3D panel
  draws the robot moving without loading anything (every second, so a seek finds it);
- `/ground` — foxglove.SceneUpdate: the ground plane and a 0.5 m grid in the ``world`` frame
  (every second);
- `/torso_pose` — foxglove.PoseInFrame: the torso link frame in the world (ground) frame;
- `/joint_states` — f3l.JointStates: servo joint names and angles (rad), for the Plot panel's
  `position[i]`;
- `/foot_pads` — f3l.FootPads: the eight pad forces (N) and their sums;
- `/walk_state` — f3l.WalkState: heading, goal and A_turn (deg), the slopes in effect (rad);
- `/walk_result` — f3l.WalkResult, once at the end: fall, costs, distance (absent from a
  recording whose walk was killed).

The URDF is attached too (`robots/...urdf`, for Foxglove's URDF layer or any other viewer) and
the episode settings are metadata (``f3l.walk``). The file is flushed every simulated second,
so a walk killed mid-way loses at most that; `f3l inspect FILE` reads a torn file up to its last
complete chunk (`reports.inspect_recording`), and ``f3l inspect FILE --salvage OUT`` writes an
indexed copy.
"""

from __future__ import annotations

import datetime as _dt
import math
import time
from pathlib import Path

from f3l_cli.recording.mcap_io import McapLog, foxglove_time
from f3l_cli.sim.episode import StepSample
from f3l_cli.sim.episode_config import EpisodeConfig
from f3l_cli.sim.telemetry_scene import GROUND, ROOT, ground_entities, level_rotation, model_entities
from f3l_cli.sim.telemetry_schemas import PAD_NAMES, TOPICS, quaternion, vector3

FLUSH_STEPS = 125  # a simulated second


class WalkRecorder:
    """Writes one walk of `config` to an MCAP file; pass `record` as the episode's on_step callback."""

    def __init__(self, path: str | Path, *, urdf: Path, settings: dict[str, object], config: EpisodeConfig):
        self.log = McapLog(path)
        self.config = config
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
        """The slopes in effect at simulated time t, faded in as the episode fades them."""
        fraction = self.config.fade_fraction(t)
        return fraction * self.config.s_frontal, fraction * self.config.s_lateral

    def record(self, sample: StepSample) -> None:
        t_ns = self.start_ns + int(round(sample.t * 1e9))
        stamp = foxglove_time(t_ns)
        if self._steps % FLUSH_STEPS == 0:
            for topic, entities in (("/robot", self._robot), ("/ground", self._ground)):
                self.log.write(topic, t_ns, {"deletions": [], "entities": [{"timestamp": stamp, **e}
                                                                            for e in entities]})
        sf, sl = self.slopes_at(sample.t)
        tilt = {"timestamp": stamp, "parent_frame_id": ROOT, "child_frame_id": GROUND,
                "translation": vector3([0, 0, 0]), "rotation": quaternion(level_rotation(sf, sl).as_quat())}
        self.log.write("/tf", t_ns, {"transforms": [tilt] + [
            {"timestamp": stamp, "parent_frame_id": parent, "child_frame_id": child,
             "translation": vector3(pos), "rotation": quaternion(orn)} for parent, child, pos, orn in sample.frames]})
        self.log.write("/torso_pose", t_ns, {"timestamp": stamp, "frame_id": GROUND, "pose": {
            "position": vector3(sample.torso_pos), "orientation": quaternion(sample.torso_orn)}})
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
