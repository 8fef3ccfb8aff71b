"""The highway-env adapter of the episode loop: :class:`HighwayStreetWorld`.

It implements :class:`pedrisk_sumo.episode.World` on a
:class:`~pedrisk_sumo.highway.env.PedRiskStreetEnv`, so that
:func:`pedrisk_sumo.episode.drive` runs every controller unchanged on
highway-env exactly as on SUMO: the layout is the one given to ``reset``, the
pedestrians are placed from drive()'s own pedestrian model, one
``env.step`` is one control step. :func:`run_highway_episode` is the
highway-env counterpart of :func:`pedrisk_sumo.episode.run_episode`.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from pedrisk_sumo.controllers import Controller, make_controller
from pedrisk_sumo.core.record import EpisodeResult
from pedrisk_sumo.core.snapshot import Snapshot
from pedrisk_sumo.episode import EpisodeError, drive
from pedrisk_sumo.highway.env import PedRiskStreetEnv, resolve_scenario
from pedrisk_sumo.scenario.generator import EpisodeLayout, generate
from pedrisk_sumo.scenario.pedestrians import PedestrianPosition
from pedrisk_sumo.scenario.spec import ScenarioSpec


def make_env(spec: ScenarioSpec, render_mode: str | None = None) -> PedRiskStreetEnv:
    """An environment for :class:`HighwayStreetWorld`: the loop places the pedestrians,
    and the observation is the ego's state only (the controller reads snapshots;
    highway-env's Kinematics observation would cost more than the controller)."""
    return PedRiskStreetEnv(
        {
            "scenario": spec,
            "move_pedestrians": False,
            "observation": {"type": "AttributesObservation", "attributes": ["ego_state"]},
        },
        render_mode=render_mode,
    )


class HighwayStreetWorld:
    """One scenario's street in one :class:`PedRiskStreetEnv`; reset for every episode."""

    def __init__(self, env: PedRiskStreetEnv) -> None:
        if env.config["move_pedestrians"]:
            raise ValueError(
                "HighwayStreetWorld needs an env with move_pedestrians=False: "
                "the episode loop moves the pedestrians (see make_env)"
            )
        self.env = env
        self._action: np.ndarray | None = None

    def reset(self, layout: EpisodeLayout) -> Snapshot:
        self.env.reset(seed=layout.seed, options={"layout": layout})
        self._action = self.env.action_for(0.0)
        return self.env.snapshot

    def apply(self, acceleration: float) -> None:
        self._action = self.env.action_for(acceleration)

    def move_pedestrians(self, positions: Sequence[PedestrianPosition]) -> None:
        self.env.place_pedestrians(positions)

    def step(self) -> Snapshot | None:
        """One env step; None once the ego has left the street (SUMO's arrival rule,
        :data:`~pedrisk_sumo.highway.env.ARRIVAL_TOLERANCE_M`)."""
        self.env.step(self._action)
        return None if self.env.finished else self.env.snapshot


def run_highway_episode(
    scenario: str | Path | ScenarioSpec,
    controller: str | Controller,
    seed: int,
    *,
    env: PedRiskStreetEnv | None = None,
    controller_name: str | None = None,
) -> EpisodeResult:
    """Run one episode on highway-env (the arguments of :func:`~pedrisk_sumo.episode.run_episode`).

    Pass ``env`` (made by :func:`make_env` for the same scenario) to reuse one
    environment across episodes. Any failure is raised as
    :class:`~pedrisk_sumo.episode.EpisodeError` naming the seed.
    """
    if seed < 0:
        raise ValueError(f"seed must be non-negative, got {seed}")
    spec = resolve_scenario(scenario)
    if isinstance(controller, str):
        controller_name = controller_name or controller
        controller = make_controller(controller)
    name = controller_name or type(controller).__name__
    if env is not None and env.spec != spec:
        raise ValueError(f"env is set up for scenario {env.spec.name}, not {spec.name}")
    own = env is None
    try:
        env = env or make_env(spec)
        return drive(HighwayStreetWorld(env), generate(spec, seed), spec, controller, name)
    except Exception as exc:
        raise EpisodeError(spec.name, name, seed, exc) from exc
    finally:
        if own and env is not None:
            env.close()
