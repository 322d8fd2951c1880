"""A user task for the execution tests: copied next to a structure, imported by name (by workers
and Ray actors too)."""

import os
import time

import numpy as np


class NoisyReach:
    """Reach a target that moves with the state; the cost carries measurement noise drawn from
    the generator f3l hands the rollout. The draw is reported, so tests can compare draws."""

    state_space = {"s": (-1.0, 1.0)}
    parameters = {"a": 0.5, "b": -0.2}

    def __init__(self, noise: float = 0.05, sleep_s: float = 0.0, hang_above: float | None = None):
        self.noise, self.sleep_s, self.hang_above = noise, sleep_s, hang_above

    def summary(self, state, params, *, rng):
        if self.hang_above is not None and state[0] > self.hang_above:
            time.sleep(600)  # a simulator that hangs: only a rollout time-out ends it
        if self.sleep_s:
            time.sleep(self.sleep_s)
        draw = float(rng.random())
        target = np.array([0.5 + 0.8 * np.sin(2 * state[0]), -0.2 + 0.6 * state[0] ** 2])
        return {"cost": 0.05 + float(np.sum((params - target) ** 2)) + self.noise * draw, "draw": draw}

    def cost(self, state, params, *, rng):
        return self.summary(state, params, rng=rng)["cost"]



class BatchedNoisyReach(NoisyReach):
    """NoisyReach with a batch entry point, as a simulator that steps several robots at once
    has: each job's summary from its own generator, and the size of the chunk it ran in
    ("chunk", so tests see how the pool split a submission). ``fail_above``: a job with a larger
    state is that job's fault alone; ``batch_fails``: the whole call raises; ``die_once``: the
    first call ends its worker process (the file it creates says it did)."""

    def __init__(self, fail_above: float | None = None, batch_fails: bool = False, die_once: str | None = None,
                 **options):
        super().__init__(**options)
        self.fail_above, self.batch_fails, self.die_once = fail_above, batch_fails, die_once

    def summary_many(self, states, params, rngs):
        if self.die_once and not os.path.exists(self.die_once):
            open(self.die_once, "w").close()
            os._exit(1)
        if self.batch_fails:
            raise RuntimeError("the simulator could not start")
        return [ValueError(f"cannot reach at s = {s[0]:.3f}") if self.fail_above is not None and s[0] > self.fail_above
                else {**self.summary(s, p, rng=rng), "chunk": len(states)} for s, p, rng in zip(states, params, rngs)]
