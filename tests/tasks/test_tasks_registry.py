"""The task registry, the protocol checker, and the synthetic robot-shaped task's definition."""

import numpy as np
import pytest

from f3l_cli.errors import TaskError
from f3l_cli.tasks.protocol import build_task, check_task_class
from f3l_cli.tasks.registry import BUILTIN, task_class
from f3l_cli.tasks.synthetic_robot import FALL_COST, FRONTAL, LATERAL, SyntheticRobot

DARWIN_ORDER = ["O_hPitch", "O_kPitch", "O_aPitch", "A_flexHip", "A_flexKnee", "C_left_hPitch", "C_left_kPitch",
                "C_right_hPitch", "C_right_kPitch", "O_aRoll", "A_balancingLeft", "A_balancingRight"]


@pytest.mark.parametrize("name", ["landscape", "triangular", "bivariate", "synthetic_robot"])
def test_builtin_tasks_follow_the_protocol(name):
    cls = task_class(name)
    task = build_task(cls, {}, name)
    state = np.array([np.mean(b) for b in cls.state_space.values()])
    params = np.array(list(cls.parameters.values()), dtype=float)
    assert np.isfinite(task.cost(state, params))


def test_darwin_is_registered_lazily_with_the_same_names():
    assert BUILTIN["darwin_slopes"] == "f3l_cli.tasks.darwin_slopes:DarwinSlopes"
    assert list(task_class("darwin_slopes").parameters) == DARWIN_ORDER
    assert list(SyntheticRobot.parameters) == DARWIN_ORDER
    assert list(SyntheticRobot.state_space) == ["s_frontal", "s_lateral"]


def test_registry_import_is_lazy():
    import subprocess
    import sys
    code = "import sys, f3l_cli.tasks.registry, f3l_cli.f3l.compiler; print('pybullet' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_bad_references_and_classes():
    with pytest.raises(TaskError, match="unknown task 'nope'"):
        task_class("nope")
    with pytest.raises(TaskError, match="cannot import"):
        task_class("no_such_module_xyz:Task")

    class NoSpace:
        parameters = {"a": 0.0}

        def cost(self, s, p):
            return 1.0

    with pytest.raises(TaskError, match="state_space"):
        check_task_class(NoSpace, "NoSpace")

    class BadDefault:
        state_space = {"s": (0.0, 1.0)}
        parameters = {"a": float("nan")}

        def cost(self, s, p):
            return 1.0

    with pytest.raises(TaskError, match="finite number"):
        check_task_class(BadDefault, "BadDefault")
    with pytest.raises(TaskError, match="options"):
        build_task(SyntheticRobot, {"x": 1}, "synthetic_robot")


def test_synthetic_robot_is_shaped_like_the_robot_problem():
    task = SyntheticRobot()
    g = np.linspace(-0.2, 0.2, 9)
    states = np.array([[a, b] for a in g for b in g])
    best = task.optimum(states)
    # separable: the frontal group moves mostly with s_frontal, the lateral group with s_lateral
    frontal = [DARWIN_ORDER.index(n) for n in FRONTAL]
    lateral = [DARWIN_ORDER.index(n) for n in LATERAL]
    on_f = task.optimum([[0.2, 0.0]]) - task.optimum([[-0.2, 0.0]])
    on_l = task.optimum([[0.0, 0.2]]) - task.optimum([[0.0, -0.2]])
    assert np.abs(on_f[0, frontal]).min() > 3 * np.abs(on_f[0, lateral]).max() - 1e-9
    assert np.abs(on_l[0, lateral]).min() > 3 * np.abs(on_l[0, frontal]).max() - 1e-9
    # ... plus a coupled term that single-slope training cannot see
    corner = task.optimum([[0.2, 0.2]]) - task.optimum([[0.2, 0.0]]) - task.optimum([[0.0, 0.2]]) + task.optimum([[0.0, 0.0]])
    assert np.abs(corner).min() > 1.0
    np.testing.assert_allclose(task.costs(states, best), 0.2)
    far = task.costs(states, best + 12.0)
    assert (far == FALL_COST).all() and FALL_COST > 1.804  # a fall that Appendix B's maximumCost rejects
    near = task.costs(states, best + 1.0)
    assert (0.2 < near).all() and (near < 0.5).all()


def test_a_structure_folder_is_searched_for_its_task_without_changing_sys_path(tmp_path):
    """A user module (and the helper it imports) is found next to its structure, while the
    process's sys.path stays as it was: a `queue.py` in that folder shadows nothing afterwards."""
    import queue
    import sys

    from f3l_cli.f3l.compiler import compile_file
    from f3l_cli.tasks.registry import TaskRef

    (tmp_path / "reach_helpers.py").write_text("TARGET = 0.25\n")
    (tmp_path / "reach_task.py").write_text(
        "from reach_helpers import TARGET\n"
        "class Reach:\n"
        "    state_space = {'s': (-1.0, 1.0)}\n"
        "    parameters = {'a': 0.0}\n"
        "    def cost(self, state, params):\n"
        "        return float((params[0] - TARGET) ** 2)\n")
    (tmp_path / "queue.py").write_text("raise ImportError('the stdlib queue was shadowed')\n")
    (tmp_path / "s.yaml").write_text(
        "name: reach\ntask: {performer: 'reach_task:Reach'}\nprimitives: {p: {states: [s], parameters: [a]}}\n"
        "steps: {'1': {learn: [p]}}\n")
    before = list(sys.path)
    plan = compile_file(tmp_path / "s.yaml")
    task = TaskRef(plan.performer, plan.task_options, plan.search_path).build()
    assert sys.path == before
    assert task.cost(np.zeros(1), np.array([0.25])) == 0.0
    sys.modules.pop("queue")
    try:
        import queue as again  # noqa: F401  (the standard library's, not the folder's)
    finally:
        sys.modules["queue"] = queue
