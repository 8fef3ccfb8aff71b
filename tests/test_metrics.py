import dataclasses
import math

import pytest

from pedrisk_sumo.controllers import ControllerConfig
from pedrisk_sumo.core.record import COLLISION, FINISHED, EpisodeResult, StepOut, StepRecord
from pedrisk_sumo.core.zones import RiskZones, ZoneParams
from pedrisk_sumo.metrics import (
    BLIP_GONE,
    BLIP_RELEASED,
    BLIP_STOPPED,
    blip_ends,
    episode_metrics,
    summarize,
)


def step(t, a, target=None, emergency=False, gap=3.0, state="x", start_speed=8.0):
    return StepRecord(t, 10.0 * t, 8.0, a, a, state, emergency, target, gap, start_speed)


def result(steps, outcome=FINISHED, hit=None):
    return EpisodeResult("sc2", "c", 1, outcome, hit, steps[-1].time, 0.1, tuple(steps), 3, 5, 4)


def test_yields_ok_failed_and_ebrake_time():
    steps = [
        step(0.1, -1.0, "a"),
        step(0.2, -2.0, "a"),  # yields to a
        step(0.3, -6.0, "b", True),
        step(0.4, -6.0, "b", True),  # emergency for b
        step(0.5, 0.0, "c"),
        step(0.6, 0.5, None, gap=0.4),
    ]
    m = episode_metrics(result(steps))
    assert (m.yields_ok, m.yields_failed) == (2, 1)  # a, c ok; b failed
    assert m.ebrake_time_s == pytest.approx(0.2)
    assert m.decel_n == 4 and m.decel_mean == pytest.approx(-15.0 / 4)
    assert m.travel_time_s == pytest.approx(0.6) and m.min_ped_distance_m == pytest.approx(0.4)


def test_collision_fails_the_pedestrian_and_the_finish():
    m = episode_metrics(
        result([step(0.1, -1.0, "a"), step(0.2, -1.0, "a", gap=0.0)], COLLISION, "a")
    )
    assert (m.yields_ok, m.yields_failed) == (0, 1)
    assert not m.finished and math.isnan(m.travel_time_s)


def test_summary_counts_finished_episodes_for_mt1_mt4_and_pools_mt2():
    ok = episode_metrics(result([step(0.1, -1.0, "a"), step(0.2, -3.0, "a")]))
    hit = episode_metrics(result([step(0.1, -2.0, "b", True)], COLLISION, "b"))
    s = summarize([ok, hit])
    assert s["mt1"] == {"successful": 1, "unsuccessful": 0}
    assert s["mt1_all"] == {"successful": 1, "unsuccessful": 1}
    assert s["mt2"]["mean"] == pytest.approx(-2.0)
    assert s["mt2"]["std"] == pytest.approx(math.sqrt(2.0 / 3.0))
    assert s["mt3"] == 1 and s["collisions"] == 1
    assert (s["mt4"]["mean"], s["mt4"]["std"], s["mt4"]["median"]) == (0.0, 0.0, 0.0)
    assert s["mt4_all"]["mean"] == pytest.approx(0.05)


DEFAULT = ControllerConfig()
#: mu = 0.3: a_max 2.94 m/s^2
WEAK = dataclasses.replace(
    DEFAULT,
    zones=ZoneParams(mu_road=0.3, a_comfort_mps2=1.0),
    yielding=dataclasses.replace(DEFAULT.yielding, a_yield_mps2=2.5),
)


def test_mt4_counts_emergency_while_moving_and_the_rest_apart():
    steps = [
        step(0.1, -3.0, "a", True, start_speed=5.0),
        step(0.2, -6.6, "a", True, start_speed=4.7),  # full braking: <= -0.95 a_max
        step(0.3, -6.87, "a", True, start_speed=4.0),
        step(0.4, 0.0, "a", True, start_speed=0.05),  # standing: not mt4
        step(0.5, 0.0, "a", start_speed=0.0),
    ]
    m = episode_metrics(result(steps), DEFAULT)
    assert m.ebrake_time_s == pytest.approx(0.3)
    assert m.standstill_emergency_s == pytest.approx(0.1)
    assert m.full_brake_s == pytest.approx(0.2)
    assert m.emergency_blips == 0
    # a weaker car: the same decelerations are full braking sooner
    assert episode_metrics(result(steps), WEAK).full_brake_s == pytest.approx(0.3)


