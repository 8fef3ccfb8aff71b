"""``pedrisk-highway-v0``: the environment on highway-env.

The world is :class:`pedrisk_sumo.highway.world.HighwayStreetWorld` over a
``PedRiskStreetEnv`` made by ``pedrisk_sumo.highway.world.make_env`` (the
highway-env adapter, imported when the environment is made); everything above
it is :class:`PedRiskEnv`'s, the same as on SUMO. highway-env starts on the
first ``reset`` and is closed in ``close``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pedrisk_sumo.envs.base import PedRiskEnv
from pedrisk_sumo.episode import World
from pedrisk_sumo.scenario.spec import ScenarioSpec


class PedRiskHighwayGymEnv(PedRiskEnv):
    """:class:`PedRiskEnv` on highway-env's street world."""

    def __init__(self, scenario: str | Path | ScenarioSpec = "sc2", **kwargs: Any) -> None:
        super().__init__(scenario, **kwargs)
        try:
            from pedrisk_sumo.highway import world
        except ImportError as exc:
            raise ImportError(
                f"pedrisk-highway-v0 needs the highway-env adapter pedrisk_sumo.highway ({exc})"
            ) from exc
        self._highway = world

    def _open_world(self) -> World:
        return self._highway.HighwayStreetWorld(self._highway.make_env(self.scenario))

    def _close_world(self, world: World) -> None:
        world.env.close()
