"""What an example run counts: contacts with pedestrians, SUMO's collisions of
the ego, red lights passed, and how long the ego stood and why.

The stands are checked independently of the controller's own reasons: a
stand longer than the bound on standing
(:data:`~pedrisk_sumo.core.standing.STANDING_BOUND_S`) is *explained* at a
step if the ego moves off (it is commanded to accelerate), SUMO shows a red
or yellow light ahead of the ego within
:data:`CAUSE_REACH_M`, a vehicle ahead within :data:`LEADER_REACH_M` (SUMO's leader), the
traffic rules giving way to a vehicle with right of way, or a pedestrian
whose body is in the ego's swept path within that reach (the ego's half
width plus the swept path's margin on a bend, 0.3 m) or who walks on, or
onto, a crossing of its path there (SUMO's lane and next edge of the person). :attr:`ExampleResult.unexplained_stands` lists
the stands with a step past the bound that nothing explains.

Contacts are counted for SUMO's own driver too, from SUMO's positions (the
ego's outline and every person within :data:`CONTACT_REACH_M` of its front):
SUMO's drivers see only the persons it walks on its crossings and walking
areas, and its collision check does not report a person a script moves with
``moveToXY`` off its footpaths (the city examples' jaywalkers), so a contact
there is the reference driver's, not SUMO's collision."""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import traci.constants as tc

from pedrisk_sumo.core.snapshot import Snapshot
from pedrisk_sumo.core.standing import STANDING_BOUND_S, STANDING_MPS, SWEPT_MARGIN_M
from pedrisk_sumo.core.traffic import GIVE_WAY, JUNCTION_BLOCKED, RED_STATES, YELLOW_STATES
from pedrisk_sumo.sumo.reader import sumo_footprint

#: A pedestrian moves at more than this when it is in contact [m/s]; chosen
#: here: SUMO's walkers stand at 0 and walk at 0.5 m/s or more even when
#: dawdling, so a contact below it is with a person standing still.
MOVING_MPS = 0.2
#: How far ahead of the ego's front a cause of a stand is looked for [m];
#: chosen here: the ego stops a few metres before a stop line, a leader or a
#: pedestrian (its yield's stop margin is 2 m), but an emergency stop for a
#: pedestrian stepping onto a crossing may leave it 15 m before the crossing
#: (seen in Berlin-Mitte), where it waits for the crossing to clear.
CAUSE_REACH_M = 20.0
#: A leader explains a stand within this gap [m]; chosen here: SUMO's min gap
#: (2.5 m) and a few metres more.
LEADER_REACH_M = 8.0
#: Persons this close to the front of SUMO's own driver's ego are checked for
#: contact [m]; chosen here: a car's length and more, so that a person at its
#: rear corner is within reach.
CONTACT_REACH_M = 10.0
#: A stand this much longer than the bound with no cause is unexplained [s];
#: chosen here: the creep takes the ego over the standing speed within a few steps.
STAND_SLACK_S = 0.5


@dataclass
class ExampleResult:
    """What happened in one run of an example."""

    example: str
    driver: str  #: the controller's name, or "sumo" for SUMO's own driver
    backend: str
    seed: int
    arrived: bool = False
    depart_time: float = math.nan  #: [s]
    end_time: float = math.nan  #: arrival, or when the run gave up [s]
    steps: int = 0  #: simulation steps with the ego in the simulation
    #: Wall time spent in simulationStep, the listener's work included [s].
    step_seconds: float = 0.0
    #: This process's CPU time in simulationStep [s]: SUMO's too on libsumo
    #: (in-process), only the client's on traci.
    step_cpu_seconds: float = 0.0
    attach_seconds: float = math.nan  #: wall time of attach_controller [s]
    #: Contacts (the outlines touch) with pedestrians who were moving / standing, by pedestrian.
    contacts_moving: Counter[str] = field(default_factory=Counter)
    contacts_standing: Counter[str] = field(default_factory=Counter)
    vehicle_collisions: int = 0  #: SUMO's collisions of the ego with a vehicle (each once)
    person_collisions: int = 0  #: SUMO's collisions of the ego with a person (each once)
    red_lights_passed: int = 0  #: stop lines the ego crossed at red
    closest: tuple[str | None, float] = (None, math.inf)  #: nearest pedestrian (id, gap [m])
    states: Counter[str] = field(default_factory=Counter)  #: control steps per FSM state
    limited_by: Counter[str] = field(default_factory=Counter)  #: control steps per traffic bound
    #: The longest stand: (duration [s], the handle's last reason in it, whom it waited for).
    longest_stand: tuple[float, str | None, str | None] = (0.0, None, None)
    #: Stands with a step past the bound that no cause explains (module
    #: docstring): (start [s], duration [s]).
    unexplained_stands: list[tuple[float, float]] = field(default_factory=list)
    #: SUMO persons walking in the simulation: the fewest and most during the ego's trip.
    persons_walking: tuple[int, int] = (0, 0)

    @property
    def travel_time(self) -> float:
        """From departure to arrival [s] (NaN if the ego did not arrive)."""
        return self.end_time - self.depart_time if self.arrived else math.nan

    @property
    def ms_per_step(self) -> float:
        """Wall time per step [ms]."""
        return 1000.0 * self.step_seconds / max(self.steps, 1)

    @property
    def cpu_ms_per_step(self) -> float:
        """This process's CPU time per step [ms] (see :attr:`step_cpu_seconds`)."""
        return 1000.0 * self.step_cpu_seconds / max(self.steps, 1)


