"""The ego's sensor: its parameters and its sensing sector.

The sensor sits at the ego's front-bumper centre and looks along the ego's
heading with range ``r_visible_m`` and a viewing angle ``fov_deg`` (paper sec.
III: "within the visible range r_visible and the viewing angle").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon


@dataclass(frozen=True)
class SensorParams:
    #: Sensing range [m]; chosen here: a typical reliable pedestrian-detection
    #: range of automotive cameras in town, and more than d_stop,comfort at 30 km/h.
    r_visible_m: float = 50.0
    #: Viewing angle, full width [deg]; chosen here: a wide forward sensor set-up.
    fov_deg: float = 120.0
    #: Points on the sensing arc; chosen here (polygon resolution only).
    arc_points: int = 24
    #: Spacing of the kerb samples used for hidden stretches [m]; chosen here.
    kerb_step_m: float = 0.5
    #: Sensing delay [s] (paper sec. V mentions it, gives no value); chosen here:
    #: one 0.1 s step, a usual perception latency.
    sensing_delay_s: float = 0.1

    def __post_init__(self) -> None:
        if self.r_visible_m <= 0 or not 0 < self.fov_deg <= 360 or self.arc_points < 2:
            raise ValueError("need r_visible_m > 0, 0 < fov_deg <= 360 and arc_points >= 2")
        if self.kerb_step_m <= 0 or self.sensing_delay_s < 0:
            raise ValueError("need kerb_step_m > 0 and sensing_delay_s >= 0")


def sensor_sector(x: float, y: float, heading: float, p: SensorParams) -> Polygon:
    """The sensing sector (a disc if the viewing angle is 360 degrees)."""
    if p.fov_deg >= 360.0:
        return shapely.Point(x, y).buffer(p.r_visible_m, quad_segs=max(p.arc_points // 4, 4))
    half = math.radians(p.fov_deg) / 2
    angles = np.linspace(heading - half, heading + half, p.arc_points)
    arc = np.column_stack([x + p.r_visible_m * np.cos(angles), y + p.r_visible_m * np.sin(angles)])
    return Polygon(np.vstack([[x, y], arc]))
