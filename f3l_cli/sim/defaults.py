"""The controller's parameters: Appendix A's values, and every change PyBullet needed, in one place.

Angles are in degrees and rates in 1/s, as in Appendix A. `APPENDIX_A` is the thesis' table
verbatim; `RETUNES` lists each deviation with its reason; `DEFAULTS` is what the simulation
uses. The 12 learned parameters of section 5.3.1 are `GAIT_PARAMETERS`, in the thesis' order.
"""

from __future__ import annotations

import math
from types import MappingProxyType

APPENDIX_A = MappingProxyType({
    "omega": math.pi / 0.64,   # oscillator rate (rad/s): a 1.28 s gait cycle
    "k": 7.0,                  # anti-phase coupling strength
    "alpha": 1.0,              # relaxation toward the offsets (1/s)
    "sigma": math.pi / 6,      # width of the flexion bump (rad of phase)
    "A_balancingLeft": 14.0,
    "A_balancingRight": 14.0,
    "A_flexHip": 15.0,
    "A_flexKnee": 30.0,
    "A_turn": 0.0,
    "A_compass": 11.0,
    "O_hRoll": 0.0,
    "O_aRoll": 0.0,
    "O_hYaw": 0.0,
    "O_hPitch": -25.0,
    "O_kPitch": 40.0,
    "O_aPitch": 20.0,
    "C_left_hPitch": 0.0,
    "C_left_kPitch": 0.0,
    "C_right_hPitch": 0.0,
    "C_right_kPitch": 0.0,
    "eta_pitch": 0.0025,
    "eta_roll": 0.005,
    "eta_alpha_direction": 4.0,
    "eta_beta_direction": 0.1,
})

# name -> (value used in PyBullet, short reason); the measurements behind each are in the comment.
RETUNES: MappingProxyType = MappingProxyType({
    # Our pads read newtons; Appendix A's η are per Webots sensor unit. Scaled per newton
    # (benchmarks/research/darwin_retune_eta.py, five slopes, 20 s fade + 10 s hold): ×1 and ×10 change
    # the costs by < 0.1; ×102 (grams-force) falls on 0.04 rad uphill at 15 s, pushing the already
    # back-loaded stance (−8.6 N front−back without feedback) further back (−14.4 N); ×30 never
    # fell and lowered the lateral-slope costs (2.45, 2.35 against 2.67, 2.42 without).
    "eta_pitch": (0.0025 * 30, "Appendix A's η_pitch × 30 per newton of pad force"),
    "eta_roll": (0.005 * 30, "Appendix A's η_roll × 30 per newton of pad force"),
})

DEFAULTS = MappingProxyType({**APPENDIX_A, **{name: value for name, (value, _) in RETUNES.items()}})

# Section 5.3.1: the parameters the learning adapts to the slope, in the thesis' order.
GAIT_PARAMETERS = (
    "O_hPitch", "O_kPitch", "O_aPitch", "A_flexHip", "A_flexKnee",
    "C_left_hPitch", "C_left_kPitch", "C_right_hPitch", "C_right_kPitch",
    "O_aRoll", "A_balancingLeft", "A_balancingRight",
)

# Beyond Appendix A: the direction feedback's A_turn is clamped to this many degrees, which
# prevents wind-up while the robot cannot turn (feasibility trial, darwin.md).
A_TURN_LIMIT = 10.0
