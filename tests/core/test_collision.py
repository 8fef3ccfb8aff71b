"""The collision rule: the ego's outline against a pedestrian's body."""

import dataclasses
import math
import random

import pytest

from pedrisk_sumo.core.collision import nearest_pedestrian
from pedrisk_sumo.core.geometry import Footprint
from tests.core.scenes import ped, scene


def test_nearest_pedestrian_is_footprint_distance_to_bit_for_bit():
    rng = random.Random(3)
    for _ in range(200):
        snap = scene(
            pedestrians=[ped(f"p{i}", rng.uniform(0, 20), rng.uniform(-5, 5)) for i in range(5)]
        )
        f = Footprint(rng.uniform(0, 20), rng.uniform(-2, 2), rng.uniform(-4, 4), 4.5, 1.8)
        snap = dataclasses.replace(snap, ego=dataclasses.replace(snap.ego, footprint=f))
        gaps = [f.distance_to(p.x, p.y) - p.radius for p in snap.pedestrians]
        best = min(range(5), key=gaps.__getitem__)
        assert nearest_pedestrian(snap) == (f"p{best}", gaps[best])


def test_a_body_over_the_outline_is_a_hit_and_a_body_ahead_is_clear():
    # the ego: front bumper at (10, 0), heading +x, 4.5 x 1.8 m; bodies of radius 0.25 m
    beside = scene(pedestrians=[ped("p", 7.75, 0.9 + 0.1)])  # 0.1 m from its left side
    assert nearest_pedestrian(beside) == ("p", pytest.approx(0.1 - 0.25))
    ahead = scene(pedestrians=[ped("p", 13.0, 0.0), ped("q", 20.0, 0.0)])  # 3 and 10 m ahead
    assert nearest_pedestrian(ahead) == ("p", pytest.approx(3.0 - 0.25))
    corner = scene(pedestrians=[ped("p", 13.0, 4.9)])  # 3 m ahead, 4 m left of the corner
    assert nearest_pedestrian(corner)[1] == pytest.approx(5.0 - 0.25)
    assert nearest_pedestrian(scene()) == (None, math.inf)
