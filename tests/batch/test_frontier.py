"""The frontier (batch/frontier.py): families run on common seeds, their
points read back with paired differences, the Pareto set, and the table and
figures a reader gets."""

import json

import pytest

from pedrisk_sumo.batch.experiment import ExecutorSpec
from pedrisk_sumo.batch.frontier import (
    Families,
    Family,
    _collapsed,
    at_reference,
    collect,
    mark_pareto,
    parameter_name,
    report,
    run_frontier,
    value_label,
)


def point(family, value, speed, injury, collisions=0):
    return {"family": family, "value": value, "progress_speed_kmh": speed,
            "injury_per_1000": injury, "collisions_per_1000": collisions}  # fmt: skip


def test_the_pareto_set_is_what_nothing_beats_on_both_axes():
    points = [point("a", 1, 20.0, 5.0), point("a", 2, 25.0, 9.0), point("b", 1, 19.0, 6.0),
              point("b", 2, 25.0, 8.0), point("c", 1, 10.0, 5.0)]  # fmt: skip
    mark_pareto(points)
    assert [p["pareto"] for p in points] == [True, False, False, True, False]


def test_each_family_is_read_at_the_references_speed():
    fams = Families((Family("ref", "proposed", "k", (1.0,)), Family("c", "constant", "f", (0.5, 1.0)),
                     Family("far", "phantom", "v", (1.0,))), ("ref", 1.0))  # fmt: skip
    points = [point("ref", 1.0, 20.0, 4.0, 30), point("c", 0.5, 15.0, 2.0, 10),
              point("c", 1.0, 25.0, 10.0, 50), point("far", 1.0, 5.0, 0.0)]  # fmt: skip
    at = at_reference(points, fams)
    assert at["c"] == {
        "collisions_per_1000": pytest.approx(30.0),
        "injury_per_1000": pytest.approx(6.0),
    }
    assert at["far"] is None  # one point, not at 20 km/h


def test_a_small_frontier_end_to_end(tmp_path):
    fams = Families(
        (Family("constant speed", "constant", "controller.baselines.constant_fraction", (0.5, 1.0)),
         Family("proposed", "proposed", "controller.fsm.threshold_scale", (1.0,))),
        ("proposed", 1.0), episodes=3, seed=7,
    )  # fmt: skip
    out = tmp_path / "frontier"
    assert run_frontier(fams, ["sc1"], out, ExecutorSpec(1)) == 0
    doc = collect(fams, ["sc1"], out)
    points = doc["scenarios"]["sc1"]["points"]
    assert [(p["family"], p["value"]) for p in points] == [
        ("constant speed", 0.5),
        ("constant speed", 1.0),
        ("proposed", 1.0),
    ]
    slow, fast, ref = points
    assert slow["progress_speed_kmh"] < fast["progress_speed_kmh"]
    assert ref["paired"]["progress_speed_kmh"]["difference"] == 0.0  # the reference against itself
    assert slow["paired"]["progress_speed_kmh"]["difference"] < 0.0
    figures = report(doc, out, "test")
    assert [f.name for f in figures] == ["frontier_sc1.png"] and figures[0].stat().st_size > 10_000
    assert json.loads((out / "frontier.json").read_text())["episodes"] == 3
    assert "| constant speed | 0.5 (15 km/h) |" in (out / "frontier.md").read_text()
    # a second run completes the first: nothing left to run, the same points
    assert run_frontier(fams, ["sc1"], out, ExecutorSpec(1)) == 0
    assert (
        collect(fams, ["sc1"], out)["scenarios"]["sc1"]["points"][0]["progress_speed_kmh"]
        == (slow["progress_speed_kmh"])
    )


@pytest.mark.parametrize(
    ("key", "value", "label", "name"),
    [
        ("controller.baselines.constant_fraction", 0.5, "15 km/h", "reference speed"),
        ("controller.fsm.alpha2", 0.2, "6 km/h", "cautious speed"),
        ("controller.phantom.speed_mps", 1.5, "1.5 m/s", "phantom's speed"),
        ("controller.fsm.threshold_scale", 0.25, "x0.25", "risk thresholds' scale"),
        ("controller.estimator.constant_probability", 0.7, "p 0.7", "emergence probability"),
        ("controller.yielding.other", 3.0, "3", "other"),
    ],
)
def test_a_familys_values_read_in_their_own_units(key, value, label, name):
    assert value_label(key, value, limit_kmh=30.0) == label
    assert parameter_name(key) == name


def test_values_that_give_the_same_point_share_one_label():
    mine = [dict(point("p", v, 8.80 + 0.01 * k, 0.08), label=f"x{v:g}")
            for k, v in enumerate((0.25, 0.5, 1.0))] + [dict(point("p", 2.0, 9.5, 0.10), label="x2")]  # fmt: skip
    labels = [label for _, label in _collapsed(mine, "injury_per_1000")]
    assert labels == ["x0.25/x0.5/x1", "x2"]
