"""The DARwIn-OP in PyBullet behind named accessors: joints, force pads, IMU, torso pose.

Nothing outside this module indexes PyBullet joints or links by number. PyBullet's base pose
is the torso's principal inertial frame (rotated ~0.53 rad by the torso tensor's Ixz), not the
URDF link frame: every torso pose read or set here goes through the local inertial frame.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from f3l_cli.sim.feedback import PadForces
from f3l_cli.sim.model import FRICTION, GROUND_CLEARANCE, PAD_HALF_HEIGHT, PAD_ORDER, URDF_FULL, URDF_RIGID_UPPER
from f3l_cli.sim.readings import Imu
from f3l_cli.sim.world import pybullet as p
from f3l_cli.sim.world import quiet


class Robot:
    """One loaded DARwIn-OP and the ground plane it stands on."""

    def __init__(self, cid: int, *, rigid_upper: bool = True):
        self.cid = cid
        urdf = URDF_RIGID_UPPER if rigid_upper else URDF_FULL
        with quiet():
            self.body = p.loadURDF(str(urdf), flags=p.URDF_USE_INERTIA_FROM_FILE, physicsClientId=cid)
        plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=cid)
        self.ground = p.createMultiBody(0, plane, physicsClientId=cid)
        self.joint_index: dict[str, int] = {}
        self.link_index: dict[str, int] = {"torso": -1}
        self.joint_limits: dict[str, tuple[float, float]] = {}
        for j in range(p.getNumJoints(self.body, physicsClientId=cid)):
            info = p.getJointInfo(self.body, j, physicsClientId=cid)
            self.link_index[info[12].decode()] = j
            if info[2] == p.JOINT_REVOLUTE:
                name = info[1].decode()
                self.joint_index[name] = j
                self.joint_limits[name] = (info[8], info[9])
        self.joint_names = tuple(self.joint_index)
        self._link_ids = [i for i in self.link_index.values() if i >= 0]
        self._link_name = {i: n for n, i in self.link_index.items()}
        self._parent = {i: p.getJointInfo(self.body, i, physicsClientId=cid)[16] for i in self._link_ids}
        self._joint_ids = [self.joint_index[n] for n in self.joint_names]
        self._pad_ids = np.array([[[self.link_index[n] for n in side] for side in leg] for leg in PAD_ORDER])
        dyn = p.getDynamicsInfo(self.body, -1, physicsClientId=cid)
        self._inertial_pos, self._inertial_orn = dyn[3], dyn[4]
        self._inv_inertial = p.invertTransform(self._inertial_pos, self._inertial_orn)
        for link in self.link_index.values():
            p.changeDynamics(self.body, link, lateralFriction=FRICTION, physicsClientId=cid)
        p.changeDynamics(self.ground, -1, lateralFriction=FRICTION, physicsClientId=cid)
        # Free the joints from PyBullet's default velocity motors; the servo model drives them.
        p.setJointMotorControlArray(self.body, self._joint_ids, p.VELOCITY_CONTROL,
                                    forces=[0.0] * len(self._joint_ids), physicsClientId=cid)

    # --- mass properties -------------------------------------------------------------------
    def total_mass(self) -> float:
        links = [-1, *self.link_index.values()]
        return float(sum(p.getDynamicsInfo(self.body, i, physicsClientId=self.cid)[0] for i in set(links)))

    # --- torso pose (URDF link frame, not PyBullet's inertial base frame) --------------------
    def torso_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Torso link origin (m) and orientation quaternion (x, y, z, w) in the world."""
        pos, orn = p.getBasePositionAndOrientation(self.body, physicsClientId=self.cid)
        pos, orn = p.multiplyTransforms(pos, orn, *self._inv_inertial)
        return np.array(pos), np.array(orn)

    def set_torso_pose(self, pos: Sequence[float], orn: Sequence[float]) -> None:
        base_pos, base_orn = p.multiplyTransforms(pos, orn, self._inertial_pos, self._inertial_orn)
        p.resetBasePositionAndOrientation(self.body, base_pos, base_orn, physicsClientId=self.cid)
        p.resetBaseVelocity(self.body, [0, 0, 0], [0, 0, 0], physicsClientId=self.cid)

    def imu(self, orn: Sequence[float] | None = None) -> Imu:
        """Torso orientation and angular velocity; pass the torso orientation if already read."""
        if orn is None:
            _, orn = self.torso_pose()
        _, ang = p.getBaseVelocity(self.body, physicsClientId=self.cid)
        return Imu(np.array(p.getEulerFromQuaternion(orn)), np.array(ang))

    def tilt(self, orn: Sequence[float] | None = None) -> float:
        """Angle (rad) between the torso's z axis and the world's (the ground normal)."""
        if orn is None:
            _, orn = self.torso_pose()
        z_axis_z = p.getMatrixFromQuaternion(orn)[8]
        return float(np.arccos(np.clip(z_axis_z, -1.0, 1.0)))

    # --- joints ------------------------------------------------------------------------------
    def joint_angles(self) -> np.ndarray:
        """Angles (rad) of the revolute joints, in `joint_names` order."""
        states = p.getJointStates(self.body, self._joint_ids, physicsClientId=self.cid)
        return np.array([s[0] for s in states])

    def set_joint_angles(self, angles: Mapping[str, float]) -> None:
        """Teleport joints (placing the robot only, never during a rollout)."""
        for name, angle in angles.items():
            p.resetJointState(self.body, self.joint_index[name], angle, 0.0, physicsClientId=self.cid)

    def command_velocities(self, velocities: np.ndarray, max_torque: float) -> None:
        """Velocity targets (rad/s, `joint_names` order) reached with at most max_torque N·m."""
        p.setJointMotorControlArray(self.body, self._joint_ids, p.VELOCITY_CONTROL,
                                    targetVelocities=list(velocities),
                                    forces=[max_torque] * len(self._joint_ids), physicsClientId=self.cid)

    def link_position(self, link: str) -> np.ndarray:
        return np.array(p.getLinkState(self.body, self.link_index[link], physicsClientId=self.cid)[4])

    def link_transforms(self) -> list[tuple[str, str, tuple, tuple]]:
        """(parent link, child link, translation, quaternion) of every link in its parent's frame,
        plus ("world", "torso", ...): the tree a URDF viewer expects."""
        torso = self.torso_pose()
        out = [("world", "torso", tuple(torso[0]), tuple(torso[1]))]
        states = p.getLinkStates(self.body, self._link_ids, physicsClientId=self.cid)
        world_pose = {-1: (tuple(torso[0]), tuple(torso[1]))}
        for i, state in zip(self._link_ids, states):
            world_pose[i] = (state[4], state[5])
        for i in self._link_ids:
            parent = self._parent[i]
            inv = p.invertTransform(*world_pose[parent])
            pos, orn = p.multiplyTransforms(*inv, *world_pose[i])
            out.append((self._link_name[parent], self._link_name[i], pos, orn))
        return out

    # --- force pads --------------------------------------------------------------------------
    def pad_forces(self) -> PadForces:
        """Normal force (N) on each sole pad, [leg][side][front, back]."""
        per_link: dict[int, float] = {}
        for c in p.getContactPoints(self.body, self.ground, physicsClientId=self.cid):
            per_link[c[3]] = per_link.get(c[3], 0.0) + c[9]
        values = [per_link.get(int(i), 0.0) for i in self._pad_ids.ravel()]
        return PadForces(np.array(values).reshape(self._pad_ids.shape))

    # --- placing -----------------------------------------------------------------------------
    def place(self, angles: Mapping[str, float], yaw: float = 0.0) -> None:
        """Set the posture and put the robot with its right sole flat just above the ground."""
        self.set_joint_angles(angles)
        self.set_torso_pose((0, 0, 0), (0, 0, 0, 1))
        foot_orn = p.getLinkState(self.body, self.link_index["r_foot"],
                                  computeForwardKinematics=True, physicsClientId=self.cid)[5]
        level = p.invertTransform((0, 0, 0), foot_orn)[1]
        turn = p.getQuaternionFromEuler((0, 0, yaw))
        orn = p.multiplyTransforms((0, 0, 0), turn, (0, 0, 0), level)[1]
        self.set_torso_pose((0, 0, 0), orn)
        centres = [p.getLinkState(self.body, int(i), computeForwardKinematics=True,
                                  physicsClientId=self.cid)[4][2] for i in self._pad_ids.ravel()]
        bottom = min(centres) - PAD_HALF_HEIGHT
        self.set_torso_pose((0, 0, GROUND_CLEARANCE - bottom), orn)

