"""EpisodeConfig: one place for the episode's defaults, descriptions and checks, which the
darwin_slopes task and `f3l walk` take their options from."""

import inspect
import math
import pickle
import subprocess
import sys
from dataclasses import fields

import numpy as np
import pytest

from f3l_cli.commands.walk import FLAGS, walk
from f3l_cli.errors import InputError
from f3l_cli.sim.episode_config import EpisodeConfig, EpisodeSettingError, Noise, described, named_as
from f3l_cli.sim.simulation import ENGINES
from f3l_cli.tasks.darwin_slopes import DarwinSlopes

GAIT = np.array(list(DarwinSlopes.parameters.values()))


def test_every_setting_has_a_description():
    for cls in (EpisodeConfig, Noise):
        for f in fields(cls):
            assert f.metadata.get("help", "").endswith("."), f"{cls.__name__}.{f.name}"
    assert all(engine in described("engine")[1] for engine in ENGINES)


@pytest.mark.parametrize("settings, setting, says", [
    ({"s_frontal": 1.0}, "s_frontal", "within ±1"), ({"s_lateral": math.nan}, "s_lateral", "within ±1"),
    ({"fade_s": -1.0}, "fade_s", "≥ 0"), ({"hold_s": math.inf}, "hold_s", "≥ 0"), ({"fade_s": "2"}, "fade_s", "'2'"),
    ({"duration_s": 0.0}, "duration_s", "> 0"), ({"fade_s": 0.0, "hold_s": 0.0}, "duration_s", "empty"),
    ({"duration_s": 1e9}, "duration_s", "at most 3600"), ({"hold_s": 3601.0}, "hold_s", "at most 3600"),
    ({"fade_s": 3000.0, "hold_s": 3000.0}, "duration_s", "fade + hold = 6000 s"),
    ({"params": {"nope": 1.0}}, "params", "unknown parameters ['nope']"),
    ({"params": {"O_hPitch": math.nan}}, "params", "finite"),
    ({"solver_iterations": 0}, "solver_iterations", "integer ≥ 1"),
    ({"solver_iterations": 50.0}, "solver_iterations", "integer ≥ 1"),
    ({"gui": True, "engine": "mujoco"}, "gui", "headless"),
    ({"noise": {"imu_rad": -0.1}}, "noise.imu_rad", "standard deviation ≥ 0"),
    ({"noise": {"fsr_n": math.nan}}, "noise.fsr_n", "standard deviation ≥ 0"),
    ({"noise": {"seed": -1}}, "noise.seed", "integer ≥ 0")])
def test_a_refused_setting_is_named_with_what_to_fix(settings, setting, says):
    settings = dict(settings)
    noise = settings.pop("noise", None)
    with pytest.raises(EpisodeSettingError) as refused:
        EpisodeConfig(**settings, **({"noise": Noise(**noise)} if noise else {}))
    assert refused.value.setting == setting and says in str(refused.value)
    assert str(refused.value).startswith(f"{setting} ")


@pytest.mark.parametrize("settings, says", [({"physics_hz": 300.0}, "multiple of 125"),
                                            ({"engine": "webots"}, "unknown physics engine")])
def test_the_engines_and_the_costs_checks_run_too(settings, says):
    with pytest.raises(InputError, match=says):
        EpisodeConfig(**settings)


def test_numbers_are_kept_as_floats_so_an_integer_runs_the_same_episode():
    config = EpisodeConfig(s_frontal=np.float32(0.5), fade_s=2, hold_s=np.int64(1), physics_hz=250,
                           noise=Noise(servo_rad=np.float64(0.01), seed=np.int64(3)))
    assert config == EpisodeConfig(s_frontal=0.5, fade_s=2.0, hold_s=1.0, physics_hz=250.0,
                                   noise=Noise(servo_rad=0.01, seed=3))
    assert type(config.fade_s) is float and type(config.noise.seed) is int and config.duration == 3.0


