"""benchmarks/README.md lists every script in benchmarks/ (and every pilot structure): a table row
each, whose first cell names it by its path inside benchmarks/ in backticks. A new script cannot
land without its line, nor a line outlive its script."""

import re
from pathlib import Path

BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"


def listed() -> set[str]:
    """The backticked names in the first cell of every table row."""
    rows = [line.split("|")[1] for line in (BENCHMARKS / "README.md").read_text(encoding="utf-8").splitlines()
            if line.startswith("|")]
    return {name for cell in rows for name in re.findall(r"`([^`]+)`", cell) if not name.startswith(".")}


def scripts() -> set[str]:
    found = {p for pattern in ("*.py", "*.sh") for p in BENCHMARKS.rglob(pattern)}
    found |= set((BENCHMARKS / "darwin_pilots").glob("*.yaml"))
    return {p.relative_to(BENCHMARKS).as_posix() for p in found}


def test_every_script_has_its_line():
    missing = sorted(scripts() - listed())
    assert not missing, "add a line to benchmarks/README.md for: " + ", ".join(missing)


def test_every_line_names_a_script_that_exists():
    stale = sorted(n for n in listed() if not (BENCHMARKS / n).is_file())
    assert not stale, "benchmarks/README.md names scripts that are gone: " + ", ".join(stale)
