"""``--set key=value`` overrides and ``--sweep FILE`` parameter sweeps.

Keys are dotted paths into the run's configuration, rooted at ``scenario``
(the scenario TOML) or ``controller`` (the controllers' configuration), e.g.
``scenario.pedestrians.count=[10, 12]`` or ``controller.fsm.alpha1=0.5``.
Values are TOML values (``0.5``, ``[1, 2]``, ``"paper"``; a bare word is a
string). Unknown keys are errors that name them.
"""

from __future__ import annotations

import copy
import itertools
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pedrisk_sumo.config import ConfigError, build, read_toml, to_dict
from pedrisk_sumo.controllers.config import ControllerConfig
from pedrisk_sumo.scenario.spec import ScenarioSpec

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

ROOTS = ("scenario", "controller")


def parse_assignment(text: str) -> tuple[str, Any]:
    """``"a.b=1.5"`` -> ``("a.b", 1.5)``."""
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise ConfigError(f"--set {text!r}: expected key=value")
    try:
        value = tomllib.loads(f"v = {raw.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw.strip()
    return key, value


def _set(tree: dict, key: str, value: Any) -> None:
    root, _, rest = key.partition(".")
    if root not in ROOTS or not rest:
        raise ConfigError(f"{key}: keys start with scenario. or controller.")
    node = tree[root]
    parts = rest.split(".")
    for part in parts[:-1]:
        child = node.get(part)
        if child is None:
            child = node[part] = {}
        if not isinstance(child, dict):
            raise ConfigError(f"{key}: {part} is not a table")
        node = child
    node[parts[-1]] = value


@dataclass(frozen=True)
class RunConfig:
    """The scenario and controller configuration of one evaluation."""

    scenario: ScenarioSpec
    controller: ControllerConfig

    def as_dict(self) -> dict:
        return {"scenario": to_dict(self.scenario), "controller": to_dict(self.controller)}

    @classmethod
    def from_dict(cls, tree: Mapping[str, Any]) -> RunConfig:
        """The inverse of :meth:`as_dict` (e.g. run.json's ``config``), built strictly."""
        return cls(
            scenario=build(ScenarioSpec, tree["scenario"], "scenario."),
            controller=build(ControllerConfig, tree["controller"], "controller."),
        )


def apply_overrides(base: RunConfig, assignments: Sequence[tuple[str, Any]]) -> RunConfig:
    """``base`` with the assignments applied, rebuilt strictly."""
    if not assignments:
        return base
    tree = copy.deepcopy(base.as_dict())
    for key, value in assignments:
        _set(tree, key, value)
    return RunConfig.from_dict(tree)


@dataclass(frozen=True)
class Sweep:
    """Points of a parameter sweep: each a list of assignments."""

    points: tuple[tuple[tuple[str, Any], ...], ...]


def load_sweep(path: Path) -> Sweep:
    """A sweep file: ``mode = "grid"`` (default) or ``"zip"`` and a
    ``[values]`` table mapping dotted keys to lists of values."""
    data = read_toml(Path(path))
    unknown = set(data) - {"mode", "values"}
    if unknown:
        raise ConfigError(f"{path}: {sorted(unknown)[0]}: unknown key; valid keys: mode, values")
    mode = data.get("mode", "grid")
    values = data.get("values")
    if mode not in ("grid", "zip"):
        raise ConfigError(f'{path}: mode: expected "grid" or "zip", got {mode!r}')
    if not isinstance(values, Mapping) or not values:
        raise ConfigError(f"{path}: values: expected a non-empty table of lists")
    keys = list(values)
    for key in keys:
        if not isinstance(values[key], list) or not values[key]:
            raise ConfigError(f"{path}: values.{key}: expected a non-empty list")
    if mode == "zip":
        lengths = {len(values[k]) for k in keys}
        if len(lengths) != 1:
            raise ConfigError(
                f"{path}: zip mode needs lists of equal length, got {sorted(lengths)}"
            )
        combos = list(zip(*(values[k] for k in keys), strict=True))
    else:
        combos = list(itertools.product(*(values[k] for k in keys)))
    return Sweep(tuple(tuple(zip(keys, combo, strict=True)) for combo in combos))
