"""Locating SUMO's binaries (``sumo``, ``netconvert``) from the ``eclipse-sumo`` wheel."""

from __future__ import annotations

import os
import shutil
import subprocess
from functools import cache
from pathlib import Path


class SumoNotFoundError(RuntimeError):
    """A SUMO binary is missing."""


def binary(name: str) -> str:
    """Path of SUMO binary ``name``: the eclipse-sumo wheel's, else $SUMO_HOME's, else PATH."""
    candidates = []
    try:
        import sumo  # the eclipse-sumo wheel

        candidates.append(Path(sumo.SUMO_HOME) / "bin" / name)
    except ImportError:
        pass
    if os.environ.get("SUMO_HOME"):
        candidates.append(Path(os.environ["SUMO_HOME"]) / "bin" / name)
    for path in candidates:
        if path.is_file() and os.access(path, os.X_OK):
            return str(path)
    found = shutil.which(name)
    if found:
        return found
    raise SumoNotFoundError(f"SUMO binary {name!r} not found; install the eclipse-sumo package")


@cache
def sumo_version() -> str:
    """SUMO's version string, e.g. ``1.28.0``."""
    out = subprocess.run([binary("sumo"), "--version"], capture_output=True, text=True, check=True)
    first = out.stdout.splitlines()[0]  # "Eclipse SUMO sumo 1.28.0"
    return first.split()[-1]
