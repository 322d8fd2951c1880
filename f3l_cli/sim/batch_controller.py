"""The CPG controller of `controller` for a batch of robots: its state an array over them.

Each robot's step is `CpgController.step`'s, operation for operation in the same order, so that
a robot's joint angles come out the same to the bit alone or in a batch of any size (tests pin
it); exp and powers go through `libm`. Parameters are floats or arrays over the robots, as
`walker.blend` makes them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from f3l_cli.sim.controller import APITCH, AROLL, CpgController, offset_rows, wrap
from f3l_cli.sim.defaults import A_TURN_LIMIT, DEFAULTS
from f3l_cli.sim.joint_map import LEGS, ROLL_FEEDBACK_SIGN, TURN_SIGN
from f3l_cli.sim.libm import elementwise

_TURN = np.array([TURN_SIGN[leg] for leg in LEGS])  # per leg (left, right)
_ROLL = np.array([ROLL_FEEDBACK_SIGN[leg] for leg in LEGS])


def _column(value) -> np.ndarray:
    """A parameter (a float, or one per robot) against (robot, leg) arrays."""
    return np.reshape(value, (-1, 1))


def motions(phase: np.ndarray, params: Mapping, a_turn: np.ndarray) -> np.ndarray:
    """`controller.motions` for each robot: Σ f (deg/s), [robot][leg][joint], from the phases
    [robot][left, right] and each robot's A_turn."""
    w, sigma2 = _column(params["omega"]), _column(elementwise(math.pow, params["sigma"], 2.0))
    a_bal = _column(np.where(np.abs(phase[:, 0]) > math.pi / 2, params["A_balancingLeft"],
                             params["A_balancingRight"]))
    f_hroll = -a_bal * w * np.sin(phase)
    bump = w * phase / sigma2 * elementwise(math.exp, -elementwise(math.pow, phase, 2.0) / (2 * sigma2))
    f_flex_h = _column(params["A_flexHip"]) * bump
    f_flex_k = -_column(params["A_flexKnee"]) * bump
    f_comp_h = -_column(params["A_compass"]) * w * np.sin(phase + math.pi / 2)
    f_yaw = _TURN * a_turn[:, None] * w * np.cos(phase)
    return np.stack([f_yaw, f_hroll, f_flex_h + f_comp_h, f_flex_k, f_flex_h + f_flex_k + f_comp_h, -f_hroll],
                    axis=2)


def offsets(params: Mapping, n: int) -> np.ndarray:
    """`controller.offset_rows` for each of n robots, [robot][leg][joint]."""
    rows = offset_rows(params)
    return np.moveaxis(np.array([[np.broadcast_to(v, (n,)) for v in row] for row in rows]), 2, 0)


class CpgBatch:
    """The phases [robot][left, right], joint angles z [robot][leg][joint] (deg) and A_turn of n
    robots, each started as `CpgController(DEFAULTS)` (the walker's start)."""

    def __init__(self, n: int):
        start = CpgController(DEFAULTS)
        self.phase = np.tile(start.phase, (n, 1))
        self.z = np.tile(start.z, (n, 1, 1))
        self.a_turn = np.full(n, start.a_turn)

    def keep(self, rows: np.ndarray) -> None:
        """Only the robots `rows` (a mask or indices) go on."""
        self.phase, self.z, self.a_turn = self.phase[rows], self.z[rows], self.a_turn[rows]

    def step(self, dt: float, params: Mapping, offsets: np.ndarray, *, f_pitch: np.ndarray, f_roll: np.ndarray,
             a_turn_rate: np.ndarray, steered: np.ndarray, amplitude: float) -> np.ndarray:
        """`CpgController.step` for every robot; the new z. offsets: `offsets(params)`; f_pitch,
        f_roll: the ankle feedbacks (0 where off); a_turn_rate: the direction feedback's Ȧ_turn
        where `steered`, elsewhere A_turn follows `params`."""
        phi_l, phi_r = self.phase[:, 0], self.phase[:, 1]
        k, w = params["k"], params["omega"]
        dphase = np.stack([w + k * np.sin(phi_r - phi_l - math.pi), w + k * np.sin(phi_l - phi_r - math.pi)], axis=1)
        alpha = np.reshape(params["alpha"], (-1, 1, 1))
        dz = -alpha * (self.z - offsets) + amplitude * motions(self.phase, params, self.a_turn)
        dz[:, :, APITCH] += f_pitch[:, None]
        dz[:, :, AROLL] += f_roll[:, None] * _ROLL
        self.z = self.z + dt * dz
        self.phase = wrap(self.phase + dt * dphase)
        steering = np.minimum(np.maximum(self.a_turn + dt * a_turn_rate, -A_TURN_LIMIT), A_TURN_LIMIT)
        self.a_turn = np.where(steered, steering, params["A_turn"])
        return self.z
