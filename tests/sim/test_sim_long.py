"""The issue's long walking checks (minutes each): run with `pytest -m slow tests/sim`."""

import math

import pytest

from f3l_cli.sim import episode
from f3l_cli.sim.feedback import FeedbackSwitches

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def flat():
    return episode.walk(episode.EpisodeConfig(duration_s=100.0, fade_s=0.0))


def test_flat_ground_100_s_all_feedback(flat):
    assert not flat.fell
    assert flat.distance_forward >= 5.0
    assert abs(flat.final_heading_error_deg) <= 10.0


def test_without_direction_feedback_the_heading_drifts_more(flat):
    open_loop = episode.walk(episode.EpisodeConfig(duration_s=100.0, fade_s=0.0,
                                                  switches=FeedbackSwitches(direction=False)))
    drift = max(abs(math.degrees(h)) for h in open_loop.headings)
    assert drift > max(abs(math.degrees(h)) for h in flat.headings)


def test_turning_to_a_30_degree_goal_in_60_s():
    r = episode.walk(episode.EpisodeConfig(duration_s=60.0, fade_s=0.0, heading_goal=episode.constant_heading(30)))
    assert not r.fell
    assert abs(r.final_heading_error_deg) <= 10.0


@pytest.mark.parametrize("sf, sl", [(0.02, 0), (-0.02, 0), (0, 0.02), (0, -0.02)])
def test_gentle_slopes_walk_the_whole_episode_near_the_flat_cost(sf, sl, flat):
    r = episode.walk(episode.EpisodeConfig(s_frontal=sf, s_lateral=sl))
    assert not r.fell
    assert r.cost < 1.5 * flat.cost
