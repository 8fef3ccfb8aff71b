"""Pedestrian emergence estimator (paper sec. III-A, eq. 1-2).

``Pr(p_e | z) = 1 / (1 + exp(-w . z))`` with ``z = [1, n1, n2, d1, d2, d3]``
evaluated at points on the ego's path ahead: n1 the normalised density of
visible parked cars, n2 of visible pedestrians, d1/d2/d3 the normalised
distances to the nearest crosswalk, parked car and visible pedestrian. Where a
cue is unobservable, densities are 0 and distances 1 (``r_visible``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pedrisk_sumo.core.perception import Perception
from pedrisk_sumo.core.snapshot import RoadView


@dataclass(frozen=True)
class EstimatorWeights:
    """w of eq. 1. The paper chose its weights by hand and does not print them;
    these are chosen here. Signs: more parked cars and more pedestrians raise
    the chance of an emergence (positive); being farther from a crosswalk, a
    parked car or a visible pedestrian lowers it (negative). Magnitudes: with
    every cue unobservable it is sigmoid(1 - 2 - 1.5 - 1) = 0.03; beside a
    single parked car, sigmoid(1 + 0.5 - 2 - 1) = 0.18; beside a full row of
    parked cars with no crosswalk or pedestrian in sight, sigmoid(1 + 2 - 2 - 1)
    = 0.5; add a crosswalk and pedestrians close by and it approaches 1."""

    bias: float = 1.0  #: w0
    parked_density: float = 2.0  #: w1 (n1)
    pedestrian_density: float = 1.5  #: w2 (n2)
    crosswalk_distance: float = -2.0  #: w3 (d1): crosswalks concentrate crossings
    parked_distance: float = -1.5  #: w4 (d2): people step out between parked cars
    pedestrian_distance: float = -1.0  #: w5 (d3): pedestrians come in groups

    @property
    def vector(self) -> np.ndarray:
        return np.array(
            [
                self.bias,
                self.parked_density,
                self.pedestrian_density,
                self.crosswalk_distance,
                self.parked_distance,
                self.pedestrian_distance,
            ]
        )


@dataclass(frozen=True)
class EstimatorParams:
    weights: EstimatorWeights = EstimatorWeights()
    #: Parked cars within +-this of a point count for n1 [m]; chosen here: one 6 m slot.
    parked_window_m: float = 6.0
    #: Parked-car count that makes n1 = 1; chosen here: two slots each side.
    parked_full: float = 4.0
    #: Pedestrians within +-this of a point count for n2 [m]; chosen here.
    pedestrian_window_m: float = 10.0
    #: Pedestrian count that makes n2 = 1; chosen here: a small group.
    pedestrian_full: float = 4.0
    #: A point carries emergence risk only if some kerb within +-this of it is
    #: hidden [m]; chosen here (the estimator is about emergence *from occlusion*).
    occlusion_window_m: float = 2.0

    def __post_init__(self) -> None:
        if (
            min(
                self.parked_window_m,
                self.parked_full,
                self.pedestrian_window_m,
                self.pedestrian_full,
            )
            <= 0
        ):
            raise ValueError("windows and normalisers must be positive")
        if self.occlusion_window_m < 0:
            raise ValueError("occlusion_window_m must be >= 0")


def features(
    s_points: np.ndarray, seen: Perception, road: RoadView, r_visible: float, p: EstimatorParams
) -> np.ndarray:
    """z of eq. 2 at path arc lengths ``s_points``: an (n, 6) array."""
    n = len(s_points)
    z = np.ones((n, 6))
    z[:, 1:3] = 0.0
    path = road.path
    parked = [v for v in seen.vehicles if v.parked]
    if parked:
        centres = np.array([path.project_static(v.footprint.x, v.footprint.y)[0] for v in parked])
        half = np.array([0.5 * v.footprint.length for v in parked])
        gap = np.abs(s_points[:, None] - centres[None, :])
        z[:, 1] = np.minimum(np.sum(gap <= p.parked_window_m, axis=1) / p.parked_full, 1.0)
        z[:, 4] = np.minimum(np.min(np.maximum(gap - half, 0.0), axis=1) / r_visible, 1.0)
    if seen.pedestrians:
        sl = np.column_stack(path.project_many([(q.x, q.y) for q in seen.pedestrians]))
        ds = np.abs(s_points[:, None] - sl[None, :, 0])
        z[:, 2] = np.minimum(np.sum(ds <= p.pedestrian_window_m, axis=1) / p.pedestrian_full, 1.0)
        dist = np.hypot(ds, sl[None, :, 1])
        z[:, 5] = np.minimum(np.min(dist, axis=1) / r_visible, 1.0)
    if seen.crosswalks:
        lo = np.array([c.s_start for c in seen.crosswalks])
        hi = np.array([c.s_end for c in seen.crosswalks])
        out = np.maximum(lo[None, :] - s_points[:, None], s_points[:, None] - hi[None, :])
        z[:, 3] = np.minimum(np.min(np.maximum(out, 0.0), axis=1) / r_visible, 1.0)
    return z


def emergence_probability(z: np.ndarray, w: EstimatorWeights) -> np.ndarray:
    """Eq. 1: sigmoid(w . z), row-wise."""
    return 1.0 / (1.0 + np.exp(-(z @ w.vector)))


def occluded_near(s_points: np.ndarray, seen: Perception, window: float) -> np.ndarray:
    """True where some kerb sample within +-window of the point is hidden (either side)."""
    hidden_s = seen.kerb_s[np.any(seen.kerb_hidden, axis=0)]
    if len(hidden_s) == 0:
        return np.zeros(len(s_points), dtype=bool)
    return np.min(np.abs(s_points[:, None] - hidden_s[None, :]), axis=1) <= window


def path_risk(
    s_points: np.ndarray, seen: Perception, road: RoadView, r_visible: float, p: EstimatorParams
) -> tuple[np.ndarray, np.ndarray]:
    """Features z (eq. 2) and the emergence risk at path arc lengths
    ``s_points``: eq. 1 where some kerb within ``p.occlusion_window_m`` is
    hidden, 0 elsewhere (Algorithm 1's risk per look-ahead point)."""
    z = features(s_points, seen, road, r_visible, p)
    risk = emergence_probability(z, p.weights)
    return z, np.where(occluded_near(s_points, seen, p.occlusion_window_m), risk, 0.0)
