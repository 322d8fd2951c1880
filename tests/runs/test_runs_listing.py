"""`f3l runs` reads an evaluation report under its keys' old names too (CHANGELOG.md: the report
JSON renamed baseline_mean_cost to default_mean_cost on 2026-12-15 without a version)."""

import json

from f3l_cli.runs.listing import _newest_evaluation


def report(run, folder, **keys):
    (run / "reports" / folder).mkdir(parents=True)
    (run / "reports" / folder / "grid.json").write_text(json.dumps(keys))


def test_the_defaults_mean_is_read_under_its_old_name(tmp_path):
    report(tmp_path, "final", evaluated="2026-12-12T06:00:00Z", mean_cost=0.3, baseline_mean_cost=0.7)
    assert _newest_evaluation(tmp_path)["default_mean_cost"] == 0.7


def test_the_newest_report_wins_whichever_names_it_uses(tmp_path):
    report(tmp_path, "final", evaluated="2026-12-12T06:00:00Z", mean_cost=0.3, baseline_mean_cost=0.7)
    report(tmp_path, "final-2", evaluated="2026-12-18T06:00:00Z", mean_cost=0.2, default_mean_cost=0.6)
    newest = _newest_evaluation(tmp_path)
    assert (newest["mean_cost"], newest["default_mean_cost"]) == (0.2, 0.6)
