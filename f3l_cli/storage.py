"""How f3l stores a file: written whole or not at all, arrays beside JSON meta in one ``.npz``,
and a versioned header checked on the way back in.

Every stored format (unit states, primitives, step checkpoints, policies, a run directory's
JSON) goes through here, so each one survives a kill mid-write, refuses pickles, and explains a
missing, damaged or foreign file the same way (:class:`StoredFileError`)."""

from __future__ import annotations

import contextlib
import json
import os
import zipfile
import zlib
from pathlib import Path
from typing import Any

import numpy as np

from f3l_cli.errors import StoredFileError

META = "__meta__"  # the JSON header's entry in an .npz


@contextlib.contextmanager
def replacing(path: str | os.PathLike):
    """A temporary name beside ``path`` to write to: fsynced and renamed over ``path`` when the
    block succeeds, removed when it fails (a full disk), so ``path`` is always the old file or
    the whole new one, never a torn one."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    try:
        yield tmp
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException as exc:
        tmp.unlink(missing_ok=True)
        if isinstance(exc, OSError) and exc.filename == str(tmp):
            exc.filename = str(path)  # the user named path; the temporary name is ours
        raise


def write_npz(path: str | os.PathLike, arrays: dict[str, np.ndarray], meta: dict) -> None:
    """Arrays plus JSON meta in one .npz, atomically (:func:`replacing`)."""
    with replacing(path) as tmp, open(tmp, "wb") as f:
        entries: dict[str, Any] = {META: np.frombuffer(json.dumps(meta).encode(), dtype=np.uint8), **arrays}
        np.savez(f, **entries)


def read_npz(path: str | os.PathLike) -> tuple[dict[str, np.ndarray], dict]:
    """The arrays and the JSON meta of a file :func:`write_npz` wrote; never unpickles."""
    try:
        with open(path, "rb") as f:  # np.load reads anything but a zip as a pickle, and says so
            if f.read(4) != b"PK\x03\x04":
                raise StoredFileError(f"{path}: damaged or not an f3l file (not an .npz archive)")
        with np.load(path, allow_pickle=False) as data:
            arrays = {k: data[k] for k in data.files if k != META}
            meta = json.loads(data[META].tobytes().decode())
    except FileNotFoundError:
        raise StoredFileError(f"{path}: missing") from None
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, zlib.error) as exc:
        raise StoredFileError(f"{path}: damaged or not an f3l file ({exc})") from None
    if not isinstance(meta, dict):
        raise StoredFileError(f"{path}: damaged header (not a JSON object)")
    return arrays, meta


def check_header(meta: dict, fmt: str, version: int, what: str, hint: str = "") -> None:
    """Refuse meta that is not ``fmt`` at ``version``, naming ``what`` was read (a path, a step)
    and, with ``hint``, how to get a good one."""
    if meta.get("format") != fmt:
        raise StoredFileError(f"{what}: not an f3l {fmt} file (format {meta.get('format')!r})"
                              + (f"; {hint}" if hint else ""))
    if meta.get("version") != version:
        raise StoredFileError(f"{what}: {fmt} version {meta.get('version')} cannot be read by this f3l "
                              f"(it reads version {version})")
