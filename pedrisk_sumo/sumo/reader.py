"""The one SUMO reader: the world around one vehicle as a core :class:`Snapshot`.

:class:`SumoReader` reads, each step, what a controller needs about the world
around the ego, on any net, with as few TraCI calls as the data allow:

- **objects**: with a sensor range, two context subscriptions around the
  ego's front (:class:`~pedrisk_sumo.sumo.subscriptions.ContextObjects`), so
  one step's results for every vehicle and person within the read range, the
  ego included, arrive with the step, whatever the size of the net; without
  one (the whole simulation: the street), one subscription per object
  (:class:`~pedrisk_sumo.sumo.subscriptions.SubscribedObjects`), where vehicles
  that never move again are read once (:meth:`SumoReader.hold`). Vehicles are
  reported when their outline is within the sensor range of the ego's front
  bumper, persons (not riding) when their body is.
- **person velocities**: SUMO's ``person.getSpeed`` is the speed along the
  lane a person is mapped to, and a person placed with ``person.moveToXY``
  walks across lanes (a jaywalker crossing at 1.4 m/s reads 0 m/s for seconds).
  The rule: a person moves at SUMO's speed and angle unless it was read on the
  previous step too and its displacement since, divided by the time between the
  two readings, differs from SUMO's velocity by more than
  :data:`SPEED_MISMATCH_MPS`: then at that displacement's velocity (SUMO's
  walkers keep SUMO's clean velocity, moved persons get the one they show). A
  person read for the first time moves at SUMO's velocity (0 for a person just
  placed; 0 when SUMO's velocities are not trusted); a displacement faster than
  :data:`PLAUSIBLE_PED_SPEED_MPS` is
  SUMO re-placing a person, and its velocity keeps its last value. Persons are
  read :data:`PERSON_READ_MARGIN_M` beyond the sensor range, so one walking
  into range has had its displacement measured before it is reported. An
  adapter that places every person itself may pass where it placed them
  (:meth:`SumoReader.snapshot`'s ``placed``): a person's displacement is then
  measured between its placements, not SUMO's positions, which SUMO may show
  up to 2 m off for a step on a walking area (a jump that, below the plausible
  speed, would read as a sideways dash); positions stay SUMO's.
- **where SUMO walks a person** (with a route window and a sensor range):
  its lane (a sidewalk, a junction's walking area, a crossing), the edge it
  walks onto next and whether it stands waiting, as a
  :class:`~pedrisk_sumo.core.snapshot.PedestrianPlace`; and for the
  crossings within the sensor range whether pedestrians may walk onto them now
  (:meth:`RoadReader.with_walk <pedrisk_sumo.sumo.road.RoadReader.with_walk>`).
  A person has a place only while SUMO walks it on its lanes: its position is
  on the lane SUMO names (within :data:`ON_LANE_TOLERANCE_M`,
  :data:`ON_WALKING_AREA_TOLERANCE_M` of a walking area) and its
  velocity is SUMO's (the rule above); a person moved with ``moveToXY``
  across a road has none (the controller then assumes it may go anywhere).
- **path**: a :class:`PathSource`:
  :class:`~pedrisk_sumo.sumo.route_window.RouteWindow` follows the ego's
  route on any net (the lane shapes of a window of lanes around the ego, kerbs,
  crossings found lazily junction by junction, lane speed limits along it);
  :class:`FixedPath` is a path known in advance (a street laid out by its
  adapter).
- **traffic** (with a route window,
  :class:`~pedrisk_sumo.sumo.traffic_reader.TrafficReader`): SUMO's leader and its safe
  following speed, the links (junctions) ahead with their signal state and
  right of way, and SUMO's stop speed before them, as a
  :class:`~pedrisk_sumo.core.snapshot.TrafficView` (decided on by
  :func:`pedrisk_sumo.core.traffic.traffic_limit`).

Variables are named by ``traci.constants`` (libsumo uses the same numbers).
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping
from typing import Any, Protocol

import shapely
import traci.constants as tc
from sumolib.geomhelper import fromNaviDegree  # navigational degrees to radians ccw from +x

from pedrisk_sumo.core.geometry import Footprint
from pedrisk_sumo.core.snapshot import (
    ON_CROSSING,
    ON_SIDEWALK,
    ON_WALKING_AREA,
    CrosswalkView,
    EgoView,
    PedestrianPlace,
    PedestrianView,
    RoadView,
    Snapshot,
    VehicleView,
    pedestrian_view,
    remember_discs,
)
from pedrisk_sumo.sumo.route_window import RouteWindow
from pedrisk_sumo.sumo.subscriptions import (
    EGO_POSE_VARS,
    PERSON_PLACE_VARS,
    PERSON_POSITION_VARS,
    PERSON_VARS,
    VEHICLE_VARS,
    ContextObjects,
    ObjectSource,
    SubscribedObjects,
)
from pedrisk_sumo.sumo.traffic_reader import TrafficReader

#: Persons are read this far beyond the sensor range [m]; chosen here: more
#: than the ego (14 m/s at 50 km/h) and a runner (3 m/s) close up in a 0.1 s
#: step, so a person has two readings before it is within range.
PERSON_READ_MARGIN_M = 5.0

#: SUMO's velocity of a person (its speed and angle) is trusted while it is
#: within this of the person's displacement over the last step divided by the
#: step [m/s]; beyond, the displacement's velocity is used. Chosen here: SUMO's
#: walkers dodge each other sideways at a few tenths of a metre per second,
#: which the displacement reads as noise across the road; a person moved with
#: moveToXY that SUMO reads at 0-0.2 m/s walks at 1 m/s or more.
SPEED_MISMATCH_MPS = 0.5

#: A person's displacement faster than this over a step is SUMO re-placing it,
#: not a walk [m/s]: its velocity keeps its last value. Chosen here:
#: above a sprinting adult (7-10 m/s); SUMO shows
#: a person moved with moveToXY on a walking area up to 2 m off for a moment,
#: and the jump back reads as 15-22 m/s.
PLAUSIBLE_PED_SPEED_MPS = 10.0

#: A person is on the sidewalk or crossing SUMO names while its position is no
#: farther than this outside it (half its width each side of its centre line)
#: [m]; chosen here: SUMO's walkers keep to their lane's width (its striping
#: model), and a person moved with moveToXY into the road is metres off the
#: sidewalk SUMO maps it to.
ON_LANE_TOLERANCE_M = 0.5
#: The same for a walking area (a junction's corner), outside its outline [m];
#: chosen here: SUMO lets a crowd waiting there for a crossing stand up to 2 m
#: outside the walking area's outline (measured on the city example at rush
#: hour: 1.0-2.0 m for persons queueing at a red crossing).
ON_WALKING_AREA_TOLERANCE_M = 2.5

#: SUMO's IDs of a junction's crossings and walking areas (``:<junction>_c<N>``,
#: ``:<junction>_w<N>``).
_CROSSING = re.compile(r":.+_c[0-9]+")
_WALKING_AREA = re.compile(r":.+_w[0-9]+")

#: Vehicles are read this far beyond the sensor range [m], since the range
#: test is on their outline and SUMO's on their front bumper; chosen here:
#: longer than an articulated bus or lorry (18.75 m) plus its width.
VEHICLE_READ_MARGIN_M = 25.0


#: :meth:`SumoReader.status` values.
READING, NEW_SIMULATION, LOST = "reading", "new simulation", "lost"


class PathSource(Protocol):
    """Where the ego's path comes from: :class:`RouteWindow` or :class:`FixedPath`."""

    road: RoadView | None
    crosswalks: tuple[CrosswalkView, ...]
    #: Walking-area lanes that overlap the ego's lane (SUMO may walk persons across it).
    walking_areas: frozenset[str]
    #: Whether it follows the ego's lane, lane position and route (read only then).
    uses_lanes: bool

    def update(self, lane: str, route_id: str, x: float, y: float) -> None:
        """Follow the ego onto ``lane`` (its front at x, y); ``route_id`` its route now."""

    def s_of(self, lane: str, lane_pos: float, x: float, y: float) -> float:
        """The arc length of the ego's front (on ``lane`` at ``lane_pos``, at x, y)."""

    def crosswalks_near(self, s_lo: float, s_hi: float) -> tuple[CrosswalkView, ...]:
        """The crosswalks, with who may walk now for those overlapping [s_lo, s_hi]."""


