"""Pedestrian motion: point masses with instant velocity change (paper sec. III).

Pure and deterministic: positions depend only on the layout (hence the seed)
and on the ego's position and speed along the street.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pedrisk_sumo.scenario.generator import PedestrianPlan
from pedrisk_sumo.scenario.street import StreetGeometry

#: Sidewalk walkers stop this far from the street's ends [m]; chosen here:
#: SUMO 1.28 crashes when a moved person is mapped onto the dead-end
#: walkingarea at a street end.
WALK_END_MARGIN_M = 1.0


@dataclass(frozen=True)
class PedestrianPosition:
    id: str
    s: float  #: [m]
    l: float  #: [m]  # noqa: E741


class PedestrianCrowd:
    """The pedestrians of one episode, advanced step by step."""

    def __init__(
        self,
        plans: tuple[PedestrianPlan, ...],
        street: StreetGeometry,
        min_ego_speed: float,
        radius: float = 0.25,
    ) -> None:
        self._radius = radius
        self._plans = plans
        self._street = street
        self._min_ego_speed = min_ego_speed
        self._s = [p.s for p in plans]
        self._l = [p.l for p in plans]
        self._started = [False] * len(plans)
        #: simulation time at which each crosser started (None while waiting)
        self.start_times: list[float | None] = [None] * len(plans)

    def positions(self) -> tuple[PedestrianPosition, ...]:
        return tuple(
            PedestrianPosition(p.id, s, l)
            for p, s, l in zip(self._plans, self._s, self._l, strict=True)  # noqa: E741
        )

    def advance(
        self, time: float, dt: float, ego_front_s: float, ego_speed: float, ego_length: float = 0.0
    ) -> None:
        """Trigger crossers on the ego's time to arrival, then move everyone by dt.

        A crosser does not step into the ego's lane while the ego's body spans
        its crossing line: it waits at the lane's edge until the ego has gone
        by. A crosser already in the lane, or ahead of the ego's front, keeps
        walking: that is the emergence the ego must handle.
        """
        approach = max(ego_speed, self._min_ego_speed)
        ego_rear_s = ego_front_s - ego_length
        lane_edge = 0.5 * self._street.lane_width_m + self._radius
        for i, plan in enumerate(self._plans):
            if plan.crosses and not self._started[i]:
                ahead = plan.s - ego_front_s
                if ahead > 0.0 and ahead / approach <= plan.trigger_tta_s:
                    self._started[i] = True
                    self.start_times[i] = time
            if plan.crosses and self._started[i]:
                current = self._l[i]
                remaining = plan.target_l - current
                step = plan.speed * dt
                new_l = (
                    plan.target_l
                    if abs(remaining) <= step
                    else current + math.copysign(step, remaining)
                )
                beside = ego_rear_s - self._radius <= plan.s <= ego_front_s + self._radius
                if beside and abs(current) >= lane_edge > abs(new_l):
                    new_l = math.copysign(lane_edge, current)  # wait at the lane's edge
                self._l[i] = new_l
            elif not plan.crosses:
                s = self._s[i] + plan.direction * plan.speed * dt
                self._s[i] = min(
                    max(s, WALK_END_MARGIN_M), self._street.length_m - WALK_END_MARGIN_M
                )
