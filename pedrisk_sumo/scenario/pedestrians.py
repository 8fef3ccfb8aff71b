"""Pedestrian motion: point masses with instant velocity change (paper sec. III).

Pure and deterministic: positions depend only on the layout (hence the seed)
and on the ego's position and speed along the street.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pedrisk_sumo.scenario.generator import PedestrianPlan
from pedrisk_sumo.scenario.street import StreetGeometry


@dataclass(frozen=True)
class PedestrianPosition:
    id: str
    s: float  #: [m]
    l: float  #: [m]  # noqa: E741


class PedestrianCrowd:
    """The pedestrians of one episode, advanced step by step."""

    def __init__(
        self, plans: tuple[PedestrianPlan, ...], street: StreetGeometry, min_ego_speed: float
    ) -> None:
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

    def advance(self, time: float, dt: float, ego_front_s: float, ego_speed: float) -> None:
        """Trigger crossers on the ego's time to arrival, then move everyone by dt."""
        approach = max(ego_speed, self._min_ego_speed)
        for i, plan in enumerate(self._plans):
            if plan.crosses and not self._started[i]:
                ahead = plan.s - ego_front_s
                if ahead > 0.0 and ahead / approach <= plan.trigger_tta_s:
                    self._started[i] = True
                    self.start_times[i] = time
            if plan.crosses and self._started[i]:
                remaining = plan.target_l - self._l[i]
                step = plan.speed * dt
                self._l[i] = (
                    plan.target_l
                    if abs(remaining) <= step
                    else (self._l[i] + math.copysign(step, remaining))
                )
            elif not plan.crosses:
                s = self._s[i] + plan.direction * plan.speed * dt
                self._s[i] = min(max(s, 0.0), self._street.length_m)
