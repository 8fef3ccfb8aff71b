"""The world as a controller sees it, one frozen snapshot per simulation step.

Adapters (SUMO, later highway-env) fill these from their simulator; everything
in the core reads only these. Positions are network coordinates [m].
"""

from __future__ import annotations

from dataclasses import dataclass

from pedrisk_sumo.core.geometry import Footprint, PathFrame


@dataclass(frozen=True)
class VehicleView:
    """Any vehicle other than the ego (parked or moving): a potential occluder."""

    id: str
    footprint: Footprint
    speed: float  #: [m/s]
    parked: bool


@dataclass(frozen=True)
class PedestrianView:
    """A pedestrian: a point mass with a body radius."""

    id: str
    x: float  #: [m]
    y: float  #: [m]
    vx: float  #: [m/s]
    vy: float  #: [m/s]
    radius: float  #: body radius [m]


@dataclass(frozen=True)
class EgoView:
    """The ego vehicle."""

    id: str
    footprint: Footprint
    s: float  #: arc length of the front bumper along the road frame [m]
    speed: float  #: [m/s]
    acceleration: float  #: realised over the last step [m/s^2]


@dataclass(frozen=True)
class CrosswalkView:
    """A marked crosswalk on the ego's path, as an interval of the road frame."""

    id: str
    s_start: float  #: [m]
    s_end: float  #: [m]
    polygon: tuple[tuple[float, float], ...]  #: outline in network coordinates


@dataclass(frozen=True)
class RoadView:
    """What does not change during an episode: the ego's path and its road."""

    path: PathFrame  #: the ego's lane centreline ahead, as a frame
    lane_width: float  #: width of the ego's lane [m]
    kerb_offsets: tuple[float, float]  #: lateral offsets (right, left) of the kerbs [m]
    speed_limit: float  #: [m/s]
    end_s: float  #: arc length at which the ego has left the road [m]


@dataclass(frozen=True)
class Snapshot:
    """Everything a controller may use at one step."""

    time: float  #: simulation time [s]
    step_length: float  #: [s]
    ego: EgoView
    vehicles: tuple[VehicleView, ...]
    pedestrians: tuple[PedestrianView, ...]
    road: RoadView
    crosswalks: tuple[CrosswalkView, ...]
