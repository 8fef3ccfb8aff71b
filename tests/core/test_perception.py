import dataclasses

import numpy as np

from pedrisk_sumo.core.perception import SensorParams, perceive

from .scenes import parked, ped, row, scene

P = SensorParams()


def visible_ids(snap, **kw):
    return {q.id for q in perceive(snap, P, **kw).pedestrians}


def test_a_pedestrian_behind_a_parked_car_is_hidden_one_in_a_gap_is_seen():
    car = parked(0, 30.0, -1)  # spans s 25.5-30, l -3.9..-2.1
    hidden = ped("hidden", 28.0, -3.0)  # beside the car, on its far side from the ego
    in_gap = ped("gap", 40.0, -3.0)  # no car around it
    snap = scene(ego_s=10.0, vehicles=[car], pedestrians=[hidden, in_gap])
    assert visible_ids(snap) == {"gap"}
    assert visible_ids(snap, occlusion=False) == {"hidden", "gap"}


def test_partly_visible_pedestrian_is_seen():
    car = parked(0, 30.0, -1)
    snap = scene(
        ego_s=10.0, vehicles=[car], pedestrians=[ped("edge", 28.0, -1.9)]
    )  # body pokes out past its inner side
    assert visible_ids(snap) == {"edge"}


def test_range_and_viewing_angle():
    snap = scene(
        ego_s=10.0,
        pedestrians=[
            ped("far", 70.0, 0.0),
            ped("near", 50.0, 0.0),
            ped("beside", 10.5, -4.0),
            ped("behind", 2.0, 0.0),
        ],
    )
    assert visible_ids(snap) == {"near"}  # far: 60 m > 50 m; beside: 83 deg > 60 deg; behind
    wide = dataclasses.replace(P, fov_deg=360.0)
    assert {q.id for q in perceive(snap, wide).pedestrians} == {"near", "beside", "behind"}


def test_vehicles_occlude_and_are_seen_in_part():
    first, second = parked(0, 30.0, -1), parked(1, 36.0, -1)
    seen = perceive(scene(vehicles=[first, second]), P)
    assert {v.id for v in seen.vehicles} == {"car0", "car1"}  # the second shows its inner side
    blocker = dataclasses.replace(
        parked(2, 20.0, -1),
        footprint=dataclasses.replace(parked(2, 20.0, -1).footprint, y=0.0, width=9.0),
    )
    seen = perceive(scene(vehicles=[blocker, first]), P)
    assert {v.id for v in seen.vehicles} == {"car2"}


def test_hidden_kerb_stretches_behind_a_row_of_parked_cars():
    snap = scene(ego_s=10.0, vehicles=row(-1, 24.0, 54.0))
    seen = perceive(snap, P)
    s = seen.kerb_s
    assert seen.kerb_hidden[0][(s >= 30.0) & (s <= 50.0)].all()  # the right kerb behind the row
    left_visible = ~seen.kerb_hidden[1][(s > 20) & (s < 55)]
    assert left_visible.all()  # the other kerb, with no cars, is in sight
    empty = perceive(scene(ego_s=10.0), P)
    assert not empty.kerb_hidden[:, (empty.kerb_s > 20) & (empty.kerb_s < 55)].any()
    assert np.all(np.diff(seen.kerb_s) > 0)


def test_culling_vehicles_behind_the_sensor_changes_nothing():
    """The fast path (vehicles behind the sensor dropped) against seeing everything."""
    rng = np.random.default_rng(0)
    for _ in range(60):
        ego_s = float(rng.uniform(5, 90))
        cars = [
            parked(i, float(s), int(side))
            for i, (s, side) in enumerate(
                zip(rng.uniform(5, 96, 12), rng.choice([-1, 1], 12), strict=True)
            )
        ]
        peds = [
            ped(f"p{i}", float(s), float(lat))
            for i, (s, lat) in enumerate(
                zip(rng.uniform(0, 96, 8), rng.uniform(-6, 6, 8), strict=True)
            )
        ]
        snap = scene(ego_s=ego_s, vehicles=cars, pedestrians=peds)
        # culls behind the sensor
        culled = perceive(snap, dataclasses.replace(P, fov_deg=180.0), method="reference")
        full = perceive(
            snap, dataclasses.replace(P, fov_deg=180.0 + 1e-9)
        )  # no culling above 180 deg
        assert {q.id for q in culled.pedestrians} == {q.id for q in full.pedestrians}
        assert np.array_equal(culled.kerb_hidden, full.kerb_hidden)
        assert {v.id for v in culled.vehicles} == {v.id for v in full.vehicles}
        assert culled.visible.symmetric_difference(full.visible).area < 1e-6
