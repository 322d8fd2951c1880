"""benchmarks/research/cell_hints.py: the winner at each cell and hints that make the whole mix that gait."""

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

from f3l_cli.f3l.policy import Policy
from f3l_cli.f3l.yaml_source import load_text

ROOT = Path(__file__).parents[2]
POLICY = ROOT / "benchmarks" / "oracle" / "darwin_slopes_quick.npz"
FIXED = ["frontalA", "frontalB", "lateralA", "lateralB"]
UNITS = ["omniA", "omniB", "omniC", "omniD"]


def record(path, policy, walks, primitives=None, base=None):
    """A darwin_perturb.py JSON: ``walks`` maps a cell to its nudged walks as (fell, cost) pairs."""
    cases = [{"state": list(cell), "episodes": {"33.5+16.5": {"fell": fell, "normalized": cost}}}
             for cell, pairs in walks.items() for fell, cost in pairs]
    path.write_text(json.dumps({"policy": policy, "primitives": primitives, "base": base or {},
                                "episodes": ["33.5+16.5"], "cases": cases}))
    return path


def cell_hints(tmp_path, *candidates, otherwise="learned", units=",".join(UNITS), checks=(), rule=()):
    out = tmp_path / "hints.yaml"
    proc = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "research" / "cell_hints.py"), "--policy", str(POLICY),
         "--fixed", ",".join(FIXED), "--units", units, *[f"--candidate={c}" for c in candidates],
         *[f"--check={c}" for c in checks], *rule,
         "--otherwise", otherwise, "--grid=-0.16:0.16:3", "--cost", "1e-05", "--out", str(out)],
        capture_output=True, text=True)
    return proc, (load_text(out.read_text()).data if out.exists() else None)  # as a structure reads it


def mix_at(hints, policy, cell):
    """The structure's whole mix at a cell: the fixed primitives' offsets plus every unit's hint."""
    base = [p for p in policy.primitives if p.name in FIXED]
    mix = replace(policy, primitives=tuple(base)).offsets(np.array([cell]))[0]
    for unit in UNITS:
        (hint,) = [h for h in hints[unit] if (h["state"]["s_frontal"], h["state"]["s_lateral"]) == cell]
        assert hint["cost"] == 1e-05
        for name, value in hint["parameters"].items():
            mix[policy.parameters.index(name)] += value
    return mix


def test_fewest_falls_wins_then_the_lower_median_and_the_mix_is_the_winner(tmp_path):
    policy = Policy.load(POLICY)
    steep, flat, tie = (-0.16, 0.0), (0.0, 0.0), (-0.16, 0.16)
    learned = record(tmp_path / "learned.json", str(POLICY), {
        steep: [(True, 0.3), (True, 0.4), (False, 0.1)], tie: [(False, 0.2), (False, 0.3)]})
    defaults = record(tmp_path / "defaults.json", None, {
        steep: [(False, 0.9), (True, 2.0), (False, 0.8)], tie: [(False, 0.25), (False, 0.26)]})
    lean = record(tmp_path / "lean.json", str(POLICY), {steep: [(True, 0.1)] * 3}, primitives=",".join(FIXED))
    proc, hints = cell_hints(tmp_path, f"learned={learned}", f"defaults={defaults}", f"lean={lean}")
    assert proc.returncode == 0, proc.stderr
    assert "defaults 1 (learned 2)" in proc.stdout  # fewer falls beat a lower cost
    assert "learned 0 (defaults 0)" in proc.stdout  # a tie on falls: the lower median cost
    assert all(len(hints[u]) == 9 for u in UNITS)  # every cell of the 3x3 grid
    np.testing.assert_allclose(mix_at(hints, policy, steep), 0.0, atol=0.006)  # the defaults
    for cell in (tie, flat):  # the winner, and the unmeasured cell takes --otherwise
        np.testing.assert_allclose(mix_at(hints, policy, cell), policy.offsets(np.array([cell]))[0], atol=0.006)


def test_a_gait_with_fixed_values_is_those_values_over_its_base(tmp_path):
    policy = Policy.load(POLICY)
    cell = (-0.16, 0.0)
    scan = record(tmp_path / "scan.json", None, {cell: [(False, 0.1)]}, base={"O_hPitch": -55.0, "A_flexHip": 15.0})
    proc, hints = cell_hints(tmp_path, f"scan={scan}", otherwise="scan")
    assert proc.returncode == 0, proc.stderr
    want = np.zeros(len(policy.parameters))
    for name, value in {"O_hPitch": -55.0, "A_flexHip": 15.0}.items():
        j = policy.parameters.index(name)
        want[j] = value - policy.defaults[j]
    np.testing.assert_allclose(mix_at(hints, policy, cell), want, atol=0.006)


def test_bad_candidates_are_refused_with_what_to_fix(tmp_path):
    walks = {(0.0, 0.0): [(False, 0.1)]}
    constant = record(tmp_path / "c.json", None, walks, base={"A_compass": 15.0})
    proc, _ = cell_hints(tmp_path, f"c={constant}", otherwise="c")
    assert proc.returncode != 0 and "A_compass: not a parameter the omni units can hint" in proc.stderr
    proc, _ = cell_hints(tmp_path, f"c={record(tmp_path / 'd.json', None, walks)}", otherwise="nope")
    assert proc.returncode != 0 and "--otherwise nope is not a candidate (c)" in proc.stderr


