"""Batched MuJoCo episodes: a robot's result is the same to the bit whatever the batch's size and
its place in it, and the same as `episode.walk` gives for its config (noise, falls, fades,
adapting policies, heading goals and different durations in one batch)."""

import hashlib

import numpy as np
import pytest

from f3l_cli.errors import InputError
from f3l_cli.sim import episode
from f3l_cli.sim.batch import EpisodeBatch, walk_batch
from f3l_cli.sim.batch_controller import CpgBatch, offsets
from f3l_cli.sim.batch_walker import WalkerBatch
from f3l_cli.sim.controller import CpgController
from f3l_cli.sim.defaults import DEFAULTS
from f3l_cli.sim.episode_config import EpisodeConfig, Noise
from f3l_cli.sim.feedback import FeedbackSwitches, PadForces
from f3l_cli.sim.readings import Imu, Sensed, SensedBatch
from f3l_cli.sim.servo import ServoModel
from f3l_cli.sim.simulation import SimulationError
from f3l_cli.sim.walker import Walker, blend

MJ = dict(engine="mujoco")
CONFIGS = [
    EpisodeConfig(duration_s=3.0, fade_s=0.0, **MJ),
    EpisodeConfig(s_frontal=0.05, fade_s=1.5, hold_s=1.5, params={"O_hPitch": -22.0},
                  noise=Noise(imu_rad=0.01, fsr_n=0.5, servo_rad=0.02, seed=11), **MJ),
    EpisodeConfig(duration_s=3.0, fade_s=0.0, noise=Noise(servo_rad=0.4, seed=1), **MJ),  # falls at 1.1 s
    EpisodeConfig(s_lateral=0.6, fade_s=0.5, hold_s=2.5, **MJ),  # falls at 0.8 s
    EpisodeConfig(duration_s=1.2, fade_s=0.6, switches=FeedbackSwitches(ankle_roll=False, direction=False),
                  heading_goal=episode.heading_schedule([(0.5, 20.0)]), servo=ServoModel(p_gain=5.0),
                  params={"A_turn": 3.0}, **MJ),
    EpisodeConfig(s_lateral=0.1, fade_s=1.0, hold_s=1.5, noise=Noise(imu_rad=0.02, seed=5),
                  adapt=lambda s_frontal, s_lateral: {"O_aRoll": 20 * s_lateral, "O_hPitch": -25 + 10 * s_frontal},
                  heading_goal=episode.around_pivot((0.0, 1.0)), **MJ),
    EpisodeConfig(duration_s=2.0, fade_s=0.0, physics_hz=250.0, noise=Noise(fsr_n=1.0, seed=3), **MJ),
    EpisodeConfig(duration_s=2.0, fade_s=1.0, rigid_upper=False, noise=Noise(servo_rad=0.03, seed=4), **MJ),
]
MIXED = [5, 2, 0, 3, 7, 2, 1, 6, 4, 0, 6, 7]  # every config, some twice, at other places and beside others


def digest(r):
    h = hashlib.sha256()
    for a in (r.times, r.track, r.heights, r.headings, r.goals, r.a_turn, r.joint_angles, r.rewards,
              [r.cost, r.distance_forward, -1.0 if r.fall_time is None else r.fall_time]):
        h.update(np.ascontiguousarray(a, dtype=float).tobytes())
    return h.hexdigest()


@pytest.fixture(scope="module")
def alone():
    return [walk_batch([c])[0] for c in CONFIGS]


def test_the_configs_cover_falls_and_walks(alone):
    assert [r.fell for r in alone] == [False, False, True, True, False, False, False, False]
    assert [len(r.times) for r in alone] == [376, 376, 139, 98, 151, 313, 251, 251]


def test_a_robots_result_does_not_depend_on_its_batch(alone):
    mixed = walk_batch([CONFIGS[i] for i in MIXED])
    assert [digest(r) for r in mixed] == [digest(alone[i]) for i in MIXED]


def test_a_batched_result_is_the_single_episodes_to_the_bit(alone):
    for config, batched in zip(CONFIGS, alone):
        single = episode.walk(config)
        assert digest(batched) == digest(single)
        assert batched.summary().keys() == single.summary().keys()
        assert batched.final_heading_error_deg == single.final_heading_error_deg


