"""A synthetic task shaped like the robot's slope-walking problem, for exercising structures in
milliseconds.

Definition (fixed before any structure was compared on it; do not tune it for a structure):

- states ``s_frontal``, ``s_lateral`` in [-0.2, 0.2] rad; u = s_frontal / 0.2, v = s_lateral / 0.2;
- the 12 parameters of section 5.3.1 as offsets (defaults 0), in degree-like units;
- the optimum γ*(s): for the 5 frontal parameters (O_hPitch .. A_flexKnee)
  ``γ*_i = A_i·u + B_i·u² + C_i·u·v``; for the 7 lateral ones (C_left_hPitch .. A_balancingRight)
  ``γ*_j = A_j·v + B_j·v² + C_j·u·v``: each group depends mainly on its own slope, plus a smaller
  coupled term in both (|C| ≈ a third of |A|);
- the error ``d² = mean_i ((γ_i - γ*_i) / 3)²`` over the 12 parameters;
- the cost ``0.2 + 1.5 (1 - exp(-d²/2))``: 0.2 at the optimum, rising steeply, and a *fall*
  (cost 2.0, above Appendix B's maximumCost 1.804) when d² > 9, i.e. an RMS error above 9.

Option ``busy_ms`` (default 0) spins the CPU that long per rollout, to stand in for a simulator
when measuring executors; it does not change any cost.
"""

from __future__ import annotations

import math
import time

import numpy as np

FRONTAL = ("O_hPitch", "O_kPitch", "O_aPitch", "A_flexHip", "A_flexKnee")
LATERAL = ("C_left_hPitch", "C_left_kPitch", "C_right_hPitch", "C_right_kPitch", "O_aRoll",
           "A_balancingLeft", "A_balancingRight")
#                 O_hP  O_kP  O_aP  A_fH  A_fK | C_lh  C_lk  C_rh  C_rk  O_aR  A_bL  A_bR
_A = np.array([6.0, -8.0, 4.0, 5.0, -6.0, 5.0, -4.0, -5.0, 4.0, 7.0, 6.0, -6.0])
_B = np.array([2.0, 1.5, -2.0, 2.5, 1.0, -1.5, 2.0, 1.5, -2.0, 1.0, 2.5, 2.5])
_C = np.array([-2.0, 2.5, 1.5, -2.0, 2.0, 2.0, -1.5, 2.0, -2.5, -2.5, 2.0, -2.0])
_FRONTAL_MASK = np.arange(12) < len(FRONTAL)
TOLERANCE = 3.0
FALL_D2 = 9.0
FALL_COST = 2.0


class SyntheticRobot:
    """2 slopes -> 12 walking parameters; separable optima plus a coupled correction."""

    state_space = {"s_frontal": (-0.2, 0.2), "s_lateral": (-0.2, 0.2)}
    parameters = {name: 0.0 for name in FRONTAL + LATERAL}
    units = {"s_frontal": "rad", "s_lateral": "rad"}

    def __init__(self, *, busy_ms: float = 0.0):
        if isinstance(busy_ms, bool) or not isinstance(busy_ms, (int, float)) or not math.isfinite(busy_ms) or busy_ms < 0:
            raise ValueError(f"busy_ms must be a finite number of milliseconds >= 0, got {busy_ms!r}")
        self.busy_ms = float(busy_ms)

    @staticmethod
    def optimum(states) -> np.ndarray:
        """γ*(s), (q, 12)."""
        s = np.atleast_2d(np.asarray(states, dtype=float))
        u, v = s[:, :1] / 0.2, s[:, 1:2] / 0.2
        own = np.where(_FRONTAL_MASK, u, v)
        return _A * own + _B * own**2 + _C * u * v

    def costs(self, states, params) -> np.ndarray:
        """Vectorised cost, (q,)."""
        err = (np.atleast_2d(np.asarray(params, dtype=float)) - self.optimum(states)) / TOLERANCE
        d2 = np.mean(err**2, axis=1)
        return np.where(d2 > FALL_D2, FALL_COST, 0.2 + 1.5 * (1.0 - np.exp(-d2 / 2.0)))

    def cost(self, state, params) -> float:
        if self.busy_ms:
            end = time.perf_counter() + self.busy_ms / 1000.0
            while time.perf_counter() < end:
                pass
        return float(self.costs(state, params)[0])
