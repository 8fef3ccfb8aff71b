"""Where the project's data lives: the one place that resolves data paths.

Nets (``sumo_nets/``) and scenarios (``scenarios/``) are top-level folders of the
repository. A wheel ships them inside the package as ``pedrisk_sumo/_data/...``
(see ``[tool.setuptools.package-dir]`` in ``pyproject.toml``). Nothing here
looks at the current working directory.
"""

from __future__ import annotations

import os
from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent

#: Environment variable that moves the cache of generated SUMO nets.
CACHE_ENV = "PEDRISK_SUMO_CACHE"


def _data_dir(name: str) -> Path:
    installed = _PACKAGE_DIR / "_data" / name
    if installed.is_dir():
        return installed
    source_tree = _PACKAGE_DIR.parent / name
    if source_tree.is_dir():
        return source_tree
    raise FileNotFoundError(
        f"pedrisk_sumo data folder {name!r} not found (looked in {installed} and {source_tree}); "
        "the installation is incomplete"
    )


def nets_dir() -> Path:
    """The folder of plain-XML SUMO net sources (``sumo_nets/``)."""
    return _data_dir("sumo_nets")


def scenarios_dir() -> Path:
    """The folder of the shipped scenario TOML files (``scenarios/``)."""
    return _data_dir("scenarios")


def cache_dir() -> Path:
    """Where generated ``.net.xml`` files are cached (``$PEDRISK_SUMO_CACHE`` or
    ``~/.cache/pedrisk_sumo``). Created on demand."""
    root = os.environ.get(CACHE_ENV)
    path = Path(root) if root else Path.home() / ".cache" / "pedrisk_sumo"
    path.mkdir(parents=True, exist_ok=True)
    return path