def test_a_diverging_robot_has_an_error_and_the_others_go_on(alone):
    batch = EpisodeBatch([CONFIGS[0], CONFIGS[1], CONFIGS[3]])
    batch.physics._data[1].qvel[6:] = 1e200
    first, error, third = batch.results()
    assert isinstance(error, SimulationError) and "diverged" in str(error)
    assert digest(first) == digest(alone[0]) and digest(third) == digest(alone[3])


def test_a_batch_refuses_what_it_cannot_run():
    with pytest.raises(InputError, match="MuJoCo"):
        EpisodeBatch([EpisodeConfig(duration_s=1.0)])
    with pytest.raises(InputError, match="share"):
        EpisodeBatch([CONFIGS[0], CONFIGS[6]])
    with pytest.raises(InputError, match="at least one"):
        EpisodeBatch([])
    with pytest.raises(InputError, match="episode configs"):
        walk_batch([{"duration_s": 1.0}])


def test_the_batched_cpg_steps_as_the_single_one_to_the_bit():
    rng = np.random.default_rng(0)
    n = 6
    targets = {name: DEFAULTS[name] * rng.uniform(0.5, 1.5, n) + rng.normal(0, 2, n) for name in DEFAULTS}
    targets["sigma"] = np.abs(targets["sigma"]) + 0.1
    batch, singles = CpgBatch(n), [CpgController(DEFAULTS) for _ in range(n)]
    steered = np.arange(n) % 2 == 0
    for step in range(400):
        fraction = np.minimum(1.0, step / rng.integers(50, 300, n))
        params = blend(targets, fraction)
        f_pitch, f_roll, rate = rng.normal(0, 5, n), rng.normal(0, 5, n), rng.normal(0, 3, n)
        amplitude = min(1.0, step / 250)
        z = batch.step(0.008, params, offsets(params, n), f_pitch=f_pitch, f_roll=f_roll, a_turn_rate=rate,
                       steered=steered, amplitude=amplitude)
        for i, single in enumerate(singles):
            one = {name: float(np.broadcast_to(v, (n,))[i]) for name, v in params.items()}
            rows = single.step(0.008, one, f_pitch=f_pitch[i], f_roll=f_roll[i],
                               a_turn_rate=rate[i] if steered[i] else None, amplitude=amplitude)
            assert np.array_equal(z[i], rows) and batch.a_turn[i] == single.a_turn
            assert np.array_equal(batch.phase[i], single.phase)


def test_the_batched_walker_commands_as_the_single_one_to_the_bit():
    joints = ("l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "l_ankle_pitch", "l_ankle_roll",
              "r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee", "r_ankle_pitch", "r_ankle_roll")
    limits = {name: (-1.5, 1.5) for name in joints}
    configs = [CONFIGS[1], CONFIGS[4], CONFIGS[5], CONFIGS[2]]
    batch, singles = WalkerBatch(configs, joints, limits), [Walker(c, joints, limits) for c in configs]
    rng = np.random.default_rng(1)
    for step in range(300):
        t, n = step * 0.008, len(configs)
        sensed = SensedBatch(rng.normal(0, 0.3, (n, 12)), rng.normal(0, 0.1, (n, 3)), rng.normal(0, 1, n),
                             rng.normal(0, 0.5, n), rng.uniform(0, 8, (n, 2, 2, 2)), rng.uniform(0, 0.3, n))
        goals, fractions = rng.normal(0, 0.5, n), [c.fade_fraction(t) for c in configs]
        commands = batch.control(t, np.array(fractions), sensed, goals)
        for i, (single, fraction) in enumerate(zip(singles, fractions)):
            one = Sensed(sensed.joint_angles[i], sensed.torso_pos[i], np.zeros(4),
                         Imu(np.array([0.0, 0.0, sensed.heading[i]]), np.array([0.0, 0.0, sensed.heading_rate[i]])),
                         PadForces(sensed.pads[i]), sensed.tilt[i])
            assert commands[i].tolist() == single.control(t, fraction, one, goals[i])
