"""Which visible pedestrians the ego must yield to, and whether it still can
by yielding or must emergency-brake (paper sec. III-C, Table I e5-e8).

A pedestrian is to be yielded if, moving on at its current velocity, it is
inside the ego's path corridor at some time while the ego, at
``max(v, v_predict_min)``, would pass it (with a time margin on both sides);
for the pedestrian the ego is already yielding to, the passage may also come
as late as at ``v_predict_min`` (chosen here: a yield once begun is kept).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pedrisk_sumo.core.snapshot import EgoView, PedestrianView, RoadView


@dataclass(frozen=True)
class YieldParams:
    #: Corridor half width beyond the ego's half width [m]; chosen here: a lateral safety margin.
    lateral_margin_m: float = 0.5
    #: The ego stops this far before the pedestrian's near side [m]; chosen here.
    stop_margin_m: float = 2.0
    #: Time margin around the ego's passage [s]; chosen here.
    time_margin_s: float = 1.0
    #: Speed assumed for a slower ego when predicting its passage [m/s]; chosen
    #: here: a stopped ego will move off, so it must not ignore pedestrians ahead.
    v_predict_min_mps: float = 2.0
    #: Yielding deceleration limit [m/s^2]; chosen here: a firm, non-emergency stop.
    a_yield_mps2: float = 3.5
    #: e8 (emergency) when the yielding limits cannot stop the ego this far
    #: before the pedestrian's near side [m]; chosen here: the corridor's
    #: lateral margin, so that stopping short of the comfortable stop line
    #: (stop_margin_m) is a firm yield, and only a stop that would reach the
    #: pedestrian is an emergency (TTC_brake < TTC_emergency, Table I).
    min_clearance_m: float = 0.5

    def __post_init__(self) -> None:
        if min(self.lateral_margin_m, self.stop_margin_m, self.time_margin_s) < 0:
            raise ValueError("margins must be >= 0")
        if not 0 <= self.min_clearance_m <= self.stop_margin_m:
            raise ValueError("min_clearance_m must be within [0, stop_margin_m]")
        if self.v_predict_min_mps <= 0 or self.a_yield_mps2 <= 0:
            raise ValueError("v_predict_min_mps and a_yield_mps2 must be positive")


@dataclass(frozen=True)
class YieldTarget:
    id: str
    s: float  #: pedestrian's arc length [m]
    gap: float  #: distance from the ego's front to the stop line [m]
    ahead: float  #: distance from the ego's front to the pedestrian's near side [m]
    #: In the corridor while the ego, at its current speed (at least
    #: v_predict_min), passes with no time margin: a collision course.
    on_course: bool = True


def _corridor_interval(lat: float, v_lat: float, half: float) -> tuple[float, float] | None:
    """Times [t_in, t_out] during which the lateral offset is within +-half."""
    if abs(lat) <= half:
        if v_lat == 0.0:
            return 0.0, math.inf
        edge = math.copysign(half, v_lat)
        return 0.0, (edge - lat) / v_lat
    if lat * v_lat >= 0.0:  # outside and not approaching
        return None
    speed = abs(v_lat)
    return (abs(lat) - half) / speed, (abs(lat) + half) / speed


def yield_targets(
    ego: EgoView,
    pedestrians: tuple[PedestrianView, ...],
    road: RoadView,
    p: YieldParams,
    horizon_m: float,
    committed: str | None = None,
) -> tuple[YieldTarget, ...]:
    """Every visible pedestrian ahead to be yielded, nearest first.

    ``committed`` names the pedestrian the ego yielded to or braked for at the
    last step: the ego is slowing for it, so its passage may come at any speed
    down to ``v_predict_min``, and the pedestrian stays a target while its
    time in the corridor overlaps that longer window. A yield, once begun,
    then lasts until the pedestrian is out of the way instead of flickering
    with the ego's own speed."""
    if not pedestrians:
        return ()
    path = road.path
    v_free = max(ego.speed, p.v_predict_min_mps)
    length = ego.footprint.length
    found = []
    s_all, lat_all = path.project_many([(q.x, q.y) for q in pedestrians])
    for q, s, lat in zip(pedestrians, s_all.tolist(), lat_all.tolist(), strict=True):
        ahead = s - q.radius - ego.s
        # Behind the front bumper: a committed pedestrian stays a target until
        # its far side is behind it (an ongoing yield is not cut); a new one
        # only while its centre is not, since one further back can only meet
        # the flank, which braking cannot prevent.
        behind = 2.0 * q.radius if q.id == committed else q.radius
        if ahead < -behind or ahead > horizon_m:
            continue
        h = path.heading(s)
        v_lat = -math.sin(h) * q.vx + math.cos(h) * q.vy
        interval = _corridor_interval(
            lat, v_lat, 0.5 * ego.footprint.width + p.lateral_margin_m + q.radius
        )
        if interval is None:
            continue
        t_front = max(ahead, 0.0) / v_free  # the ego's front reaches the pedestrian
        t_rear = (ahead + 2 * q.radius + length) / v_free  # its rear has passed
        v_slow = p.v_predict_min_mps if q.id == committed else v_free
        t_leave = (ahead + 2 * q.radius + length) / v_slow + p.time_margin_s
        if interval[0] <= t_leave and interval[1] >= t_front - p.time_margin_s:
            on_course = interval[0] <= t_rear and interval[1] >= t_front
            found.append(YieldTarget(q.id, s, ahead - p.stop_margin_m, ahead, on_course))
    return tuple(sorted(found, key=lambda t: t.s))
