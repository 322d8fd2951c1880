"""The chapter-5 task: the cost of walking on a slope (s_frontal, s_lateral) with 12 gait parameters.

Cheap to construct and to pickle (it holds its options and the episode settings they make,
checked by `EpisodeConfig`, where their defaults come from too); the physics engine (`engine`:
PyBullet, the default, or MuJoCo) is loaded on the first `cost` call, one simulation per process,
and every rollout starts from a reset world, so a cost does not depend on what the process
simulated before.

Noise (``servo_noise``, ``imu_noise``, ``fsr_noise``) is drawn anew for every rollout: the
framework hands `cost`/`summary` the rollout's generator (``rng``), from which the episode's
noise seed is drawn, plus the ``seed`` option as an offset (change it to re-draw all the noise
of a run without changing anything else). Called without ``rng``, the ``seed`` option is the
episode's noise seed itself, as `f3l walk --noise-seed` is.

On MuJoCo the task has a batch entry point (`summary_many`): a worker handed several rollouts
walks them as one batch of robots, each with the result its own episode gives.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace

import numpy as np

from f3l_cli.errors import InputError
from f3l_cli.sim.defaults import DEFAULTS, GAIT_PARAMETERS
from f3l_cli.sim.episode_config import EpisodeConfig, Noise, named_as
from f3l_cli.sim.feedback import FeedbackSwitches
from f3l_cli.tasks.reporting import Cost, Event, Reporting

EPISODE = EpisodeConfig()  # the episode settings' defaults, which the options share
#: the option that sets an episode setting of another name, for the errors that name it
OPTION_NAMES = {"noise.imu_rad": "imu_noise", "noise.fsr_n": "fsr_noise", "noise.servo_rad": "servo_noise",
                "noise.seed": "seed"}


class DarwinSlopes:
    """γ_walkSlope of section 5.3.1: state (s_frontal, s_lateral) in rad, absolute gait parameters."""

    state_space = {"s_frontal": (-0.2, 0.2), "s_lateral": (-0.2, 0.2)}
    parameters = {name: DEFAULTS[name] for name in GAIT_PARAMETERS}
    units = {"s_frontal": "rad", "s_lateral": "rad", **{name: "deg" for name in GAIT_PARAMETERS}}
    #: the reports count falls (F) and compare the thesis' cost too: the options may change the one learned on
    reporting = Reporting(events=(Event("fell", noun="fall", mark="F"),), costs=(Cost("thesis_cost", name="thesis"),))

    def __init__(self, *, fade_s: float = EPISODE.fade_s, hold_s: float = EPISODE.hold_s,
                 ankle_feedback: bool = EPISODE.switches.ankle_pitch,
                 direction_feedback: bool = EPISODE.switches.direction, physics_hz: float = EPISODE.physics_hz,
                 solver_iterations: int = EPISODE.solver_iterations, imu_noise: float = EPISODE.noise.imu_rad,
                 fsr_noise: float = EPISODE.noise.fsr_n, servo_noise: float = EPISODE.noise.servo_rad,
                 seed: int = EPISODE.noise.seed, normalized_cost: bool = False, fall_cost: float | None = None,
                 fall_penalty: float = 0.0, engine: str = EPISODE.engine,
                 controller: Mapping[str, float] | None = None):
        #: targets for controller parameters the task does not learn (`DEFAULTS` for the others); the
        #: episode fades them in from `DEFAULTS` over ``fade_s`` with the slope, as the learned ones
        self.controller = _controller_values(controller)
        with named_as(OPTION_NAMES):
            #: every rollout's episode, but for its slopes, parameters and noise seed
            self.episode = replace(
                EPISODE, fade_s=fade_s, hold_s=hold_s, physics_hz=physics_hz,
                solver_iterations=int(solver_iterations), engine=engine,
                switches=FeedbackSwitches(ankle_pitch=bool(ankle_feedback), ankle_roll=bool(ankle_feedback),
                                          direction=bool(direction_feedback)),
                noise=Noise(imu_rad=imu_noise, fsr_n=fsr_noise, servo_rad=servo_noise))
        e = self.episode
        if e.fade_s + e.hold_s < 1.0:
            raise InputError("fade_s + hold_s must be at least 1 s (one reward cycle is 0.96 s)")
        if fall_cost is not None and not (isinstance(fall_cost, (int, float)) and math.isfinite(fall_cost)
                                          and fall_cost > 0):
            raise InputError(f"fall_cost must be a cost > 0 (or null: the thesis' rule), got {fall_cost!r}")
        if not (isinstance(fall_penalty, (int, float)) and math.isfinite(fall_penalty) and fall_penalty >= 0):
            raise InputError(f"fall_penalty must be a cost ≥ 0 added to a fall's cost, got {fall_penalty!r}")
        self.options = dict(fade_s=e.fade_s, hold_s=e.hold_s, ankle_feedback=e.switches.ankle_pitch,
                            direction_feedback=e.switches.direction, physics_hz=e.physics_hz,
                            solver_iterations=e.solver_iterations, imu_noise=e.noise.imu_rad,
                            fsr_noise=e.noise.fsr_n, servo_noise=e.noise.servo_rad, seed=int(seed),
                            normalized_cost=bool(normalized_cost),
                            fall_cost=None if fall_cost is None else float(fall_cost),
                            fall_penalty=float(fall_penalty), engine=e.engine)
        if self.controller:  # absent when unused, so the options of every earlier run stay as they were
            self.options["controller"] = dict(self.controller)

    def config(self, state, params, rng: np.random.Generator | None = None) -> EpisodeConfig:
        """The episode for one rollout (validated): the slopes, the absolute parameters, the noise."""
        state = np.asarray(state, float)
        params = np.asarray(params, float)
        if state.shape != (len(self.state_space),):
            raise InputError(f"state must be {len(self.state_space)} numbers {tuple(self.state_space)}, "
                             f"got {state.tolist()}")
        if params.shape != (len(self.parameters),):
            raise InputError(f"params must be {len(self.parameters)} numbers, got shape {params.shape}")
        with named_as(OPTION_NAMES):
            return replace(self.episode, s_frontal=float(state[0]), s_lateral=float(state[1]),
                           params={**self.controller, **dict(zip(self.parameters, params.tolist()))},
                           noise=replace(self.episode.noise, seed=self.noise_seed(rng)))

    def noise_seed(self, rng: np.random.Generator | None = None) -> int:
        """The episode's noise seed: drawn from the rollout's generator, offset by the ``seed``
        option; without a generator, the ``seed`` option."""
        return self.options["seed"] if rng is None else int(rng.integers(2**62)) + self.options["seed"]

    def rollout(self, state, params, rng: np.random.Generator | None = None):
        """The full episode result (trajectory, fall, cost) for one rollout."""
        from f3l_cli.sim import episode

        return episode.walk(self.config(state, params, rng))

    def cost(self, state, params, *, rng: np.random.Generator | None = None) -> float:
        """C_final of section 5.3.3 for walking the slope `state` with absolute `params`, with the
        deviations the options ask for (`normalized_cost`, `fall_cost`, `fall_penalty`; none by default)."""
        return self.summary(state, params, rng=rng)["cost"]

    def summary(self, state, params, *, rng: np.random.Generator | None = None) -> dict:
        """The rollout's cost and what explains it: the thesis' cost, the fall, the walk."""
        return self._summarised(self.rollout(state, params, rng))

    @property
    def summary_many(self):
        """The batch entry point on MuJoCo, which steps a batch's robots in lockstep; None on
        PyBullet, which has no batched episodes, so its rollouts run one at a time."""
        return self._walk_many if self.episode.engine == "mujoco" else None

    def _walk_many(self, states, params, rngs) -> list:
        """Each rollout's `summary`, to the bit (`sim.batch.walk_batch`), or the exception it
        raised (a refused state, a diverged simulation) in its place."""
        from f3l_cli.sim.batch import walk_batch

        configs: list = []
        for state, p, rng in zip(states, params, rngs):
            try:
                configs.append(self.config(state, p, rng))
            except Exception as exc:  # this rollout's fault alone
                configs.append(exc)
        walks = iter(walk_batch([c for c in configs if isinstance(c, EpisodeConfig)]))
        results = [c if isinstance(c, Exception) else next(walks) for c in configs]
        return [r if isinstance(r, Exception) else self._summarised(r) for r in results]

    def _summarised(self, result) -> dict:
        """A walk's result as its rollout's summary, one rule for a walk alone and in a batch."""
        o = self.options
        return {"cost": float(result.scored(normalized=o["normalized_cost"], fall_cost=o["fall_cost"],
                                            fall_penalty=o["fall_penalty"])),
                "thesis_cost": float(result.cost), "fell": result.fell, "fall_time": result.fall_time,
                "distance_forward": result.distance_forward,
                "final_heading_error_deg": result.final_heading_error_deg}


def _controller_values(controller) -> dict[str, float]:
    """The ``controller`` option checked: names of `DEFAULTS` that are not learned, finite numbers."""
    if controller is None:
        return {}
    if not isinstance(controller, Mapping):
        raise InputError(f"controller must map controller parameters to numbers, got {controller!r}")
    settable = ", ".join(n for n in DEFAULTS if n not in GAIT_PARAMETERS)
    learned = sorted(set(controller) & set(GAIT_PARAMETERS))
    if learned:
        raise InputError(f"controller: the rollouts set {', '.join(learned)} (learned parameters); the option "
                         f"sets only the others: {settable}")
    unknown = sorted(set(controller) - set(DEFAULTS))
    if unknown:
        raise InputError(f"controller: unknown parameters {unknown}; known: {settable}")
    bad = {n: v for n, v in controller.items()
           if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)}
    if bad:
        raise InputError(f"controller: values must be finite numbers, got {bad}")
    return {n: float(controller[n]) for n in sorted(controller)}
