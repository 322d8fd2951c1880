"""Each motion's effect in simulation, on short flat-ground episodes shared per module."""

import math

import numpy as np
import pytest

from f3l_cli.sim import episode
from f3l_cli.sim.feedback import FeedbackSwitches

OPEN_LOOP = FeedbackSwitches(direction=False)


def walk(seconds, params=None, switches=FeedbackSwitches(), **kw):
    samples = []
    result = episode.walk(episode.EpisodeConfig(duration_s=seconds, fade_s=0.0, params=params or {},
                                               switches=switches, **kw), on_step=samples.append)
    return result, samples


@pytest.fixture(scope="module")
def straight():
    return walk(12.0)


def test_default_gait_walks_forward_without_falling(straight):
    result, _ = straight
    assert not result.fell
    # ~0.06 m/s once the 2 s start ramp is over
    assert result.distance_forward > 0.4
    assert result.track[-1, 0] == pytest.approx(result.distance_forward, rel=0.05)
    assert np.all(result.heights > 0.28)


def test_torso_sways_over_the_stance_foot(straight):
    _, samples = straight
    lateral = []  # torso's lateral offset from the feet midpoint, and which foot swings
    for s in samples[500:]:
        left, right = s.feet
        if abs(left[2] - right[2]) < 0.002:
            continue
        stance = right if left[2] > right[2] else left
        toward_stance = (s.torso_pos[:2] - (left[:2] + right[:2]) / 2) @ (stance[:2] - (left[:2] + right[:2]) / 2)
        lateral.append(toward_stance)
    assert len(lateral) > 100
    assert np.mean(np.array(lateral) > 0) > 0.7


def test_swing_foot_clears_the_ground(straight):
    _, samples = straight
    feet_z = np.array([s.feet[:, 2] for s in samples[500:]])
    rest = feet_z.min(axis=0)
    clearance = feet_z.max(axis=0) - rest
    assert np.all(clearance > 0.002)  # a few millimetres: the gait shuffles (darwin.md)
    # and the feet take turns: they are rarely lifted together
    lifted = feet_z - rest > 0.0015
    assert np.mean(lifted[:, 0] & lifted[:, 1]) < 0.1


@pytest.fixture(scope="module")
def straight_open():
    return walk(8.0, {}, OPEN_LOOP)[0]


@pytest.mark.parametrize("a_turn, sign", [(3.0, +1), (-3.0, -1)])
def test_a_turn_sign_sets_the_turning_direction(a_turn, sign, straight_open):
    turned, _ = walk(8.0, {"A_turn": a_turn}, OPEN_LOOP)
    heading = math.degrees(turned.headings[-1])
    assert sign * heading > 20  # A_turn > 0 turns left (counter-clockwise seen from above)
    assert abs(heading) > 2 * abs(math.degrees(straight_open.headings[-1]))
