"""Stopping distances against the closed form and a simulated stop."""

import math

import pytest

from pedrisk_sumo.core.zones import RiskZones, ZoneParams, braking_distance, stopping_distance


def closed_form(v, a, t_ramp):
    # ramp: decel grows linearly to a over t_ramp; then constant a
    v1 = v - a * t_ramp / 2
    return v * t_ramp - a * t_ramp**2 / 6 + v1**2 / (2 * a)


def simulate(v, a, t_ramp, t_reaction=0.0, a0=0.0, dt=1e-5, a_now=None):
    """Euler integration; ``a_now`` (default -a0) is held through the reaction time."""
    d, t = 0.0, 0.0
    jerk = a / t_ramp
    hold = -a0 if a_now is None else a_now
    while v > 0:
        decel = -hold if t < t_reaction else min(a0 + jerk * (t - t_reaction), a)
        v_next = max(v - decel * dt, 0.0)
        d += 0.5 * (v + v_next) * dt
        v, t = v_next, t + dt
    return d


@pytest.mark.parametrize(
    "v, a, t_ramp", [(8.33, 6.87, 0.2), (8.33, 2.0, 2.22), (5.0, 3.5, 1.75), (20.0, 8.0, 0.5)]
)
def test_braking_distance_matches_the_closed_form_and_a_simulation(v, a, t_ramp):
    assert braking_distance(v, a, t_ramp) == pytest.approx(closed_form(v, a, t_ramp), rel=1e-12)
    assert braking_distance(v, a, t_ramp) == pytest.approx(simulate(v, a, t_ramp), abs=1e-3)


def test_stop_during_the_ramp_and_from_a_running_deceleration():
    v, a, t_ramp = 1.0, 2.0, 2.0  # stops before the ramp ends
    assert v - a * t_ramp / 2 < 0
    assert braking_distance(v, a, t_ramp) == pytest.approx(simulate(v, a, t_ramp), abs=1e-3)
    assert braking_distance(8.0, 3.5, 1.75, a0=1.5) == pytest.approx(
        simulate(8.0, 3.5, 1.75, a0=1.5), abs=1e-3
    )
    assert braking_distance(0.0, 3.0, 1.0) == 0.0


def test_reaction_time_adds_constant_speed_travel():
    assert stopping_distance(8.0, 6.0, 0.2, 0.3) == pytest.approx(
        2.4 + braking_distance(8.0, 6.0, 0.2)
    )
    assert stopping_distance(8.0, 6.0, 0.2, 0.3) == pytest.approx(
        simulate(8.0, 6.0, 0.2, t_reaction=0.3), abs=1e-3
    )


@pytest.mark.parametrize("a_now", [2.0, 0.7, -1.0, -3.0])
def test_stopping_from_a_running_acceleration_of_either_sign(a_now):
    # the ego keeps a_now through the reaction time, then its deceleration
    # ramps from -a_now to a: an accelerating ego needs more room, a braking one less
    v, a, t_ramp, t_r = 6.5, 3.5, 1.75, 0.2
    got = stopping_distance(v, a, t_ramp, t_r, a_now=a_now)
    assert got == pytest.approx(simulate(v, a, t_ramp, t_r, a0=-a_now, a_now=a_now), abs=2e-3)
    flat = stopping_distance(v, a, t_ramp, t_r)
    assert (got > flat) if a_now > 0 else (got < flat)


def test_a_braking_ego_may_stop_within_the_reaction_time():
    assert stopping_distance(1.0, 3.5, 1.75, 0.5, a_now=-4.0) == pytest.approx(1.0 / 8.0)


def test_zones_are_ordered_and_use_mu_g():
    p = ZoneParams()
    assert p.a_max_mps2 == pytest.approx(0.7 * 9.81)
    assert p.t_ramp_comfort_s == pytest.approx(2.0 / 0.9)
    z = RiskZones.at(30 / 3.6, p, 0.3, 50.0)
    assert 0 < z.d_stop_min < z.d_stop_comfort < z.r_visible
    assert z.d_stop_min == pytest.approx(0.3 * 30 / 3.6 + closed_form(30 / 3.6, p.a_max_mps2, 0.2))
    assert RiskZones.at(0.0, p, 0.3, 50.0).d_stop_comfort == 0.0
    assert math.isclose(z.d_stop_comfort, 0.3 * 30 / 3.6 + closed_form(30 / 3.6, 2.0, 2.0 / 0.9))
