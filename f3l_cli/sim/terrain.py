"""Slopes of section 5.3.1 as a tilted gravity vector over a flat, infinite ground plane.

The intended walking direction d is world +x, so r = R(−90°) d = −y (the robot's right).
`s_frontal = −arctan(∇_d f)`: uphill along d gives s_frontal < 0; `s_lateral = −arctan(∇_r f)`:
ground higher on the right gives s_lateral < 0. Standing on the plane f in a gravity field g is
the same as standing on flat ground with gravity rotated into the plane's frame; we keep the
ground flat (z = 0, no collision mesh to tilt) and rotate gravity.
"""

from __future__ import annotations

import math

import numpy as np

GRAVITY = 9.81


def gravity(s_frontal: float, s_lateral: float) -> np.ndarray:
    """Gravity (m/s²) in the ground's frame for the slopes (rad): it pulls downhill along the plane."""
    for name, value in (("s_frontal", s_frontal), ("s_lateral", s_lateral)):
        if not math.isfinite(value) or abs(value) >= math.pi / 2:
            raise ValueError(f"{name} must be a finite slope in (−π/2, π/2) rad, got {value}")
    # The plane f has gradient (−tan s_f, tan s_l) in world (x, y); its normal and downhill
    # direction give gravity (−∇f, −1)/‖·‖ · g in a frame that lies on the plane.
    v = np.array([math.tan(s_frontal), -math.tan(s_lateral), -1.0])
    return GRAVITY * v / np.linalg.norm(v)
