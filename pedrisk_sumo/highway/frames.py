"""The street of a scenario as the snapshot sees it, and highway-env's plane.

Pure (no highway-env import). Two frames:

- **network coordinates**, the snapshot's: right-handed, x along the street,
  y to the left of the direction of travel. The road-frame point (s, l) is at
  ``(s, l - kerb_l_m)``: the left kerb lies on y = 0 and the travel lane's
  centreline on y = -kerb_l_m, where netconvert puts the street of
  ``sumo_nets/`` (a test checks the SUMO adapter's road view against this one);
  snapshots of the two backends are then directly comparable.
- **highway-env's plane**: the same x, y mirrored (``y_hw = -y``), since
  highway-env's y axis points down on the screen and its lanes' lateral offset
  points to the right of travel. Headings flip sign with it.
"""

from __future__ import annotations

from pedrisk_sumo.core.geometry import PathFrame
from pedrisk_sumo.core.snapshot import CrosswalkView, RoadView
from pedrisk_sumo.scenario.street import StreetGeometry

#: Identifier of the street's crosswalk in snapshots (SUMO names its crossing
#: edge after the junction, ``:cw_c0``; the same name keeps snapshots alike).
CROSSWALK_ID = ":cw_c0"


def network_xy(street: StreetGeometry, s: float, l: float) -> tuple[float, float]:  # noqa: E741
    """Network coordinates of the road-frame point (s, l) [m]."""
    return float(s), float(l) - street.kerb_l_m


def to_highway(x: float, y: float) -> tuple[float, float]:
    """Network coordinates to highway-env's plane (the y axis mirrored)."""
    return float(x), -float(y)


def from_highway(x: float, y: float) -> tuple[float, float]:
    """highway-env's plane to network coordinates (its own inverse)."""
    return float(x), -float(y)


def road_view(street: StreetGeometry) -> RoadView:
    """The travel lane's centreline, lane width, kerbs, speed limit and end."""
    path = PathFrame((network_xy(street, 0.0, 0.0), network_xy(street, street.length_m, 0.0)))
    return RoadView(
        path=path,
        lane_width=street.lane_width_m,
        kerb_offsets=(-street.kerb_l_m, street.kerb_l_m),
        speed_limit=street.speed_limit_mps,
        end_s=path.length,
    )


def crosswalk_view(street: StreetGeometry) -> CrosswalkView:
    """The crosswalk: its interval along the street, kerb to kerb."""
    s0, s1 = street.crosswalk_interval
    k = street.kerb_l_m
    corners = ((s1, k), (s1, -k), (s0, -k), (s0, k))
    return CrosswalkView(
        CROSSWALK_ID, s0, s1, tuple(network_xy(street, s, lat) for s, lat in corners)
    )
