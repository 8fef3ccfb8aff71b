"""Cross-check of the two backends: the same seeds on SUMO and on highway-env.

For each seed both backends run the same controller on the same layout
(:func:`~pedrisk_sumo.scenario.generator.generate`) with the same pedestrian
model; :func:`compare` then says whether they agree on

- the **outcome** (finished, collision, timeout) and on **collision** alone;
- the **FSM state sequence**: the sequence of distinct states, run-length
  compressed (``normal > steady > yielding > ...``), identical on both;
- the **per-step state agreement**: the fraction of control steps, over the
  longer episode, at which both are in the same state (steps past the end of
  the shorter episode count as disagreement).

Known sources of difference, all on the SUMO side; :func:`run_sumo` and
:func:`run_highway` switch the first two off to measure their share
(:data:`COMPARISONS`; ``docs/highway.md`` has the numbers):

- the SUMO adapter's first snapshot shows the pedestrians where SUMO
  inserted them (onto a pedestrian lane), not at the plan's position; the
  first moveToXY takes effect with the first step, so step 1 also reports a
  spurious pedestrian velocity (metres per step). highway-env places them
  exactly from the start. ``fix_sumo_first_snapshot=True`` reports SUMO's
  first snapshot with the plan's positions (what SUMO holds one step later).
- SUMO's net stores the lane speed with two decimals (8.33 m/s for 30 km/h);
  highway-env takes the scenario's 8.333... m/s. ``sumo_speed_limit=True``
  gives highway-env SUMO's rounded value.
- SUMO's moveToXY sometimes shows a sidewalk walker near the crosswalk's
  walking areas off the position it was given, for a step;
  :class:`PlacementAudit` measures it (``*_misplacement_m``).
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

from pedrisk_sumo.controllers import make_controller
from pedrisk_sumo.core.record import EpisodeResult
from pedrisk_sumo.core.snapshot import PedestrianView, Snapshot
from pedrisk_sumo.episode import drive
from pedrisk_sumo.highway.env import PedRiskStreetEnv
from pedrisk_sumo.highway.street import network_xy
from pedrisk_sumo.highway.world import HighwayStreetWorld, make_env
from pedrisk_sumo.scenario.generator import EpisodeLayout, generate
from pedrisk_sumo.scenario.spec import ScenarioSpec

#: SUMO's net files store speeds with this many decimals (netconvert's output precision).
SUMO_SPEED_DECIMALS = 2


def compress(states: Sequence[str]) -> tuple[str, ...]:
    """The sequence of distinct states: runs of one state collapsed to one entry."""
    return tuple(state for state, _ in itertools.groupby(states))


@dataclass(frozen=True)
class PairComparison:
    """One seed on both backends."""

    seed: int
    sumo_outcome: str
    highway_outcome: str
    sumo_end_time: float  #: [s]
    highway_end_time: float  #: [s]
    sumo_sequence: tuple[str, ...]  #: run-length compressed FSM states
    highway_sequence: tuple[str, ...]
    step_agreement: float  #: fraction of steps (over the longer episode) in the same state
    first_state_difference: int | None  #: first step index whose state differs
    first_position_difference: int | None  #: first step whose ego positions differ by > 1 cm
    #: largest distance between where the loop placed a pedestrian and where the
    #: backend's next snapshot shows it, over the episode [m] (NaN: not measured)
    sumo_misplacement_m: float = math.nan
    highway_misplacement_m: float = math.nan

    @property
    def outcome_agrees(self) -> bool:
        return self.sumo_outcome == self.highway_outcome

    @property
    def collision_agrees(self) -> bool:
        return (self.sumo_outcome == "collision") == (self.highway_outcome == "collision")

    @property
    def sequence_agrees(self) -> bool:
        return self.sumo_sequence == self.highway_sequence

    def as_row(self) -> dict:
        return {
            "seed": self.seed,
            "sumo_outcome": self.sumo_outcome,
            "highway_outcome": self.highway_outcome,
            "outcome_agrees": self.outcome_agrees,
            "collision_agrees": self.collision_agrees,
            "sequence_agrees": self.sequence_agrees,
            "step_agreement": round(self.step_agreement, 6),
            "sumo_end_time_s": self.sumo_end_time,
            "highway_end_time_s": self.highway_end_time,
            "first_state_difference": self.first_state_difference,
            "first_position_difference": self.first_position_difference,
            "sumo_misplacement_m": round(self.sumo_misplacement_m, 6),
            "highway_misplacement_m": round(self.highway_misplacement_m, 6),
            "sumo_sequence": " > ".join(self.sumo_sequence),
            "highway_sequence": " > ".join(self.highway_sequence),
        }


#: Ego positions closer than this count as the same [m]; chosen here: far
#: below anything a controller reacts to, far above float noise.
POSITION_TOLERANCE_M = 0.01


def compare(
    sumo: EpisodeResult,
    highway: EpisodeResult,
    sumo_misplacement_m: float = math.nan,
    highway_misplacement_m: float = math.nan,
) -> PairComparison:
    """How far one seed's two episodes agree (see the module docstring)."""
    if sumo.seed != highway.seed:
        raise ValueError(f"different seeds: {sumo.seed} and {highway.seed}")
    a = [r.state for r in sumo.steps]
    b = [r.state for r in highway.steps]
    longest = max(len(a), len(b))
    same = [x == y for x, y in zip(a, b, strict=False)]
    agreement = sum(same) / longest if longest else 1.0
    first_state = next((k for k, ok in enumerate(same) if not ok), None)
    if first_state is None and len(a) != len(b):
        first_state = min(len(a), len(b))
    first_pos = next(
        (
            k
            for k, (x, y) in enumerate(zip(sumo.steps, highway.steps, strict=False))
            if abs(x.s - y.s) > POSITION_TOLERANCE_M
        ),
        None,
    )
    return PairComparison(
        seed=sumo.seed,
        sumo_outcome=sumo.outcome,
        highway_outcome=highway.outcome,
        sumo_end_time=sumo.end_time,
        highway_end_time=highway.end_time,
        sumo_sequence=compress(a),
        highway_sequence=compress(b),
        step_agreement=agreement,
        first_state_difference=first_state,
        first_position_difference=first_pos,
        sumo_misplacement_m=sumo_misplacement_m,
        highway_misplacement_m=highway_misplacement_m,
    )


