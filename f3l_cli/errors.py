"""One exception family for everything a user can get wrong; the CLI maps it to a message."""


class F3lError(Exception):
    """Base of every error meant for a user: its message says what to fix."""

    exit_code = 1


class SettingsError(F3lError, ValueError):
    """A unit setting is unknown, of the wrong type, or out of range.

    ``problems`` holds each problem as (the setting's key under the thesis' name, or None where
    the settings as a whole are wrong; what is wrong), so that a caller places each one at the
    key that set it instead of parsing the message; a message alone is one problem of no key.
    """

    exit_code = 2

    def __init__(self, message: str, problems: tuple[tuple[str | None, str], ...] = ()) -> None:
        super().__init__(message)
        self.problems = problems or ((None, message),)


class InputError(F3lError, ValueError):
    """A state, parameter vector or cost handed to a unit is malformed."""

    exit_code = 2


class StructureError(F3lError):
    """A YAML learning structure is malformed or impossible."""

    exit_code = 2


class TaskError(F3lError):
    """A task could not be found, built, or evaluated."""


class RunDirError(F3lError):
    """A run directory is missing, busy, incompatible or damaged."""


class StoredFileError(F3lError):
    """A stored file (unit state, primitive, checkpoint, policy) is missing, damaged, or of a
    format or version this f3l does not read."""


class RecordingError(F3lError):
    """An MCAP recording is truncated, foreign, or of an incompatible version."""


class Interrupted(F3lError):
    """Stopped by the user (Ctrl-C, SIGTERM); says what was kept and how to go on."""

    exit_code = 130
