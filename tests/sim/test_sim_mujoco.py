"""The DARwIn-OP in MuJoCo: the MJCF against the facts and the URDF, the facade's readings, the
walking checks, determinism, and the typed error for a diverging state."""

import hashlib
import math
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml
from scipy.spatial.transform import Rotation

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "robots"))
import make_mjcf  # noqa: E402
import make_urdf  # noqa: E402

from f3l_cli.errors import InputError  # noqa: E402
from f3l_cli.sim import episode, mujoco_sim  # noqa: E402
from f3l_cli.sim.model import MJCF_FULL, MJCF_RIGID_UPPER  # noqa: E402
from f3l_cli.sim.servo import ServoModel  # noqa: E402
from f3l_cli.sim.simulation import SimulationError, create  # noqa: E402
from f3l_cli.sim.walker import Walker  # noqa: E402
from f3l_cli.tasks.darwin_slopes import DarwinSlopes  # noqa: E402

FACTS = yaml.safe_load((ROOT / "robots" / "darwin_op_facts.yaml").read_text())
MJ = dict(engine="mujoco")


def body(m, name):
    return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)


def test_committed_mjcf_files_are_what_the_facts_table_generates():
    for path, text in make_mjcf.outputs().items():
        assert path.read_text() == text, f"{path.name} is stale: run python robots/make_mjcf.py"


@pytest.mark.parametrize("path, welded", [(MJCF_FULL, False), (MJCF_RIGID_UPPER, True)])
def test_masses_inertias_and_joints_are_the_facts(path, welded):
    m = mujoco.MjModel.from_xml_path(str(path))
    assert m.body_mass.sum() == pytest.approx(2.9253, abs=1e-3)
    pad_mass = FACTS["pads"]["mass"]
    for link, (mass, com, inertia) in FACTS["links"].items():
        b = body(m, link)
        assert m.body_mass[b] == pytest.approx(mass - (4 * pad_mass if link.endswith("_foot") else 0.0), rel=1e-6)
        np.testing.assert_allclose(m.body_ipos[b], com, atol=1e-9)
        # MuJoCo keeps principal moments and their frame; the tensor they make is the facts'
        ixx, iyy, izz, ixy, ixz, iyz = (1e-6 * x for x in inertia)
        rot = Rotation.from_quat(np.roll(m.body_iquat[b], -1)).as_matrix()
        np.testing.assert_allclose(rot @ np.diag(m.body_inertia[b]) @ rot.T,
                                   [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]], atol=1e-10)
    servoed = [j for j in FACTS["joints"] if not (welded and any(k in j for k in make_urdf.UPPER_BODY))]
    assert m.njnt == len(servoed) + 1 and m.nu == len(servoed) == (12 if welded else 20)
    for name in servoed:
        _, parent, child, xyz, axis, lower, upper = FACTS["joints"][name]
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        assert m.jnt_bodyid[j] == body(m, child) and m.body_parentid[body(m, child)] == body(m, parent)
        np.testing.assert_allclose(m.body_pos[body(m, child)], xyz, atol=1e-9)
        np.testing.assert_allclose(m.jnt_axis[j], np.asarray(axis) / np.linalg.norm(axis), atol=1e-6)
        np.testing.assert_allclose(m.jnt_range[j], (lower, upper))
        a = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, name)
        np.testing.assert_allclose(m.actuator_forcerange[a], (-FACTS["servo"]["effort"], FACTS["servo"]["effort"]))


def test_pads_are_the_urdf_pads_and_the_only_foot_contact():
    m = mujoco.MjModel.from_xml_path(str(MJCF_RIGID_UPPER))
    for side in ("l", "r"):
        for name, xyz in make_urdf.pad_layout(FACTS, side):
            g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name)
            np.testing.assert_allclose(m.body_pos[body(m, name)], xyz, atol=1e-9)
            np.testing.assert_allclose(2 * m.geom_size[g], FACTS["pads"]["size"], atol=1e-9)
            assert m.geom_contype[g] == 1
        foot = [g for g in range(m.ngeom) if m.geom_bodyid[g] == body(m, f"{side}_foot")]
        assert len(foot) == 1 and m.geom_contype[foot[0]] == 0 and m.geom_conaffinity[foot[0]] == 0
    assert m.nsensor == 8 and all(m.sensor_type == mujoco.mjtSensor.mjSENS_TOUCH)


def placed(engine, rigid_upper=False):
    sim = create(engine)
    sim.reset(physics_hz=500, solver_iterations=50, rigid_upper=rigid_upper)
    walker = Walker(episode.EpisodeConfig(engine=engine), sim.joint_names, sim.joint_limits)
    sim.place(walker.posture)
    return sim, walker


