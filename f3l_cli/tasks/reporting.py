"""What a task's evaluation reports show of its summary, and the cost scale they judge it on.

A task with a ``summary`` may declare a class attribute ``reporting = Reporting(...)``: each
``Event`` (a yes/no field, the robot's fall) is counted over the grid and given a rate on a
held-out set; each ``Cost`` (another cost the summary gives, the thesis' cost beside the one
the robot learns on) is averaged and compared with the defaults' like the cost itself. Their
names make the report's keys, so a report reads in the task's words. ``tolerance`` is how much
a cell's cost must differ from the defaults' before the reports call it worse or better, in the
task's cost units. A task that declares nothing gets no summary fields and the tolerance every
report used before tasks declared one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from f3l_cli.errors import TaskError

TOLERANCE = 0.05  # cost units; a task whose costs are far larger or smaller should declare its own


@dataclass(frozen=True)
class Event:
    """A yes/no field of the summary, true when it happened. ``Event("fell", "fall", "F")``
    gives a report's ``falls``, ``fall_rate`` and ``states_with_a_fall``, and marks a cell's
    cost with F."""

    field: str
    noun: str  # what one occurrence is called: the reports count ``noun + "s"``
    mark: str  # beside a cell's cost in tables and figures

    @property
    def plural(self) -> str:
        return self.noun + "s"


@dataclass(frozen=True)
class Cost:
    """Another cost of the summary, compared with the defaults' as the cost is:
    ``Cost("thesis_cost", "thesis")`` gives ``mean_thesis_cost`` and ``thesis_cells_worse``."""

    field: str
    name: str  # the prefix of its cells-worse and cells-better counts


@dataclass(frozen=True)
class Reporting:
    """The summary fields a task's reports show, and the tolerance they judge a cell by."""

    events: tuple[Event, ...] = ()
    costs: tuple[Cost, ...] = ()
    tolerance: float = TOLERANCE

    def __post_init__(self) -> None:
        fields = self.fields
        if len(set(fields)) != len(fields) or "cost" in fields:
            raise TaskError(f"reporting: each summary field once, and not 'cost' itself; got {', '.join(fields)}")
        if isinstance(self.tolerance, bool) or not isinstance(self.tolerance, (int, float)) \
                or not math.isfinite(self.tolerance) or self.tolerance <= 0:
            raise TaskError(f"reporting: tolerance must be a cost difference > 0, got {self.tolerance!r}")

    @property
    def fields(self) -> tuple[str, ...]:
        """The summary fields shown, events first (the order of the report's CSV columns)."""
        return tuple(e.field for e in self.events) + tuple(c.field for c in self.costs)


def reporting_of(cls: type) -> Reporting:
    """A task class's declared ``reporting``, else none of its fields and the usual tolerance."""
    declared = getattr(cls, "reporting", None)
    return Reporting() if declared is None else declared
