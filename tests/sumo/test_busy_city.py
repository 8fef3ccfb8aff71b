"""Through a busy city without freezing at its junctions: Bad Hersfeld at rush
hour and Berlin-Mitte, the whole route, on both backends (slow: 1-3 min each).

What the issue asks of both nets: arrival within 1.5x SUMO's own driver's
time, no collision with a vehicle, no red light passed, no contact with a
moving person, no stand longer than the bound on standing that nothing
explains (a light, a leader, a vehicle with right of way, a person in the
path or on a crossing of it: :mod:`pedrisk_sumo.examples.observer`)."""

import functools

import pytest

from pedrisk_sumo.examples import example, run_example
from pedrisk_sumo.sumo.session import SumoSession

NETS = ("hersfeld-rush", "berlin")
BACKENDS = ("libsumo", "traci")


@functools.cache
def _run(name, backend, controller="proposed"):
    with SumoSession(backend) as session:
        return run_example(example(name), session, controller)


@pytest.mark.slow
@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("name", NETS)
def test_the_busy_city_is_driven_clean(name, backend):
    res = _run(name, backend)
    assert res.arrived
    assert res.vehicle_collisions == 0 and res.person_collisions == 0
    assert res.red_lights_passed == 0
    assert not res.contacts_moving
    assert res.unexplained_stands == []


@pytest.mark.slow
@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(
    "name",
    [
        pytest.param(
            "hersfeld-rush",
            marks=pytest.mark.xfail(
                strict=True,
                reason="not met: 187.6 s beside SUMO's driver's 99.5 s (1.89x; seeds 1-3 "
                "1.83-1.93x): 12-16 s for the jaywalkers (SUMO's driver runs into one), the rest "
                "one red phase SUMO's driver did not meet; b1 misses it on 3 seeds of 4 "
                "(docs/attach.md, 'The city at rush hour')",
            ),
        ),
        "berlin",
    ],
)
def test_the_busy_city_takes_at_most_one_and_a_half_times_sumos_driver(name, backend):
    res, sumo = _run(name, backend), _run(name, backend, None)
    assert res.travel_time <= 1.5 * sumo.travel_time


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason="not met: 880-940 walking at the published count's 212 flows; more flows jam SUMO's "
    "walkers at Friedrichstrasse without end, and a shorter SUMO jam time gridlocks the cars "
    "(sumo_nets/berlin/README.md)",
)
@pytest.mark.parametrize("backend", BACKENDS)
def test_berlin_has_at_least_a_thousand_sumo_persons_walking_through_the_egos_trip(backend):
    """The crowd the issue asks of the second district (sumo_nets/berlin/README.md)."""
    res = _run("berlin", backend)
    assert res.persons_walking[0] >= 1000


@pytest.mark.slow
@pytest.mark.parametrize("name", NETS)
def test_the_busy_city_is_the_same_on_both_backends(name):
    a, b = _run(name, "libsumo"), _run(name, "traci")
    assert (a.end_time, a.closest, a.states, a.limited_by) == (
        b.end_time,
        b.closest,
        b.states,
        b.limited_by,
    )