def test_state_changes_and_emergency_blips():
    states = ["normal", "steady", "steady", "yielding", "emergency", "yielding", "normal"]
    targets = [None, None, None, "a", "b", "a", None]
    steps = [
        step(0.1 * (k + 1), 0.0, t, s == "emergency", state=s)
        for k, (s, t) in enumerate(zip(states, targets, strict=True))
    ]
    m = episode_metrics(result(steps), DEFAULT)
    assert m.state_changes == 5
    assert m.emergency_blips == 1  # b: failed with one emergency step
    assert (m.yields_ok, m.yields_failed) == (1, 1)


def test_the_collision_step_alone_is_not_a_blip():
    # the only emergency step for the pedestrian hit is the collision step
    hit = [step(0.1, -1.0, "a"), step(0.2, -6.8, "a", True, gap=0.0)]
    m = episode_metrics(result(hit, COLLISION, "a"), DEFAULT)
    assert m.emergency_blips == 0 and m.yields_failed == 1
    # a single emergency step earlier, for someone else, or without the hit, still is
    early = [step(0.1, -6.8, "a", True), step(0.2, -1.0, "a", gap=0.0)]
    assert episode_metrics(result(early, COLLISION, "a"), DEFAULT).emergency_blips == 1
    other = [step(0.1, -1.0, "a"), step(0.2, -6.8, "b", True, gap=0.0)]
    assert episode_metrics(result(other, COLLISION, "a"), DEFAULT).emergency_blips == 1
    assert episode_metrics(result(hit), DEFAULT).emergency_blips == 1


def test_blip_ends_say_how_the_single_emergency_step_ended():
    stops = [step(0.1, -1.0, "a", True), dataclasses.replace(step(0.2, 0.0, "a"), speed=0.0)]
    gone = [step(0.1, -6.0, "b", True), step(0.2, -6.0, None)]
    released = [step(0.1, -6.0, "c", True), step(0.2, -3.0, "c")]
    cut = [step(0.1, 0.0, "d"), step(0.2, -6.0, "d", True)]
    held = [step(0.1, -6.0, "e", True), step(0.2, -6.0, "e", True), step(0.3, 0.0, "e")]
    assert blip_ends(result(stops)) == [("a", BLIP_STOPPED)]
    assert blip_ends(result(gone)) == [("b", BLIP_GONE)]
    assert blip_ends(result(released)) == [("c", BLIP_RELEASED)]
    assert blip_ends(result(cut)) == [("d", "episode ended")]
    assert blip_ends(result(cut, COLLISION, "d")) == []  # the collision step
    assert blip_ends(result(held)) == []
    both = stops + gone
    assert episode_metrics(result(both), DEFAULT).emergency_blips == len(blip_ends(result(both)))


def test_summary_has_the_distributions_of_skewed_times():
    eps = [
        episode_metrics(result([step(0.1, -6.8, "a", True)] * k + [step(1.0, 0.0)]), DEFAULT)
        for k in (0, 1, 1, 2, 10)
    ]
    s = summarize(eps)
    assert s["mt4"]["median"] == pytest.approx(0.1)
    assert (s["mt4"]["q1"], s["mt4"]["q3"]) == (pytest.approx(0.1), pytest.approx(0.2))
    assert s["mt4"]["mean"] == pytest.approx(0.28)
    assert s["full_brake"]["mean"] == pytest.approx(0.28)
    assert s["emergency_blips"] == 2 and s["state_changes"]["mean"] == 0.0  # one state: "x"


def test_conflict_classes_use_the_ego_stopping_distances_at_step_out():
    v = 8.0
    z = RiskZones.at(v, DEFAULT.zones, DEFAULT.reaction_time_s(0.1), 50.0)
    outs = [
        StepOut("a", "midblock_hidden", "dart_out", 1.0, 10.0, v, z.d_stop_min - 0.1),
        StepOut("b", "midblock_hidden", "dart_out", 2.0, 10.0, v, z.d_stop_min + 0.1),
        StepOut("c", "crosswalk", "gap_acceptance", 3.0, 10.0, v, z.d_stop_comfort + 0.1),
        StepOut("d", "crosswalk", "gap_acceptance", 4.0, 10.0, v, -1.0),  # behind: no conflict
    ]
    r = dataclasses.replace(result([step(0.1, 0.0)]), step_outs=tuple(outs))
    m = episode_metrics(r, DEFAULT)
    assert (m.conflicts_danger, m.conflicts_discomfort, m.conflicts_comfort) == (1, 1, 1)
    # a slower ego at the same distances: more room, so less danger
    slow = [dataclasses.replace(o, ego_speed=2.0) for o in outs]
    m = episode_metrics(dataclasses.replace(r, step_outs=tuple(slow)), DEFAULT)
    assert m.conflicts_danger == 0 and m.conflicts_comfort == 3
    assert summarize([m])["conflicts"] == {"comfort": 3, "discomfort": 0, "danger": 0}
