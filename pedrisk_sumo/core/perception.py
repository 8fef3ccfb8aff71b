"""What the ego's sensor sees: a visibility polygon and what lies inside it.

The sensor sits at the ego's front-bumper centre, looks along the ego's heading
with range ``r_visible_m`` and a viewing angle ``fov_deg`` (paper sec. III:
"within the visible range r_visible and the viewing angle"). Every other
vehicle, parked or moving, occludes. A pedestrian is seen when some part of its
body is inside the visible region; a vehicle when some part of its outline is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon

from pedrisk_sumo.core.geometry import Footprint
from pedrisk_sumo.core.snapshot import (
    CrosswalkView,
    PedestrianView,
    Snapshot,
    VehicleView,
)


@dataclass(frozen=True)
class SensorParams:
    #: Sensing range [m]; chosen here: a typical reliable pedestrian-detection
    #: range of automotive cameras in town, and more than d_stop,comfort at 30 km/h.
    r_visible_m: float = 50.0
    #: Viewing angle, full width [deg]; chosen here: a wide forward sensor set-up.
    fov_deg: float = 120.0
    #: Points on the sensing arc; chosen here (polygon resolution only).
    arc_points: int = 24
    #: Spacing of the kerb samples used for hidden stretches [m]; chosen here.
    kerb_step_m: float = 0.5
    #: Sensing delay [s] (paper sec. V mentions it, gives no value); chosen here:
    #: one 0.1 s step, a usual perception latency.
    sensing_delay_s: float = 0.1

    def __post_init__(self) -> None:
        if self.r_visible_m <= 0 or not 0 < self.fov_deg <= 360 or self.arc_points < 2:
            raise ValueError("need r_visible_m > 0, 0 < fov_deg <= 360 and arc_points >= 2")
        if self.kerb_step_m <= 0 or self.sensing_delay_s < 0:
            raise ValueError("need kerb_step_m > 0 and sensing_delay_s >= 0")


@dataclass(frozen=True, eq=False)
class Perception:
    """What the ego perceives at one instant."""

    visible: Polygon  #: the visible region (network coordinates)
    vehicles: tuple[VehicleView, ...]  #: vehicles of which some part is visible
    pedestrians: tuple[PedestrianView, ...]  #: pedestrians of which some part is visible
    crosswalks: tuple[CrosswalkView, ...]  #: crosswalks within range ahead
    kerb_s: np.ndarray  #: arc lengths of the kerb samples ahead [m]
    kerb_hidden: np.ndarray  #: (2, n) bool: right / left kerb sample hidden

    def hidden_stretches(self, side: int) -> list[tuple[float, float]]:
        """Hidden intervals (first, last hidden sample) of the right (0) or left (1) kerb [m]."""
        out: list[tuple[float, float]] = []
        start = last = None
        for s, hidden in zip(self.kerb_s.tolist(), self.kerb_hidden[side].tolist(), strict=True):
            if hidden:
                start = s if start is None else start
                last = s
            elif start is not None:
                out.append((start, last))
                start = None
        if start is not None:
            out.append((start, last))
        return out


def sensor_sector(x: float, y: float, heading: float, p: SensorParams) -> Polygon:
    """The sensing sector (a disc if the viewing angle is 360 degrees)."""
    if p.fov_deg >= 360.0:
        return shapely.Point(x, y).buffer(p.r_visible_m, quad_segs=max(p.arc_points // 4, 4))
    half = math.radians(p.fov_deg) / 2
    angles = np.linspace(heading - half, heading + half, p.arc_points)
    arc = np.column_stack([x + p.r_visible_m * np.cos(angles), y + p.r_visible_m * np.sin(angles)])
    return Polygon(np.vstack([[x, y], arc]))


def corner_array(footprints: list[Footprint]) -> np.ndarray:
    """Corners of many rectangles: an (n, 4, 2) array."""
    return np.array([f.corners() for f in footprints], dtype=float).reshape(-1, 4, 2)


def shadows(x: float, y: float, corners: np.ndarray, reach: float) -> np.ndarray:
    """The regions rectangles hide from a point: for each, the convex hull of
    its corners and their projections to distance ``reach`` (vectorised)."""
    rel = corners - np.array([x, y])
    dist = np.maximum(np.hypot(rel[..., 0], rel[..., 1]), 1e-9)
    far = np.array([x, y]) + rel / dist[..., None] * reach
    hull_points = np.concatenate([corners, far], axis=1)  # (n, 8, 2)
    n = len(hull_points)
    multi = shapely.multipoints(hull_points.reshape(-1, 2), indices=np.repeat(np.arange(n), 8))
    return shapely.convex_hull(multi)


def perceive(snapshot: Snapshot, p: SensorParams, occlusion: bool = True) -> Perception:
    """Visibility from the ego's front bumper; ``occlusion=False`` sees through vehicles."""
    ego = snapshot.ego
    x, y = ego.footprint.front
    sector = sensor_sector(x, y, ego.footprint.heading, p)
    reach = 2.0 * p.r_visible_m
    near = [v for v in snapshot.vehicles if v.footprint.distance_to(x, y) <= p.r_visible_m]
    corners = corner_array([v.footprint for v in near])
    if near and p.fov_deg <= 180.0:
        # A vehicle wholly behind the sensor's plane shadows only what lies
        # behind that plane: outside a forward sector of at most 180 degrees,
        # and behind every kerb sample as long as the path ahead bends less
        # than 90 degrees within range (a test checks the equivalence).
        forward = (corners[..., 0] - x) * math.cos(ego.footprint.heading) + (
            corners[..., 1] - y
        ) * math.sin(ego.footprint.heading)
        ahead = (forward > 0.0).any(axis=1)
        near = [v for v, keep in zip(near, ahead.tolist(), strict=True) if keep]
        corners = corners[ahead]
    visible, hidden_by_vehicles = sector, None
    if occlusion and near:
        hidden_by_vehicles = shapely.union_all(shadows(x, y, corners, reach))
        visible = sector.difference(hidden_by_vehicles)
    vehicles: tuple[VehicleView, ...] = ()
    if near:
        outlines = shapely.polygons(corners)
        touched = shapely.intersects(visible.buffer(1e-6), outlines)
        vehicles = tuple(v for v, ok in zip(near, touched.tolist(), strict=True) if ok)
    pedestrians: tuple[PedestrianView, ...] = ()
    if snapshot.pedestrians:
        centres = shapely.points([(q.x, q.y) for q in snapshot.pedestrians])
        radii = np.array([q.radius for q in snapshot.pedestrians])
        inside = shapely.dwithin(visible, centres, radii)
        pedestrians = tuple(
            q for q, ok in zip(snapshot.pedestrians, inside.tolist(), strict=True) if ok
        )
    s0 = ego.s
    crosswalks = tuple(
        c
        for c in snapshot.crosswalks
        if c.s_end >= s0 - ego.footprint.length and c.s_start - s0 <= p.r_visible_m
    )
    kerb_s = np.arange(s0, min(s0 + p.r_visible_m, snapshot.road.end_s) + 1e-9, p.kerb_step_m)
    path = snapshot.road.path
    # A kerb sample is hidden when a vehicle occludes it or it is out of range;
    # not when it is merely outside the viewing angle (the ego saw it coming).
    hidden = np.zeros((2, len(kerb_s)), dtype=bool)
    for side, offset in enumerate(snapshot.road.kerb_offsets):
        if len(kerb_s) == 0:
            break
        pts = path.points_at(kerb_s, offset)
        out_of_range = np.hypot(pts[:, 0] - x, pts[:, 1] - y) > p.r_visible_m
        occluded = (
            shapely.contains_xy(hidden_by_vehicles, pts[:, 0], pts[:, 1])
            if hidden_by_vehicles is not None
            else False
        )
        hidden[side] = out_of_range | occluded
    return Perception(visible, vehicles, pedestrians, crosswalks, kerb_s, hidden)
