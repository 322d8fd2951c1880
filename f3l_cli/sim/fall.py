"""Fall detection: the torso is too low above the ground, or too tilted from the slope's normal.

With tilted gravity the ground is the plane z = 0, so "relative to the slope" is relative to
the world frame. Walking, the torso origin is ~0.30 m up and tilts < 0.3 rad; a robot lying
down has it below 0.12 m; kneeling or sitting it crosses 0.18 m or 1.0 rad (57°).
"""

from __future__ import annotations

MIN_TORSO_HEIGHT = 0.18  # m, torso origin (shoulder-axis midpoint) above the ground plane
MAX_TORSO_TILT = 1.0     # rad, angle between the torso's z axis and the ground normal


def has_fallen(torso_height: float, torso_tilt: float) -> bool:
    """True once the torso is below MIN_TORSO_HEIGHT or tilted beyond MAX_TORSO_TILT."""
    return torso_height < MIN_TORSO_HEIGHT or torso_tilt > MAX_TORSO_TILT
