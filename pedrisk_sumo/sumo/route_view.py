"""Reading any SUMO net around one vehicle into a core :class:`Snapshot`.

The street adapter (``world.py``) knows its 96 m street; this reader knows
nothing of the net. Each step it reads the world around the ego:

- **path**: a window of the ego's route as a :class:`PathFrame`: the lane
  shapes of the lane the ego is on, of the lanes it left within
  :data:`BEHIND_M`, and of the lanes ahead along its route (internal junction
  lanes included) for ``lookahead_m`` past the end of its lane. The window is
  rebuilt when the ego enters a new lane or its route changes; it keeps the arc
  lengths of the lanes it shares with the last window (``PathFrame.s_start``),
  so ``ego.s`` and every ``s`` a controller remembers stay in one frame for as
  long as the ego follows its lanes. A lane the window does not hold (a lane
  change, a teleport) starts a new window anchored at the ego's ``s`` in the
  old one, so ``s`` stays continuous there too.
- **kerbs**: lateral offsets of the outer edges of the vehicle lanes of the
  ego's road, both directions (the ego's edge and the edge running the other
  way between the same junctions).
- **crosswalks**: the crossing edges (``:<junction>_c<N>``, pedestrians only)
  of the junctions in the window whose walking line crosses the centre line of
  the ego's lane; their ``s`` interval is where their outline overlaps the lane.
- **speed limit**: the lowest lane speed over the comfortable braking distance
  ahead, so the ego slows for a turn (SUMO gives internal lanes the turn's
  speed) before it is in it.
- **vehicles** (any state; parked = stopped) and **persons** (walking or
  standing, not riding) within the sensor range of the ego's front bumper.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import shapely
from shapely.geometry import LineString, Polygon

from pedrisk_sumo.core.geometry import Footprint, PathFrame
from pedrisk_sumo.core.snapshot import (
    CrosswalkView,
    EgoView,
    PedestrianView,
    RoadView,
    Snapshot,
    VehicleView,
)
from pedrisk_sumo.core.zones import braking_distance

#: Lanes the ego has left are kept in the window while they end less than this
#: far behind its front bumper [m]; chosen here: more than a car length plus a
#: crossing, so the ego's body and a crossing it is on stay in the frame.
BEHIND_M = 30.0

#: Consecutive lane shapes meet in a shared point; closer than this is the same point [m].
_SAME_POINT_M = 1e-6

#: SUMO names a junction's pedestrian crossings ":<junction>_c<index>".
_CROSSING_EDGE = re.compile(r":(.+)_c[0-9]+")


@dataclass(frozen=True)
class _WindowLane:
    id: str
    s_start: float  #: [m]
    s_end: float  #: [m]
    max_speed: float  #: [m/s]


def navigation_to_heading(angle_deg: float) -> float:
    """SUMO's navigational angle (0 = north, clockwise) to radians ccw from +x."""
    return math.radians(90.0 - angle_deg)


def crossing_junction(conn: Any, edge: str) -> str | None:
    """The junction of a pedestrian crossing edge (``:<junction>_c<N>``, its lane
    for pedestrians only), or None if ``edge`` is not one."""
    match = _CROSSING_EDGE.fullmatch(edge)
    if match is None or tuple(conn.lane.getAllowed(f"{edge}_0")) != ("pedestrian",):
        return None
    return match.group(1)


def edge_of(lane: str) -> str:
    """The edge of a lane ID (``<edge>_<index>``)."""
    return lane.rsplit("_", 1)[0]


def junction_of_internal(lane: str) -> str:
    """The junction of an internal lane ID (``:<junction>_<link>_<index>``)."""
    return lane[1:].rsplit("_", 2)[0]


def lanes_ahead(conn: Any, first_lane: str, edges: Sequence[str], min_length: float) -> list[str]:
    """Lanes from ``first_lane`` along the route ``edges`` that follow its edge,
    internal junction lanes included, until they are ``min_length`` long or the
    route ends. Stops early where ``first_lane``'s successors have no
    connection onto the next edge (SUMO must change lanes first)."""
    lanes, total, k = [first_lane], conn.lane.getLength(first_lane), 0
    while total < min_length and k < len(edges):
        for link in conn.lane.getLinks(lanes[-1]):
            to_lane, via = link[0], link[4]
            if edge_of(to_lane) == edges[k]:
                nxt = via or to_lane
                break
        else:
            break
        lanes.append(nxt)
        total += conn.lane.getLength(nxt)
        if not nxt.startswith(":"):
            k += 1
    return lanes


def crossings_by_junction(conn: Any) -> dict[str, list[tuple[str, LineString, Polygon]]]:
    """Every pedestrian crossing of the net, by junction: (edge ID, walking line, outline)."""
    found: dict[str, list[tuple[str, LineString, Polygon]]] = {}
    for edge in conn.edge.getIDList():
        junction = crossing_junction(conn, edge)
        if junction is None:
            continue
        lane = f"{edge}_0"
        shape = conn.lane.getShape(lane)
        line = LineString([shape[0], shape[-1]])
        outline = line.buffer(0.5 * conn.lane.getWidth(lane), cap_style="flat")
        found.setdefault(junction, []).append((edge, line, outline))
    return found


