import math

import pytest

from pedrisk_sumo.core.record import COLLISION, FINISHED, EpisodeResult, StepRecord
from pedrisk_sumo.metrics import episode_metrics, summarize


def step(t, a, target=None, emergency=False, gap=3.0):
    return StepRecord(t, 10.0 * t, 8.0, a, a, "x", emergency, target, gap)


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
    assert s["mt4"] == {"mean": 0.0, "std": 0.0}
    assert s["mt4_all"]["mean"] == pytest.approx(0.05)
