"""Heading goals: constant, scheduled (Fig. 5.7) and around a pivot (Fig. 5.18)."""

import math

import numpy as np
import pytest

from f3l_cli.sim.episode import around_pivot, constant_heading, heading_schedule


def test_constant_goal_is_in_radians():
    assert constant_heading(30)(5.0, np.zeros(2)) == pytest.approx(math.radians(30))


def test_schedule_switches_at_its_times_and_starts_straight():
    goal = heading_schedule([(40.0, 3.0), (10.0, 6.0)])
    assert [math.degrees(goal(t, np.zeros(2))) for t in (0, 9.9, 10, 39, 40, 100)] == pytest.approx(
        [0, 0, 6, 6, 3, 3])


def test_pivot_goal_is_perpendicular_to_the_pivot_vector_keeping_it_on_the_left():
    goal = around_pivot((0.0, 1.0))
    assert goal(0.0, np.array([0.0, 0.0])) == pytest.approx(0.0)           # pivot to the left: walk +x
    assert goal(0.0, np.array([1.0, 1.0])) == pytest.approx(math.pi / 2)   # pivot behind-left: walk +y