class FixedPath:
    """A path known in advance: the street's, laid out by its adapter."""

    uses_lanes = False
    walking_areas: frozenset[str] = frozenset()

    def __init__(self, road: RoadView, crosswalks: tuple[CrosswalkView, ...]) -> None:
        self.road = road
        self.crosswalks = crosswalks

    def update(self, lane: str, route_id: str, x: float, y: float) -> None:
        """The path does not move."""

    def s_of(self, lane: str, lane_pos: float, x: float, y: float) -> float:
        """The ego's arc length: the projection of its front on the path."""
        return self.road.path.project(x, y)[0]

    def crosswalks_near(self, s_lo: float, s_hi: float) -> tuple[CrosswalkView, ...]:
        """The crosswalks as laid out (who may walk is not read)."""
        return self.crosswalks


class SumoReader:
    """Reads snapshots of the world around ``ego_id``.

    ``path`` is where the ego's path comes from (default: a
    :class:`RouteWindow` reaching ``lookahead_m`` past the ego's lane).
    ``sensor_range_m`` is the radius objects are reported in (None: the whole
    net). ``person_radius_m`` is every person's body radius (None: half its
    width in SUMO). ``trust_sumo_speed=False`` takes every person's velocity
    from its displacement (for an adapter that moves every person itself).
    ``traffic`` reads leaders, signals and right of way (needs a
    :class:`RouteWindow`).
    """

    def __init__(
        self,
        conn: Any,
        ego_id: str,
        sensor_range_m: float | None,
        *,
        lookahead_m: float = 100.0,
        path: PathSource | None = None,
        person_radius_m: float | None = None,
        trust_sumo_speed: bool = True,
        traffic: bool = True,
    ) -> None:
        self._conn = conn
        self._ego = ego_id
        self._range = math.inf if sensor_range_m is None else sensor_range_m
        self._path = path if path is not None else RouteWindow(conn, ego_id, lookahead_m)
        if traffic and not isinstance(self._path, RouteWindow):
            raise ValueError("reading traffic needs the route window (path=None)")
        self._person_radius = person_radius_m
        self._trust_sumo = trust_sumo_speed
        self._lookahead = lookahead_m
        self._dt = conn.simulation.getDeltaT()
        self._views: dict[str, tuple[dict, VehicleView]] = {}
        self._held: tuple[dict, tuple[VehicleView, ...]] = ({}, ())  #: held readings, views
        self._vehicle_tuple: tuple[VehicleView, ...] = ()  #: the last vehicles reported
        self._persons: dict[str, tuple[float, float]] | None = None  #: last positions (a range)
        self._persons_time: float | None = None
        self._radii: dict[str, float] = {}
        #: Each person reported on the last reading: what its view was made of, and the view.
        self._ped_views: dict[str, tuple] = {}
        self._traffic = TrafficReader(conn, ego_id, lookahead_m) if traffic else None
        person_vars = PERSON_VARS if trust_sumo_speed else PERSON_POSITION_VARS
        #: Where SUMO walks each person is read along a route, within a range.
        self._places = bool(trust_sumo_speed and self._path.uses_lanes and sensor_range_m)
        if self._places:
            person_vars = (*person_vars, *PERSON_PLACE_VARS)
        #: lane -> where a person on it may be: its outline widened by the tolerance
        self._lane_areas: dict[str, Any] = {}
        self._objects: ObjectSource = (
            SubscribedObjects(
                conn, ego_id, person_vars, VEHICLE_VARS if self._path.uses_lanes else EGO_POSE_VARS
            )
            if sensor_range_m is None
            else ContextObjects(
                conn,
                ego_id,
                sensor_range_m + VEHICLE_READ_MARGIN_M,
                sensor_range_m + PERSON_READ_MARGIN_M,
                person_vars,
            )
        )
        self._read: tuple[dict, dict] | None = None  #: results read by status()
        #: Riding persons are left out where the source reads whom they ride with.
        self._riding_var = tc.VAR_VEHICLE if tc.VAR_VEHICLE in self._objects.person_vars else None

    def hold(self, vehicle_ids: Iterable[str]) -> None:
        """Read these vehicles once, now, and keep their views: they do not move
        for as long as the simulation runs (parked cars whose stop outlasts it).
        Only a reader of the whole simulation (``sensor_range_m=None``) holds."""
        if not isinstance(self._objects, SubscribedObjects):
            raise ValueError("only a reader of the whole simulation holds vehicles")
        self._objects.hold(vehicle_ids)

    def close(self) -> None:
        """Drop the subscriptions and the anchor (if the simulation still has them)."""
        self._objects.close()

    def status(self) -> str:
        """:data:`READING` while the ego is among the objects read;
        :data:`NEW_SIMULATION` once the simulation is not the one the reader was
        made in (a load); :data:`LOST` when the ego is not among them (it left
        the simulation, or jumped out of its context: a teleport; the context
        then moves to it). The results read here serve the next :meth:`snapshot`."""
        objects = self._objects
        self._read = objects.read()
        if self._ego in self._read[0]:
            return READING
        self._read = None
        if objects.gone():
            return NEW_SIMULATION
        if self._ego in self._conn.vehicle.getIDList():
            objects.find()
        return LOST

    @property
    def path(self) -> PathSource:
        return self._path

    # -- one step -----------------------------------------------------------
    def snapshot(self, placed: Mapping[str, tuple[float, float]] | None = None) -> Snapshot:
        """The world around the ego now (the ego must be in the simulation).

        ``placed``: where the adapter put persons for this step (x, y), for
        those it moves itself; their velocities come from the displacement of
        these placements (module docstring)."""
        conn, ego = self._conn, self._ego
        read = self._read if self._read is not None else self._objects.read()
        self._read = None
        vehicles, persons = read
        raw = vehicles.get(ego)
        if raw is None:
            raise RuntimeError(f"vehicle {ego!r} is not among the objects read (see status())")
        (x, y) = raw[tc.VAR_POSITION]
        self._objects.follow(x, y)
        lane, lane_pos = "", 0.0
        if self._path.uses_lanes:
            lane, lane_pos = raw[tc.VAR_LANE_ID], raw[tc.VAR_LANEPOSITION]
            if lane:
                self._path.update(lane, raw[tc.VAR_ROUTE_ID], x, y)
        road = self._path.road
        if road is None:
            raise RuntimeError(f"vehicle {ego!r} is on no lane (teleporting?)")
        footprint = sumo_footprint(raw)
        s = self._path.s_of(lane, lane_pos, x, y)
        speed = raw[tc.VAR_SPEED]
        ego_view = EgoView(ego, footprint, s, speed, raw[tc.VAR_ACCELERATION])
        now = conn.simulation.getTime()
        traffic = None
        if self._traffic is not None and lane:
            traffic = self._traffic.read(self._path, lane, lane_pos, speed, vehicles)
        crosswalks = self._path.crosswalks_near(s - raw[tc.VAR_LENGTH], s + self._range)
        return Snapshot(
            time=now,
            step_length=self._dt,
            ego=ego_view,
            vehicles=self._vehicles(vehicles, (x, y)),  # the front bumper's centre
            pedestrians=self._pedestrians(persons, (x, y), now, placed),
            road=road,
            crosswalks=crosswalks,
            traffic=traffic,
        )

    def _vehicles(self, results: dict, front: tuple[float, float]) -> tuple[VehicleView, ...]:
        """Every vehicle but the ego whose outline is within range, held ones
        included, in SUMO's order (by ID). A vehicle whose readings are unchanged
        keeps its view (a parked car's geometry is derived once), and the same
        views in the same order are the same tuple (perception keeps the corners
        of the last tuple it saw)."""
        held = self._objects.held
        if held is not self._held[0]:  # held views, made once
            self._held = (held, tuple(_vehicle_view(vid, raw) for vid, raw in held.items()))
        held_views = self._held[1]
        if len(results) == 1 and self._ego in results:  # nothing moving but the ego
            return held_views
        out, views, kept = [], self._views, {}
        everything = math.isinf(self._range)
        for vid, raw in results.items():
            if vid == self._ego:
                continue
            cached = views.get(vid)
            if cached is None or cached[0] != raw:
                cached = (raw, _vehicle_view(vid, raw))
            kept[vid] = cached
            if everything or cached[1].footprint.distance_to(*front) <= self._range:
                out.append(cached[1])
        self._views = kept
        if held_views:
            out = sorted([*held_views, *out], key=lambda v: v.id)
        last = self._vehicle_tuple
        if len(out) == len(last) and all(a is b for a, b in zip(out, last, strict=True)):
            return last
        self._vehicle_tuple = tuple(out)
        return self._vehicle_tuple

    def _radius(self, pid: str) -> float:
        """Half a person's width [m], read once."""
        if pid not in self._radii:
            self._radii[pid] = 0.5 * self._conn.person.getWidth(pid)
        return self._radii[pid]

    def _pedestrians(
        self,
        results: dict,
        front: tuple[float, float],
        now: float,
        placed: Mapping[str, tuple[float, float]] | None = None,
    ) -> tuple[PedestrianView, ...]:
        """Every person within range who is not riding, with the velocity rule above.
        A person read as on the last step (the same two positions, SUMO's same
        speed and angle) keeps its view: a standing person's is made once. The
        tuple's discs are handed over with it (:func:`remember_discs`)."""
        first = self._persons_time is None
        dt = 0.0 if first else now - self._persons_time
        if abs(dt - self._dt) < 1e-9:  # one step: the step length, not the difference's rounding
            dt = self._dt
        # Each person's last reading: (position, the tracked position before, dt,
        # SUMO's speed and angle if trusted, view, tracked position: its placement
        # if given, else its position, where SUMO walks it as read (lane, next
        # edge, waiting, on a walking area of the path) and its disc: x, y,
        # radius); with a range, the tracked positions of all persons read.
        views, made, out, flat, hypot = self._ped_views, {}, [], [], math.hypot
        fx, fy = front
        reach = None if math.isinf(self._range) else self._range
        positions: dict | None = None if reach is None else {}
        last = self._persons
        trust, riding, radius_all = self._trust_sumo, self._riding_var, self._person_radius
        position, speed_var, angle_var = tc.VAR_POSITION, tc.VAR_SPEED, tc.VAR_ANGLE
        places, areas = self._places, self._path.walking_areas
        lane_var, next_var, wait_var = tc.VAR_LANE_ID, tc.VAR_NEXT_EDGE, tc.VAR_WAITING_TIME
        for pid, raw in results.items():
            if riding is not None and raw[riding]:
                continue
            xy = raw[position]
            track = xy if placed is None else placed.get(pid, xy)
            cached = views.get(pid)
            if positions is None:  # every person is reported, so its last reading is its view's
                before = None if first or cached is None else cached[5]
            else:
                positions[pid] = track
                before = None if first else last.get(pid)
                radius = radius_all or self._radius(pid)
                if hypot(xy[0] - fx, xy[1] - fy) > reach + radius:
                    continue
            sumo = (raw[speed_var], raw[angle_var]) if trust else None
            where = None
            if places:
                lane = raw[lane_var]
                where = (lane, raw[next_var], raw[wait_var] > 0.0, lane in areas)
            if (
                cached is None
                or cached[0] != xy
                or cached[5] != track
                or cached[1] != before
                or cached[2] != dt
                or cached[3] != sumo
                or cached[6] != where
            ):
                x, y = xy
                radius = radius_all or self._radius(pid)
                moved = before is not None and dt > 0.0
                if moved:
                    mx, my = (track[0] - before[0]) / dt, (track[1] - before[1]) / dt
                    moved = hypot(mx, my) <= PLAUSIBLE_PED_SPEED_MPS  # else re-placed
                if moved and not trust:
                    vx, vy = mx, my
                elif before is not None and dt > 0.0 and cached is not None and not moved:
                    vx, vy = cached[4].vx, cached[4].vy  # a re-placement keeps the velocity
                elif trust:
                    speed, heading = sumo[0], fromNaviDegree(sumo[1])
                    vx, vy = speed * math.cos(heading), speed * math.sin(heading)
                    if moved and hypot(mx - vx, my - vy) > SPEED_MISMATCH_MPS:
                        vx, vy = mx, my
                        where = None  # moved by someone else: SUMO does not walk it
                else:
                    vx, vy = 0.0, 0.0  # no displacement yet: a person just placed stands
                place = self._place(xy, where) if where is not None else None
                view = pedestrian_view(pid, x, y, vx, vy, radius, place)
                cached = (xy, before, dt, sumo, view, track, where, (x, y, radius))
            made[pid] = cached
            out.append(cached[4])
            flat += cached[7]
        self._persons, self._persons_time, self._ped_views = positions, now, made
        pedestrians = tuple(out)
        remember_discs(pedestrians, flat)
        return pedestrians

    def _place(
        self, xy: tuple[float, float], where: tuple[str, str, bool, bool]
    ) -> PedestrianPlace | None:
        """Where SUMO walks a person on ``lane`` (next edge ``next_edge``,
        waiting or not, on a walking area that overlaps the ego's lane or
        not), if its position ``xy`` is on that lane (module docstring)."""
        lane, next_edge, waiting, in_path = where
        if not lane:  # not walking (riding, or a stage without a lane)
            return None
        area = self._lane_areas.get(lane)
        if area is None:  # the lane's outline widened by the tolerance, read once
            conn, shape = self._conn, self._conn.lane.getShape(lane)
            if _WALKING_AREA.fullmatch(lane.rsplit("_", 1)[0]):
                area = shapely.Polygon(shape).buffer(ON_WALKING_AREA_TOLERANCE_M)
            else:
                half = 0.5 * conn.lane.getWidth(lane)
                area = shapely.LineString(shape).buffer(half + ON_LANE_TOLERANCE_M)
            shapely.prepare(area)
            self._lane_areas[lane] = area
        if not shapely.contains_xy(area, *xy):
            return None  # off the lane SUMO maps it to: moved there by someone else
        edge = lane.rsplit("_", 1)[0]
        if _CROSSING.fullmatch(edge):
            return PedestrianPlace(ON_CROSSING, edge, waiting)
        if _WALKING_AREA.fullmatch(edge):
            onto = next_edge if _CROSSING.fullmatch(next_edge) else None
            return PedestrianPlace(ON_WALKING_AREA, onto, waiting, in_path)
        return PedestrianPlace(ON_SIDEWALK, None, waiting)


def sumo_footprint(raw: Mapping[int, Any]) -> Footprint:
    """A vehicle's outline from SUMO's variables of it (by ``traci.constants``
    number): its front-bumper centre ``VAR_POSITION``, its navigational
    ``VAR_ANGLE`` [degrees], ``VAR_LENGTH`` and ``VAR_WIDTH`` [m]."""
    (x, y), heading = raw[tc.VAR_POSITION], fromNaviDegree(raw[tc.VAR_ANGLE])
    return Footprint.from_front(x, y, heading, raw[tc.VAR_LENGTH], raw[tc.VAR_WIDTH])


def _vehicle_view(vid: str, raw: dict) -> VehicleView:
    footprint = sumo_footprint(raw)
    return VehicleView(vid, footprint, raw[tc.VAR_SPEED], bool(raw[tc.VAR_STOPSTATE] & 1))