def test_the_fade_runs_from_zero_to_one_over_fade_s():
    assert [EpisodeConfig(fade_s=2.0).fade_fraction(t) for t in (0.0, 1.0, 2.0, 3.0)] == [0.0, 0.5, 1.0, 1.0]
    assert EpisodeConfig(fade_s=0.0).fade_fraction(0.0) == 1.0


def test_a_refusal_is_renamed_for_its_caller_and_pickles():
    with pytest.raises(InputError, match=r"^--imu-noise must be a finite standard deviation") as renamed:
        with named_as({"noise.imu_rad": "--imu-noise"}):
            Noise(imu_rad=-1.0)
    assert not isinstance(renamed.value, EpisodeSettingError)
    with pytest.raises(InputError, match=r"^fade_s "), named_as({}):
        EpisodeConfig(fade_s=-1.0)
    back = pickle.loads(pickle.dumps(EpisodeSettingError("fade_s", "is wrong")))
    assert (back.setting, str(back)) == ("fade_s", "fade_s is wrong")


def test_described_reaches_into_the_noise():
    assert described("fade_s") == (67.0, EpisodeConfig.__dataclass_fields__["fade_s"].metadata["help"])
    assert described("noise.seed")[0] == 0 and "Seed" in described("noise.seed")[1]
    assert described("params")[0] == {}


def _walk_options() -> dict:
    """flag -> (default, help) of every `f3l walk` option."""
    out = {}
    for parameter in inspect.signature(walk).parameters.values():
        info = parameter.default
        for flag in info.param_decls:
            out[flag.split("/")[0]] = (info.default, info.help)
    return out


def test_walk_takes_its_options_defaults_and_help_from_the_settings():
    options = _walk_options()
    for setting, flag in FLAGS.items():
        if setting == "params":  # NAME=VALUE items, not the mapping
            continue
        default, help_text = described(setting)
        if setting == "engine":  # unset, it is the policy's engine (else the setting's default)
            assert options[flag][0] is None and f"else {default}" in options[flag][1]
            default = None
        assert options[flag][0] == default and options[flag][1].startswith(help_text), flag


def test_walk_keeps_every_option_name_and_default():
    assert {flag: default for flag, (default, _) in _walk_options().items()} == {
        "--s-frontal": 0.0, "--s-lateral": 0.0, "--duration": None, "--fade": 67.0, "--hold": 33.0, "--param": [],
        "--policy": None, "--adapt": None, "--compare": False, "--no-direction-feedback": False,
        "--no-ankle-feedback": False, "--heading-goal": None, "--pivot": None, "--engine": None,
        "--physics-hz": 500.0, "--solver-iterations": 50, "--full-body": False, "--servo-noise": 0.0,
        "--imu-noise": 0.0, "--noise-seed": 0, "--gui": False, "--record": None, "--plot": None, "--json": None}


def test_the_tasks_defaults_are_the_episodes_and_its_errors_name_its_options():
    task = DarwinSlopes()
    assert task.episode == EpisodeConfig()
    assert task.config([0.0, 0.0], GAIT) == EpisodeConfig(params=dict(zip(DarwinSlopes.parameters, GAIT.tolist())))
    with pytest.raises(InputError, match=r"^servo_noise must be a finite standard deviation"):
        DarwinSlopes(servo_noise=-0.1)
    with pytest.raises(InputError, match=r"^s_frontal must be a slope"):
        task.config([1.5, 0.0], GAIT)
    with pytest.raises(InputError, match=r"^seed must be an integer ≥ 0"):
        DarwinSlopes(seed=-1).config([0.0, 0.0], GAIT)


def test_the_settings_import_without_numpy():
    """The command line builds `f3l walk`'s options from them at every start-up."""
    code = "import sys, f3l_cli.sim.episode_config; print('numpy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and out.stdout.strip() == "False", out.stderr
