"""Where a run came from: the host, Python, the package versions and the project's git revision,
which run.json keeps for every session (`f3l --version` prints the same)."""

from __future__ import annotations

import platform
import socket
import subprocess
import sys
from importlib import metadata
from pathlib import Path

PACKAGES = ("f3l-cli", "numpy", "scipy", "pydantic", "pyyaml", "mcap", "typer", "pybullet")


def provenance() -> dict:
    """Host, Python, package versions and the project's git revision."""
    versions: dict[str, str | None] = {}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = None
    return {"host": socket.gethostname(), "platform": platform.platform(), "python": sys.version.split()[0],
            "packages": versions, "git": _checkout_revision(Path(__file__).resolve().parents[2])}


def _checkout_revision(root: Path) -> dict:
    """The commit of the package's own checkout (an editable install); none for an installed
    package, which may sit inside some other repository's folder."""
    git: dict[str, str | bool | None] = {"commit": None, "dirty": None}
    if not ((root / ".git").exists() and (root / "pyproject.toml").is_file()):
        return git
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                                text=True, timeout=5)
        if commit.returncode == 0:
            status = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                                    capture_output=True, text=True, timeout=5)
            git = {"commit": commit.stdout.strip(), "dirty": bool(status.stdout.strip())}
    except (OSError, subprocess.SubprocessError):
        pass
    return git
