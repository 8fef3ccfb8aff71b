"""Synthetic snapshots of the straight street for pure unit tests."""

from pedrisk_sumo.core.geometry import Footprint, PathFrame
from pedrisk_sumo.core.snapshot import (
    CrosswalkView,
    EgoView,
    PedestrianView,
    RoadView,
    Snapshot,
    VehicleView,
)

ROAD = RoadView(
    path=PathFrame(((0.0, 0.0), (96.0, 0.0))),
    lane_width=3.0,
    kerb_offsets=(-4.5, 4.5),
    speed_limit=8.33,
    end_s=96.0,
)
CROSSWALK = CrosswalkView("cw", 62.0, 66.0, ((62.0, 1.5), (66.0, 1.5), (66.0, -1.5), (62.0, -1.5)))


def parked(i, s_front, side):
    return VehicleView(
        f"car{i}", Footprint.from_front(s_front, 3.0 * side, 0.0, 4.5, 1.8), 0.0, True
    )


def ped(pid, s, lat, vx=0.0, vy=0.0):
    return PedestrianView(pid, s, lat, vx, vy, 0.25)


def scene(ego_s=10.0, speed=8.33, vehicles=(), pedestrians=(), crosswalks=()):
    ego = EgoView("ego", Footprint.from_front(ego_s, 0.0, 0.0, 4.5, 1.8), ego_s, speed, 0.0)
    return Snapshot(0.0, 0.1, ego, tuple(vehicles), tuple(pedestrians), ROAD, tuple(crosswalks))


def row(side, start=0.0, end=96.0):
    """A full row of parked cars in 6 m slots."""
    return [
        parked(int(s) * 10 + (side > 0), s + 5.25, side) for s in range(int(start), int(end) - 5, 6)
    ]
