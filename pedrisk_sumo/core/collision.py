"""The project's collision rule: the ego's outline against a pedestrian's body.

Pure. A pedestrian is hit when its body (a circle of its radius) overlaps the
ego's footprint (a rectangle); the same rule on every backend, whatever the
simulator's own collision checks say.
"""

from __future__ import annotations

import math

from pedrisk_sumo.core.snapshot import Snapshot


def nearest_pedestrian(snapshot: Snapshot) -> tuple[str | None, float]:
    """(id, clearance [m]) of the pedestrian closest to the ego's outline; clearance < 0 is a hit.

    (None, inf) without pedestrians."""
    best_id, best = None, math.inf
    f = snapshot.ego.footprint
    # Footprint.distance_to inlined (the same arithmetic), its rotation computed once
    c, s = math.cos(f.heading), math.sin(f.heading)
    half_length, half_width = 0.5 * f.length, 0.5 * f.width
    for p in snapshot.pedestrians:
        dx, dy = p.x - f.x, p.y - f.y
        ou = max(abs(c * dx + s * dy) - half_length, 0.0)
        ov = max(abs(-s * dx + c * dy) - half_width, 0.0)
        gap = math.hypot(ou, ov) - p.radius
        if gap < best:
            best_id, best = p.id, gap
    return best_id, best
