"""The cost of section 5.3.3 on hand-made ground tracks, the fall criterion, and the walk's task
that applies them to an episode."""

import math

import numpy as np
import pytest

from f3l_cli.sim import cost
from f3l_cli.sim.episode_config import EpisodeConfig
from f3l_cli.sim.walk_task import MAX_TORSO_TILT, MIN_TORSO_HEIGHT, WalkTask

X = np.array([1.0, 0.0])


def line(velocity, n_cycles):
    """A track moving at a constant velocity (m/s), sampled every control step."""
    t = np.arange(n_cycles * cost.CYCLE_STEPS + 1) * cost.CONTROL_DT
    return np.outer(t, velocity)


def test_final_cost_transformation_matches_the_printed_constants():
    assert cost.final_cost(0.0) == pytest.approx(-0.061786 + 0.0618018)
    assert cost.final_cost(0.5) == pytest.approx(-0.061786 + 0.0618018 * 49.381 ** 9.284983685)
    # maximumCost 1.804 sits at C ≈ 0.0471, i.e. Σ R ≈ 20.2 reward cycles
    c = 1 / (1 + 20.2)
    assert cost.final_cost(c) == pytest.approx(1.804, rel=0.02)


def test_walking_straight_at_v_max_earns_one_per_cycle():
    rewards = cost.cycle_rewards(line([cost.V_MAX, 0], 10), X, None, 10)
    np.testing.assert_allclose(rewards, 1.0)
    assert cost.episode_cost(rewards) == pytest.approx(cost.final_cost(1 / 11))


def test_half_speed_straight_gives_the_weighted_geometric_mean():
    rewards = cost.cycle_rewards(line([cost.V_MAX / 2, 0], 4), X, None, 4)
    np.testing.assert_allclose(rewards, 1.0**cost.W_E * 0.5 ** (1 - cost.W_E))


def test_diagonal_walking_loses_efficiency():
    v = cost.V_MAX / 2
    rewards = cost.cycle_rewards(line([v * math.cos(math.pi / 4), v * math.sin(math.pi / 4)], 3), X, None, 3)
    np.testing.assert_allclose(rewards, math.cos(math.pi / 4) ** cost.W_E * 0.5 ** (1 - cost.W_E))


def test_sideways_backwards_and_standing_still_earn_nothing():
    for velocity in ([0, 0.05], [-0.05, 0], [0, 0]):
        assert cost.cycle_rewards(line(velocity, 3), X, None, 3).sum() == 0.0


def test_speed_above_v_max_is_clipped():
    np.testing.assert_allclose(cost.cycle_rewards(line([3 * cost.V_MAX, 0], 2), X, None, 2), 1.0)


def test_a_fall_zeroes_its_cycle_and_every_later_one():
    track = line([cost.V_MAX, 0], 5)
    fall_step = 2 * cost.CYCLE_STEPS + 10  # inside the third cycle
    rewards = cost.cycle_rewards(track[: fall_step + 1], X, fall_step, 5)
    np.testing.assert_allclose(rewards, [1, 1, 0, 0, 0])
    assert cost.episode_cost(rewards) > cost.episode_cost(np.ones(5))


def test_an_early_fall_costs_far_above_maximum_cost_and_a_full_walk_well_under_one():
    assert cost.episode_cost(np.zeros(104)) > 1e30
    walk = cost.cycle_rewards(line([0.06, 0], 104), X, None, 104)
    assert cost.episode_cost(walk) < 0.2


def test_per_cycle_directions_follow_a_changing_goal():
    track = np.concatenate([line([0.1, 0], 1), line([0.1, 0], 1)[-1] + line([0, 0.1], 1)[1:]])
    directions = np.array([[1.0, 0.0], [0.0, 1.0]])
    np.testing.assert_allclose(cost.cycle_rewards(track, directions, None, 2), [1, 1])
    np.testing.assert_allclose(cost.cycle_rewards(track, X, None, 2), [1, 0])


