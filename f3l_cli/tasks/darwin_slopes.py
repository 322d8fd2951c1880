"""The chapter-5 task: the cost of walking on a slope (s_frontal, s_lateral) with 12 gait parameters.

Cheap to construct and to pickle (it holds only options); the physics engine (`engine`:
PyBullet, the default, or MuJoCo) is loaded on the first `cost` call, one simulation per process,
and every rollout starts from a reset world, so a cost does not depend on what the process
simulated before.

Noise (``servo_noise``, ``imu_noise``, ``fsr_noise``) is drawn anew for every rollout: the
framework hands `cost`/`summary` the rollout's generator (``rng``), from which the episode's
noise seed is drawn, plus the ``seed`` option as an offset (change it to re-draw all the noise
of a run without changing anything else). Called without ``rng``, the ``seed`` option is the
episode's noise seed itself, as `f3l walk --noise-seed` is.
"""

from __future__ import annotations

import math

import numpy as np

from f3l_cli.errors import InputError
from f3l_cli.sim.cost import physics_substeps
from f3l_cli.sim.defaults import DEFAULTS, GAIT_PARAMETERS
from f3l_cli.sim.simulation import check_engine


class DarwinSlopes:
    """γ_walkSlope of section 5.3.1: state (s_frontal, s_lateral) in rad, absolute gait parameters."""

    state_space = {"s_frontal": (-0.2, 0.2), "s_lateral": (-0.2, 0.2)}
    parameters = {name: DEFAULTS[name] for name in GAIT_PARAMETERS}
    units = {"s_frontal": "rad", "s_lateral": "rad", **{name: "deg" for name in GAIT_PARAMETERS}}

    def __init__(self, *, fade_s: float = 67.0, hold_s: float = 33.0, ankle_feedback: bool = True,
                 direction_feedback: bool = True, physics_hz: float = 500.0,
                 solver_iterations: int = 50, imu_noise: float = 0.0, fsr_noise: float = 0.0,
                 servo_noise: float = 0.0, seed: int = 0, normalized_cost: bool = False,
                 fall_cost: float | None = None, fall_penalty: float = 0.0, engine: str = "pybullet"):
        for name, value in (("fade_s", fade_s), ("hold_s", hold_s)):
            if not math.isfinite(value) or value < 0:
                raise InputError(f"{name} must be a finite number of seconds ≥ 0, got {value}")
        if fade_s + hold_s < 1.0:
            raise InputError("fade_s + hold_s must be at least 1 s (one reward cycle is 0.96 s)")
        physics_substeps(physics_hz)
        check_engine(engine)
        if int(solver_iterations) < 1:
            raise InputError(f"solver_iterations must be ≥ 1, got {solver_iterations}")
        for name, value in (("imu_noise", imu_noise), ("fsr_noise", fsr_noise), ("servo_noise", servo_noise)):
            if not math.isfinite(value) or value < 0:
                raise InputError(f"{name} must be a standard deviation ≥ 0, got {value}")
        if fall_cost is not None and not (isinstance(fall_cost, (int, float)) and math.isfinite(fall_cost)
                                          and fall_cost > 0):
            raise InputError(f"fall_cost must be a cost > 0 (or null: the thesis' rule), got {fall_cost!r}")
        if not (isinstance(fall_penalty, (int, float)) and math.isfinite(fall_penalty) and fall_penalty >= 0):
            raise InputError(f"fall_penalty must be a cost ≥ 0 added to a fall's cost, got {fall_penalty!r}")
        self.options = dict(fade_s=float(fade_s), hold_s=float(hold_s), ankle_feedback=bool(ankle_feedback),
                            direction_feedback=bool(direction_feedback), physics_hz=float(physics_hz),
                            solver_iterations=int(solver_iterations), imu_noise=float(imu_noise),
                            fsr_noise=float(fsr_noise), servo_noise=float(servo_noise), seed=int(seed),
                            normalized_cost=bool(normalized_cost),
                            fall_cost=None if fall_cost is None else float(fall_cost),
                            fall_penalty=float(fall_penalty), engine=engine)

    def config(self, state, params, rng: np.random.Generator | None = None):
        """The episode for one rollout (validated): the slopes, the absolute parameters, the noise."""
        from f3l_cli.sim.episode import EpisodeConfig, Noise
        from f3l_cli.sim.feedback import FeedbackSwitches

        state = np.asarray(state, float)
        params = np.asarray(params, float)
        if state.shape != (len(self.state_space),) or not np.all(np.isfinite(state)):
            raise InputError(f"state must be {len(self.state_space)} finite numbers "
                             f"{tuple(self.state_space)}, got {state.tolist()}")
        if params.shape != (len(self.parameters),) or not np.all(np.isfinite(params)):
            raise InputError(f"params must be {len(self.parameters)} finite numbers, got shape {params.shape}")
        if np.any(np.abs(state) >= 1.0):
            raise InputError(f"slopes are in radians and must be within ±1, got {state.tolist()}")
        o = self.options
        return EpisodeConfig(
            s_frontal=float(state[0]), s_lateral=float(state[1]), fade_s=o["fade_s"], hold_s=o["hold_s"],
            params=dict(zip(self.parameters, params.tolist())),
            switches=FeedbackSwitches(ankle_pitch=o["ankle_feedback"], ankle_roll=o["ankle_feedback"],
                                      direction=o["direction_feedback"]),
            physics_hz=o["physics_hz"], solver_iterations=o["solver_iterations"], engine=o["engine"],
            noise=Noise(imu_rad=o["imu_noise"], fsr_n=o["fsr_noise"], servo_rad=o["servo_noise"],
                        seed=self.noise_seed(rng)))

    def noise_seed(self, rng: np.random.Generator | None = None) -> int:
        """The episode's noise seed: drawn from the rollout's generator, offset by the ``seed``
        option; without a generator, the ``seed`` option."""
        return self.options["seed"] if rng is None else int(rng.integers(2**62)) + self.options["seed"]

    def rollout(self, state, params, rng: np.random.Generator | None = None):
        """The full episode result (trajectory, fall, cost) for one rollout."""
        from f3l_cli.sim import episode

        return episode.run(self.config(state, params, rng))

    def cost(self, state, params, *, rng: np.random.Generator | None = None) -> float:
        """C_final of section 5.3.3 for walking the slope `state` with absolute `params`, with the
        deviations the options ask for (`normalized_cost`, `fall_cost`, `fall_penalty`; none by default)."""
        return self.summary(state, params, rng=rng)["cost"]

    def summary(self, state, params, *, rng: np.random.Generator | None = None) -> dict:
        """The rollout's cost and what explains it: the thesis' cost, the fall, the walk."""
        result = self.rollout(state, params, rng)
        o = self.options
        return {"cost": float(result.scored(normalized=o["normalized_cost"], fall_cost=o["fall_cost"],
                                            fall_penalty=o["fall_penalty"])),
                "thesis_cost": float(result.cost), "fell": result.fell, "fall_time": result.fall_time,
                "distance_forward": result.distance_forward,
                "final_heading_error_deg": result.final_heading_error_deg}
