"""The simulation facade on MuJoCo: the MJCF robot (`robots/make_mjcf.py`) behind the same verbs
and readings as PyBullet's.

Each model is compiled once per process; a simulation steps a copy of its own, and every `reset`
gives it a new `MjData` and sets the options an episode may change (time step, solver iterations,
gravity), so a rollout does not depend on what ran before it or beside it. MuJoCo's body frames
are the link frames (no inertial-frame trap);
the free joint's angular velocity is in the torso frame and is turned into the world's.
"""

from __future__ import annotations

import copy
import logging
import math
from collections.abc import Mapping, Sequence

import mujoco
import numpy as np

from f3l_cli.errors import InputError
from f3l_cli.sim import cost, terrain
from f3l_cli.sim.feedback import PadForces
from f3l_cli.sim.model import GROUND_CLEARANCE, MJCF_FULL, MJCF_RIGID_UPPER, PAD_HALF_HEIGHT, PAD_ORDER
from f3l_cli.sim.readings import Imu, Sensed, SimulationError

_log = logging.getLogger(__name__)
# MuJoCo's own warning handler prints and appends to MUJOCO_LOG.TXT in the working directory; here
# its messages go to logging, and a diverging state becomes a SimulationError in `step`.
mujoco.set_mju_user_warning(lambda message: _log.warning("MuJoCo: %s", message))

_models: dict[bool, mujoco.MjModel] = {}
#: the warnings with which MuJoCo reports (and resets) a non-finite state
BAD_STATE = [int(w) for w in (mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQPOS,
                              mujoco.mjtWarning.mjWARN_BADQVEL)]


def model(rigid_upper: bool) -> mujoco.MjModel:
    """The compiled robot, once per process (a template: simulations step copies of it)."""
    if rigid_upper not in _models:
        _models[rigid_upper] = mujoco.MjModel.from_xml_path(str(MJCF_RIGID_UPPER if rigid_upper else MJCF_FULL))
    return _models[rigid_upper]


def _xyzw(wxyz) -> np.ndarray:
    return np.array([wxyz[1], wxyz[2], wxyz[3], wxyz[0]])


def rpy(x: float, y: float, z: float, w: float) -> np.ndarray:
    """Roll, pitch, yaw (rad) of a quaternion, as PyBullet's getEulerFromQuaternion reads them
    (rotations about the fixed x, y, z axes in that order)."""
    pitch = math.asin(max(-1.0, min(1.0, 2.0 * (w * y - x * z))))
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return np.array([roll, pitch, yaw])


class MujocoSimulation:
    engine = "mujoco"

    def __init__(self) -> None:
        self.model: mujoco.MjModel | None = None
        self.data: mujoco.MjData | None = None
        self._rigid_upper: bool | None = None

    def reset(self, *, physics_hz: float, solver_iterations: int, rigid_upper: bool, gui: bool = False) -> None:
        if gui:
            raise InputError("the window (--gui) is PyBullet's; MuJoCo runs headless here (record "
                             "telemetry with --record and open it in Foxglove)")
        self._substeps = cost.physics_substeps(physics_hz)
        if self._rigid_upper is not rigid_upper:  # a copy of its own: options set here stay here
            self.model, self._rigid_upper = copy.copy(model(rigid_upper)), rigid_upper
        m = self.model
        m.opt.timestep = 1.0 / physics_hz
        m.opt.iterations = int(solver_iterations)
        m.opt.gravity[:] = terrain.gravity(0.0, 0.0)
        self.data = mujoco.MjData(m)
        body = lambda name: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)  # noqa: E731
        # what `sense` reads, by address (a batch of robots, `mujoco_batch`, reads them alike)
        self.torso = body("torso")
        self._names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, i) for i in range(m.nbody)]
        hinges = [j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
        self.joint_names = tuple(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in hinges)
        self.joint_limits = {n: (float(m.jnt_range[j][0]), float(m.jnt_range[j][1]))
                             for n, j in zip(self.joint_names, hinges)}
        self.qpos_adr = [int(m.jnt_qposadr[j]) for j in hinges]
        self._joint_qpos = dict(zip(self.joint_names, self.qpos_adr))
        actuated = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, int(m.actuator_trnid[a][0])) for a in range(m.nu)]
        if actuated != list(self.joint_names):
            raise SimulationError(f"the MJCF's actuators {actuated} are not its joints {self.joint_names}")
        sensor = lambda name: int(m.sensor_adr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, name)])  # noqa: E731
        self.pad_adr = np.array([sensor(n) for leg in PAD_ORDER for side in leg for n in side])
        self._pad_bodies = [body(n) for leg in PAD_ORDER for side in leg for n in side]
        self._r_foot = body("r_foot")

    def place(self, posture: Mapping[str, float]) -> None:
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        for name, angle in posture.items():
            if name in self._joint_qpos:
                d.qpos[self._joint_qpos[name]] = angle
        d.qpos[0:7] = (0, 0, 0, 1, 0, 0, 0)
        mujoco.mj_kinematics(m, d)
        level = np.empty(4)
        mujoco.mju_negQuat(level, d.xquat[self._r_foot])  # the torso turned so the right sole lies flat
        d.qpos[3:7] = level
        mujoco.mj_kinematics(m, d)
        bottom = min(d.xpos[b][2] for b in self._pad_bodies) - PAD_HALF_HEIGHT
        d.qpos[2] = GROUND_CLEARANCE - bottom
        mujoco.mj_forward(m, d)

    def set_slopes(self, s_frontal: float, s_lateral: float) -> None:
        self.model.opt.gravity[:] = terrain.gravity(s_frontal, s_lateral)

    def step(self, velocities: Sequence[float], max_torque: float) -> None:
        d = self.data
        d.ctrl[:] = velocities  # the actuators' force range is the servo's torque limit
        mujoco.mj_step(self.model, d, nstep=self._substeps)
        if any(d.warning[w].number for w in BAD_STATE):
            raise SimulationError(f"MuJoCo's state diverged at t = {d.time:.3f} s (it reset the robot)")

    def sense(self) -> Sensed:
        # A non-finite state never gets here: MuJoCo's own checks flag it in `step`.
        d = self.data
        qpos = d.qpos
        w, x, y, z = qpos[3:7].tolist()
        rot = d.xmat[self.torso].reshape(3, 3)
        pads = PadForces(d.sensordata[self.pad_adr].reshape(2, 2, 2))
        return Sensed(qpos[self.qpos_adr], qpos[0:3].copy(), np.array((x, y, z, w)),
                      Imu(rpy(x, y, z, w), rot @ d.qvel[3:6]), pads, math.acos(max(-1.0, min(1.0, rot[2, 2]))))

    def link_transforms(self) -> list[tuple[str, str, tuple, tuple]]:
        m, d = self.model, self.data
        out = [("world", "torso", tuple(d.xpos[self.torso]), tuple(_xyzw(d.xquat[self.torso])))]
        inv, pos, quat = np.empty(4), np.empty(3), np.empty(4)
        for b in range(self.torso + 1, m.nbody):
            parent = int(m.body_parentid[b])
            mujoco.mju_negQuat(inv, d.xquat[parent])
            mujoco.mju_rotVecQuat(pos, d.xpos[b] - d.xpos[parent], inv)
            mujoco.mju_mulQuat(quat, inv, d.xquat[b])
            out.append((self._names[parent], self._names[b], tuple(pos), tuple(_xyzw(quat))))
        return out

    def link_position(self, link: str) -> np.ndarray:
        return self.data.xpos[self._names.index(link)].copy()
