import math

import pytest

from pedrisk_sumo.core.geometry import Footprint, PathFrame


def test_footprint_from_front_and_corners():
    fp = Footprint.from_front(10.0, 0.0, 0.0, 4.0, 2.0)
    assert (fp.x, fp.y) == pytest.approx((8.0, 0.0))
    assert fp.front == pytest.approx((10.0, 0.0))
    xs = sorted(c[0] for c in fp.corners())
    ys = sorted(c[1] for c in fp.corners())
    assert xs == pytest.approx([6, 6, 10, 10]) and ys == pytest.approx([-1, -1, 1, 1])


def test_footprint_distance_rotated():
    fp = Footprint(
        0.0, 0.0, math.pi / 2, 4.0, 2.0
    )  # pointing north: spans x in [-1,1], y in [-2,2]
    assert fp.distance_to(0.0, 0.0) == 0.0
    assert fp.distance_to(0.0, 3.0) == pytest.approx(1.0)
    assert fp.distance_to(2.0, 0.0) == pytest.approx(1.0)
    assert fp.distance_to(4.0, 6.0) == pytest.approx(5.0)  # corner (1, 2) to (4, 6)


def test_path_frame_straight_and_bent():
    straight = PathFrame(((0.0, -4.5), (96.0, -4.5)))
    assert straight.length == pytest.approx(96.0)
    assert straight.project(30.0, -1.5) == pytest.approx((30.0, 3.0))
    assert straight.point(30.0, -3.0) == pytest.approx((30.0, -7.5))
    assert straight.project(-2.0, -4.5) == pytest.approx((-2.0, 0.0))  # extends before the start

    bent = PathFrame(((0.0, 0.0), (10.0, 0.0), (10.0, 10.0)))  # left turn
    assert bent.length == pytest.approx(20.0)
    for s, lat in [(3.0, 1.0), (15.0, -0.5), (15.0, 0.5), (19.0, 0.0)]:
        x, y = bent.point(s, lat)
        assert bent.project(x, y) == pytest.approx((s, lat))
    assert bent.heading(15.0) == pytest.approx(math.pi / 2)


def test_path_needs_two_points():
    with pytest.raises(ValueError):
        PathFrame(((0.0, 0.0),))


def test_vectorised_points_match_point():
    import numpy as np

    bent = PathFrame(((0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (20.0, 15.0)))
    s = np.linspace(-2.0, 30.0, 57)
    lat = np.linspace(-3.0, 3.0, 57)
    expected = [bent.point(float(a), float(b)) for a, b in zip(s, lat, strict=True)]
    assert bent.points_at(s, lat) == pytest.approx(np.array(expected))
    assert bent.points_at(s, 1.5)[:, 1] == pytest.approx([bent.point(float(a), 1.5)[1] for a in s])


def test_a_path_starting_further_along_keeps_the_shared_arc_lengths():
    import numpy as np

    whole = PathFrame(((0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (20.0, 10.0)))
    window = PathFrame(((10.0, 0.0), (10.0, 10.0), (20.0, 10.0)), s_start=10.0)
    assert (window.length, window.s_end) == pytest.approx((20.0, 30.0))
    for x, y in [(11.0, 4.0), (9.0, 7.5), (15.0, 9.0), (25.0, 11.0)]:
        assert window.project(x, y) == pytest.approx(whole.project(x, y))
    s = np.linspace(10.0, 32.0, 23)
    assert window.points_at(s, -0.7) == pytest.approx(whole.points_at(s, -0.7))
    assert window.heading(12.0) == pytest.approx(whole.heading(12.0))
    assert window.point(10.0) == pytest.approx((10.0, 0.0))
