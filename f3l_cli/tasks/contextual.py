"""The contextual test functions of the C-CMA-ES paper (Abdolmaleki et al., IJCAI 2017, sec. 6.1).

f(θ, s) = h(θ₀ + γ + G s) with h the sphere Σ x_i² or Rosenbrock Σ 100(x_{i+1} − x_i²)² +
(1 − x_i)², 20 parameters, contexts s uniform in [1, 2]^{d_s} (d_s = 2 for the sphere, 1 for
Rosenbrock), G with standard normal entries and a standard normal start θ₀, both drawn from the
task's ``seed`` (the paper draws them per run). θ₀ is folded into the cost so that γ starts at
0 as in every f3l task; the minimum is 0 at γ*(s) = x* − θ₀ − G s (x* = 0, resp. 1), so the cost
of a policy is its regret. Each class follows the task protocol and adds the vectorised ``costs``
and the closed-form ``optimum``.
"""

from __future__ import annotations

import numpy as np

N_PARAMETERS = 20


def sphere(x: np.ndarray) -> np.ndarray:
    return np.sum(x * x, axis=1)


def rosenbrock(x: np.ndarray) -> np.ndarray:
    return np.sum(100.0 * (x[:, 1:] - x[:, :-1] ** 2) ** 2 + (1.0 - x[:, :-1]) ** 2, axis=1)


class _Contextual:
    state_space: dict[str, tuple[float, float]]
    parameters = {f"theta{i}": 0.0 for i in range(N_PARAMETERS)}
    minimiser = 0.0

    def __init__(self, seed=0):
        rng = np.random.default_rng(seed)
        self.G = rng.standard_normal((N_PARAMETERS, len(self.state_space)))
        self.theta0 = rng.standard_normal(N_PARAMETERS)

    def _x(self, states, params) -> np.ndarray:
        return self.theta0 + np.asarray(params, dtype=float) + np.asarray(states, dtype=float) @ self.G.T

    def costs(self, states: np.ndarray, params: np.ndarray) -> np.ndarray:
        """The cost of each row (states and params of shape (n, d) and (n, g))."""
        raise NotImplementedError  # each landscape below

    def cost(self, state, params) -> float:
        return float(self.costs(np.atleast_2d(state), np.atleast_2d(params))[0])

    def optimum(self, states) -> np.ndarray:
        return self.minimiser - self.theta0 - np.asarray(states, dtype=float) @ self.G.T


class ContextualSphere(_Contextual):
    """The sphere on θ₀ + γ + G s, context s in [1, 2]²."""

    state_space = {"s1": (1.0, 2.0), "s2": (1.0, 2.0)}

    def costs(self, states, params):
        return sphere(self._x(states, params))


class ContextualRosenbrock(_Contextual):
    """Rosenbrock on θ₀ + γ + G s, context s in [1, 2]."""

    state_space = {"s": (1.0, 2.0)}
    minimiser = 1.0

    def costs(self, states, params):
        return rosenbrock(self._x(states, params))