def join_shapes(
    conn: Any, lanes: Sequence[str]
) -> tuple[tuple[tuple[float, float], ...], list[int]]:
    """The lanes' shapes as one polyline (a point shared by two lanes once), and
    the index of each lane's first point in it."""
    points: list[tuple[float, float]] = []
    starts = []
    for lane in lanes:
        shape = [(float(x), float(y)) for x, y in conn.lane.getShape(lane)]
        joined = bool(points) and math.dist(shape[0], points[-1]) <= _SAME_POINT_M
        starts.append(len(points) - 1 if joined else len(points))
        for point in shape:
            if not points or math.dist(point, points[-1]) > _SAME_POINT_M:
                points.append(point)
    return tuple(points), starts


class RouteReader:
    """Reads snapshots of the world around ``ego_id`` on any net."""

    def __init__(
        self,
        conn: Any,
        ego_id: str,
        sensor_range_m: float,
        lookahead_m: float,
        a_comfort_mps2: float,
        t_ramp_comfort_s: float,
    ) -> None:
        self._conn = conn
        self._ego = ego_id
        self._range = sensor_range_m
        self._lookahead = lookahead_m
        self._a_comfort, self._t_ramp = a_comfort_mps2, t_ramp_comfort_s
        self._crossings = crossings_by_junction(conn)
        self._dims: dict[str, tuple[float, float]] = {}
        self._radius: dict[str, float] = {}
        self._window: list[_WindowLane] = []
        self._lane: str | None = None
        self._route: tuple[str, ...] = ()
        self._road: RoadView | None = None
        self._crosswalks: tuple[CrosswalkView, ...] = ()

    @property
    def window_lanes(self) -> tuple[str, ...]:
        """Lane IDs of the current path window, in driving order."""
        return tuple(lane.id for lane in self._window)

    # -- the path window ----------------------------------------------------
    def _rebuild(self, lane: str, route: tuple[str, ...], x: float, y: float) -> None:
        """A new path window from ``lane`` (the ego's, its front at x, y) along ``route``."""
        conn = self._conn
        known = [w.id for w in self._window]
        index = conn.vehicle.getRouteIndex(self._ego)
        ahead = lanes_ahead(
            conn, lane, route[index + 1 :], conn.lane.getLength(lane) + self._lookahead
        )
        if lane in known:  # the ego followed its lanes: keep the frame
            i = known.index(lane)
            s_front = self._road.path.project(x, y)[0]
            behind = [w.id for w in self._window[:i] if w.s_end >= s_front - BEHIND_M]
            ids = behind + ahead
            points, starts = join_shapes(conn, ids)
            s_origin = self._window[i - len(behind)].s_start
        else:  # a new lane: anchor the new window at the ego's s in the old one
            ids = ahead
            points, starts = join_shapes(conn, ids)
            s_local = PathFrame(points).project(x, y)[0]
            s_old = self._road.path.project(x, y)[0] if self._road is not None else s_local
            s_origin = s_old - s_local
        path = PathFrame(points, s_start=s_origin)
        vertex_s = [s_origin]
        for (ax, ay), (bx, by) in zip(points, points[1:], strict=False):
            vertex_s.append(vertex_s[-1] + math.hypot(bx - ax, by - ay))
        bounds = [vertex_s[k] for k in starts] + [path.s_end]
        self._window = [
            _WindowLane(lid, bounds[k], bounds[k + 1], conn.lane.getMaxSpeed(lid))
            for k, lid in enumerate(ids)
        ]
        self._lane, self._route = lane, route
        self._road = self._road_view(lane, ids, path)
        self._crosswalks = self._crosswalks_on(ids, path, 0.5 * self._road.lane_width)

    def _road_view(self, lane: str, window: Sequence[str], path: PathFrame) -> RoadView:
        conn = self._conn
        # kerbs of the ego's road; on a junction, of the road it drives onto
        start = window.index(lane)
        normal = next((w for w in window[start:] if not w.startswith(":")), None)
        normal = normal or next(w for w in reversed(window[:start]) if not w.startswith(":"))
        edge, index = edge_of(normal), int(normal.rsplit("_", 1)[1])
        widths = _vehicle_lane_widths(conn, edge)
        half = 0.5 * conn.lane.getWidth(normal)
        right = -(half + sum(w for i, w in widths.items() if i < index))
        left = half + sum(w for i, w in widths.items() if i > index)
        opposite = _opposite_edge(conn, edge)
        if opposite is not None:
            left += sum(_vehicle_lane_widths(conn, opposite).values())
        return RoadView(
            path=path,
            lane_width=conn.lane.getWidth(lane),
            kerb_offsets=(right, left),
            speed_limit=conn.lane.getMaxSpeed(lane),
            end_s=path.s_end,
        )

    def _crosswalks_on(
        self, window: Sequence[str], path: PathFrame, half_width: float
    ) -> tuple[CrosswalkView, ...]:
        conn = self._conn
        junctions: set[str] = set()
        for lane in window:
            if lane.startswith(":"):
                junctions.add(junction_of_internal(lane))
            else:
                edge = edge_of(lane)
                junctions.update((conn.edge.getFromJunction(edge), conn.edge.getToJunction(edge)))
        centre = LineString(path.points)
        corridor = centre.buffer(half_width, cap_style="flat")
        found = []
        for junction in junctions:
            for edge, line, outline in self._crossings.get(junction, ()):
                if not line.intersects(centre):  # it crosses another road of the junction
                    continue
                cut = corridor.intersection(outline)
                ss = [path.project(px, py)[0] for px, py in shapely.get_coordinates(cut)]
                polygon = tuple((float(px), float(py)) for px, py in outline.exterior.coords[:-1])
                found.append(CrosswalkView(edge, min(ss), max(ss), polygon))
        return tuple(sorted(found, key=lambda c: c.s_start))

    # -- one step -----------------------------------------------------------
    def snapshot(self) -> Snapshot:
        """The world around the ego now (the ego must be in the simulation)."""
        conn, ego = self._conn, self._ego
        x, y = conn.vehicle.getPosition(ego)
        lane = conn.vehicle.getLaneID(ego)
        route = tuple(conn.vehicle.getRoute(ego))
        if lane and (lane != self._lane or route != self._route or self._road is None):
            self._rebuild(lane, route, x, y)
        road = self._road
        if road is None:
            raise RuntimeError(f"vehicle {ego!r} is on no lane (teleporting?)")
        s = road.path.project(x, y)[0]
        speed = conn.vehicle.getSpeed(ego)
        ego_view = EgoView(
            ego,
            self._footprint(ego, x, y),
            s,
            speed,
            conn.vehicle.getAcceleration(ego),
        )
        horizon = s + braking_distance(speed, self._a_comfort, self._t_ramp)
        limit = min(
            (w.max_speed for w in self._window if w.s_end > s and w.s_start <= horizon),
            default=road.speed_limit,
        )
        return Snapshot(
            time=conn.simulation.getTime(),
            step_length=conn.simulation.getDeltaT(),
            ego=ego_view,
            vehicles=self._vehicles(x, y),
            pedestrians=self._pedestrians(x, y),
            road=RoadView(road.path, road.lane_width, road.kerb_offsets, limit, road.end_s),
            crosswalks=self._crosswalks,
        )

    def _footprint(self, vid: str, x: float, y: float) -> Footprint:
        conn = self._conn
        if vid not in self._dims:
            self._dims[vid] = (conn.vehicle.getLength(vid), conn.vehicle.getWidth(vid))
        length, width = self._dims[vid]
        heading = navigation_to_heading(conn.vehicle.getAngle(vid))
        return Footprint.from_front(x, y, heading, length, width)

    def _vehicles(self, ex: float, ey: float) -> tuple[VehicleView, ...]:
        conn, out = self._conn, []
        for vid in conn.vehicle.getIDList():
            if vid == self._ego:
                continue
            x, y = conn.vehicle.getPosition(vid)
            reach = sum(self._dims.get(vid, (_REACH_UNKNOWN_M, 0.0)))
            if math.hypot(x - ex, y - ey) > self._range + reach:
                continue
            footprint = self._footprint(vid, x, y)
            if footprint.distance_to(ex, ey) > self._range:
                continue
            out.append(
                VehicleView(vid, footprint, conn.vehicle.getSpeed(vid), conn.vehicle.isStopped(vid))
            )
        return tuple(out)

    def _pedestrians(self, ex: float, ey: float) -> tuple[PedestrianView, ...]:
        conn, out = self._conn, []
        for pid in conn.person.getIDList():
            x, y = conn.person.getPosition(pid)
            if pid not in self._radius:
                self._radius[pid] = 0.5 * conn.person.getWidth(pid)
            radius = self._radius[pid]
            if math.hypot(x - ex, y - ey) > self._range + radius or conn.person.getVehicle(pid):
                continue
            speed = conn.person.getSpeed(pid)
            heading = navigation_to_heading(conn.person.getAngle(pid))
            out.append(
                PedestrianView(
                    pid, x, y, speed * math.cos(heading), speed * math.sin(heading), radius
                )
            )
        return tuple(out)


#: Reach of a vehicle not yet measured, for the range pre-filter [m]; chosen
#: here: longer than a bus or an articulated lorry (18.75 m) plus its width.
_REACH_UNKNOWN_M = 25.0


def _vehicle_lane_widths(conn: Any, edge: str) -> dict[int, float]:
    """Widths of the lanes of ``edge`` that are not pedestrians-only, by index [m]."""
    out = {}
    for i in range(conn.edge.getLaneNumber(edge)):
        lane = f"{edge}_{i}"
        if tuple(conn.lane.getAllowed(lane)) != ("pedestrian",):
            out[i] = conn.lane.getWidth(lane)
    return out


def _opposite_edge(conn: Any, edge: str) -> str | None:
    """An edge running the other way between the same two junctions, if any."""
    start, end = conn.edge.getFromJunction(edge), conn.edge.getToJunction(edge)
    for other in conn.junction.getOutgoingEdges(end):
        if not other.startswith(":") and conn.edge.getToJunction(other) == start:
            return other
    return None