class Observer:
    """Counts contacts, SUMO's collisions and red lights passed, each step."""

    def __init__(
        self, conn: Any, ego: str, result: ExampleResult, sumo_contacts: bool = True
    ) -> None:
        self._conn, self._ego, self._result = conn, ego, result
        self._in_contact: set[str] = set()
        self._lane = ""
        self._next_tls: tuple | None = None
        self._remaining = math.inf
        self._colliding: set[tuple[str, str]] = set()
        self._stand: list | None = None  #: [start, duration, unexplained, (reason, who)]
        self._sumo_contacts_on = sumo_contacts  #: count SUMO's own driver's contacts
        #: SUMO's own driver's ego's length and width, read when the persons
        #: near it are subscribed (None: not yet)
        self._ego_size: dict[int, float] | None = None
        self._radii: dict[str, float] = {}
        #: (time [s], positions by person) of the last step, for the speed of
        #: a person moved with ``moveToXY``: SUMO gives it the speed of its
        #: waiting stage, so a person is taken at the higher of SUMO's speed and
        #: its displacement's
        self._last_positions: tuple[float, dict] = (math.nan, {})

    def step(self, snap: Snapshot | None, handle: Any = None) -> None:
        conn, ego, res = self._conn, self._ego, self._result
        colliding = set()
        for c in conn.simulation.getCollisions():  # every step while they overlap: count once
            if ego in (c.collider, c.victim):
                pair = (c.collider, c.victim)
                colliding.add(pair)
                if pair in self._colliding:
                    continue
                other_type = c.victimType if c.collider == ego else c.colliderType
                if conn.vehicletype.getVehicleClass(other_type) == "pedestrian":
                    res.person_collisions += 1
                else:
                    res.vehicle_collisions += 1
        self._colliding = colliding
        lane = conn.vehicle.getLaneID(ego)
        if lane.startswith(":") and not self._lane.startswith(":") and self._next_tls:
            _, _, distance, state = self._next_tls
            if distance <= self._remaining + 1e-6 and state in RED_STATES:
                res.red_lights_passed += 1
        self._lane = lane
        tls = conn.vehicle.getNextTLS(ego)
        self._next_tls = tls[0] if tls else None
        self._remaining = conn.lane.getLength(lane) - conn.vehicle.getLanePosition(ego)
        walking = len(conn.person.getIDList())  # departed, not arrived
        lo, hi = res.persons_walking
        res.persons_walking = (walking if lo == hi == 0 else min(lo, walking), max(hi, walking))
        if snap is not None:
            self._contacts(snap)
            self._stands(snap, handle)
        elif self._sumo_contacts_on:
            self._sumo_contacts()

    def _stands(self, snap: Snapshot, handle: Any) -> None:
        res = self._result
        if snap.ego.speed >= STANDING_MPS:
            self._stand = None
            return
        now = snap.time
        if self._stand is None:
            self._stand = [now, 0.0, False, (None, None)]
        stand = self._stand
        stand[1] = now - stand[0]
        standing = handle.standing if handle is not None else None
        if standing is not None and standing.reason is not None:
            stand[3] = (standing.reason, standing.who)  # the last reason it stood for
        if stand[1] > res.longest_stand[0]:
            res.longest_stand = (stand[1], *stand[3])
        if stand[2]:
            res.unexplained_stands[-1] = (stand[0], stand[1])
        elif stand[1] > STANDING_BOUND_S + STAND_SLACK_S and not self._explained(snap, handle):
            stand[2] = True
            res.unexplained_stands.append((stand[0], stand[1]))

    def _explained(self, snap: Snapshot, handle: Any) -> bool:
        """A cause of standing in SUMO now (module docstring)."""
        conn, ego = self._conn, self._ego
        if handle is not None and handle.acceleration is not None and handle.acceleration > 0.0:
            return True  # it moves off
        tls = conn.vehicle.getNextTLS(ego)
        if tls and tls[0][2] <= CAUSE_REACH_M and tls[0][3] in RED_STATES | YELLOW_STATES:
            return True
        leader = conn.vehicle.getLeader(ego, LEADER_REACH_M)
        if leader and leader[0]:
            return True
        if handle is not None and handle.limited_by in (GIVE_WAY, JUNCTION_BLOCKED):
            return True
        path, s0 = snap.road.path, snap.ego.s
        crossings = {
            c.id for c in snap.crosswalks if c.s_end >= s0 and c.s_start <= s0 + CAUSE_REACH_M
        }
        half = 0.5 * snap.ego.footprint.width + SWEPT_MARGIN_M
        for q in snap.pedestrians:
            s, lat = path.project(q.x, q.y)
            ahead = s - s0
            if -q.radius <= ahead <= CAUSE_REACH_M + q.radius and abs(lat) <= half + q.radius:
                return True
            if crossings and (
                conn.person.getRoadID(q.id) in crossings
                or conn.person.getNextEdge(q.id) in crossings
            ):
                return True
        return False

    def _contacts(self, snap: Snapshot) -> None:
        footprint = snap.ego.footprint
        self._count_contacts(
            (p.id, footprint.distance_to(p.x, p.y) - p.radius, math.hypot(p.vx, p.vy))
            for p in snap.pedestrians
        )

    def _sumo_contacts(self) -> None:
        """Contacts of SUMO's own driver, from SUMO's positions (module docstring)."""
        conn, ego = self._conn, self._ego
        if self._ego_size is None:  # the persons near the ego, on either backend in one call
            conn.vehicle.subscribeContext(
                ego, tc.CMD_GET_PERSON_VARIABLE, CONTACT_REACH_M,
                [tc.VAR_POSITION, tc.VAR_SPEED],
            )  # fmt: skip
            self._ego_size = {
                tc.VAR_LENGTH: conn.vehicle.getLength(ego),
                tc.VAR_WIDTH: conn.vehicle.getWidth(ego),
            }
        footprint = sumo_footprint({
            tc.VAR_POSITION: conn.vehicle.getPosition(ego),
            tc.VAR_ANGLE: conn.vehicle.getAngle(ego),
            **self._ego_size,
        })  # fmt: skip
        near = conn.vehicle.getContextSubscriptionResults(ego) or {}
        now, last = conn.simulation.getTime(), self._last_positions
        positions = {pid: v[tc.VAR_POSITION] for pid, v in near.items()}
        self._count_contacts(
            (pid, footprint.distance_to(*xy) - self._radius(pid),
             max(near[pid][tc.VAR_SPEED], _displacement_speed(last, pid, xy, now)))
            for pid, xy in positions.items()
        )  # fmt: skip
        self._last_positions = (now, positions)

    def _radius(self, pid: str) -> float:
        """Half a person's width [m] (as the reader's), read once."""
        if pid not in self._radii:
            self._radii[pid] = 0.5 * self._conn.person.getWidth(pid)
        return self._radii[pid]

    def _count_contacts(self, gaps: Iterable[tuple[str, float, float]]) -> None:
        """Count the contacts among (person, gap to the ego's outline [m], speed [m/s])."""
        res = self._result
        touching = set()
        for pid, gap, speed in gaps:
            if gap < res.closest[1]:
                res.closest = (pid, gap)
            if gap < 0.0:
                touching.add(pid)
                if pid not in self._in_contact:
                    moving = speed > MOVING_MPS
                    (res.contacts_moving if moving else res.contacts_standing)[pid] += 1
        self._in_contact = touching


def _displacement_speed(last: tuple[float, dict], pid: str, xy: tuple, now: float) -> float:
    """A person's speed from its displacement since the last step [m/s] (0 if unknown)."""
    then, positions = last
    before = positions.get(pid)
    if before is None or not now > then:
        return 0.0
    return math.hypot(xy[0] - before[0], xy[1] - before[1]) / (now - then)
