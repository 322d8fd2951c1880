"""The walker of `walker` for a batch of robots: from one control step's readings of n robots to
their servo velocity commands, as arrays over the robots.

Each robot keeps its own episode settings (parameter targets, feedback switches, servo model,
noise) and its own noise generator, `default_rng(noise.seed)`, drawn in `Walker.control`'s order,
so that a robot's commands do not depend on the batch it runs in; every operation is the single
walker's, in its order (`batch_controller`, `libm`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from f3l_cli.sim import feedback
from f3l_cli.sim.batch_controller import CpgBatch, offsets
from f3l_cli.sim.cost import CONTROL_DT
from f3l_cli.sim.defaults import DEFAULTS
from f3l_cli.sim.episode_config import EpisodeConfig
from f3l_cli.sim.joint_map import LEGS, SERVO_JOINT, SIGN
from f3l_cli.sim.libm import elementwise
from f3l_cli.sim.readings import SensedBatch
from f3l_cli.sim.walker import ADAPT_STEPS, Walker, blend, faced_slopes, start_amplitude

NOISE_BLOCK = 125  # control steps (1 s) of noise drawn ahead at a time, per robot
_SIGN = np.array([SIGN[leg] for leg in LEGS])  # [leg][joint], controller to servo angles


class NoiseBatch:
    """Each robot's sensor and actuator noise from its own `default_rng(noise.seed)`, drawn
    NOISE_BLOCK steps ahead: per step, as `Walker.control` draws them, 8 pad readings (if fsr_n),
    the heading and its rate (if imu_rad), one per joint (if servo_rad). ``rng.normal(0, s)`` is
    ``s`` times the generator's next standard normal, so a block drawn at once is the same stream."""

    def __init__(self, noises: Sequence, n_joints: int):
        kinds = [("fsr_n", 8), ("imu_rad", 2), ("servo_rad", n_joints)]
        self._slices, start = {}, 0
        for name, width in kinds:
            self._slices[name] = slice(start, start + width)
            start += width
        self.on = {name: np.array([getattr(nz, name) > 0 for nz in noises]) for name, _ in kinds}
        self._scale = np.array([np.concatenate([np.full(width, getattr(nz, name)) for name, width in kinds])
                                for nz in noises])
        self._columns = [[i for name, s in self._slices.items() if getattr(nz, name) for i in range(s.start, s.stop)]
                         for nz in noises]  # the values each robot's generator draws, in its order
        self._rngs = [np.random.default_rng(nz.seed) for nz in noises]
        self._block = np.zeros((len(noises), NOISE_BLOCK, start))
        self._next = NOISE_BLOCK

    def keep(self, rows: np.ndarray) -> None:
        """Only the robots `rows` (a mask) go on."""
        self.on = {name: on[rows] for name, on in self.on.items()}
        self._scale, self._block = self._scale[rows], self._block[rows]
        self._columns = [c for c, kept in zip(self._columns, rows) if kept]
        self._rngs = [r for r, kept in zip(self._rngs, rows) if kept]

    def draw(self) -> dict[str, np.ndarray]:
        """This step's noise by kind, [robot][value] (zero for a robot without that noise; none
        when no robot has any)."""
        if not any(self._columns):
            return {}
        if self._next == NOISE_BLOCK:
            for row, (rng, columns) in enumerate(zip(self._rngs, self._columns)):
                if len(columns):
                    self._block[row][:, columns] = rng.standard_normal((NOISE_BLOCK, len(columns)))
            self._next = 0
        noise = self._scale * self._block[:, self._next]
        self._next += 1
        return {name: noise[:, s] for name, s in self._slices.items()}


