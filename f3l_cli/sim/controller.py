"""The CPG walking controller of section 5.1.2 as a dynamical system (after Matos & Santos 2012).

Two phase oscillators in anti-phase drive perturbations f (balancing, flexion, compass,
turning) added to first-order joint dynamics `ż = −α (z − offset) + Σ f`. Because parameters
enter only through ż, an abrupt parameter change bends the joint trajectories instead of making
them jump. Angles in degrees (Appendix A), phases in radians, controller (anatomical) angles in
the right leg's convention: `joint_map` turns them into servo angles.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from f3l_cli.sim.defaults import A_TURN_LIMIT
from f3l_cli.sim.joint_map import LEG_JOINTS, LEGS, ROLL_FEEDBACK_SIGN, TURN_SIGN

HYAW, HROLL, HPITCH, KPITCH, APITCH, AROLL = range(len(LEG_JOINTS))


def wrap(angle):
    """Angles wrapped to (−π, π]."""
    return np.pi - np.mod(np.pi - np.asarray(angle, float), 2 * np.pi)


def offsets(params: Mapping[str, float]) -> np.ndarray:
    """The (2, 6) joint offsets each leg relaxes toward (the C terms bend each leg on its own)."""
    out = np.empty((len(LEGS), len(LEG_JOINTS)))
    for li, leg in enumerate(LEGS):
        c_h, c_k = params[f"C_{leg}_hPitch"], params[f"C_{leg}_kPitch"]
        out[li] = (params["O_hYaw"], params["O_hRoll"], params["O_hPitch"] + c_h,
                   params["O_kPitch"] + c_k, params["O_aPitch"] + c_h + c_k, params["O_aRoll"])
    return out


def motions(phase: np.ndarray, params: Mapping[str, float], a_turn: float) -> np.ndarray:
    """Σ f for each leg and joint (deg/s), given the oscillator phases (left, right)."""
    w, sigma = params["omega"], params["sigma"]
    # Balancing: the amplitude follows which leg is in its swing half (|φ_left| > π/2: right swings).
    a_bal = params["A_balancingLeft"] if abs(phase[0]) > math.pi / 2 else params["A_balancingRight"]
    f = np.zeros((len(LEGS), len(LEG_JOINTS)))
    for li, leg in enumerate(LEGS):
        phi = phase[li]
        f_hroll = -a_bal * w * math.sin(phi)
        bump = w * phi / sigma**2 * math.exp(-phi**2 / (2 * sigma**2))  # d/dt of −exp(−φ²/2σ²)
        f_flex_h = params["A_flexHip"] * bump          # hip flexes (−) around the swing peak
        f_flex_k = -params["A_flexKnee"] * bump        # knee flexes (+)
        f_comp_h = -params["A_compass"] * w * math.sin(phi + math.pi / 2)  # swing leg forward
        f[li, HROLL] = f_hroll
        f[li, AROLL] = -f_hroll
        f[li, HPITCH] = f_flex_h + f_comp_h
        f[li, KPITCH] = f_flex_k
        # The ankle undoes hip and knee pitch so the sole stays parallel to the torso's ground.
        f[li, APITCH] = f_flex_h + f_flex_k + f_comp_h
        f[li, HYAW] = TURN_SIGN[leg] * a_turn * w * math.cos(phi)
    return f


class CpgController:
    """Oscillator phases, joint angles z and the turning amplitude, advanced by `step`."""

    def __init__(self, params: Mapping[str, float], phase=(-math.pi / 2, math.pi / 2)):
        self.phase = wrap(np.array(phase, float))
        self.z = offsets(params)
        self.a_turn = float(params["A_turn"])

    def step(self, dt: float, params: Mapping[str, float], *, f_pitch: float = 0.0,
             f_roll: float = 0.0, a_turn_rate: float | None = None,
             amplitude: float = 1.0) -> np.ndarray:
        """Advance by dt seconds (explicit Euler) and return the new z (2, 6), in degrees.

        f_pitch / f_roll are the ankle feedbacks (deg/s); a_turn_rate, when given, is the
        direction feedback's Ȧ_turn, otherwise A_turn follows `params`. amplitude (0..1)
        scales the motions, so that a gait can start from standing still.
        """
        phi_l, phi_r = self.phase
        k, w = params["k"], params["omega"]
        # Anti-phase coupling: sin(φ_o − φ_i − π) pulls φ_i − φ_o toward π.
        dphase = np.array([w + k * math.sin(phi_r - phi_l - math.pi),
                           w + k * math.sin(phi_l - phi_r - math.pi)])
        dz = -params["alpha"] * (self.z - offsets(params)) + amplitude * motions(self.phase, params, self.a_turn)
        dz[:, APITCH] += f_pitch
        dz[:, AROLL] += f_roll * np.array([ROLL_FEEDBACK_SIGN[leg] for leg in LEGS])
        self.z = self.z + dt * dz
        self.phase = wrap(self.phase + dt * dphase)
        if a_turn_rate is None:
            self.a_turn = float(params["A_turn"])
        else:
            self.a_turn = float(np.clip(self.a_turn + dt * a_turn_rate, -A_TURN_LIMIT, A_TURN_LIMIT))
        return self.z.copy()
