"""The DARwIn-OP model against its facts: URDF up to date, joints, mass, height, standing, sensors."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "robots"))
import make_urdf  # noqa: E402

from f3l_cli.sim import world  # noqa: E402
from f3l_cli.sim.episode import UPPER_BODY_POSTURE  # noqa: E402
from f3l_cli.sim.robot import Robot  # noqa: E402
from f3l_cli.sim.servo import ServoModel  # noqa: E402
from f3l_cli.sim.world import pybullet as p  # noqa: E402

FACTS = yaml.safe_load((ROOT / "robots" / "darwin_op_facts.yaml").read_text())


def fresh_robot(rigid_upper=False, hz=500):
    cid = world.fresh(physics_hz=hz, solver_iterations=50, gravity=(0, 0, -9.81))
    return Robot(cid, rigid_upper=rigid_upper)


def test_committed_urdfs_are_what_the_facts_table_generates():
    for path, text in make_urdf.outputs().items():
        assert path.read_text() == text, f"{path.name} is stale: run python robots/make_urdf.py"


def test_urdf_loads_in_direct_mode_without_warnings():
    code = ("import pybullet as p; p.connect(p.DIRECT); "
            f"p.loadURDF({str(ROOT / 'robots' / 'darwin_op.urdf')!r}, flags=p.URDF_USE_INERTIA_FROM_FILE); "
            f"p.loadURDF({str(ROOT / 'robots' / 'darwin_op_rigid_upper.urdf')!r}, flags=p.URDF_USE_INERTIA_FROM_FILE)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0
    output = (done.stdout + done.stderr).lower()
    assert "warning" not in output and "error" not in output


def test_twenty_revolute_joints_with_the_published_limits():
    robot = fresh_robot()
    assert set(robot.joint_names) == set(FACTS["joints"])
    assert len(robot.joint_names) == 20
    for name, row in FACTS["joints"].items():
        assert robot.joint_limits[name] == pytest.approx((row[5], row[6]))
    rigid = fresh_robot(rigid_upper=True)
    assert len(rigid.joint_names) == 12 and all("hip" in n or "knee" in n or "ankle" in n for n in rigid.joint_names)


def test_total_mass_matches_the_facts():
    for rigid in (False, True):
        assert fresh_robot(rigid).total_mass() == pytest.approx(2.9253, abs=1e-3)  # ≈ 2.9 kg published


def test_standing_height_matches_the_facts():
    robot = fresh_robot()
    robot.set_joint_angles({"head_tilt": 0.785})  # head upright
    robot.set_torso_pose((0, 0, 1.0), (0, 0, 0, 1))
    pads = [robot.link_position(n)[2] for n in robot.link_index if "_pad_" in n]
    sole = min(pads) - FACTS["pads"]["size"][2] / 2
    head_pos = p.getLinkState(robot.body, robot.link_index["head"], computeForwardKinematics=True,
                              physicsClientId=robot.cid)
    _, centre, radius, length, rpy = FACTS["collisions"]["head"][0]
    rot = np.array(p.getMatrixFromQuaternion(
        p.multiplyTransforms((0, 0, 0), head_pos[5], (0, 0, 0), p.getQuaternionFromEuler(rpy))[1])).reshape(3, 3)
    centre_world = np.array(head_pos[4]) + np.array(p.getMatrixFromQuaternion(head_pos[5])).reshape(3, 3) @ centre
    top = centre_world[2] + abs(rot[2, 2]) * length / 2 + radius
    # published 0.455–0.46 m; the facts' primitives give 0.4567 m, our pads add 1 mm below the sole
    assert top - sole == pytest.approx(0.4567 + FACTS["pads"]["proud"], abs=2e-3)


def test_torso_pose_is_the_urdf_link_frame_not_the_inertial_frame():
    robot = fresh_robot()
    inertial = p.getDynamicsInfo(robot.body, -1, physicsClientId=robot.cid)[4]
    assert 2 * math.acos(min(1.0, abs(inertial[3]))) > 0.4  # the trap: a rotated principal frame
    orn = p.getQuaternionFromEuler((0.05, 0.1, 0.3))
    robot.set_torso_pose((0.1, -0.2, 0.5), orn)
    pos, got = robot.torso_pose()
    np.testing.assert_allclose(pos, (0.1, -0.2, 0.5), atol=1e-9)
    assert abs(np.dot(got, orn)) == pytest.approx(1.0, abs=1e-6)
    np.testing.assert_allclose(robot.imu().rpy, (0.05, 0.1, 0.3), atol=1e-5)


@pytest.fixture(scope="module")
def standing():
    """The robot held by its servos in the walking posture for 10 s (no gait)."""
    from f3l_cli.sim.controller import offsets
    from f3l_cli.sim.defaults import DEFAULTS
    from f3l_cli.sim.joint_map import servo_targets

    robot = fresh_robot(rigid_upper=False)
    posture = {**UPPER_BODY_POSTURE, **servo_targets(offsets(DEFAULTS))}
    robot.place(posture)
    target = np.array([posture[n] for n in robot.joint_names])
    lo, hi = (np.array([robot.joint_limits[n][i] for n in robot.joint_names]) for i in (0, 1))
    servo = ServoModel()
    heights, tilts = [], []
    for _ in range(1250):
        robot.command_velocities(servo.velocities(target, robot.joint_angles(), lo, hi), servo.max_torque)
        for _ in range(4):
            p.stepSimulation(physicsClientId=robot.cid)
        heights.append(robot.torso_pose()[0][2])
        tilts.append(robot.tilt())
    return robot, np.array(heights), np.array(tilts)


def test_the_robot_stands_in_its_walking_posture_for_ten_seconds(standing):
    robot, heights, tilts = standing
    assert heights.min() > 0.30 and tilts.max() < 0.15
    assert np.ptp(heights[-250:]) < 2e-3  # settled, not slowly collapsing


def test_the_pads_carry_the_robot_s_weight(standing):
    robot, _, _ = standing
    forces = robot.pad_forces()
    assert forces.values.sum() == pytest.approx(robot.total_mass() * 9.81, rel=0.05)
    assert forces.values[0].sum() == pytest.approx(forces.values[1].sum(), rel=0.2)  # both feet
