"""The walker: from one control step's sensor readings to servo velocity commands.

Pure (no physics engine): the parameters' blend at the episode's fade, sensor and actuator noise,
the feedbacks of section 5.2, the CPG controller and the Webots-like servo. The episode loop feeds
it `Sensed` records and hands its commands to the simulation facade.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from f3l_cli.sim import feedback
from f3l_cli.sim.controller import CpgController
from f3l_cli.sim.cost import CONTROL_DT
from f3l_cli.sim.defaults import DEFAULTS
from f3l_cli.sim.episode_config import EpisodeConfig
from f3l_cli.sim.feedback import PadForces
from f3l_cli.sim.joint_map import servo_targets
from f3l_cli.sim.readings import Sensed

START_S = 2.0  # the motions' amplitude ramps from 0 to 1 over the gait's first seconds
ADAPT_STEPS = 15  # control steps (0.12 s) between queries of an adapting policy
UPPER_BODY_POSTURE = {  # radians, servo convention (robots/darwin_op_facts.yaml)
    "r_shoulder_pitch": -0.8438, "l_shoulder_pitch": 0.7210, "r_shoulder_roll": -0.3119,
    "l_shoulder_roll": 0.3068, "r_elbow": 0.5114, "l_elbow": -0.5165,
    "head_pan": 0.0, "head_tilt": 0.1728,
}


def blend(targets: Mapping[str, float | np.ndarray], fraction: float | np.ndarray) -> dict[str, Any]:
    """Every controller parameter `fraction` of the way from its default to its target (names
    that are not controller parameters are ignored); targets and fraction may be arrays over a
    batch's robots (`batch_walker`), each robot's then blended as one robot's."""
    params = dict(DEFAULTS)
    for name, target in targets.items():
        if name in params:
            base = DEFAULTS[name]
            params[name] = base + fraction * (target - base)
    return params


def start_amplitude(t: float) -> float:
    """The motions' amplitude (0 to 1) at t (s) while the gait starts from standing still."""
    return min(1.0, t / START_S) if START_S > 0 else 1.0


def faced_slopes(s_frontal: float, s_lateral: float, heading: float) -> tuple[float, float]:
    """The (s_frontal, s_lateral) a robot heading `heading` (rad) meets on the plane whose slopes
    are (s_frontal, s_lateral) along the world's +x (section 5.3.1: d the facing direction,
    r = R(−90°) d)."""
    grad = np.array([-math.tan(s_frontal), math.tan(s_lateral)])  # ∇f in world x, y
    d = np.array([math.cos(heading), math.sin(heading)])
    r = np.array([math.sin(heading), -math.cos(heading)])
    return -math.atan(float(grad @ d)), -math.atan(float(grad @ r))


class Walker:
    """The controller side of one episode, for a robot with the given servoed joints."""

    def __init__(self, config: EpisodeConfig, joint_names: Sequence[str],
                 joint_limits: Mapping[str, tuple[float, float]]):
        self.config = config
        self.controller = CpgController(DEFAULTS)
        legs = servo_targets(self.controller.rows)
        #: the starting posture: the upper body's, and the legs at the controller's offsets
        self.posture = {**{n: a for n, a in UPPER_BODY_POSTURE.items() if n in joint_names}, **legs}
        self._target = [self.posture[n] for n in joint_names]
        self._lower = [joint_limits[n][0] for n in joint_names]
        self._upper = [joint_limits[n][1] for n in joint_names]
        self._leg_slots = [list(joint_names).index(n) for n in legs]
        self._rng = np.random.default_rng(config.noise.seed)
        self._targets = dict(config.params)
        self._steps = 0
        self._blended: tuple[float, dict, dict] | None = None  # (fraction, targets, params)

    @property
    def a_turn(self) -> float:
        return self.controller.a_turn

    def control(self, t: float, fraction: float, sensed: Sensed, goal: float) -> list[float]:
        """Servo velocity commands (rad/s) for the step starting at t, with the fade at `fraction`
        and the heading goal `goal` (rad)."""
        c = self.config
        if c.adapt is not None and self._steps % ADAPT_STEPS == 0:
            self._targets = dict(c.adapt(*faced_slopes(c.s_frontal, c.s_lateral, sensed.imu.heading)))
        self._steps += 1
        cached = self._blended
        if cached is not None and cached[0] == fraction and cached[1] is self._targets:
            params = cached[2]  # held (fraction 1): the same parameters as the step before
        else:
            params = blend(self._targets, fraction)
            self._blended = (fraction, self._targets, params)
        noise, rng = c.noise, self._rng
        pads = sensed.pads
        if noise.fsr_n:
            pads = PadForces(np.maximum(pads.values + rng.normal(0, noise.fsr_n, (2, 2, 2)), 0))
        heading, rate = sensed.imu.heading, sensed.imu.heading_rate
        if noise.imu_rad:
            heading += rng.normal(0, noise.imu_rad)
            rate += rng.normal(0, noise.imu_rad)
        sw = c.switches
        z = self.controller.step(
            CONTROL_DT, params,
            f_pitch=feedback.ankle_pitch(pads, params) if sw.ankle_pitch else 0.0,
            f_roll=feedback.ankle_roll(pads, params) if sw.ankle_roll else 0.0,
            a_turn_rate=feedback.direction(heading, rate, goal, params) if sw.direction else None,
            amplitude=start_amplitude(t))
        target = self._target
        for slot, angle in zip(self._leg_slots, servo_targets(z).values()):
            target[slot] = angle
        command = target
        if noise.servo_rad:
            command = [a + e for a, e in zip(target, rng.normal(0, noise.servo_rad, len(target)).tolist())]
        return c.servo.velocities(command, sensed.joint_angles.tolist(), self._lower, self._upper)
