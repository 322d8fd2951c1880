"""A GridReport's folder: ``grid.json`` (or ``random.json``), its CSV, the figures and the HTML
page, written whole or not at all."""

from __future__ import annotations

import csv
import logging
import shutil
from pathlib import Path

from f3l_cli.errors import StructureError
from f3l_cli.f3l.policy import Policy
from f3l_cli.reports.grid_report import GridReport
from f3l_cli.runs.rundir import check_output, swap_in, write_json

log = logging.getLogger(__name__)

REPORT_FILES = frozenset({"grid.json", "grid.csv", "heatmap.png", "curves.png", "report.html",
                          "random.json", "random.csv", "scatter.png"})


def check_folder(folder: Path) -> None:
    """An --out folder that exists may hold an earlier report (it is replaced), nothing else."""
    check_output(folder, "--out", folder=True, parents=True)
    if folder.exists() and (not folder.is_dir() or not {p.name for p in folder.iterdir()} <= REPORT_FILES):
        raise StructureError(f"--out {folder}: exists and holds more than a report; name a new folder, "
                             "or one an earlier evaluation wrote")


def write(folder: Path, report: GridReport, policy: Policy) -> None:
    """The report's files, written into FOLDER.tmp and renamed into place once all are written
    (an earlier report in an explicit --out folder is replaced only then). The policy gives the
    learning curves' layout: the ranges each step was tested on, the steps it came after."""
    from f3l_cli.reports import plots  # matplotlib takes ~1 s to import: not before the episodes ran
    folder = folder.resolve()
    tmp = folder.with_name(folder.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    figure = tmp / ("heatmap.png" if report.held_out is None else "scatter.png")
    try:
        tmp.mkdir(parents=True)
        write_json(tmp / f"{report.name}.json", report.to_json())
        write_csv(tmp / f"{report.name}.csv", report)
        if report.held_out is None:
            plots.grid_figure(figure, report)
        else:
            plots.scatter_figure(figure, report)
        plots.curve_figure(tmp / "curves.png", report.curves, policy.test_ranges, after=policy.steps_after,
                           states=policy.states, units=report.units)
        plots.html_report(tmp / "report.html", report, [figure, tmp / "curves.png"])
        if folder.exists():
            log.info("replacing the report in %s", folder)
        swap_in(tmp, folder)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def write_csv(path: Path, report: GridReport) -> None:
    """A row per episode: the state (and repeat), both costs, their difference, the fields the
    task's reporting declares as the first cell has them, the policy's then the defaults'."""
    cells = report.cells
    repeated = report.repeats > 1
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        extra = [k for name in report.reporting.fields for k in (name, f"default_{name}") if k in cells[0].values]
        w.writerow([*report.states, *(["repeat"] if repeated else []), "cost", "default_cost", "difference", *extra])
        for c in cells:
            for r, e in enumerate(c.episodes):
                diff = None if e["cost"] is None or e["default_cost"] is None else e["cost"] - e["default_cost"]
                w.writerow([*c.state.values(), *([r] if repeated else []), e["cost"], e["default_cost"], diff,
                            *(e.get(k) for k in extra)])
