"""The highway-env adapter of the episode loop: :class:`HighwayStreetWorld`.

It implements :class:`pedrisk_sumo.episode.World` on a
:class:`~pedrisk_sumo.highway.env.PedRiskStreetEnv`, so that the one loop
(:class:`pedrisk_sumo.episode.Episode`) runs every controller unchanged on
highway-env exactly as on SUMO: the layout is the one given to ``reset``, the
pedestrians are placed where the loop's pedestrian model puts them, one
``env.step`` is one control step, and the ego leaves the street by SUMO's
arrival rule. :func:`run_highway_episode` is
:func:`pedrisk_sumo.episode.run` on highway-env.
"""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Iterator, Sequence
from pathlib import Path

import numpy as np

from pedrisk_sumo.controllers import Controller
from pedrisk_sumo.core.record import EpisodeResult
from pedrisk_sumo.core.snapshot import Snapshot
from pedrisk_sumo.episode import run
from pedrisk_sumo.highway.env import PedRiskStreetEnv
from pedrisk_sumo.scenario.generator import EpisodeLayout
from pedrisk_sumo.scenario.pedestrians import PedestrianPosition
from pedrisk_sumo.scenario.spec import ScenarioSpec

#: The ego has left the street once its front is this close to the end [m]:
#: SUMO's POSITION_EPS, with which SUMO lets a vehicle arrive
#: (``MSVehicle::hasArrived``: position > arrival position - POSITION_EPS), so
#: that both backends end an episode at the same step.
ARRIVAL_TOLERANCE_M = 0.1


def make_env(spec: ScenarioSpec, render_mode: str | None = None) -> PedRiskStreetEnv:
    """An environment for :class:`HighwayStreetWorld`: its observation is the
    ego's state only (the controller reads snapshots; highway-env's Kinematics
    observation would cost more than the controller)."""
    return PedRiskStreetEnv(
        {
            "scenario": spec,
            "observation": {"type": "AttributesObservation", "attributes": ["ego_state"]},
        },
        render_mode=render_mode,
    )


class HighwayStreetWorld:
    """One scenario's street in one :class:`PedRiskStreetEnv`; reset for every episode."""

    def __init__(self, env: PedRiskStreetEnv) -> None:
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
        """One env step; None once the ego has left the street (SUMO's arrival
        rule, :data:`ARRIVAL_TOLERANCE_M`)."""
        self.env.step(self._action)
        snap = self.env.snapshot
        return None if snap.ego.s > snap.road.end_s - ARRIVAL_TOLERANCE_M else snap


@contextlib.contextmanager
def open_highway(
    spec: ScenarioSpec, *, env: PedRiskStreetEnv | None = None
) -> Iterator[HighwayStreetWorld]:
    """The street of ``spec`` on highway-env, for a ``with`` block: in ``env``
    (made by :func:`make_env` for the same scenario), or in one made here and
    closed at the end of the block (a :data:`~pedrisk_sumo.episode.WorldFactory`
    once ``env`` is bound)."""
    if env is not None and env.spec != spec:
        raise ValueError(f"env is set up for scenario {env.spec.name}, not {spec.name}")
    own = env is None
    env = env or make_env(spec)
    try:
        yield HighwayStreetWorld(env)
    finally:
        if own:
            env.close()


def run_highway_episode(
    scenario: str | Path | ScenarioSpec,
    controller: str | Controller,
    seed: int,
    *,
    env: PedRiskStreetEnv | None = None,
    controller_name: str | None = None,
) -> EpisodeResult:
    """Run one episode on highway-env (:func:`~pedrisk_sumo.episode.run` on
    :func:`open_highway`; the arguments of :func:`~pedrisk_sumo.episode.run_episode`).

    Pass ``env`` (made by :func:`make_env` for the same scenario) to reuse one
    environment across episodes.
    """
    world = functools.partial(open_highway, env=env)
    return run(scenario, controller, seed, world, controller_name=controller_name)
