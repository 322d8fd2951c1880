"""A run's console log: what ``f3l run`` and ``f3l resume`` say on stderr, kept in
``RUN/console.log`` as well.

Every session appends to the same file, each line stamped with the UTC time, so the file is
the run's history as a terminal would have shown it: the run directory, the resumes, a line per
step and for the whole run every ``F3L_PROGRESS_EVERY`` seconds (the live bar is not copied),
each finished step, warnings, the traceback of a failing task, and how the session ended. The
log is a record, not the run's state: if it cannot be written (a full disk) the run goes on and
stops, if it must, for the files that matter.
"""

from __future__ import annotations

import datetime as _dt
import sys
from pathlib import Path

NAME = "console.log"


class ConsoleLog:
    """Lines for stderr and the run's ``console.log``; ``path=None`` keeps nothing."""

    def __init__(self, path: Path | None):
        self.path = path
        self._file = None
        if path is not None:
            try:
                self._file = open(path, "a", encoding="utf-8")
            except OSError:
                self._file = None

    def say(self, text: str) -> None:
        """Print on stderr and keep."""
        print(text, file=sys.stderr, flush=True)
        self.keep(text)

    def keep(self, text: str) -> None:
        """Keep in the file only (what the terminal shows otherwise, or not at all)."""
        if self._file is None:
            return
        stamp = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
        try:
            self._file.write("".join(f"{stamp} {line}\n" for line in text.splitlines() or [""]))
            self._file.flush()
        except OSError:
            self._file = None  # the disk is full: the run's own files report it

    def close(self) -> None:
        if self._file is not None:
            try:
                self._file.close()
            except OSError:
                pass
            self._file = None
