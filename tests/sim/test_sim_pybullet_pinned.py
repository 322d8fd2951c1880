"""The PyBullet episode pinned bit for bit: short episodes on flat and sloped ground, with and
without noise and feedbacks, must reproduce the digests recorded from commit 74cceec (before
the simulation facade and MuJoCo). Any change to these numbers changes every PyBullet result
(learning runs, grids, resumes), so a refactor that moves one bit fails here.
"""

import hashlib

import numpy as np
import pytest

from f3l_cli.sim import episode
from f3l_cli.sim.feedback import FeedbackSwitches

OFF = FeedbackSwitches(ankle_pitch=False, ankle_roll=False, direction=False)

CASES = {
    "flat": dict(duration_s=3.0, fade_s=0.0),
    "slope_params_schedule": dict(s_frontal=-0.08, s_lateral=0.06, fade_s=2.0, hold_s=1.0,
                                  params={"O_hPitch": -30.0, "C_left_kPitch": 4.0},
                                  heading_goal=episode.heading_schedule([(1.0, 15.0), (2.0, -10.0)])),
    "noise": dict(s_frontal=0.05, s_lateral=-0.05, fade_s=1.5, hold_s=1.0,
                  noise=episode.Noise(imu_rad=0.01, fsr_n=0.5, servo_rad=0.02, seed=3)),
    "no_feedback_turning": dict(s_lateral=0.1, fade_s=1.0, hold_s=1.5, switches=OFF, params={"A_turn": 3.0}),
    "full_body_250hz": dict(duration_s=2.0, fade_s=0.0, rigid_upper=False, physics_hz=250.0,
                            solver_iterations=30),
    "adapt_pivot": dict(s_frontal=0.1, s_lateral=0.1, fade_s=1.0, hold_s=1.5,
                        heading_goal=episode.around_pivot((0.0, 0.5)),
                        adapt=lambda sf, sl: {"O_aPitch": 20.0 + 10.0 * sf, "O_aRoll": 5.0 * sl}),
    "fall": dict(s_frontal=-0.35, fade_s=2.0, hold_s=2.0),
}

GOLDEN = {  # recorded at commit 74cceec
    'flat': {"trajectory": 'd477548cc19588d8f89d62f147bc01aa', "cost": '0x1.4784d3666be25p+41', "fell": False,
        "fall_time": None, "distance_forward": '0x1.66f91a0000000p-4',
        "joints": '9ae91217be09909d'},
    'slope_params_schedule': {"trajectory": '4a18a32439d881d8b0ba5bf0aefc4150', "cost": '0x1.d6b55bd55d1d2p+51', "fell": False,
        "fall_time": None, "distance_forward": '0x1.c2081c92c3ac0p-5',
        "joints": '9ae91217be09909d'},
    'noise': {"trajectory": '893680708926778cf93230a9df3605a2', "cost": '0x1.378c1b04fe54ep+62', "fell": False,
        "fall_time": None, "distance_forward": '0x1.94fa740000000p-5',
        "joints": '9ae91217be09909d'},
    'no_feedback_turning': {"trajectory": '2d9a9c9e10012bf2eb09b1b68c6449ff', "cost": '0x1.30b92e8f73c60p+57', "fell": False,
        "fall_time": None, "distance_forward": '0x1.8273100000000p-5',
        "joints": '9ae91217be09909d'},
    'full_body_250hz': {"trajectory": 'cdc0d1cf2749a64a2640c6605eb772ce', "cost": '0x1.1d828ff3bdffep+75', "fell": False,
        "fall_time": None, "distance_forward": '-0x1.33ca900000000p-8',
        "joints": '5b68aaada5c16479'},
    'adapt_pivot': {"trajectory": '6c3a6c63ddb228f3b004c5ee09b41b72', "cost": '0x1.e60f077beb6acp+52', "fell": False,
        "fall_time": None, "distance_forward": '0x1.149b7aeeb2fa1p-4',
        "joints": '9ae91217be09909d'},
    'fall': {"trajectory": 'cb5ade86fe33a74ebf4c9697ef564f66', "cost": '0x1.5f3b38216adf0p+100', "fell": True,
        "fall_time": '0x1.7ced916872b02p+0', "distance_forward": '-0x1.4e580c0000000p-2',
        "joints": '9ae91217be09909d'},
}
STEPS_GOLDEN = 'e4ccf0f3123612607fcfa56a08a47973'
FRAMES = 'world>torso,torso>r_shoulder,r_shoulder>r_upper_arm,r_upper_arm>r_forearm,torso>l_shoulder,l_shoulder>l_upper_arm,l_upper_arm>l_forearm,torso>r_hip_yaw_link,r_hip_yaw_link>r_hip_roll_link,r_hip_roll_link>r_thigh,r_thigh>r_shank,r_shank>r_ankle_link,r_ankle_link>r_foot,r_foot>r_pad_front_left,r_foot>r_pad_front_right,r_foot>r_pad_back_left,r_foot>r_pad_back_right,torso>l_hip_yaw_link,l_hip_yaw_link>l_hip_roll_link,l_hip_roll_link>l_thigh,l_thigh>l_shank,l_shank>l_ankle_link,l_ankle_link>l_foot,l_foot>l_pad_front_left,l_foot>l_pad_front_right,l_foot>l_pad_back_left,l_foot>l_pad_back_right,torso>neck,neck>head'


def _h(*arrays) -> str:
    digest = hashlib.sha256()
    for a in arrays:
        digest.update(np.ascontiguousarray(np.asarray(a, dtype=float)).tobytes())
    return digest.hexdigest()[:32]


def digest(result) -> dict:
    return {"trajectory": _h(result.times, result.track, result.heights, result.headings, result.goals,
                             result.a_turn, result.joint_angles, result.rewards),
            "cost": float(result.cost).hex(), "fell": result.fell,
            "fall_time": None if result.fall_time is None else float(result.fall_time).hex(),
            "distance_forward": float(result.distance_forward).hex(),
            "joints": hashlib.sha256(",".join(result.joint_names).encode()).hexdigest()[:16]}


def steps_digest(samples) -> str:
    rows = []
    for s in samples:
        rows.append([s.t, *s.joint_angles, *s.torso_pos, *s.torso_orn, *s.pads.values.ravel(), s.heading,
                     s.heading_goal, s.a_turn, *s.feet.ravel(),
                     *(x for _, _, pos, orn in s.frames for x in (*pos, *orn))])
    return _h(np.array(rows)), ",".join(f"{p}>{c}" for p, c, _, _ in samples[0].frames)


@pytest.mark.parametrize("name", sorted(CASES))
def test_pybullet_episode_is_bit_identical_to_the_recorded_one(name):
    got = digest(episode.walk(episode.EpisodeConfig(**CASES[name])))
    assert got == GOLDEN[name]


def test_pybullet_step_samples_are_bit_identical_to_the_recorded_ones():
    samples = []
    episode.walk(episode.EpisodeConfig(duration_s=1.0, fade_s=0.0, s_lateral=0.05), on_step=samples.append)
    assert steps_digest(samples) == (STEPS_GOLDEN, FRAMES)


if __name__ == "__main__":  # prints the digests of the code as it is (how GOLDEN was recorded)
    import json

    print(json.dumps({name: digest(episode.walk(episode.EpisodeConfig(**kw))) for name, kw in CASES.items()},
                     indent=1))
    samples = []
    episode.walk(episode.EpisodeConfig(duration_s=1.0, fade_s=0.0, s_lateral=0.05), on_step=samples.append)
    print(json.dumps(steps_digest(samples)))