@dataclass(frozen=True)
class Agreement:
    """Agreement rates over many seeds."""

    episodes: int
    outcome: float  #: fraction of seeds with the same outcome
    collision: float  #: fraction of seeds that agree on collision / no collision
    sequence: float  #: fraction with identical compressed FSM state sequences
    step: float  #: mean per-step state agreement
    sumo_collisions: int
    highway_collisions: int
    sumo_finishes: int
    highway_finishes: int
    #: episodes in which a backend showed a pedestrian > POSITION_TOLERANCE_M
    #: away from where the loop placed it
    sumo_misplaced: int
    highway_misplaced: int
    #: of the episodes with different FSM sequences, those SUMO misplaced a pedestrian in
    sequence_differences_misplaced: int

    @staticmethod
    def of(pairs: Sequence[PairComparison]) -> Agreement:
        n = len(pairs)
        if n == 0:
            raise ValueError("no episodes to summarise")
        return Agreement(
            episodes=n,
            outcome=sum(p.outcome_agrees for p in pairs) / n,
            collision=sum(p.collision_agrees for p in pairs) / n,
            sequence=sum(p.sequence_agrees for p in pairs) / n,
            step=sum(p.step_agreement for p in pairs) / n,
            sumo_collisions=sum(p.sumo_outcome == "collision" for p in pairs),
            highway_collisions=sum(p.highway_outcome == "collision" for p in pairs),
            sumo_finishes=sum(p.sumo_outcome == "finished" for p in pairs),
            highway_finishes=sum(p.highway_outcome == "finished" for p in pairs),
            sumo_misplaced=sum(p.sumo_misplacement_m > POSITION_TOLERANCE_M for p in pairs),
            highway_misplaced=sum(p.highway_misplacement_m > POSITION_TOLERANCE_M for p in pairs),
            sequence_differences_misplaced=sum(
                not p.sequence_agrees and p.sumo_misplacement_m > POSITION_TOLERANCE_M
                for p in pairs
            ),
        )


class PlacementAudit:
    """Wraps a world: how far its snapshots show the pedestrians from where the loop put them."""

    def __init__(self, world) -> None:
        self._world = world
        self._street = None
        self._placed: dict[str, tuple[float, float]] = {}
        self.max_error_m = 0.0  #: [m]

    def reset(self, layout: EpisodeLayout) -> Snapshot:
        self._street, self._placed, self.max_error_m = layout.street, {}, 0.0
        return self._world.reset(layout)

    def apply(self, acceleration: float) -> None:
        self._world.apply(acceleration)

    def move_pedestrians(self, positions) -> None:
        self._placed = {p.id: network_xy(self._street, p.s, p.l) for p in positions}
        self._world.move_pedestrians(positions)

    def step(self) -> Snapshot | None:
        snap = self._world.step()
        for p in snap.pedestrians if snap is not None else ():
            x, y = self._placed[p.id]
            self.max_error_m = max(self.max_error_m, math.hypot(p.x - x, p.y - y))
        return snap


