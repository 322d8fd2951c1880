"""The PyBullet episode against the one recorded at commit 74cceec (before the simulation facade
and MuJoCo): short episodes on flat and sloped ground, with and without noise and feedbacks.

Two checks, because floating point is exact only on one machine (issue 26):

- the tests compare every episode's trajectory, joint angles, rewards and cost with the
  recorded ones (`pybullet_recorded.json`) within tolerances 50-100x wider than the spread
  measured here with OpenBLAS on other kernels (``OPENBLAS_CORETYPE=Prescott``: track 1.6e-6 m,
  joint angles 1.9e-6 rad, cost 1.2e-4 relative), so they pass on any machine and still fail
  when a change moves the robot by a fraction of a millimetre;
- ``python tests/sim/test_sim_pybullet_pinned.py --exact`` compares SHA-256 digests of the whole
  episodes with those recorded at 74cceec on this project's machine, bit for bit: the check a
  behaviour-preserving refactor runs on that machine (exit status 1 when one bit moved).
  ``--record`` rewrites the tolerance reference from the code as it is.
"""

import hashlib
import json
from pathlib import Path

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

EXACT = {  # SHA-256 digests recorded at commit 74cceec on the project's 2-core AMD EPYC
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
STEPS_EXACT = 'e4ccf0f3123612607fcfa56a08a47973'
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


def steps_digest(samples) -> tuple[str, str]:
    return _h(step_rows(samples)), ",".join(f"{p}>{c}" for p, c, _, _ in samples[0].frames)


RECORDED = Path(__file__).with_name("pybullet_recorded.json")
EVERY = 25  # the reference keeps every 25th control step (0.2 s) and the last
#: absolute tolerances of the sampled arrays (m, rad) and relative ones of rewards and cost
ATOL = {"track": 2e-4, "heights": 2e-4, "headings": 1e-3, "joint_angles": 2e-4}
RTOL = {"rewards": 2e-3, "cost": 5e-3}


def sampled(result) -> dict:
    rows = list(range(0, len(result.times), EVERY)) + [len(result.times) - 1]
    out = {k: np.asarray(getattr(result, k), dtype=float)[rows].tolist() for k in ATOL}
    return {**out, "rewards": np.asarray(result.rewards, dtype=float).tolist(), "cost": float(result.cost),
            "fell": result.fell, "fall_time": result.fall_time, "distance_forward": float(result.distance_forward),
            "samples": len(result.times), "joint_names": list(result.joint_names)}


@pytest.mark.parametrize("name", sorted(CASES))
def test_pybullet_episode_matches_the_recorded_one_within_tolerance(name):
    want = json.loads(RECORDED.read_text())[name]
    got = sampled(episode.walk(episode.EpisodeConfig(**CASES[name])))
    assert (got["samples"], got["joint_names"], got["fell"]) == (want["samples"], want["joint_names"], want["fell"])
    for key, atol in ATOL.items():
        np.testing.assert_allclose(got[key], want[key], rtol=0, atol=atol, err_msg=key)
    for key, rtol in RTOL.items():
        np.testing.assert_allclose(got[key], want[key], rtol=rtol, atol=0, err_msg=key)
    assert got["distance_forward"] == pytest.approx(want["distance_forward"], abs=ATOL["track"])
    assert (got["fall_time"] is None) == (want["fall_time"] is None)
    if want["fall_time"] is not None:
        assert got["fall_time"] == pytest.approx(want["fall_time"], abs=0.02)  # 2.5 control steps


def step_rows(samples) -> np.ndarray:
    """One row per control step: time, joints, torso pose, foot pads, heading, goal, turn, feet, frames."""
    return np.array([[s.t, *s.joint_angles, *s.torso_pos, *s.torso_orn, *s.pads.values.ravel(), s.heading,
                      s.heading_goal, s.a_turn, *s.feet.ravel(), *(x for _, _, pos, orn in s.frames for x in (*pos, *orn))]
                     for s in samples])


def walked_steps():
    samples = []
    episode.walk(episode.EpisodeConfig(duration_s=1.0, fade_s=0.0, s_lateral=0.05), on_step=samples.append)
    return samples


PADS = slice(1 + 12 + 3 + 4, 1 + 12 + 3 + 4 + 8)  # the foot pads' forces (N) in a step row


def test_pybullet_step_samples_match_the_recorded_ones_within_tolerance():
    samples = walked_steps()
    rows, want = step_rows(samples), np.array(json.loads(RECORDED.read_text())["steps"])
    got = rows[list(range(0, len(rows), EVERY)) + [len(rows) - 1]]
    assert got.shape == want.shape and steps_digest(samples)[1] == FRAMES
    atol = np.full(got.shape[1], 2e-4)
    atol[PADS] = 0.05  # a contact force settles to a few hundredths of a newton
    assert np.all(np.abs(got - want) <= atol), np.abs(got - want).max(axis=0)


if __name__ == "__main__":
    import sys

    if sys.argv[1:] == ["--record"]:
        rows = step_rows(walked_steps())
        recorded = {n: sampled(episode.walk(episode.EpisodeConfig(**kw))) for n, kw in CASES.items()}
        recorded["steps"] = rows[list(range(0, len(rows), EVERY)) + [len(rows) - 1]].tolist()
        RECORDED.write_text(json.dumps(recorded, indent=0) + "\n")
        print(f"wrote {RECORDED}")
    elif sys.argv[1:] == ["--exact"]:
        got = {name: digest(episode.walk(episode.EpisodeConfig(**kw))) for name, kw in CASES.items()}
        steps = steps_digest(walked_steps())
        moved = [n for n in CASES if got[n] != EXACT[n]] + (["steps"] if steps != (STEPS_EXACT, FRAMES) else [])
        print("bit-identical to 74cceec" if not moved else f"moved from 74cceec: {', '.join(moved)}")
        sys.exit(1 if moved else 0)
    else:
        sys.exit("usage: python tests/sim/test_sim_pybullet_pinned.py --exact | --record")
