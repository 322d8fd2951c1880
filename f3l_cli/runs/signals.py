"""Stopping a run cleanly: SIGINT and SIGTERM ask the runner to stop between batches and
checkpoint; a second Ctrl-C stops at once (the last checkpoint stands)."""

from __future__ import annotations

import logging
import signal

log = logging.getLogger(__name__)


class StopSignals:
    """SIGINT/SIGTERM set a flag the runner checks between batches; a second Ctrl-C raises
    KeyboardInterrupt at once (inside a rollout, too), which the session reports as an
    interruption: the last checkpoint stands."""

    def __init__(self):
        self.reason: str | None = None
        self._old = {}

    def __enter__(self):
        for sig in (signal.SIGINT, signal.SIGTERM):
            self._old[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum, frame):
        if self.reason is not None and signum == signal.SIGINT:
            raise KeyboardInterrupt
        self.reason = signal.Signals(signum).name
        log.warning("%s: stopping after the rollouts in progress, then checkpointing "
                    "(Ctrl-C again stops at once; the last checkpoint stands)", self.reason)

    def __exit__(self, *exc):
        for sig, old in self._old.items():
            signal.signal(sig, old)
