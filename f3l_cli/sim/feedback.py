"""The feedback mechanisms of section 5.2: ankle pitch, ankle roll and direction corrections.

Pad readings are `PadForces` in newtons; the η gains (defaults.RETUNES) carry the scale from
the thesis' sensor units.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PadForces:
    """Normal force on each pad, indexed [leg (left, right)][side (left, right)][front, back]."""

    values: np.ndarray  # shape (2, 2, 2)

    # Plain floats (cheaper than NumPy at this size).
    def front_minus_back(self) -> float:
        return front_minus_back(self.values.tolist())

    def left_minus_right(self) -> float:
        return left_minus_right(self.values.tolist())


# Summed in the order NumPy sums these slices, over nested lists of floats or over arrays whose
# leading axes are [leg][side][fore] (a batch of robots on a trailing axis: the same sums, elementwise).
def front_minus_back(pads):
    """Σ front − Σ back pad forces (N)."""
    left, right = pads[0], pads[1]  # each [side][front, back]
    return ((((left[0][0] + left[1][0]) + right[0][0]) + right[1][0])
            - (((left[0][1] + left[1][1]) + right[0][1]) + right[1][1]))


def left_minus_right(pads):
    """Σ left − Σ right side pad forces (N)."""
    left, right = pads[0], pads[1]
    return ((((left[0][0] + left[0][1]) + right[0][0]) + right[0][1])
            - (((left[1][0] + left[1][1]) + right[1][0]) + right[1][1]))


@dataclass(frozen=True)
class FeedbackSwitches:
    """Which corrections run; Fig. 5.13 compares ankle feedback off/on, Fig. 5.14 direction."""

    ankle_pitch: bool = True
    ankle_roll: bool = True
    direction: bool = True


def ankle_pitch(pads: PadForces, params: Mapping[str, float]) -> float:
    """F_pitch (deg/s, added to both ankles' ż_aPitch): front-loaded soles turn their toes up."""
    return params["eta_pitch"] * pads.front_minus_back()


def ankle_roll(pads: PadForces, params: Mapping[str, float]) -> float:
    """F_roll (deg/s, added to ż_aRoll): the more loaded side edge of each sole rises."""
    return params["eta_roll"] * pads.left_minus_right()


def direction(heading: float, heading_rate: float, goal: float,
              params: Mapping[str, float]) -> float:
    """Ȧ_turn = η_α (η_β (θ_goal − θ) − θ̇), θ in radians (degrees were unstable on slopes)."""
    return turn_rate(math.remainder(goal - heading, 2 * math.pi), heading_rate, params)


def turn_rate(error, heading_rate, params: Mapping[str, float]):
    """`direction`'s Ȧ_turn from the heading error θ_goal − θ wrapped to [−π, π] (floats or arrays)."""
    return params["eta_alpha_direction"] * (params["eta_beta_direction"] * error - heading_rate)
