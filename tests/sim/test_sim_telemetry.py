"""The walk telemetry's rotations, scene and fade, against references worked out by hand (the
recorded walk as a user runs it is tests/sim/test_sim_walk_cli.py's)."""

import math

import numpy as np
import pytest

from f3l_cli.sim.episode_config import EpisodeConfig
from f3l_cli.sim.model import URDF_RIGID_UPPER
from f3l_cli.sim.telemetry import WalkRecorder
from f3l_cli.sim.telemetry_scene import level_rotation, model_entities, urdf_rotation
from f3l_cli.sim.terrain import gravity

HALF = math.sqrt(0.5)


def test_urdf_roll_pitch_yaw_turn_about_the_fixed_axes_roll_first():
    assert urdf_rotation([0, 0, math.pi / 2]).as_quat() == pytest.approx([0, 0, HALF, HALF])
    assert urdf_rotation([math.pi / 2, 0, 0]).as_quat() == pytest.approx([HALF, 0, 0, HALF])
    # roll 90° then yaw 90° (fixed axes): x → y → z → x, a third of a turn about (1, 1, 1)
    turn = urdf_rotation([math.pi / 2, 0, math.pi / 2])
    assert turn.as_quat() == pytest.approx([0.5, 0.5, 0.5, 0.5], abs=1e-15)
    assert turn.apply(np.eye(3)) == pytest.approx(np.array([[0, 1, 0], [0, 0, 1], [1, 0, 0]]), abs=1e-15)


def test_the_level_frame_sees_the_ground_tilted_by_the_slopes():
    assert level_rotation(0.0, 0.0).as_quat() == pytest.approx([0, 0, 0, 1], abs=1e-15)
    uphill = level_rotation(-0.1, 0.0)  # a pitch of the ground about the level y axis, its front up
    assert uphill.as_rotvec() == pytest.approx([0, -0.1, 0], abs=1e-12)
    assert uphill.apply([1, 0, 0])[2] == pytest.approx(math.sin(0.1), abs=1e-12)
    tilted = level_rotation(0.2, -0.3)
    assert tilted.apply(gravity(0.2, -0.3) / 9.81) == pytest.approx([0, 0, -1], abs=1e-12)  # gravity straight down
    assert tilted.as_rotvec()[2] == pytest.approx(0, abs=1e-15)  # the shortest turn: about a level axis


def test_a_capsule_is_a_cylinder_with_a_sphere_at_each_end(tmp_path):
    urdf = tmp_path / "one.urdf"
    urdf.write_text(f"""<robot name="one"><link name="base"/><link name="shin"><visual>
        <origin xyz="0 0 0.1" rpy="{math.pi / 2} 0 0"/><geometry><capsule radius="0.01" length="0.04"/></geometry>
        </visual><visual><geometry><box size="0.1 0.2 0.3"/></geometry></visual></link></robot>""")
    (shin,) = model_entities(urdf)  # base has no visual, so no entity
    assert (shin["frame_id"], shin["id"], shin["frame_locked"]) == ("shin", "link/shin", True)
    (cylinder,) = shin["cylinders"]
    assert cylinder["size"] == {"x": 0.02, "y": 0.02, "z": 0.04}
    assert cylinder["pose"]["orientation"] == pytest.approx({"x": HALF, "y": 0, "z": 0, "w": HALF})
    # rolled 90°, the capsule's z axis lies along −y: its ends 2 cm either side of its centre
    ends = np.array([[s["pose"]["position"][k] for k in "xyz"] for s in shin["spheres"]])
    assert ends == pytest.approx(np.array([[0, -0.02, 0.1], [0, 0.02, 0.1]]), abs=1e-15)
    assert [c["size"] for c in shin["cubes"]] == [{"x": 0.1, "y": 0.2, "z": 0.3}]


def test_the_recorded_slopes_fade_in_as_the_episode_fades_them(tmp_path):
    config = EpisodeConfig(s_frontal=-0.1, s_lateral=0.04, fade_s=2.0, hold_s=1.0)
    recorder = WalkRecorder(tmp_path / "w.mcap", urdf=URDF_RIGID_UPPER, settings={}, config=config)
    try:
        for t in (0.0, 0.5, 2.0, 3.0):
            f = config.fade_fraction(t)
            assert recorder.slopes_at(t) == (f * -0.1, f * 0.04)
        assert recorder.slopes_at(1.0) == pytest.approx((-0.05, 0.02))
    finally:
        recorder.close()
