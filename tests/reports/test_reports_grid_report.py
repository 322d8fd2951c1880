"""A report reads in its task's words: the summary fields a task's `reporting` declares name the
report's keys, its tolerance judges worse and better, and the stored form of a cell reads back
as it was written. No episodes: cells as `f3l evaluate` writes them."""

import pytest

from f3l_cli.errors import TaskError
from f3l_cli.reports import held_out
from f3l_cli.reports.aggregate import summarize
from f3l_cli.reports.grid_report import Cell
from f3l_cli.tasks.protocol import check_task_class
from f3l_cli.tasks.reporting import TOLERANCE, Cost, Event, Reporting, reporting_of

SLIPS = Reporting(events=(Event("slipped", noun="slip", mark="S"),), costs=(Cost("effort_cost", name="effort"),),
                  tolerance=0.5)


def cell(cost, default, effort=1.0, default_effort=1.0, slipped=False, default_slipped=False):
    return Cell.from_json({"state": {"s": 0.0}, "parameters": {"p": 1.0}, "cost": cost, "default_cost": default,
                           "slipped": slipped, "effort_cost": effort, "default_slipped": default_slipped,
                           "default_effort_cost": default_effort})


CELLS = (cell(1.0, 2.0, effort=0.2, default_effort=1.0, slipped=True),  # better by more than 0.5, by both costs
         cell(1.0, 1.4, default_slipped=True),                          # better, but within the tolerance
         cell(3.0, 1.0, effort=2.0),                                    # worse by both
         cell(None, 1.0, slipped=True))                                 # the policy's episode failed


def test_a_tasks_reporting_names_the_summary_and_its_tolerance_judges_the_cells():
    s = summarize(CELLS, SLIPS).to_json()
    assert (s["cells_worse"], s["cells_better"], s["tolerance"], s["failed_cells"]) == (1, 1, 0.5, 1)
    assert (s["slips"], s["default_slips"]) == (2, 1)  # over every cell, the failed one too
    assert (s["effort_cells_worse"], s["effort_cells_better"]) == (1, 1)
    assert s["mean_effort_cost"] == pytest.approx(3.2 / 3) and s["default_mean_effort_cost"] == 1.0
    assert not any("fall" in key or "thesis" in key for key in s)
    plain = summarize(CELLS, Reporting()).to_json()  # declared nothing: the cost alone, judged at 0.05
    assert (plain["cells_worse"], plain["cells_better"], plain["tolerance"]) == (1, 2, TOLERANCE)
    assert set(plain) == {"mean_cost", "default_mean_cost", "difference", "ratio", "failed_cells", "cells_worse",
                          "cells_better", "tolerance"}


def test_a_held_out_set_rates_the_tasks_events_under_their_own_names():
    summary = summarize(CELLS, SLIPS)
    stats = held_out.statistics(CELLS, 1, SLIPS, summary.cost).to_json()
    assert stats["slip_rate"] == 1 / 3 and stats["default_slip_rate"] == 1 / 3  # over the 3 compared states
    assert stats["slip_rate_95"] == list(held_out.wilson(1, 3)) and stats["states_with_a_slip"] == 1
    assert stats["slip_ratio"] == 1.0 and (stats["share_worse"], stats["share_better"]) == (1 / 3, 1 / 3)
    line = held_out.line(held_out.statistics(CELLS, 1, SLIPS, summary.cost), 7)
    assert "(seed 7)" in line and "slip rate 33.3 %" in line


def test_a_cell_reads_back_as_it_was_stored():
    stored = {"state": {"s": 0.5}, "parameters": {"p": 2.0}, "cost": 1.5, "cost_std": 0.1, "default_cost": 2.0,
              "default_cost_std": 0.0, "slipped": 1, "repeats": [{"cost": 1.4, "default_cost": 2.0, "slipped": True},
                                                                 {"cost": 1.6, "default_cost": 2.0, "slipped": False}]}
    c = Cell.from_json(stored)
    assert c.to_json() == stored and list(c.to_json()) == list(stored)
    assert c.compared and len(c.episodes) == 2 and c.values["slipped"] == 1


def test_a_reporting_that_cannot_judge_is_refused():
    with pytest.raises(TaskError, match="tolerance must be a cost difference > 0"):
        Reporting(tolerance=0.0)
    with pytest.raises(TaskError, match="each summary field once"):
        Reporting(events=(Event("fell", "fall", "F"),), costs=(Cost("fell", "fell"),))
    with pytest.raises(TaskError, match="not 'cost' itself"):
        Reporting(costs=(Cost("cost", "again"),))
    task = type("Task", (), {"state_space": {"s": (0, 1)}, "parameters": {"p": 0.0}, "cost": lambda self, s, p: 1.0})
    assert reporting_of(task) == Reporting()
    task.reporting = {"events": ["fell"]}
    with pytest.raises(TaskError, match="reporting must be a f3l_cli.tasks.reporting.Reporting"):
        check_task_class(task, "Task")
