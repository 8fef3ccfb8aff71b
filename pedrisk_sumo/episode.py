"""Running one episode: the one loop of the project.

Read, decide, apply, step: the controller reads a snapshot and decides, the
decision is applied, the pedestrians move, the simulator steps, collisions and
the finish are checked. :func:`drive` is backend-agnostic (any object with the
:class:`World` methods); :func:`run_episode` runs it on SUMO and is the single
place that runs an episode.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Protocol

from pedrisk_sumo.controllers import Controller, make_controller
from pedrisk_sumo.core.record import COLLISION, FINISHED, TIMEOUT, EpisodeResult, StepRecord
from pedrisk_sumo.core.snapshot import Snapshot
from pedrisk_sumo.scenario.generator import EpisodeLayout, generate
from pedrisk_sumo.scenario.pedestrians import PedestrianCrowd, PedestrianPosition
from pedrisk_sumo.scenario.spec import ScenarioSpec, load_scenario


class World(Protocol):
    """A simulator adapter for :func:`drive`."""

    def reset(self, layout: EpisodeLayout) -> Snapshot: ...

    def apply(self, acceleration: float) -> None: ...

    def move_pedestrians(self, positions: Sequence[PedestrianPosition]) -> None: ...

    def step(self) -> Snapshot | None:
        """Advance one step; None once the ego has left the road."""


class EpisodeError(RuntimeError):
    """An episode failed; the message names the scenario, controller and seed."""

    def __init__(self, scenario: str, controller: str, seed: int, cause: BaseException) -> None:
        super().__init__(
            f"episode failed (scenario {scenario}, controller {controller}, seed {seed}): "
            f"{type(cause).__name__}: {cause}"
        )
        self.scenario, self.controller, self.seed = scenario, controller, seed


def nearest_pedestrian(snapshot: Snapshot) -> tuple[str | None, float]:
    """(id, clearance [m]) of the pedestrian closest to the ego's outline; clearance < 0 is a hit."""
    best_id, best = None, float("inf")
    footprint = snapshot.ego.footprint
    for p in snapshot.pedestrians:
        gap = footprint.distance_to(p.x, p.y) - p.radius
        if gap < best:
            best_id, best = p.id, gap
    return best_id, best


def drive(
    world: World, layout: EpisodeLayout, spec: ScenarioSpec, controller: Controller, name: str
) -> EpisodeResult:
    """Run one episode of ``layout`` in ``world`` with ``controller``."""
    sim = spec.simulation
    dt = sim.step_length_s
    snap = world.reset(layout)
    t0 = snap.time
    crowd = PedestrianCrowd(
        layout.pedestrians, spec.street, spec.pedestrians.trigger_min_ego_speed_mps
    )
    world.move_pedestrians(crowd.positions())
    controller.reset()
    steps: list[StepRecord] = []
    outcome, hit = TIMEOUT, None
    for k in range(sim.max_steps):
        decision = controller.act(snap)
        world.apply(decision.acceleration)
        crowd.advance(snap.time - t0, dt, snap.ego.s, snap.ego.speed, snap.ego.footprint.length)
        world.move_pedestrians(crowd.positions())
        nxt = world.step()
        if nxt is None:  # the ego drove off the street's end
            outcome = FINISHED
            break
        nearest, gap = nearest_pedestrian(nxt)
        steps.append(
            StepRecord(
                time=round((k + 1) * dt, 9),
                s=nxt.ego.s,
                speed=nxt.ego.speed,
                acceleration=nxt.ego.acceleration,
                commanded=decision.acceleration,
                state=decision.state,
                emergency=decision.emergency,
                target=decision.target,
                min_ped_gap=max(gap, 0.0),
            )
        )
        snap = nxt
        if gap < 0.0:
            outcome, hit = COLLISION, nearest
            break
        if nxt.ego.s >= nxt.road.end_s:
            outcome = FINISHED
            break
    else:
        k = sim.max_steps - 1
    return EpisodeResult(
        scenario=spec.name,
        controller=name,
        seed=layout.seed,
        outcome=outcome,
        collided_with=hit,
        end_time=round((k + 1) * dt, 9),
        step_length=dt,
        steps=tuple(steps),
        n_parked=len(layout.parked),
        n_pedestrians=len(layout.pedestrians),
        n_crossing=sum(p.crosses for p in layout.pedestrians),
    )


def run_episode(
    scenario: str | Path | ScenarioSpec,
    controller: str | Controller,
    seed: int,
    *,
    session=None,
    backend: str = "libsumo",
    sumo_args: Sequence[str] = (),
    net_file: Path | None = None,
    controller_name: str | None = None,
) -> EpisodeResult:
    """Run one episode on SUMO.

    ``scenario`` is a name (``"sc2"``), a TOML path or a spec; ``controller`` a
    registered name or any object with ``reset``/``act``. Pass a
    :class:`~pedrisk_sumo.sumo.session.SumoSession` to reuse one SUMO across
    episodes; otherwise one is started (``backend``) and closed here. Any
    failure is raised as :class:`EpisodeError` naming the seed. ``net_file``
    replaces the street net built from ``sumo_nets/`` (same edge and lane IDs).
    """
    from pedrisk_sumo.sumo.session import SumoSession
    from pedrisk_sumo.sumo.world import SumoStreetWorld

    if seed < 0:
        raise ValueError(f"seed must be non-negative, got {seed}")
    spec = scenario if isinstance(scenario, ScenarioSpec) else load_scenario(scenario)
    if isinstance(controller, str):
        controller_name = controller_name or controller
        controller = make_controller(controller)
    name = controller_name or type(controller).__name__
    own = session is None
    session = session or SumoSession(backend)
    try:
        world = SumoStreetWorld(session, spec, sumo_args, net_file)
        return drive(world, generate(spec, seed), spec, controller, name)
    except Exception as exc:
        raise EpisodeError(spec.name, name, seed, exc) from exc
    finally:
        if own:
            session.close()
