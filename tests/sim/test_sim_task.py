"""The darwin_slopes task: protocol, validation, cheap pickling, and no leaks between rollouts."""

import pickle
import subprocess
import sys

import numpy as np
import pytest

from f3l_cli.errors import InputError
from f3l_cli.sim.defaults import DEFAULTS
from f3l_cli.tasks.darwin_slopes import DarwinSlopes

ORDER = ["O_hPitch", "O_kPitch", "O_aPitch", "A_flexHip", "A_flexKnee", "C_left_hPitch", "C_left_kPitch",
         "C_right_hPitch", "C_right_kPitch", "O_aRoll", "A_balancingLeft", "A_balancingRight"]


def test_protocol_attributes_in_the_thesis_order():
    assert list(DarwinSlopes.state_space) == ["s_frontal", "s_lateral"]
    assert list(DarwinSlopes.parameters) == ORDER
    assert DarwinSlopes.parameters == {n: DEFAULTS[n] for n in ORDER}
    from f3l_cli.tasks.protocol import check_task_class

    check_task_class(DarwinSlopes, "darwin_slopes")


def test_importing_the_task_does_not_import_pybullet():
    code = "import sys, f3l_cli.tasks.darwin_slopes as t; t.DarwinSlopes(fade_s=1); print('pybullet' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and out.stdout.strip() == "False"


def test_the_task_pickles_with_its_options():
    task = DarwinSlopes(fade_s=2.0, hold_s=1.0, ankle_feedback=False, seed=3)
    clone = pickle.loads(pickle.dumps(task))
    assert clone.options == task.options


@pytest.mark.parametrize("options", [{"fade_s": -1}, {"hold_s": float("nan")}, {"physics_hz": 50}, {"physics_hz": 300},
                                     {"fade_s": 0, "hold_s": 0.5}, {"servo_noise": -0.1}])
def test_bad_options_are_refused(options):
    with pytest.raises(InputError):
        DarwinSlopes(**options)


@pytest.mark.parametrize("state, params", [([0.0], None), ([0.0, np.nan], None), ([1.2, 0.0], None),
                                           ([0.0, 0.0], np.zeros(11))])
def test_bad_states_and_parameters_are_refused(state, params):
    task = DarwinSlopes(fade_s=1.0, hold_s=0.0)
    with pytest.raises(InputError):
        task.cost(state, np.array(list(DarwinSlopes.parameters.values())) if params is None else params)


def test_a_rollout_costs_the_same_whatever_ran_before_it_in_the_process():
    task = DarwinSlopes(fade_s=2.0, hold_s=1.0)
    defaults = np.array(list(DarwinSlopes.parameters.values()))
    first = task.cost([0.05, -0.05], defaults)
    other = DarwinSlopes(fade_s=1.0, hold_s=1.0, ankle_feedback=False, servo_noise=0.01)
    other.cost([-0.1, 0.1], defaults + 3.0)
    again = task.cost([0.05, -0.05], defaults)
    assert again == first
    assert np.isfinite(first) and first > 0


def test_noise_is_seeded():
    defaults = np.array(list(DarwinSlopes.parameters.values()))
    a = DarwinSlopes(fade_s=1.5, hold_s=0.5, servo_noise=0.02, imu_noise=0.01, seed=1)
    b = DarwinSlopes(fade_s=1.5, hold_s=0.5, servo_noise=0.02, imu_noise=0.01, seed=2)
    ra, rb = a.rollout([0, 0], defaults), a.rollout([0, 0], defaults)
    np.testing.assert_array_equal(ra.track, rb.track)
    assert not np.array_equal(ra.track, b.rollout([0, 0], defaults).track)


@pytest.mark.parametrize("controller, said", [({"O_hPitch": -30.0}, "learned parameters"), ({"eta_pich": 0.1}, "unknown"),
                                              ({"eta_pitch": float("nan")}, "finite"), ({"eta_pitch": "x"}, "finite"),
                                              ([0.1], "must map")])
def test_bad_controller_values_are_refused_with_what_to_fix(controller, said):
    with pytest.raises(InputError, match=said):
        DarwinSlopes(controller=controller)


def test_controller_values_reach_every_rollout_and_are_in_the_options_only_when_given():
    assert "controller" not in DarwinSlopes().options  # the options of earlier runs, unchanged
    task = DarwinSlopes(engine="mujoco", fade_s=2.0, hold_s=2.0, controller={"eta_pitch": -0.2})
    assert task.options["controller"] == {"eta_pitch": -0.2}
    assert pickle.loads(pickle.dumps(task)).options == task.options
    defaults = np.array(list(DarwinSlopes.parameters.values()))
    assert task.config([0.0, 0.0], defaults).params["eta_pitch"] == -0.2
    # the walk is the episode a hand-made config with that gain walks, and not the defaults' one
    from dataclasses import replace

    from f3l_cli.sim import episode

    plain = DarwinSlopes(engine="mujoco", fade_s=2.0, hold_s=2.0)
    by_hand = replace(plain.config([-0.1, 0.0], defaults), params={**DEFAULTS, "eta_pitch": -0.2})
    walked = task.rollout([-0.1, 0.0], defaults)
    np.testing.assert_array_equal(walked.track, episode.walk(by_hand).track)
    assert not np.array_equal(walked.track, plain.rollout([-0.1, 0.0], defaults).track)
    # a batch walks each rollout with them too
    rngs = [np.random.default_rng(1), np.random.default_rng(1)]
    one = task.summary([-0.1, 0.0], defaults, rng=rngs[0])
    assert task.summary_many([[-0.1, 0.0]], [defaults], [rngs[1]]) == [one]
