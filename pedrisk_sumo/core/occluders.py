"""The fast perception's occlusion in numpy: rectangles seen from the sensor, ray by ray.

Exact by construction: the visible region is a star polygon around the
sensor, cast ray by ray at every angle where its outline can bend (the
sector's arc points, every vehicle corner, every crossing of a vehicle edge
with the range circle), and a point is hidden when the segment from the
sensor to it crosses a vehicle (no polygon union). Needs a viewing angle of
at most 180 degrees (the occluders are then all ahead of the sensor). The
reference of the compiled pass (:mod:`pedrisk_sumo.core.rays`) and its
fallback; :mod:`pedrisk_sumo.core.perception` uses both.

Angles are measured from the sensor's heading, in radians. A rectangle's
angular interval is unwrapped around the direction of its centre (a
rectangle that does not contain the sensor spans less than 180 degrees), so
its two *outermost corners* bound it: the first and the last corner a sweep
of the rays meets.
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import Polygon

from pedrisk_sumo.core.sensor import SensorParams, sensor_sector

#: A ray's angle counts as within a rectangle's interval up to this beyond its
#: ends [rad]; chosen here: far above the rounding of the angles (1e-15 rad).
ANGLE_SLACK_RAD = 1e-9
#: The rounding allowance of the cast geometry [m] and [rad]; chosen here: far
#: above float rounding at street scale, far below anything that matters.
CAST_TOLERANCE = 1e-9
#: A rectangle met by a ray up to this fraction beyond the range is within it;
#: chosen here: float rounding of the range test, no more.
RANGE_SLACK = 1e-12
#: Consecutive outline points closer than this are one point [m]; chosen here.
SAME_POINT_M = 1e-9


class Occluders:
    """Rectangles seen from the sensor at (x, y) looking along ``heading``,
    prepared for casting rays: each in its own frame (to test rays by the slab
    method) and with its angular interval. A ray is only tested against the
    rectangles whose interval holds its angle."""

    def __init__(self, x: float, y: float, heading: float, corners: np.ndarray) -> None:
        self.x, self.y, self.heading = x, y, heading
        self.cos_heading, self.sin_heading = math.cos(heading), math.sin(heading)
        #: (m, 4, 2): the rectangles' corners relative to the sensor [m]
        self.corners = rel = corners - np.array([x, y])
        centre = rel.mean(axis=1)
        half_length = 0.5 * (rel[:, 0] - rel[:, 1])  # along the vehicle
        half_width = 0.5 * (rel[:, 1] - rel[:, 2])
        #: (m, 2, 2): each rectangle's half-axes over their squared lengths; a
        #: point's dot products with them are its coordinates in the rectangle's
        #: frame, in which the rectangle is [-1, 1]^2
        self.axes = np.stack(
            [
                half_length / np.sum(half_length * half_length, axis=1)[:, None],
                half_width / np.sum(half_width * half_width, axis=1)[:, None],
            ],
            axis=1,
        )
        #: (m, 2): the sensor in each rectangle's frame
        self.sensor_local = -np.einsum("mj,mkj->mk", centre, self.axes)
        centre_angle = np.arctan2(centre[:, 1], centre[:, 0]) - heading
        #: (m,): the direction of each rectangle's centre, in [-pi, pi)
        self.centre_angle = (centre_angle + math.pi) % (2 * math.pi) - math.pi
        #: (m, 4): each corner's angle, unwrapped around its rectangle's centre's
        self.corner_angle = self.unwrap(
            self.angle_of(rel[..., 0], rel[..., 1]), self.centre_angle[:, None]
        )
        #: (m,): the index of each rectangle's first and last outermost corner
        self.first_corner = np.argmin(self.corner_angle, axis=1)
        self.last_corner = np.argmax(self.corner_angle, axis=1)
        rows = np.arange(len(corners))
        #: (m,): each rectangle's angular interval [angle_min, angle_max]
        self.angle_min = self.corner_angle[rows, self.first_corner]
        self.angle_max = self.corner_angle[rows, self.last_corner]
        #: (m, 4): the corners' distances from the sensor [m]
        self.corner_distance = np.hypot(rel[..., 0], rel[..., 1])

    _PER_RECTANGLE = (
        "corners", "axes", "sensor_local", "centre_angle", "corner_angle", "first_corner",
        "last_corner", "angle_min", "angle_max", "corner_distance",
    )  # fmt: skip

    @property
    def count(self) -> int:
        """How many rectangles."""
        return len(self.corners)

    def subset(self, keep: np.ndarray) -> Occluders:
        """The same sensor and a subset of the rectangles (a boolean mask)."""
        out = object.__new__(Occluders)
        out.x, out.y, out.heading = self.x, self.y, self.heading
        out.cos_heading, out.sin_heading = self.cos_heading, self.sin_heading
        for name in self._PER_RECTANGLE:
            setattr(out, name, getattr(self, name)[keep])
        return out

    def angle_of(self, dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
        """Angle of sensor-relative vectors from the heading, in [-pi, pi]."""
        c, s = self.cos_heading, self.sin_heading
        return np.arctan2(c * dy - s * dx, c * dx + s * dy)

    @staticmethod
    def unwrap(angle: np.ndarray, around: np.ndarray) -> np.ndarray:
        """``angle`` moved by whole turns to within half a turn of ``around``."""
        return around + (angle - around + math.pi) % (2 * math.pi) - math.pi

    def rays_within(self, phi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(ray index, rectangle index) of every ray angle within a rectangle's interval."""
        unwrapped = self.unwrap(phi[:, None], self.centre_angle[None, :])
        return np.nonzero(
            (unwrapped >= self.angle_min - ANGLE_SLACK_RAD)
            & (unwrapped <= self.angle_max + ANGLE_SLACK_RAD)
        )

    def slab_hits(
        self, directions: np.ndarray, ray: np.ndarray, rect: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """(t_in, t_out) where the rays ``sensor + t * directions[ray]`` meet the
        rectangles ``rect`` (t_in > t_out: a miss). Slab method in each
        rectangle's frame."""
        v = np.einsum("pj,pkj->pk", directions[ray], self.axes[rect])  # the rays in local units
        o = self.sensor_local[rect]
        with np.errstate(divide="ignore", invalid="ignore"):
            a, b = (-1.0 - o) / v, (1.0 - o) / v
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        parallel = v == 0.0
        if parallel.any():  # a ray parallel to a side: inside that slab all along, or never
            inside = np.abs(o) <= 1.0
            lo = np.where(parallel, np.where(inside, -np.inf, np.inf), lo)
            hi = np.where(parallel, np.where(inside, np.inf, -np.inf), hi)
        return lo.max(axis=1), hi.min(axis=1)

    def range_crossings(self, r: float) -> np.ndarray:
        """Angles where rectangle edges cross the circle of radius ``r`` around the sensor."""
        beyond = self.corner_distance.max(axis=1) > r  # only rectangles reaching out of range
        if not beyond.any():
            return np.empty(0)
        q = edge_circle_points(self.corners[beyond], np.zeros(2), np.array([r]))
        return self.angle_of(q[:, 0], q[:, 1])

    def hidden(self, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        """True where the segment from the sensor to a point crosses a rectangle."""
        d = np.column_stack([px - self.x, py - self.y])
        ray, rect = self.rays_within(self.angle_of(d[:, 0], d[:, 1]))
        t_in, t_out = self.slab_hits(d, ray, rect)
        hit = (t_in <= t_out) & (t_out >= 0.0) & (t_in <= 1.0)
        return np.bincount(ray[hit], minlength=len(d)) > 0

    def first_hits(self, theta: np.ndarray, skip: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(distance, rectangle) of the first rectangle along each ray at angle
        ``theta`` (inf and -1: none); ``skip[i]`` is a rectangle to leave out
        of ray i (-1: none)."""
        ray, rect = self.rays_within(theta)
        keep = rect != skip[ray]
        ray, rect = ray[keep], rect[keep]
        directions = np.column_stack([np.cos(theta + self.heading), np.sin(theta + self.heading)])
        t_in, t_out = self.slab_hits(directions, ray, rect)
        hit = (t_in <= t_out) & (t_out >= 0.0)
        dense = np.full((len(theta), self.count), np.inf)
        dense[ray[hit], rect[hit]] = np.maximum(t_in[hit], 0.0)
        first = np.argmin(dense, axis=1)
        dist = dense[np.arange(len(theta)), first]
        return dist, np.where(np.isfinite(dist), first, -1)

    def outermost(self, half: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The outermost corners within the viewing angle ``[-half, half]``: their
        angles unwrapped around the heading, their rectangles, which end of the
        interval each is (0: its start, 1: its end) and its corner's index."""
        m = self.count
        rows = np.arange(m)
        angle = self.unwrap(np.concatenate([self.angle_min, self.angle_max]), 0.0)
        in_view = (angle >= -half) & (angle <= half)
        end = np.concatenate([np.zeros(m, dtype=int), np.ones(m, dtype=int)])[in_view]
        own = np.concatenate([rows, rows])[in_view]
        corner = np.concatenate([self.first_corner, self.last_corner])[in_view]
        return angle[in_view], own, end, corner


def circle_edge_angles(
    occ: Occluders, cx: np.ndarray, cy: np.ndarray, radius: np.ndarray
) -> np.ndarray:
    """Angles of the points where circles (sensor-relative centres) cross
    rectangle edges; empty unless a disc overlaps a rectangle."""
    if len(cx) == 0:
        return np.empty(0)
    # Candidates: circles that reach a rectangle's circumscribed circle.
    centre = occ.corners.mean(axis=1)  # (m, 2)
    reach = np.hypot(*(occ.corners[:, 0] - centre).T) + radius[:, None]  # (n, m)
    near = (cx[:, None] - centre[:, 0]) ** 2 + (cy[:, None] - centre[:, 1]) ** 2 <= reach**2
    if not near.any():
        return np.empty(0)
    disc, rect = np.nonzero(near)
    q = edge_circle_points(occ.corners[rect], np.stack([cx[disc], cy[disc]], axis=1), radius[disc])
    return occ.angle_of(q[:, 0], q[:, 1])


def edge_circle_points(corners: np.ndarray, centre: np.ndarray, radius: np.ndarray) -> np.ndarray:
    """Where the edges of rectangles (corners (k, 4, 2)) cross circles (centres
    (k, 2) or one (2,), radii (k,) or (1,)): an (n, 2) array of points."""
    a = corners
    d = np.roll(a, -1, axis=1) - a  # each edge, from its corner to the next
    ac = a - np.reshape(centre, (-1, 1, 2))
    qa = np.sum(d * d, axis=-1)
    qb = 2 * np.sum(ac * d, axis=-1)
    qc = np.sum(ac * ac, axis=-1) - np.reshape(radius, (-1, 1)) ** 2
    disc = qb * qb - 4 * qa * qc
    root = np.sqrt(np.maximum(disc, 0.0))
    out = []
    for sign in (-1.0, 1.0):
        tq = (-qb + sign * root) / (2 * qa)
        keep = (disc >= 0) & (tq >= 0.0) & (tq <= 1.0)
        out.append(a[keep] + tq[keep][:, None] * d[keep])
    return np.concatenate(out)


def visible_star(occ: Occluders, p: SensorParams) -> tuple[Polygon, np.ndarray]:
    """The sensing sector minus what the occluders hide, cast ray by ray (fov <= 180 degrees).

    Between two consecutive cast angles the outline follows one straight
    vehicle edge or the sector's arc chord, so joining the cast points is
    exact; at a vehicle's outermost corner the outline jumps, and both ends
    of the jump are cast. Also returns which rectangles are seen: those that
    some cast ray meets first within range (a rectangle seen over any angle
    is met first at one of the cast angles, which include every angle where
    the first rectangle along the rays can change).
    """
    x, y, heading = occ.x, occ.y, occ.heading
    half = math.radians(p.fov_deg) / 2
    seen = np.zeros(occ.count, dtype=bool)
    in_view = (occ.angle_min <= half) & (occ.angle_max >= -half)
    if not in_view.any():
        return sensor_sector(x, y, heading, p), seen
    if not in_view.all():  # only rectangles within the viewing angle shape the region
        polygon, seen[in_view] = visible_star(occ.subset(in_view), p)
        return polygon, seen
    r = p.r_visible_m
    # Cast: the plain angles once, each outermost corner twice (with and
    # without its rectangle), in the order the sweep meets them.
    plain = _plain_angles(occ, half, r, p.arc_points)
    tangent, own, end, corner = occ.outermost(half)
    n_plain = len(plain)
    first_dist, first = occ.first_hits(
        np.concatenate([plain, tangent]), np.concatenate([np.full(n_plain, -1), own])
    )
    without = np.minimum(first_dist, r)  # each ray's reach
    corner_dist = occ.corner_distance[own, corner]
    grazing = without[n_plain:]  # past the grazed corner
    stopped = np.minimum(grazing, corner_dist)  # at the grazed corner
    seen[first[(first >= 0) & (first_dist <= r * (1 + RANGE_SLACK))]] = True
    seen[own[corner_dist <= np.minimum(first_dist[n_plain:], r * (1 + RANGE_SLACK))]] = True
    # At one angle: entering a rectangle (its interval's start), far then
    # near; leaving it, near then far.
    angle = np.concatenate([plain, tangent, tangent])
    reach = np.concatenate([without[:n_plain], grazing, stopped])
    rank = np.concatenate([np.ones(n_plain), np.where(end == 0, 0, 2), np.where(end == 0, 2, 0)])
    order = np.lexsort((rank, angle))
    angle, reach = angle[order], reach[order]
    ring = np.vstack(
        [
            [x, y],
            np.column_stack(
                [x + reach * np.cos(angle + heading), y + reach * np.sin(angle + heading)]
            ),
        ]
    )
    step = np.hypot(*np.diff(ring, axis=0).T)
    return Polygon(ring[np.concatenate([[True], step > SAME_POINT_M])]), seen  # no repeated points


def _plain_angles(occ: Occluders, half: float, r: float, arc_points: int) -> np.ndarray:
    """The angles cast once: the arc's points, the corners that are not
    outermost, and where edges leave the range, within the viewing angle."""
    rows = np.arange(occ.count)
    arc = np.linspace(-half, half, arc_points)
    inner = np.ones(occ.corner_angle.shape, dtype=bool)
    inner[rows, occ.first_corner] = inner[rows, occ.last_corner] = False
    plain = np.concatenate([arc, occ.unwrap(occ.corner_angle[inner], 0.0), occ.range_crossings(r)])
    return plain[(plain >= -half) & (plain <= half)]


def seen_by_rays(
    occ: Occluders, p: SensorParams, px: np.ndarray, py: np.ndarray, radius: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Which rectangles and which discs (pedestrians) the sensor sees, by casting rays.

    A rectangle or disc is seen if some part of it is within range and the
    viewing angle and no rectangle is in front of it along the ray. Its seen
    angles form intervals whose ends are among: its own outermost angles
    within range, the edges of the viewing angle, the outermost corners of
    the rectangles (a ray grazing one sees past it: it is cast without that
    rectangle) and, for rectangles, where their edges leave the range. The
    rays are cast at exactly those angles. (Two disjoint convex shapes are in
    the same order along every ray that meets both, which is what makes the
    ends enough.)
    """
    half, r = math.radians(p.fov_deg) / 2, p.r_visible_m
    discs = _DiscExtents(occ, px, py, radius, half, r)
    # The rays: the viewing angle's edges, where edges leave the range, the
    # outermost corners (cast without their rectangle), the discs' extents and
    # where a disc's outline crosses a rectangle's (its seen part may end there).
    crossing = occ.range_crossings(r)
    crossing = crossing[(crossing >= -half) & (crossing <= half)]
    tangent, own, _, corner = occ.outermost(half)
    ok = discs.in_view
    overlaps = circle_edge_angles(occ, discs.dx[ok], discs.dy[ok], radius[ok])
    overlaps = overlaps[(overlaps >= -half) & (overlaps <= half)]
    theta = np.concatenate([[-half, half], crossing, tangent, discs.lo[ok], discs.hi[ok], overlaps])
    n_before = 2 + len(crossing)
    skip = np.full(len(theta), -1)
    skip[n_before : n_before + len(own)] = own  # the grazed rectangle is left out
    first_dist, first = occ.first_hits(theta, skip)
    # Rectangles: met first within range by some ray, or grazed at a corner nothing hides.
    seen_rect = np.zeros(occ.count, dtype=bool)
    seen_rect[first[(first >= 0) & (first_dist <= r + CAST_TOLERANCE)]] = True
    corner_dist = occ.corner_distance[own, corner]
    beyond = first_dist[n_before : n_before + len(own)]
    seen_rect[own[corner_dist <= np.minimum(beyond, r + CAST_TOLERANCE)]] = True
    return seen_rect, discs.seen(theta, np.minimum(first_dist, r))


class _DiscExtents:
    """Discs (pedestrians) seen from the sensor: their distance, direction and
    the angular interval of their part within range and the viewing angle."""

    def __init__(
        self,
        occ: Occluders,
        px: np.ndarray,
        py: np.ndarray,
        radius: np.ndarray,
        half: float,
        r: float,
    ) -> None:
        self.radius = radius
        self.dx, self.dy = px - occ.x, py - occ.y
        self.dist = dist = np.hypot(self.dx, self.dy)
        self.phi = occ.angle_of(self.dx, self.dy)
        with np.errstate(divide="ignore", invalid="ignore"):
            tangent = np.arcsin(np.clip(radius / dist, 0.0, 1.0))  # half the disc's width
            arc = np.arccos(  # half the width of its part within range
                np.clip((dist**2 + r * r - radius**2) / (2 * dist * r), -1.0, 1.0)
            )
        alpha = np.where(r * r >= dist**2 - radius**2, tangent, arc)
        self.lo = np.maximum(self.phi - alpha, -half)
        self.hi = np.minimum(self.phi + alpha, half)
        self.in_view = (dist - radius <= r) & (self.lo <= self.hi)

    def seen(self, theta: np.ndarray, depth: np.ndarray) -> np.ndarray:
        """Discs that some ray within their interval enters before it meets
        anything else (``depth``: each ray's reach), or that hold the sensor."""
        tol = CAST_TOLERANCE
        phi, dist, radius = self.phi, self.dist, self.radius
        rel = theta[None, :] - phi[:, None]  # (discs, rays)
        within = (rel >= self.lo[:, None] - phi[:, None] - tol) & (
            rel <= self.hi[:, None] - phi[:, None] + tol
        )
        d = dist[:, None]
        entry = d * np.cos(rel) - np.sqrt(
            np.maximum(radius[:, None] ** 2 - (d * np.sin(rel)) ** 2, 0.0)
        )
        seen = np.any(within & self.in_view[:, None] & (entry <= depth[None, :] + tol), axis=1)
        return seen | (dist <= radius)
