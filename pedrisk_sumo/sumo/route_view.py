"""Small helpers for reading a SUMO net's lanes, junctions and crossings.

Shared by the two SUMO adapters: the street world (``world.py``) and the
reader of any net (``reader.py``, :class:`~pedrisk_sumo.sumo.reader.SumoReader`).
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from typing import Any

#: Consecutive lane shapes meet in a shared point; closer than this is the same point [m].
_SAME_POINT_M = 1e-6

#: SUMO names a junction's pedestrian crossings ":<junction>_c<index>".
_CROSSING_EDGE = re.compile(r":(.+)_c[0-9]+")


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