def test_unknown_or_overlapping_units_are_refused(tmp_path):
    c = record(tmp_path / "c.json", None, {(0.0, 0.0): [(False, 0.1)]})
    proc, hints = cell_hints(tmp_path, f"c={c}", otherwise="c", units="omniA,omniZ")
    assert proc.returncode != 0 and "has no primitive omniZ" in proc.stderr and hints is None
    proc, hints = cell_hints(tmp_path, f"c={c}", otherwise="c", units="omniA,omniA")
    assert proc.returncode != 0 and "--units must map disjoint parameters" in proc.stderr and hints is None


def test_a_check_adds_its_falls_to_its_candidate_and_keeps_the_candidate_median(tmp_path):
    cell = (-0.16, 0.0)
    first = record(tmp_path / "first.json", None, {cell: [(False, 0.2), (False, 0.2)]}, base={"O_hPitch": -55.0})
    second = record(tmp_path / "second.json", None, {cell: [(False, 0.3), (False, 0.3)]})
    proc, _ = cell_hints(tmp_path, f"first={first}", f"second={second}", otherwise="second")
    assert proc.returncode == 0, proc.stderr
    assert "first 0 (second 0)" in proc.stdout
    long_walks = record(tmp_path / "long.json", None, {cell: [(True, 0.01), (False, 0.01)]}, base={"O_hPitch": -55.0})
    proc, hints = cell_hints(tmp_path, f"first={first}", f"second={second}", otherwise="second",
                             checks=[f"first={long_walks}"])
    assert proc.returncode == 0, proc.stderr
    assert "second 0 (first 1)" in proc.stdout  # the check's fall, not its lower cost, decides
    np.testing.assert_allclose(mix_at(hints, Policy.load(POLICY), cell), 0.0, atol=0.006)  # second: the defaults
    cheap = record(tmp_path / "cheap.json", None, {cell: [(False, 0.01)] * 4})
    proc, _ = cell_hints(tmp_path, f"first={first}", f"second={second}", otherwise="second", checks=[f"second={cheap}"])
    assert "first 0 (second 0)" in proc.stdout  # second's cheaper check walks leave its own median 0.3


def test_a_check_of_another_gait_or_cell_is_refused(tmp_path):
    cell = (0.0, 0.0)
    c = record(tmp_path / "c.json", None, {cell: [(False, 0.1)]})
    other = record(tmp_path / "o.json", None, {cell: [(True, 0.1)]}, base={"O_hPitch": -55.0})
    proc, hints = cell_hints(tmp_path, f"c={c}", otherwise="c", checks=[f"c={other}"])
    assert proc.returncode != 0 and "walked another gait than candidate c" in proc.stderr and hints is None
    elsewhere = record(tmp_path / "e.json", None, {(-0.16, 0.0): [(True, 0.1)]})
    proc, _ = cell_hints(tmp_path, f"c={c}", otherwise="c", checks=[f"c={elsewhere}"])
    assert proc.returncode != 0 and "where candidate c has no walks" in proc.stderr
    proc, _ = cell_hints(tmp_path, f"c={c}", otherwise="c", checks=[f"d={elsewhere}"])
    assert proc.returncode != 0 and "--check d: not a candidate (c)" in proc.stderr


def test_the_fall_rule_prices_a_fall_at_its_cost_and_flags_winners_no_check_walked(tmp_path):
    cell = (-0.16, 0.0)
    risky = record(tmp_path / "risky.json", None, {cell: [(True, 0.1)] + [(False, 0.1)] * 3}, base={"O_hPitch": -55.0})
    safe = record(tmp_path / "safe.json", None, {cell: [(False, 0.6)] * 4})
    proc, _ = cell_hints(tmp_path, f"risky={risky}", f"safe={safe}", otherwise="safe")
    assert "safe 0 (risky 1)" in proc.stdout  # fewest falls first
    proc, hints = cell_hints(tmp_path, f"risky={risky}", f"safe={safe}", otherwise="safe", rule=["--rule", "fall-cost"])
    assert proc.returncode == 0, proc.stderr
    assert "risky 1/4 0.575 (safe 0/4 0.600)" in proc.stdout  # (2 + 3 x 0.1) / 4 against 0.6
    assert "not yet checked" not in proc.stdout  # no candidate was checked anywhere
    policy = Policy.load(POLICY)
    want = np.zeros(len(policy.parameters))
    j = policy.parameters.index("O_hPitch")
    want[j] = -55.0 - policy.defaults[j]
    np.testing.assert_allclose(mix_at(hints, policy, cell), want, atol=0.006)  # the risky gait, hinted
    more = record(tmp_path / "more.json", None, {cell: [(False, 0.6)] * 4})
    proc, _ = cell_hints(tmp_path, f"risky={risky}", f"safe={safe}", otherwise="safe", rule=["--rule", "fall-cost"],
                         checks=[f"safe={more}"])
    assert "risky 1/4 0.575 (safe 0/8 0.600)" in proc.stdout
    assert "not yet checked, and winning where others were: risky at (-0.16, +0.00)" in proc.stdout