class PlacedAtResetSumoWorld:
    """The SUMO adapter with its first snapshot's pedestrians at the plan's positions.

    Wraps a :class:`~pedrisk_sumo.sumo.world.SumoStreetWorld` (it is not
    modified): the first snapshot reports every pedestrian where the episode
    loop places it before the first step (with zero velocity), and the
    velocities of the first step are computed from there. Used only to
    measure how much of the backends' difference that first snapshot makes.
    """

    def __init__(self, world) -> None:
        self._world = world
        self._plans: dict[str, tuple[float, float]] = {}
        self._first_step = False

    def reset(self, layout: EpisodeLayout) -> Snapshot:
        snap = self._world.reset(layout)
        street = layout.street
        self._plans = {p.id: network_xy(street, p.s, p.l) for p in layout.pedestrians}
        self._first_step = True
        peds = tuple(
            PedestrianView(p.id, *self._plans[p.id], 0.0, 0.0, p.radius) for p in snap.pedestrians
        )
        return dataclasses.replace(snap, pedestrians=peds)

    def apply(self, acceleration: float) -> None:
        self._world.apply(acceleration)

    def move_pedestrians(self, positions) -> None:
        self._world.move_pedestrians(positions)

    def step(self) -> Snapshot | None:
        snap = self._world.step()
        if snap is None or not self._first_step:
            return snap
        self._first_step = False
        dt = snap.step_length
        peds = tuple(
            dataclasses.replace(
                p, vx=(p.x - self._plans[p.id][0]) / dt, vy=(p.y - self._plans[p.id][1]) / dt
            )
            for p in snap.pedestrians
        )
        return dataclasses.replace(snap, pedestrians=peds)


def sumo_rounded_street(spec: ScenarioSpec) -> ScenarioSpec:
    """The scenario with its speed limit as SUMO's net stores it."""
    limit = round(spec.street.speed_limit_mps, SUMO_SPEED_DECIMALS)
    return dataclasses.replace(spec, street=dataclasses.replace(spec.street, speed_limit_mps=limit))


def run_sumo(
    spec: ScenarioSpec,
    controller: str,
    seed: int,
    session,
    *,
    fix_sumo_first_snapshot: bool = False,
) -> tuple[EpisodeResult, float]:
    """One episode on SUMO through ``session`` (optionally with the first snapshot
    fixed): the result and the largest pedestrian misplacement [m]."""
    from pedrisk_sumo.sumo.world import SumoStreetWorld

    world = SumoStreetWorld(session, spec)
    if fix_sumo_first_snapshot:
        world = PlacedAtResetSumoWorld(world)
    audit = PlacementAudit(world)
    result = drive(audit, generate(spec, seed), spec, make_controller(controller), controller)
    return result, audit.max_error_m


def run_highway(
    spec: ScenarioSpec,
    controller: str,
    seed: int,
    env: PedRiskStreetEnv | None = None,
    *,
    sumo_speed_limit: bool = False,
) -> tuple[EpisodeResult, float]:
    """One episode on highway-env (optionally with SUMO's rounded speed limit): the
    result and the largest pedestrian misplacement [m]; ``env`` (from
    :func:`~pedrisk_sumo.highway.world.make_env`) is reused when it fits."""
    if sumo_speed_limit:
        spec = sumo_rounded_street(spec)
    own = env is None or env.spec != spec
    if own:
        env = make_env(spec)
    try:
        audit = PlacementAudit(HighwayStreetWorld(env))
        result = drive(audit, generate(spec, seed), spec, make_controller(controller), controller)
        return result, audit.max_error_m
    finally:
        if own:
            env.close()


#: The comparisons :func:`cross_check_seed` makes: name -> (SUMO first snapshot
#: fixed, highway-env with SUMO's rounded speed limit). "as_is" compares the
#: two backends as they are; the others remove one known difference each.
COMPARISONS = {
    "as_is": (False, False),
    "sumo_first_snapshot_fixed": (True, False),
    "sumo_speed_limit": (False, True),
    "both_removed": (True, True),
}


def cross_check_seed(
    spec: ScenarioSpec, controller: str, seed: int, session, *, explain: bool = False
) -> dict[str, PairComparison]:
    """Run one seed on both backends and compare; ``explain`` adds the comparisons
    with the known differences removed (four episodes instead of two)."""
    names = list(COMPARISONS) if explain else ["as_is"]
    sumo: dict[bool, tuple[EpisodeResult, float]] = {}
    highway: dict[bool, tuple[EpisodeResult, float]] = {}
    out = {}
    for name in names:
        fixed, rounded = COMPARISONS[name]
        if fixed not in sumo:
            sumo[fixed] = run_sumo(spec, controller, seed, session, fix_sumo_first_snapshot=fixed)
        if rounded not in highway:
            highway[rounded] = run_highway(spec, controller, seed, sumo_speed_limit=rounded)
        (a, a_err), (b, b_err) = sumo[fixed], highway[rounded]
        out[name] = compare(a, b, a_err, b_err)
    return out