@pytest.mark.parametrize("rigid_upper", [False, True])
def test_both_engines_place_every_link_at_the_same_spot(rigid_upper):
    """The same posture gives the same link poses: the two models have the same kinematics."""
    poses = {}
    for engine in ("pybullet", "mujoco"):
        sim, _ = placed(engine, rigid_upper)
        frames = {child: (np.array(pos), np.array(orn)) for _, child, pos, orn in sim.link_transforms()}
        s = sim.sense()
        poses[engine] = frames, s.torso_pos, s.torso_orn, s.imu.rpy, s.tilt, tuple(sim.joint_names)
    (fb, pb, _ob, rb, tb, nb), (fm, pm, _om, rm, tm, nm) = poses["pybullet"], poses["mujoco"]
    assert set(nb) == set(nm) and set(fb) == set(fm) and len(fm) == 29
    for link, (pos, orn) in fb.items():
        np.testing.assert_allclose(fm[link][0], pos, atol=1e-6, err_msg=link)
        assert abs(np.dot(fm[link][1], orn)) == pytest.approx(1.0, abs=1e-6), link
    np.testing.assert_allclose(pm, pb, atol=1e-6)
    np.testing.assert_allclose(rm, rb, atol=1e-6)
    assert tm == pytest.approx(tb, abs=1e-6)


def test_imu_angles_read_like_pybullet_s_euler_angles():
    from f3l_cli.sim.world import pybullet as p

    for q in Rotation.random(20, random_state=1).as_quat():
        np.testing.assert_allclose(mujoco_sim.rpy(*q), p.getEulerFromQuaternion(q), atol=1e-9)


def test_imu_rate_is_the_world_frame_yaw_rate():
    sim, _ = placed("mujoco", True)
    d = sim.data
    d.qpos[3:7] = Rotation.from_euler("xyz", (0.4, 0.0, 0.0)).as_quat()[[3, 0, 1, 2]]  # rolled 0.4 rad
    d.qvel[3:6] = (0.0, math.sin(0.4), math.cos(0.4))  # body frame: a pure world-z spin of 1 rad/s
    mujoco.mj_forward(sim.model, d)
    np.testing.assert_allclose(sim.sense().imu.angular_velocity, (0, 0, 1), atol=1e-12)


@pytest.fixture(scope="module")
def standing():
    sim, walker = placed("mujoco", False)
    names = sim.joint_names
    target = [walker.posture[n] for n in names]
    lo, hi = ([sim.joint_limits[n][i] for n in names] for i in (0, 1))
    servo, heights, tilts = ServoModel(), [], []
    for _ in range(1250):
        s = sim.sense()
        sim.step(servo.velocities(target, s.joint_angles.tolist(), lo, hi), servo.max_torque)
        heights.append(s.torso_pos[2])
        tilts.append(s.tilt)
    return sim, np.array(heights), np.array(tilts)


def test_the_robot_stands_in_its_walking_posture_for_ten_seconds(standing):
    _, heights, tilts = standing
    assert heights.min() > 0.30 and tilts.max() < 0.15
    assert np.ptp(heights[-250:]) < 2e-3


def test_the_pads_carry_the_robot_s_weight(standing):
    sim, _, _ = standing
    pads = sim.sense().pads.values
    assert pads.sum() == pytest.approx(sim.model.body_mass.sum() * 9.81, rel=0.05)
    assert pads[0].sum() == pytest.approx(pads[1].sum(), rel=0.2)


def test_a_diverging_state_is_a_simulation_error(tmp_path, monkeypatch, caplog):
    monkeypatch.chdir(tmp_path)
    sim, _ = placed("mujoco", True)
    sim.data.qvel[6:] = 1e200
    with pytest.raises(SimulationError, match="diverged"):
        sim.step([0.0] * len(sim.joint_names), 2.5)
    assert "unstable" in caplog.text and not list(tmp_path.iterdir())  # logged, no MUJOCO_LOG.TXT
    with pytest.raises(InputError, match="headless"):
        episode.walk(episode.EpisodeConfig(duration_s=1.0, gui=True, **MJ))


def digest(r):
    h = hashlib.sha256()
    for a in (r.track, r.headings, r.joint_angles, r.heights, r.a_turn, [r.cost]):
        h.update(np.ascontiguousarray(a, dtype=float).tobytes())
    return h.hexdigest()


