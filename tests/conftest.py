import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import pytest  # noqa: E402


@pytest.fixture
def one_error_line():
    """Checks that a failed `f3l` subprocess said what is wrong in exactly one "error: " line,
    without a traceback, containing every fragment; returns the line."""
    def check(proc, *fragments):
        assert proc.returncode != 0
        assert "Traceback" not in proc.stderr, proc.stderr
        errors = [line for line in proc.stderr.splitlines() if line.startswith("error: ")]
        assert len(errors) == 1, proc.stderr
        for fragment in fragments:
            assert fragment in errors[0], errors[0]
        return errors[0]
    return check