@pytest.mark.parametrize("track, directions", [
    (np.zeros((10, 3)), X), (np.full((10, 2), np.nan), X), (np.zeros((10, 2)), np.array([2.0, 0]))])
def test_malformed_inputs_are_refused(track, directions):
    with pytest.raises(ValueError):
        cost.cycle_rewards(track, directions, None, 1)


def test_fall_criterion_thresholds():
    assert not WalkTask.fallen(0.30, 0.2)
    assert WalkTask.fallen(MIN_TORSO_HEIGHT - 0.01, 0.0)
    assert WalkTask.fallen(0.30, MAX_TORSO_TILT + 0.01)


def test_the_task_scores_a_walk_along_its_goal_heading_up_to_its_fall():
    task = WalkTask(EpisodeConfig(duration_s=5 * cost.T_CYCLE))
    track = line([cost.V_MAX, 0], 5)
    walked = task.score(track, np.zeros(len(track)), None)
    np.testing.assert_allclose(walked.rewards, 1.0)
    assert (walked.fell, walked.fall_time, walked.cost) == (False, None, cost.episode_cost(walked.rewards))
    assert walked.distance_forward == pytest.approx(cost.V_MAX * 5 * cost.T_CYCLE)
    backwards = task.score(track, np.full(len(track), math.pi), None)  # the goal behind it
    assert backwards.rewards.tolist() == [0.0] * 5
    assert backwards.distance_forward == pytest.approx(-walked.distance_forward)
    fall = 2 * cost.CYCLE_STEPS + 10
    fallen = task.score(track[: fall + 1], np.zeros(fall + 1), fall)
    np.testing.assert_allclose(fallen.rewards, [1.0, 1.0, 0.0, 0.0, 0.0])
    assert (fallen.fell, fallen.fall_time) == (True, fall * cost.CONTROL_DT)
    assert fallen.distance_forward == pytest.approx(cost.V_MAX * fall * cost.CONTROL_DT)


def test_the_normalized_cost_of_a_clean_walk_does_not_depend_on_the_episode_length():
    full = cost.cycle_rewards(line([0.06, 0], 104), X, None, 104)
    short = cost.cycle_rewards(line([0.06, 0], 31), X, None, 31)
    assert cost.episode_cost(short) > 5 * cost.episode_cost(full)  # the thesis' cost punishes length
    assert cost.episode_cost(short, normalized=True) == pytest.approx(cost.episode_cost(full), rel=1e-12)
    assert cost.episode_cost(full, normalized=True) == cost.episode_cost(full)  # 100 s: the thesis' cost


def test_fall_rules_put_every_fall_behind_a_bad_walk_and_keep_late_falls_before_early_ones():
    track = line([cost.V_MAX, 0], 104)
    late = cost.cycle_rewards(track[: 60 * cost.CYCLE_STEPS + 1], X, 60 * cost.CYCLE_STEPS, 104)
    early = cost.cycle_rewards(track[: 40 * cost.CYCLE_STEPS + 1], X, 40 * cost.CYCLE_STEPS, 104)
    slow = cost.cycle_rewards(line([0.2 * cost.V_MAX, 0], 104), X, None, 104)  # walks, badly
    assert cost.episode_cost(late) < cost.episode_cost(slow)  # the thesis prefers the late fall
    assert cost.episode_cost(late, fell=True, fall_penalty=2.0) == pytest.approx(cost.episode_cost(late) + 2.0)
    assert cost.episode_cost(slow, fall_penalty=2.0) == cost.episode_cost(slow)  # no fall, no penalty
    assert (cost.episode_cost(slow) < cost.episode_cost(late, fell=True, fall_penalty=2.0)
            < cost.episode_cost(early, fell=True, fall_penalty=2.0))
    assert cost.episode_cost(late, fell=True, fall_cost=1.9) == 1.9
    assert cost.episode_cost(early, fell=True, fall_cost=1.9) == 1.9
