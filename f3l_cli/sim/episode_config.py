"""The settings of one walking episode: each one's default, description and check, in one place.

The episode runs an `EpisodeConfig`; the `darwin_slopes` task and `f3l walk` take their
options' defaults and help from its fields (`described`) and leave the checks to it, naming a
refused setting as their user does (`named_as`).

Importable without NumPy or an engine (the command line builds `f3l walk`'s options from it at
start-up): the checks that live beside the engines and the cost are imported when a config is
built.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import MISSING, dataclass, field, fields
from typing import TYPE_CHECKING, Any

from f3l_cli.errors import InputError
from f3l_cli.sim.defaults import DEFAULTS
from f3l_cli.sim.servo import ServoModel

if TYPE_CHECKING:
    import numpy as np

    from f3l_cli.sim.feedback import FeedbackSwitches

#: the longest episode (s): 36 of the thesis' 100 s episodes; an episode runs in one go, with no
#: progress to show, and its telemetry grows with it
MAX_EPISODE_S = 3600.0

HeadingGoal = Callable[[float, "np.ndarray"], float]  # (t, torso ground position) -> θ_goal (rad)


class EpisodeSettingError(InputError):
    """A refused setting; `setting` names it ("fade_s", "noise.imu_rad") so that a caller can
    report it under the name its user gave it (`named_as`)."""

    def __init__(self, setting: str, problem: str):
        super().__init__(setting, problem)  # both in args: the error pickles back from a worker
        self.setting, self.problem = setting, problem

    def __str__(self) -> str:
        return f"{self.setting} {self.problem}"


@contextmanager
def named_as(names: Mapping[str, str]) -> Iterator[None]:
    """Report a setting refused in the block under the caller's name for it (a task option, a
    command-line flag); settings `names` does not list keep theirs."""
    try:
        yield
    except EpisodeSettingError as exc:
        raise InputError(f"{names.get(exc.setting, exc.setting)} {exc.problem}") from None


def _setting(default: Any = MISSING, help: str = "", *, factory: Any = MISSING) -> Any:
    return field(default=default, default_factory=factory, metadata={"help": help})


def _every_feedback() -> FeedbackSwitches:
    from f3l_cli.sim.feedback import FeedbackSwitches

    return FeedbackSwitches()


def _number(owner: Any, name: str, rule: str, holds: Callable[[float], bool] = lambda v: True,
            setting: str | None = None) -> None:
    """Refuse `owner.name` (saying `rule`) unless it is a finite number that `holds`; keep it as a
    float, so a NumPy or integer option runs as the same episode as its float."""
    value = getattr(owner, name)
    if not (isinstance(value, numbers.Real) and math.isfinite(float(value)) and holds(float(value))):
        raise EpisodeSettingError(setting or name, f"{rule}, got {value!r}")
    object.__setattr__(owner, name, float(value))


def _integer(owner: Any, name: str, low: int, setting: str | None = None) -> None:
    value = getattr(owner, name)
    if not (isinstance(value, numbers.Integral) and int(value) >= low):
        raise EpisodeSettingError(setting or name, f"must be an integer ≥ {low}, got {value!r}")
    object.__setattr__(owner, name, int(value))


@dataclass(frozen=True)
class Noise:
    """Gaussian noise on the sensors and servo targets (standard deviations); zero = exact."""

    imu_rad: float = _setting(0.0, "Gaussian noise on the IMU heading and yaw rate (rad, rad/s; std).")
    fsr_n: float = _setting(0.0, "Gaussian noise on each foot pad reading (N, std; readings stay ≥ 0).")
    servo_rad: float = _setting(0.0, "Gaussian noise on each servo target (rad, std).")
    seed: int = _setting(0, "Seed of the sensor and actuator noise (an integer ≥ 0).")

    def __post_init__(self) -> None:
        for name in ("imu_rad", "fsr_n", "servo_rad"):
            _number(self, name, "must be a finite standard deviation ≥ 0", lambda v: v >= 0, f"noise.{name}")
        _integer(self, "seed", 0, "noise.seed")


@dataclass(frozen=True)
class EpisodeConfig:
    """One episode, checked when built: gait on flat ground, a linear fade of the slopes and
    parameters to their targets over fade_s, a hold for hold_s."""

    s_frontal: float = _setting(0.0, "Frontal slope (rad, within ±1); < 0 walks uphill.")
    s_lateral: float = _setting(0.0, "Lateral slope (rad, within ±1); < 0: ground higher on the right.")
    fade_s: float = _setting(67.0, "Seconds over which slopes and parameters fade in (≥ 0).")
    hold_s: float = _setting(33.0, "Seconds held at the targets after the fade (≥ 0).")
    duration_s: float | None = _setting(None, "Episode length (s, > 0); default fade + hold.")
    params: Mapping[str, float] = _setting(
        help="Absolute targets of controller parameters by name (sim.defaults); the others keep their "
             "defaults.", factory=dict)
    switches: FeedbackSwitches = _setting(help="The feedbacks of section 5.2 that run (all by default).",
                                          factory=_every_feedback)
    heading_goal: HeadingGoal | None = _setting(
        None, "θ_goal (rad) from the time and the torso's ground position; default straight ahead (0).")
    physics_hz: float = _setting(500.0, "Physics rate (Hz); a multiple of 125 between 125 and 2000.")
    solver_iterations: int = _setting(50, "Constraint solver iterations per physics step (≥ 1).")
    rigid_upper: bool = _setting(True, "Arms and head held rigid, only the 12 leg joints servoed (faster "
                                       "than all 20).")
    servo: ServoModel = _setting(ServoModel(), "The servos' gain and speed and torque caps.")
    noise: Noise = _setting(Noise(), "Sensor and actuator noise (none by default).")
    gui: bool = _setting(False, "Show PyBullet's window (needs a display).")
    adapt: Callable[[float, float], Mapping[str, float]] | None = _setting(
        None, "Parameter targets (absolute, by name) from the slopes the robot faces (s_frontal, s_lateral); "
              "replaces params, re-queried every ADAPT_STEPS control steps along the current heading "
              "(Fig. 5.18's pivot walk).")
    engine: str = _setting("pybullet", "Physics engine: pybullet or mujoco.")

    def __post_init__(self) -> None:
        from f3l_cli.sim.cost import physics_substeps
        from f3l_cli.sim.simulation import check_engine

        for name in ("s_frontal", "s_lateral"):
            _number(self, name, "must be a slope in radians within ±1", lambda v: abs(v) < 1.0)
        for name in ("fade_s", "hold_s"):
            _number(self, name, f"must be a finite number of seconds ≥ 0 and at most {MAX_EPISODE_S:g}",
                    lambda v: 0 <= v <= MAX_EPISODE_S)
        if self.duration_s is not None:
            _number(self, "duration_s", f"must be a finite number of seconds > 0 and at most {MAX_EPISODE_S:g} "
                    "(an episode's longest)", lambda v: 0 < v <= MAX_EPISODE_S)
        elif self.duration <= 0:
            raise EpisodeSettingError("duration_s", "must be given when fade and hold are both 0 (the episode "
                                                    "would be empty)")
        elif self.duration > MAX_EPISODE_S:
            raise EpisodeSettingError("duration_s", f"defaults to fade + hold = {self.duration:g} s, longer than "
                                                    f"an episode may be ({MAX_EPISODE_S:g} s): shorten them, "
                                                    "or give the duration")
        unknown = sorted(set(self.params) - set(DEFAULTS))
        if unknown:
            raise EpisodeSettingError("params", f"names unknown parameters {unknown}; known: {', '.join(DEFAULTS)}")
        wrong = {name: value for name, value in self.params.items()
                 if not (isinstance(value, numbers.Real) and math.isfinite(value))}
        if wrong:
            raise EpisodeSettingError("params", f"must be finite numbers, got {wrong}")
        _number(self, "physics_hz", "must be a rate in Hz")
        physics_substeps(self.physics_hz)
        _integer(self, "solver_iterations", 1)
        check_engine(self.engine)
        if self.gui and self.engine != "pybullet":
            raise EpisodeSettingError("gui", f"is PyBullet's window; {self.engine} runs headless here: record "
                                             "telemetry instead")

    @property
    def duration(self) -> float:
        return self.fade_s + self.hold_s if self.duration_s is None else self.duration_s

    def fade_fraction(self, t: float) -> float:
        """How far (0 to 1) the slopes and parameters have faded from flat and the defaults to
        their targets at t (s)."""
        return min(1.0, t / self.fade_s) if self.fade_s > 0 else 1.0


def described(setting: str) -> tuple[Any, str]:
    """The default and the description of a setting: "fade_s", or "noise.seed" inside the noise."""
    owner: type = EpisodeConfig
    *outer, name = setting.split(".")
    for part in outer:
        owner = type(_field(owner, part).default)
    spec = _field(owner, name)
    return spec.default_factory() if spec.default is MISSING else spec.default, spec.metadata["help"]


def _field(owner: type, name: str):
    return next(f for f in fields(owner) if f.name == name)
