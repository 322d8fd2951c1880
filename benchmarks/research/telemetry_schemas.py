"""The walk telemetry's JSON channels against Foxglove's typed (protobuf) schemas, written into
the project's own MCAP writer: file size and the recorder's time on one walk (issue 28, item 8).

One walk is simulated once and its control steps kept; each variant then records them into a
fresh file, so only the recorder is timed:

- ``json``: `f3l walk --record` as it is (`f3l_cli.sim.telemetry.WalkRecorder`);
- ``sdk``: /tf, /robot, /ground, /torso_pose and /joint_states as the Foxglove SDK's messages
  (``foxglove.messages``: FrameTransforms, SceneUpdate, PoseInFrame, JointStates), encoded by
  the SDK and written with the schema it gives; f3l's own topics stay JSON;
- ``protobuf``: the same topics from ``foxglove_schemas_protobuf`` (the generated classes of
  Foxglove's schemas, on Google's protobuf runtime).

Neither package is a dependency: put them in a folder of their own and name it,

    pip install --target /tmp/fg foxglove-sdk foxglove-schemas-protobuf protobuf
    .venv/bin/python benchmarks/research/telemetry_schemas.py --packages /tmp/fg --duration 30

a variant whose package is missing is skipped. Times are the fastest of ``--repeat`` rounds (CPU
and wall seconds of the recorder alone, the variants taking turns).
"""

from __future__ import annotations

import argparse
import importlib
import math
import sys
import tempfile
import time
from pathlib import Path

from mcap.reader import make_reader

from f3l_cli.recording.mcap_io import McapLog, foxglove_time
from f3l_cli.sim import episode
from f3l_cli.sim.model import URDF_RIGID_UPPER
from f3l_cli.sim.telemetry import FLUSH_STEPS, WalkRecorder
from f3l_cli.sim.telemetry_scene import GROUND, ROOT, ground_entities, level_rotation, model_entities
from f3l_cli.sim.telemetry_schemas import PAD_NAMES, TOPICS

TYPED = ("/tf", "/robot", "/ground", "/torso_pose", "/joint_states")


class TypedRecorder:
    """WalkRecorder's messages with the Foxglove topics in a typed encoding, built by `messages`
    (one of the encoders below); it registers them on the log's writer itself, since McapLog
    knows JSON channels only."""

    def __init__(self, path: Path, *, config: episode.EpisodeConfig, messages: "_Encoder"):
        self.log, self.config, self.messages = McapLog(path), config, messages
        self.start_ns, self._steps = time.time_ns(), 0
        writer = self.log._writer
        for topic, (schema_name, schema) in TOPICS.items():
            if topic not in TYPED:
                self.log.channel(topic, schema_name, schema)
                continue
            name, encoding, data = messages.schema(topic)
            channel = writer.register_channel(topic, encoding, writer.register_schema(name, encoding, data))
            self.log._channels[topic], self.log._sequence[topic] = (channel, ""), 0
        self.log.metadata("f3l.walk", {"wall_start": str(self.start_ns)})
        self.log.attachment(URDF_RIGID_UPPER.name, "application/xml", URDF_RIGID_UPPER.read_bytes(), self.start_ns)
        self._robot = model_entities(URDF_RIGID_UPPER)
        self._ground = ground_entities()

    def _put(self, topic: str, t_ns: int, data: bytes) -> None:
        self.log._add_message(self.log._channels[topic][0], topic, t_ns, data)

    def record(self, sample: episode.StepSample) -> None:
        m, t_ns = self.messages, self.start_ns + int(round(sample.t * 1e9))
        if self._steps % FLUSH_STEPS == 0:
            for topic, entities in (("/robot", self._robot), ("/ground", self._ground)):
                self._put(topic, t_ns, m.scene(t_ns, entities))
        fraction = self.config.fade_fraction(sample.t)
        sf, sl = fraction * self.config.s_frontal, fraction * self.config.s_lateral
        frames = [(ROOT, GROUND, (0.0, 0.0, 0.0), level_rotation(sf, sl).as_quat()), *sample.frames]
        self._put("/tf", t_ns, m.transforms(t_ns, frames))
        self._put("/torso_pose", t_ns, m.pose(t_ns, GROUND, sample.torso_pos, sample.torso_orn))
        self._put("/joint_states", t_ns, m.joints(t_ns, sample.joint_names, sample.joint_angles))
        stamp, pads = foxglove_time(t_ns), sample.pads
        self.log.write("/foot_pads", t_ns, {
            "timestamp": stamp, "unit": "N", **{name: float(v) for name, v in zip(PAD_NAMES, pads.values.ravel())},
            "front_minus_back": pads.front_minus_back(), "left_minus_right": pads.left_minus_right()})
        self.log.write("/walk_state", t_ns, {
            "timestamp": stamp, "heading_deg": math.degrees(sample.heading),
            "heading_goal_deg": math.degrees(sample.heading_goal),
            "a_turn_deg": float(sample.a_turn), "torso_height": float(sample.torso_pos[2]), "s_frontal": sf,
            "s_lateral": sl})
        self._steps += 1
        if self._steps % FLUSH_STEPS == 0:
            self.log.flush()

    def close(self) -> None:
        self.log.close()


