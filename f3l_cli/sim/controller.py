"""The CPG walking controller of section 5.1.2 as a dynamical system (after Matos & Santos 2012).

Two phase oscillators in anti-phase drive perturbations f (balancing, flexion, compass,
turning) added to first-order joint dynamics `ż = −α (z − offset) + Σ f`. Because parameters
enter only through ż, an abrupt parameter change bends the joint trajectories instead of making
them jump. Angles in degrees (Appendix A), phases in radians, controller (anatomical) angles in
the right leg's convention: `joint_map` turns them into servo angles.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import TypeVar

import numpy as np

from f3l_cli.sim.defaults import A_TURN_LIMIT
from f3l_cli.sim.joint_map import LEG_JOINTS, LEGS, ROLL_FEEDBACK_SIGN, TURN_SIGN

HYAW, HROLL, HPITCH, KPITCH, APITCH, AROLL = range(len(LEG_JOINTS))
_LEGS = [(f"C_{leg}_hPitch", f"C_{leg}_kPitch", TURN_SIGN[leg], ROLL_FEEDBACK_SIGN[leg]) for leg in LEGS]


Angle = TypeVar("Angle", float, np.ndarray)


def wrap(angle: Angle) -> Angle:
    """An angle wrapped to (−π, π] (or each of an array's, as `batch_controller` wraps them)."""
    return math.pi - (math.pi - angle) % (2 * math.pi)


def offset_rows(params: Mapping[str, float]) -> list[list[float]]:
    """The joint offsets each leg relaxes toward, [leg][joint] (the C terms bend each leg on its own)."""
    rows = []
    for c_hip, c_knee, _, _ in _LEGS:
        c_h, c_k = params[c_hip], params[c_knee]
        rows.append([params["O_hYaw"], params["O_hRoll"], params["O_hPitch"] + c_h,
                     params["O_kPitch"] + c_k, params["O_aPitch"] + c_h + c_k, params["O_aRoll"]])
    return rows


def offsets(params: Mapping[str, float]) -> np.ndarray:
    """`offset_rows` as a (2, 6) array."""
    return np.array(offset_rows(params))


def motions(phase: Sequence[float], params: Mapping[str, float], a_turn: float) -> list[list[float]]:
    """Σ f for each leg and joint (deg/s), [leg][joint], given the oscillator phases (left, right)."""
    w, sigma = params["omega"], params["sigma"]
    # Balancing: the amplitude follows which leg is in its swing half (|φ_left| > π/2: right swings).
    a_bal = params["A_balancingLeft"] if abs(phase[0]) > math.pi / 2 else params["A_balancingRight"]
    a_hip, a_knee, a_compass = params["A_flexHip"], params["A_flexKnee"], params["A_compass"]
    f = []
    for phi, (_, _, turn_sign, _) in zip(phase, _LEGS):
        f_hroll = -a_bal * w * math.sin(phi)
        bump = w * phi / sigma**2 * math.exp(-phi**2 / (2 * sigma**2))  # d/dt of −exp(−φ²/2σ²)
        f_flex_h = a_hip * bump          # hip flexes (−) around the swing peak
        f_flex_k = -a_knee * bump        # knee flexes (+)
        f_comp_h = -a_compass * w * math.sin(phi + math.pi / 2)  # swing leg forward
        # [hYaw, hRoll, hPitch, kPitch, aPitch, aRoll]; the ankle undoes hip and knee pitch so the
        # sole stays parallel to the torso's ground
        f.append([turn_sign * a_turn * w * math.cos(phi), f_hroll, f_flex_h + f_comp_h, f_flex_k,
                  f_flex_h + f_flex_k + f_comp_h, -f_hroll])
    return f


class CpgController:
    """Oscillator phases, joint angles z and the turning amplitude, advanced by `step`.

    The state is plain Python floats: the step runs on a dozen numbers, where small NumPy
    arrays cost more in overhead than in arithmetic (the results are the same to the bit).
    """

    def __init__(self, params: Mapping[str, float], phase=(-math.pi / 2, math.pi / 2)):
        self._phase = [wrap(float(x)) for x in phase]
        self.rows = [tuple(row) for row in offset_rows(params)]
        self.a_turn = float(params["A_turn"])

    @property
    def phase(self) -> np.ndarray:
        """(left, right) oscillator phases (rad)."""
        return np.array(self._phase)

    @property
    def z(self) -> np.ndarray:
        """(2, 6) joint angles (deg), [leg][joint]."""
        return np.array(self.rows)

    def step(self, dt: float, params: Mapping[str, float], *, f_pitch: float = 0.0,
             f_roll: float = 0.0, a_turn_rate: float | None = None,
             amplitude: float = 1.0) -> list[tuple[float, ...]]:
        """Advance by dt seconds (explicit Euler) and return the new z, [leg][joint] in degrees.

        f_pitch / f_roll are the ankle feedbacks (deg/s); a_turn_rate, when given, is the
        direction feedback's Ȧ_turn, otherwise A_turn follows `params`. amplitude (0..1)
        scales the motions, so that a gait can start from standing still.
        """
        phi_l, phi_r = self._phase
        k, w, alpha = params["k"], params["omega"], params["alpha"]
        # Anti-phase coupling: sin(φ_o − φ_i − π) pulls φ_i − φ_o toward π.
        dphase = (w + k * math.sin(phi_r - phi_l - math.pi), w + k * math.sin(phi_l - phi_r - math.pi))
        rows = []
        for z, off, fl, (_, _, _, roll_sign) in zip(self.rows, offset_rows(params),
                                                    motions(self._phase, params, self.a_turn), _LEGS):
            dz = [-alpha * (zj - oj) + amplitude * fj for zj, oj, fj in zip(z, off, fl)]
            dz[APITCH] += f_pitch
            dz[AROLL] += f_roll * roll_sign
            rows.append(tuple([zj + dt * dj for zj, dj in zip(z, dz)]))
        self.rows = rows
        self._phase = [wrap(phi_l + dt * dphase[0]), wrap(phi_r + dt * dphase[1])]
        if a_turn_rate is None:
            self.a_turn = float(params["A_turn"])
        else:
            self.a_turn = min(max(self.a_turn + dt * a_turn_rate, -A_TURN_LIMIT), A_TURN_LIMIT)
        return rows
