"""Where a learning curve walks: the test grid end to end (the thesis') or at the centres of equal
parts of each range (`testPlacement: centres`), and either way the tests change nothing learned."""

import numpy as np
import pytest

from f3l_cli.recording.mcap_io import read_messages
from f3l_cli.runs.session import start


def _target(s: float) -> np.ndarray:
    """NoisyReach's target (tests/execution/noisy_task.py), written out again."""
    return np.array([0.5 + 0.8 * np.sin(2 * s), -0.2 + 0.6 * s ** 2])


def test_centres_walk_the_middles_of_equal_parts_and_learn_what_ends_learn(tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user", samples=40, options="{noise: 0.0}")
    for name, placement in {"ends": "ends", "centres": "centres"}.items():
        start(structure, out=None, run_dir=tmp_path / name, seed=None, workers=1,
              overrides=[f"defaults.testPlacement={placement}"], argv=["test"], progress=False)
    assert tools.fingerprints(tmp_path / "ends") == tools.fingerprints(tmp_path / "centres")
    first = {name: next(m for _, _, m in read_messages(tmp_path / name / "recording.mcap", ["/f3l/test"])
                        if m["step"] == "1") for name in ("ends", "centres")}
    # before step 1 learns, its mix is the task's defaults (a, b) = (0.5, -0.2) at every state;
    # s spans the task's (-1, 1): ends at -1, 0, 1, centres of three thirds at -2/3, 0, 2/3
    for name, states in {"ends": (-1.0, 0.0, 1.0), "centres": (-2 / 3, 0.0, 2 / 3)}.items():
        expected = [0.05 + float(np.sum((np.array([0.5, -0.2]) - _target(s)) ** 2)) for s in states]
        assert first[name]["costs"] == pytest.approx(expected, rel=1e-12), name


def test_an_unknown_placement_is_refused_with_the_choices(tmp_path, tools):
    structure = tools.write_structure(tmp_path / "user", samples=40)
    done = tools.f3l("run", structure, "--set", "defaults.testPlacement=corners", "--run-dir", tmp_path / "r",
                     check=False)
    assert done.returncode != 0 and "testPlacement" in done.stderr and "centres" in done.stderr
    assert not (tmp_path / "r" / "recording.mcap").exists()