class _Encoder:
    """The typed messages of one package, from what the JSON recorder writes."""

    schema_names = {"/tf": "FrameTransforms", "/robot": "SceneUpdate", "/ground": "SceneUpdate",
                    "/torso_pose": "PoseInFrame", "/joint_states": "JointStates"}


class SdkEncoder(_Encoder):
    def __init__(self):
        import foxglove.messages as fm

        self.fm = fm

    def schema(self, topic: str) -> tuple[str, str, bytes]:
        s = getattr(self.fm, self.schema_names[topic]).get_schema()
        return s.name, s.encoding, s.data

    def _vec(self, v):
        return self.fm.Vector3(x=float(v[0]), y=float(v[1]), z=float(v[2]))

    def _quat(self, q):
        return self.fm.Quaternion(x=float(q[0]), y=float(q[1]), z=float(q[2]), w=float(q[3]))

    def _time(self, t_ns):
        return self.fm.Timestamp(t_ns // 10**9, t_ns % 10**9)

    def _pose(self, d):
        p, o = d["position"], d["orientation"]
        return self.fm.Pose(position=self._vec([p["x"], p["y"], p["z"]]), orientation=self._quat(
            [o["x"], o["y"], o["z"], o["w"]]))

    def _color(self, c):
        return self.fm.Color(**c)

    def transforms(self, t_ns, frames) -> bytes:
        stamp = self._time(t_ns)
        return self.fm.FrameTransforms(transforms=[self.fm.FrameTransform(
            timestamp=stamp, parent_frame_id=parent, child_frame_id=child, translation=self._vec(pos),
            rotation=self._quat(orn)) for parent, child, pos, orn in frames]).encode()

    def pose(self, t_ns, frame, pos, orn) -> bytes:
        return self.fm.PoseInFrame(timestamp=self._time(t_ns), frame_id=frame,
                                   pose=self.fm.Pose(position=self._vec(pos), orientation=self._quat(orn))).encode()

    def joints(self, t_ns, names, angles) -> bytes:
        return self.fm.JointStates(timestamp=self._time(t_ns), joints=[
            self.fm.JointState(name=n, position=float(a)) for n, a in zip(names, angles)]).encode()

    def scene(self, t_ns, entities) -> bytes:
        fm = self.fm

        def size(d):
            return self._vec([d["size"][k] for k in "xyz"])

        out = []
        for e in entities:
            out.append(fm.SceneEntity(
                timestamp=self._time(t_ns), frame_id=e["frame_id"], id=e["id"], lifetime=fm.Duration(0, 0),
                frame_locked=True,
                cubes=[fm.CubePrimitive(pose=self._pose(c["pose"]), size=size(c), color=self._color(c["color"]))
                       for c in e["cubes"]],
                spheres=[fm.SpherePrimitive(pose=self._pose(c["pose"]), size=size(c), color=self._color(c["color"]))
                         for c in e["spheres"]],
                cylinders=[fm.CylinderPrimitive(pose=self._pose(c["pose"]), size=size(c), bottom_scale=1.0,
                                                top_scale=1.0, color=self._color(c["color"])) for c in e["cylinders"]],
                lines=[fm.LinePrimitive(type=fm.LinePrimitiveLineType.LineList, pose=self._pose(ln["pose"]),
                                        thickness=ln["thickness"], points=[fm.Point3(**p) for p in ln["points"]],
                                        color=self._color(ln["color"])) for ln in e["lines"]]))
        return fm.SceneUpdate(entities=out).encode()


class ProtobufEncoder(_Encoder):
    def __init__(self):
        from foxglove_schemas_protobuf import FrameTransforms_pb2, JointStates_pb2, PoseInFrame_pb2, SceneUpdate_pb2
        from google.protobuf import descriptor_pb2

        self.classes = {"FrameTransforms": FrameTransforms_pb2.FrameTransforms,
                        "SceneUpdate": SceneUpdate_pb2.SceneUpdate, "PoseInFrame": PoseInFrame_pb2.PoseInFrame,
                        "JointStates": JointStates_pb2.JointStates}
        self._descriptor_set = descriptor_pb2.FileDescriptorSet

    def schema(self, topic: str) -> tuple[str, str, bytes]:
        message = self.classes[self.schema_names[topic]].DESCRIPTOR
        files, seen = [], set()

        def add(fd):  # the file and every file it imports, dependencies first
            if fd.name in seen:
                return
            seen.add(fd.name)
            for dep in fd.dependencies:
                add(dep)
            files.append(fd)

        add(message.file)
        out = self._descriptor_set()
        for fd in files:
            fd.CopyToProto(out.file.add())
        return message.full_name, "protobuf", out.SerializeToString()

    def transforms(self, t_ns, frames) -> bytes:
        msg = self.classes["FrameTransforms"]()
        for parent, child, pos, orn in frames:
            tf = msg.transforms.add(parent_frame_id=parent, child_frame_id=child)
            tf.timestamp.FromNanoseconds(t_ns)
            tf.translation.x, tf.translation.y, tf.translation.z = map(float, pos)
            r = tf.rotation
            r.x, r.y, r.z, r.w = map(float, orn)
        return msg.SerializeToString()

    def pose(self, t_ns, frame, pos, orn) -> bytes:
        msg = self.classes["PoseInFrame"](frame_id=frame)
        msg.timestamp.FromNanoseconds(t_ns)
        p, o = msg.pose.position, msg.pose.orientation
        p.x, p.y, p.z = map(float, pos)
        o.x, o.y, o.z, o.w = map(float, orn)
        return msg.SerializeToString()

    def joints(self, t_ns, names, angles) -> bytes:
        msg = self.classes["JointStates"]()
        msg.timestamp.FromNanoseconds(t_ns)
        for n, a in zip(names, angles):
            msg.joints.add(name=n, position=float(a))
        return msg.SerializeToString()

    def scene(self, t_ns, entities) -> bytes:
        msg = self.classes["SceneUpdate"]()
        for e in entities:
            entity = msg.entities.add(frame_id=e["frame_id"], id=e["id"], frame_locked=True)
            entity.timestamp.FromNanoseconds(t_ns)
            for kind in ("cubes", "spheres", "cylinders", "lines"):
                for shape in e[kind]:
                    fields = {k: v for k, v in shape.items() if not (isinstance(v, list) and not v)}
                    getattr(entity, kind).add(**fields)
        return msg.SerializeToString()


def walk_steps(engine: str, duration: float) -> tuple[episode.EpisodeConfig, list[episode.StepSample], float]:
    config = episode.EpisodeConfig(engine=engine, duration_s=duration)  # flat: the default gait walks it all
    steps: list[episode.StepSample] = []
    t0 = time.perf_counter()
    episode.walk(config, on_step=steps.append)
    return config, steps, time.perf_counter() - t0


def record(variant: str, config, steps, path: Path) -> tuple[float, float]:
    cpu, wall = time.process_time(), time.perf_counter()
    if variant == "json":
        recorder = WalkRecorder(path, urdf=URDF_RIGID_UPPER, settings={}, config=config)
    else:
        recorder = TypedRecorder(path, config=config, messages=SdkEncoder() if variant == "sdk" else ProtobufEncoder())
    for sample in steps:
        recorder.record(sample)
    recorder.close()
    return time.process_time() - cpu, time.perf_counter() - wall


def payload(path: Path) -> dict[str, int]:
    """Bytes of message data per topic, as written (before the chunks' compression)."""
    sizes: dict[str, int] = {}
    with open(path, "rb") as handle:
        for _, channel, message in make_reader(handle).iter_messages():
            sizes[channel.topic] = sizes.get(channel.topic, 0) + len(message.data)
    return sizes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--packages", help="a folder holding foxglove-sdk and/or foxglove-schemas-protobuf")
    parser.add_argument("--engine", default="mujoco")
    parser.add_argument("--duration", type=float, default=30.0)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    if args.packages:
        sys.path.append(args.packages)
    config, steps, walked = walk_steps(args.engine, args.duration)
    print(f"{args.engine} walk of {args.duration:g} s on flat ground: {len(steps)} control steps, {walked:.2f} s wall")
    variants = ["json"]
    for variant, module in (("sdk", "foxglove.messages"), ("protobuf", "foxglove_schemas_protobuf")):
        try:
            importlib.import_module(module)
            variants.append(variant)
        except ImportError as exc:
            print(f"{variant}: skipped ({exc})")
    best: dict[str, tuple[float, float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.repeat):  # the variants in turn, so that a change of load hits them alike
            for variant in variants:
                cpu, wall = record(variant, config, steps, Path(tmp) / f"{variant}.mcap")
                before = best.get(variant, (cpu, wall))
                best[variant] = (min(before[0], cpu), min(before[1], wall))
        for variant in variants:
            path = Path(tmp) / f"{variant}.mcap"
            cpu, wall = best[variant]
            print(f"{variant:9s} {path.stat().st_size / 1e6:7.3f} MB  recorder {cpu:6.3f} s CPU, {wall:6.3f} s wall "
                  f"({1e6 * cpu / len(steps):.0f} µs CPU per step); messages before compression, kB: "
                  + ", ".join(f"{topic} {size / 1e3:.0f}" for topic, size in payload(path).items()))

if __name__ == "__main__":
    main()
