"""Locating SUMO's binaries (``sumo``, ``netconvert``) from the ``eclipse-sumo`` wheel."""

from __future__ import annotations

import os
import shutil
import subprocess
from functools import cache
from pathlib import Path

import sumolib


class SumoNotFoundError(RuntimeError):
    """A SUMO binary is missing."""


def binary(name: str) -> str:
    """Path of SUMO binary ``name`` as ``sumolib.checkBinary`` finds it ($<NAME>_BINARY,
    then the eclipse-sumo wheel's, then $SUMO_HOME's), else on PATH."""
    wheel_bin = None
    try:
        import sumo  # the eclipse-sumo wheel

        wheel_bin = str(Path(sumo.SUMO_HOME) / "bin")
    except ImportError:
        pass
    found = sumolib.checkBinary(name, wheel_bin)
    if found == name:  # checkBinary's answer when it found nothing
        found = shutil.which(name)
    if not found or not os.access(found, os.X_OK):
        raise SumoNotFoundError(f"SUMO binary {name!r} not found; install the eclipse-sumo package")
    return found


@cache
def sumo_version() -> str:
    """SUMO's version string, e.g. ``1.28.0``."""
    out = subprocess.run([binary("sumo"), "--version"], capture_output=True, text=True, check=True)
    first = out.stdout.splitlines()[0]  # "Eclipse SUMO sumo 1.28.0"
    return first.split()[-1]
