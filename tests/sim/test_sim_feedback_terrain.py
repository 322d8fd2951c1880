"""Feedback laws and the slope's gravity vector (signs of section 5.3.1), with a sliding box."""

import math

import numpy as np
import pytest

from f3l_cli.sim import feedback, terrain
from f3l_cli.sim.defaults import DEFAULTS


def pads(**loads):
    """PadForces with named pads loaded: key like 'left_left_front' = leg_side_fore."""
    v = np.zeros((2, 2, 2))
    idx = {"left": 0, "right": 1, "front": 0, "back": 1}
    for name, force in loads.items():
        leg, side, fore = name.split("_")
        v[idx[leg], idx[side], idx[fore]] = force
    return feedback.PadForces(v)


def test_ankle_pitch_is_positive_when_the_fronts_carry_more():
    p = pads(left_left_front=10, right_right_front=5, left_right_back=3)
    assert p.front_minus_back() == 12
    assert feedback.ankle_pitch(p, DEFAULTS) == pytest.approx(DEFAULTS["eta_pitch"] * 12)
    assert feedback.ankle_pitch(pads(right_left_back=4), DEFAULTS) < 0


def test_ankle_roll_is_positive_when_the_left_edges_carry_more():
    p = pads(left_left_front=2, right_left_back=6, left_right_front=1)
    assert p.left_minus_right() == 7
    assert feedback.ankle_roll(p, DEFAULTS) == pytest.approx(DEFAULTS["eta_roll"] * 7)


def test_direction_feedback_turns_toward_the_goal_the_short_way_and_damps_rate():
    left_goal = feedback.direction(0.0, 0.0, math.radians(30), DEFAULTS)
    assert left_goal == pytest.approx(4 * 0.1 * math.radians(30))
    across = feedback.direction(math.radians(-179), 0.0, math.radians(179), DEFAULTS)
    assert across < 0  # 2° clockwise, not 358° anticlockwise
    assert feedback.direction(0.0, 0.5, 0.0, DEFAULTS) == pytest.approx(-4 * 0.5)


def test_flat_ground_has_plain_gravity():
    np.testing.assert_allclose(terrain.gravity(0, 0), [0, 0, -terrain.GRAVITY])


@pytest.mark.parametrize("sf, sl", [(-0.1, 0), (0.16, 0), (0, -0.1), (0, 0.2), (0.1, -0.1)])
def test_gravity_keeps_its_magnitude_and_points_downhill(sf, sl):
    g = terrain.gravity(sf, sl)
    assert np.linalg.norm(g) == pytest.approx(terrain.GRAVITY)
    # uphill along +x (s_frontal < 0) pulls toward −x; ground higher on the right (s_lateral < 0) pulls left (+y)
    assert np.sign(g[0]) == np.sign(sf)
    assert np.sign(g[1]) == -np.sign(sl)
    tilt = math.acos(-g[2] / terrain.GRAVITY)
    assert tilt == pytest.approx(math.atan(math.hypot(math.tan(sf), math.tan(sl))))


@pytest.mark.parametrize("bad", [math.nan, math.pi / 2, -2.0])
def test_impossible_slopes_are_refused(bad):
    with pytest.raises(ValueError):
        terrain.gravity(bad, 0.0)


@pytest.mark.parametrize("sf, sl, axis, sign", [(-0.3, 0, 0, -1), (0.3, 0, 0, +1), (0, -0.3, 1, +1), (0, 0.3, 1, -1)])
def test_a_box_released_on_the_slope_slides_downhill(sf, sl, axis, sign):
    from f3l_cli.sim import world
    from f3l_cli.sim.world import pybullet as p

    cid = world.fresh(physics_hz=240, solver_iterations=20, gravity=terrain.gravity(sf, sl))
    plane = p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, physicsClientId=cid), physicsClientId=cid)
    box = p.createMultiBody(1.0, p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.05] * 3, physicsClientId=cid),
                            basePosition=[0, 0, 0.05], physicsClientId=cid)
    for body in (plane, box):
        p.changeDynamics(body, -1, lateralFriction=0.1, physicsClientId=cid)
    for _ in range(240):
        p.stepSimulation(physicsClientId=cid)
    pos = p.getBasePositionAndOrientation(box, physicsClientId=cid)[0]
    # PyBullet multiplies the two frictions (μ = 0.01); over 1 s, s = ½ g (sin θ − μ cos θ) t²
    theta, mu = 0.3, 0.1 * 0.1
    expected = 0.5 * terrain.GRAVITY * (math.sin(theta) - mu * math.cos(theta))
    assert sign * pos[axis] == pytest.approx(expected, rel=0.05)
    assert abs(pos[1 - axis]) < 0.01
