"""Between the structure's names and the task's own order: a step's states and offsets as the
jobs the executor runs (the task's defaults added, states the structure leaves out at the
middle of their range)."""

from __future__ import annotations

import numpy as np

from f3l_cli.f3l.plan import Plan


class TaskFrame:
    """Converts between the structure's names and the task's own state and parameter order."""

    def __init__(self, plan: Plan):
        self.plan = plan
        self._state_cols = [plan.states.index(s) if s in plan.states else None for s in plan.task_states]
        # task states the structure leaves out sit at the middle of their range
        self._fill = np.array([0.5 * (lo + hi) for lo, hi in plan.task_space])
        self._param_cols = [plan.task_parameters.index(p) for p in plan.parameters]
        self.defaults = np.array(plan.task_defaults)

    def jobs(self, states: np.ndarray, offsets: np.ndarray) -> tuple[tuple[tuple, tuple], ...]:
        out = []
        for s, o in zip(states, offsets):
            full_s = self._fill.copy()
            for j, col in enumerate(self._state_cols):
                if col is not None:
                    full_s[j] = s[col]
            params = self.defaults.copy()
            params[self._param_cols] += o
            out.append((tuple(float(v) for v in full_s), tuple(float(v) for v in params)))
        return tuple(out)

    def absolute(self, offsets: np.ndarray) -> np.ndarray:
        """Structure-parameter values as the task runs them, (q, len(plan.parameters))."""
        return self.defaults[self._param_cols] + offsets