def test_a_rollout_is_bit_identical_whatever_ran_before_it_in_the_process():
    import json

    config = episode.EpisodeConfig(s_frontal=0.05, s_lateral=-0.04, fade_s=2.0, hold_s=1.0,
                                   noise=episode.Noise(servo_rad=0.01, imu_rad=0.005, seed=2), **MJ)
    result = episode.walk(config)
    first = digest(result)
    episode.walk(episode.EpisodeConfig(duration_s=1.5, fade_s=0.0, rigid_upper=False, physics_hz=1000.0, **MJ))
    episode.walk(episode.EpisodeConfig(duration_s=1.0, s_lateral=0.3, fade_s=0.5, solver_iterations=5, **MJ))
    episode.walk(episode.EpisodeConfig(duration_s=1.0))  # PyBullet in between
    assert digest(episode.walk(config)) == first
    # and in a fresh process, through the command line: the same numbers to the last bit
    done = subprocess.run([sys.executable, "-m", "f3l_cli", "walk", "--engine", "mujoco", "--s-frontal", "0.05",
                           "--s-lateral", "-0.04", "--fade", "2", "--hold", "1", "--servo-noise", "0.01",
                           "--imu-noise", "0.005", "--noise-seed", "2"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    fresh = json.loads(done.stdout)
    assert (fresh["cost"], fresh["distance_forward"], fresh["final_heading_deg"]) == (
        result.cost, result.distance_forward, math.degrees(result.headings[-1]))


def test_the_task_runs_on_mujoco_and_refuses_unknown_engines():
    defaults = np.array(list(DarwinSlopes.parameters.values()))
    task = DarwinSlopes(fade_s=2.0, hold_s=1.0, engine="mujoco")
    assert task.options["engine"] == "mujoco"
    assert np.isfinite(task.cost([0.02, 0.0], defaults))
    with pytest.raises(InputError, match="engine"):
        DarwinSlopes(engine="webots")
    code = "import sys, f3l_cli.tasks.darwin_slopes as t; t.DarwinSlopes(engine='mujoco'); print('mujoco' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.stdout.strip() == "False"


# --- the walking checks of issue 8 (each a few wall seconds on MuJoCo) ---------------------

@pytest.fixture(scope="module")
def flat():
    return episode.walk(episode.EpisodeConfig(duration_s=100.0, fade_s=0.0, **MJ))


def test_flat_ground_100_s_without_a_fall(flat):
    assert not flat.fell
    assert flat.distance_forward >= 5.0
    assert abs(flat.final_heading_error_deg) <= 10.0


def test_turning_to_a_30_degree_goal_in_60_s():
    r = episode.walk(episode.EpisodeConfig(duration_s=60.0, fade_s=0.0, heading_goal=episode.constant_heading(30), **MJ))
    assert not r.fell
    assert abs(r.final_heading_error_deg) <= 10.0


@pytest.mark.parametrize("a_turn, sign", [(3.0, +1), (-3.0, -1)])
def test_a_turn_sign_sets_the_turning_direction(a_turn, sign):
    from f3l_cli.sim.feedback import FeedbackSwitches

    r = episode.walk(episode.EpisodeConfig(duration_s=8.0, fade_s=0.0, params={"A_turn": a_turn},
                                          switches=FeedbackSwitches(direction=False), **MJ))
    assert sign * math.degrees(r.headings[-1]) > 20  # A_turn > 0 turns left, as on PyBullet


def test_a_steep_uphill_is_harder_than_flat_ground(flat):
    assert episode.walk(episode.EpisodeConfig(s_frontal=-0.16, **MJ)).cost > 2 * flat.cost


@pytest.mark.slow
@pytest.mark.parametrize("sf, sl", [(0.02, 0), (-0.02, 0), (0, 0.02), (0, -0.02)])
def test_gentle_slopes_walk_the_whole_episode_near_the_flat_cost(sf, sl, flat):
    r = episode.walk(episode.EpisodeConfig(s_frontal=sf, s_lateral=sl, **MJ))
    assert not r.fell
    assert r.cost < 1.5 * flat.cost


def test_f3l_walk_on_mujoco_writes_its_summary_and_telemetry(tmp_path):
    import json

    from f3l_cli.recording.mcap_io import read_messages

    done = subprocess.run([sys.executable, "-m", "f3l_cli", "walk", "--engine", "mujoco", "--duration", "2",
                           "--json", "w.json", "--record", "w.mcap"], capture_output=True, text=True,
                          cwd=tmp_path, timeout=120)
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    assert summary["engine"] == "mujoco" and summary["sim_seconds"] == pytest.approx(2.0) and not summary["fell"]
    tf = [m for topic, _, m in read_messages(tmp_path / "w.mcap") if topic == "/tf"]
    assert len(tf) == 251 and len(tf[-1]["transforms"]) == 30  # level → world (the slope) and the 29 link frames
    gui = subprocess.run([sys.executable, "-m", "f3l_cli", "walk", "--engine", "mujoco", "--gui"],
                         capture_output=True, text=True, cwd=tmp_path, timeout=60)
    assert gui.returncode == 2 and "--gui is PyBullet's" in gui.stderr and "Traceback" not in gui.stderr
