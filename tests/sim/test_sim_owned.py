"""Each episode holds its own simulation: two episodes that take turns in one process, on one
engine, each end exactly as they do alone (dm_control's Environment(physics, task) shape: no
process-wide world)."""

import numpy as np
import pytest

from f3l_cli.sim import episode, simulation
from f3l_cli.sim.episode_config import Noise

FIELDS = ("times", "track", "heights", "headings", "a_turn", "joint_angles", "rewards")


def configs(engine):
    return (episode.EpisodeConfig(engine=engine, s_frontal=-0.1, s_lateral=0.05, fade_s=1.0, hold_s=1.0),
            episode.EpisodeConfig(engine=engine, s_frontal=0.08, fade_s=0.5, hold_s=1.5, params={"O_hPitch": -30.0},
                                  noise=Noise(servo_rad=0.01, imu_rad=0.01, seed=4)))


def same(a, b):
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    assert (a.fell, a.fall_time, a.cost) == (b.fell, b.fall_time, b.cost)


@pytest.mark.parametrize("engine", ["pybullet", "mujoco"])
def test_two_interleaved_episodes_each_match_their_solo_walk(engine):
    first, second = configs(engine)
    alone = [episode.walk(first), episode.walk(second)]
    a, b = episode.Episode(first), episode.Episode(second)
    assert a.sim is not b.sim
    turns = 0
    while True:  # a step of one, a step of the other, until both are over
        more = [a.step(), b.step()]
        turns += 1
        if not any(more):
            break
    assert turns > 200
    same(a.result(), alone[0])
    same(b.result(), alone[1])


@pytest.mark.parametrize("engine", ["pybullet", "mujoco"])
def test_an_episode_given_a_simulation_runs_on_it_and_leaves_it_to_its_owner(engine):
    first, _ = configs(engine)
    sim = simulation.create(engine)
    run = episode.Episode(first, sim=sim)
    assert run.sim is sim
    result = run.result()
    same(result, episode.walk(first))
    same(episode.walk(first, sim=sim), result)  # the owner's simulation again: the same episode
    with pytest.raises(ValueError, match="simulation given"):
        episode.Episode(episode.EpisodeConfig(engine="pybullet" if engine == "mujoco" else "mujoco"), sim=sim)


def test_a_released_simulation_is_reused_by_the_next_episode():
    sim = simulation.acquire("mujoco")
    simulation.release(sim)
    run = episode.Episode(configs("mujoco")[0])
    assert run.sim is sim
    run.result()
    assert simulation.acquire("mujoco") is sim  # given back when the episode ended
