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

The one known source of difference is on the SUMO side: SUMO's moveToXY
sometimes shows a sidewalk walker near the crosswalk's walking areas off the
position it was given, for a step (a phantom walking speed);
:class:`PlacementAudit` measures it (``*_misplacement_m``).
"""

from __future__ import annotations

import contextlib
import functools
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

from pedrisk_sumo.core.record import EpisodeResult
from pedrisk_sumo.core.snapshot import Snapshot
from pedrisk_sumo.episode import WorldFactory, run
from pedrisk_sumo.highway.frames import network_xy
from pedrisk_sumo.scenario.generator import EpisodeLayout
from pedrisk_sumo.scenario.spec import ScenarioSpec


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


def run_audited(
    spec: ScenarioSpec, controller: str, seed: int, world: WorldFactory
) -> tuple[EpisodeResult, float]:
    """One episode in the world ``world`` opens: the result and the largest
    pedestrian misplacement [m]."""
    audits: list[PlacementAudit] = []

    @contextlib.contextmanager
    def audited(spec: ScenarioSpec):
        with world(spec) as opened:
            audits.append(PlacementAudit(opened))
            yield audits[-1]

    result = run(spec, controller, seed, audited)
    return result, audits[-1].max_error_m


def cross_check_seed(spec: ScenarioSpec, controller: str, seed: int, session) -> PairComparison:
    """Run one seed on SUMO (in ``session``) and on highway-env and compare."""
    from pedrisk_sumo.highway.world import open_highway
    from pedrisk_sumo.sumo.world import open_street

    sumo, sumo_err = run_audited(
        spec, controller, seed, functools.partial(open_street, session=session)
    )
    highway, highway_err = run_audited(spec, controller, seed, open_highway)
    return compare(sumo, highway, sumo_err, highway_err)