class WalkerBatch:
    """The controller side of n episodes (`configs`) in lockstep, for robots with the given
    servoed joints; `keep` drops the robots whose episodes are over."""

    def __init__(self, configs: Sequence[EpisodeConfig], joint_names: Sequence[str],
                 joint_limits: Mapping[str, tuple[float, float]]):
        self.configs = list(configs)
        single = Walker(self.configs[0], joint_names, joint_limits)
        self.posture = single.posture  # every robot starts as the single walker does
        self._target = np.tile([self.posture[n] for n in joint_names], (len(self.configs), 1))
        self._lower = np.array([joint_limits[n][0] for n in joint_names])
        self._upper = np.array([joint_limits[n][1] for n in joint_names])
        self._leg_slots = [list(joint_names).index(j) for leg in LEGS for j in SERVO_JOINT[leg]]
        self.controller = CpgBatch(len(self.configs))
        self._noise = NoiseBatch([c.noise for c in self.configs], len(joint_names))
        names = sorted({name for c in self.configs for name in c.params})
        self._targets = {name: np.array([c.params.get(name, DEFAULTS[name]) for c in self.configs]) for name in names}
        self._steps = 0
        self._blended: tuple[np.ndarray, dict, np.ndarray] | None = None  # (fractions, params, offsets)
        self._per_robot_settings()

    def _per_robot_settings(self) -> None:
        c = self.configs
        self._switches = {s: np.array([getattr(x.switches, s) for x in c]) for s in ("ankle_pitch", "ankle_roll",
                                                                                      "direction")}
        self._p_gain = np.array([[x.servo.p_gain] for x in c])
        self._max_velocity = np.array([[x.servo.max_velocity] for x in c])

    @property
    def a_turn(self) -> np.ndarray:
        return self.controller.a_turn

    def keep(self, rows: np.ndarray) -> None:
        """Only the robots `rows` (a mask) go on."""
        self.configs = [c for c, kept in zip(self.configs, rows) if kept]
        self.controller.keep(rows)
        self._noise.keep(rows)
        self._target = self._target[rows]
        self._targets = {name: t[rows] for name, t in self._targets.items()}
        self._blended = None
        self._per_robot_settings()

    def _adapt(self, heading: np.ndarray) -> None:
        """The adapting robots' targets from the slopes they face (`Walker.control`'s query)."""
        for row, (c, h) in enumerate(zip(self.configs, heading.tolist())):
            if c.adapt is None:
                continue
            targets = {n: v for n, v in c.adapt(*faced_slopes(c.s_frontal, c.s_lateral, h)).items() if n in DEFAULTS}
            for name in targets.keys() - self._targets.keys():
                self._targets[name] = np.full(len(self.configs), DEFAULTS[name])
            for name, values in self._targets.items():
                values[row] = targets.get(name, DEFAULTS[name])
            self._blended = None

    def control(self, t: float, fractions: np.ndarray, sensed: SensedBatch, goals: np.ndarray) -> np.ndarray:
        """Servo velocity commands (rad/s), [robot][joint], for the step starting at t, each robot
        with its fade at `fractions` and its heading goal `goals` (rad)."""
        if self._steps % ADAPT_STEPS == 0 and any(c.adapt is not None for c in self.configs):
            self._adapt(sensed.heading)
        self._steps += 1
        cached = self._blended
        if cached is not None and np.array_equal(cached[0], fractions):
            params, offs = cached[1], cached[2]  # held: the same parameters as the step before
        else:
            params = blend(self._targets, fractions)
            offs = offsets(params, len(self.configs))
            self._blended = (fractions, params, offs)
        noise, on = self._noise.draw(), self._noise.on
        pads = sensed.pads
        if on["fsr_n"].any():
            noisy = np.maximum(pads + noise["fsr_n"].reshape(pads.shape), 0)
            pads = np.where(on["fsr_n"][:, None, None, None], noisy, pads)
        heading, rate = sensed.heading, sensed.heading_rate
        if on["imu_rad"].any():
            heading = np.where(on["imu_rad"], heading + noise["imu_rad"][:, 0], heading)
            rate = np.where(on["imu_rad"], rate + noise["imu_rad"][:, 1], rate)
        sw, zero, by_pad = self._switches, np.zeros(len(self.configs)), np.moveaxis(pads, 0, -1)
        error = elementwise(math.remainder, goals - heading, 2 * math.pi)
        z = self.controller.step(  # the ankle feedbacks of `feedback.ankle_pitch` and `ankle_roll`
            CONTROL_DT, params, offs,
            f_pitch=np.where(sw["ankle_pitch"], params["eta_pitch"] * feedback.front_minus_back(by_pad), zero),
            f_roll=np.where(sw["ankle_roll"], params["eta_roll"] * feedback.left_minus_right(by_pad), zero),
            a_turn_rate=feedback.turn_rate(error, rate, params), steered=sw["direction"], amplitude=start_amplitude(t))
        target = self._target
        target[:, self._leg_slots] = (_SIGN * np.radians(z)).reshape(len(z), -1)
        command = target
        if on["servo_rad"].any():
            command = np.where(on["servo_rad"][:, None], target + noise["servo_rad"], target)
        return self._velocities(command, sensed.joint_angles)

    def _velocities(self, target: np.ndarray, angle: np.ndarray) -> np.ndarray:
        """`ServoModel.velocities` for each robot's servo model."""
        held = np.minimum(np.maximum(target, self._lower), self._upper)
        u = self._p_gain * (held - angle)
        return np.minimum(np.maximum(u, -self._max_velocity), self._max_velocity)
