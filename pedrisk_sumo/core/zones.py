"""Stopping distances and risk zones (paper sec. III-B).

A stop is modelled as a reaction time at constant speed, then a linear ramp of
the deceleration from 0 to ``a`` over ``t_ramp``, then constant ``a``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

G_MPS2 = 9.81  #: gravitational acceleration [m/s^2]


@dataclass(frozen=True)
class ZoneParams:
    #: Road friction coefficient; chosen here: dry asphalt (0.7-0.9), lower end.
    mu_road: float = 0.7
    #: Comfortable acceleration bound [m/s^2]; chosen here: a common comfort limit for passengers.
    a_comfort_mps2: float = 2.0
    #: Comfortable jerk bound [m/s^3]: the paper's j2 = 0.9, "maximum jerk for normal driving" (sec. III-C).
    j_comfort_mps3: float = 0.9
    #: Ramp time from 0 to a_max [s]; chosen here: brake pressure build-up of a modern car.
    t_ramp_min_s: float = 0.2
    #: Actuation delay [s] (paper sec. V mentions it, gives no value); chosen here: one 0.1 s step.
    actuation_delay_s: float = 0.1

    def __post_init__(self) -> None:
        if not 0 < self.mu_road <= 1.5 or self.a_comfort_mps2 <= 0 or self.j_comfort_mps3 <= 0:
            raise ValueError("need 0 < mu_road <= 1.5 and positive comfort limits")
        if self.t_ramp_min_s <= 0 or self.actuation_delay_s < 0:
            raise ValueError("need t_ramp_min_s > 0 and actuation_delay_s >= 0")
        if self.a_comfort_mps2 >= self.a_max_mps2:
            raise ValueError("a_comfort_mps2 must be below a_max = mu_road * g")

    @property
    def a_max_mps2(self) -> float:
        """Maximum deceleration, mu * g (Algorithm 1, line 2) [m/s^2]."""
        return self.mu_road * G_MPS2

    @property
    def t_ramp_comfort_s(self) -> float:
        """Ramp time from 0 to a_comfort at the comfortable jerk [s]."""
        return self.a_comfort_mps2 / self.j_comfort_mps3


def braking_distance(v: float, a: float, t_ramp: float, a0: float = 0.0) -> float:
    """Distance to stop from speed v [m]: the deceleration ramps linearly from
    a0 to a at the jerk a / t_ramp, then stays at a. A negative a0 is an ego
    still accelerating: its speed grows until the deceleration passes 0."""
    if v <= 0.0:
        return 0.0
    if a0 >= a or t_ramp <= 0.0:
        return v * v / (2.0 * max(a, a0))
    jerk = a / t_ramp
    t_r = (a - a0) / jerk
    v_after_ramp = v - a0 * t_r - 0.5 * jerk * t_r**2
    if v_after_ramp <= 0.0:  # stops during the ramp: v - a0 t - jerk t^2 / 2 = 0
        t = (-a0 + math.sqrt(a0 * a0 + 2.0 * jerk * v)) / jerk
        return v * t - 0.5 * a0 * t**2 - jerk * t**3 / 6.0
    ramp = v * t_r - 0.5 * a0 * t_r**2 - jerk * t_r**3 / 6.0
    return ramp + v_after_ramp**2 / (2.0 * a)


def stopping_distance(
    v: float, a: float, t_ramp: float, t_reaction: float, a_now: float = 0.0
) -> float:
    """Reaction distance plus braking distance [m].

    During the reaction time the ego keeps its acceleration ``a_now`` (either
    sign; 0: constant speed, the risk zones' case); then its deceleration
    ramps from ``-a_now`` to ``a`` at the jerk ``a / t_ramp``."""
    if v <= 0.0:
        return 0.0
    v_react = v + a_now * t_reaction
    if v_react <= 0.0:  # braking hard enough to stop within the reaction time
        return v * v / (-2.0 * a_now)
    reaction = v * t_reaction + 0.5 * a_now * t_reaction**2
    return reaction + braking_distance(v_react, a, t_ramp, a0=-a_now)


@dataclass(frozen=True)
class RiskZones:
    """Spans ahead of the front bumper [m]: danger [0, d_stop_min], discomfort
    [d_stop_min, d_stop_comfort], safety [d_stop_comfort, r_visible]."""

    d_stop_min: float
    d_stop_comfort: float
    r_visible: float

    @staticmethod
    def at(v: float, p: ZoneParams, t_reaction: float, r_visible: float) -> RiskZones:
        """The zones at speed ``v`` [m/s] with reaction time ``t_reaction`` [s]."""
        d_min = stopping_distance(v, p.a_max_mps2, p.t_ramp_min_s, t_reaction)
        d_comfort = stopping_distance(v, p.a_comfort_mps2, p.t_ramp_comfort_s, t_reaction)
        return RiskZones(d_min, d_comfort, r_visible)
