"""tta_window for every kind re-makes the layouts and trajectories of the code
before the emergence model (commit 7b12653), bit for bit.

The fingerprints below hash, for twelve seeds per scenario, every parked car,
every pedestrian plan's fields of that code and every pedestrian position along
an ego that cruises, brakes to a stop, waits and drives on; they were computed
with the old code. Floats enter as ``float.hex``, so any change of a draw, of
the order of draws or of the arithmetic of the motion changes the hash.
"""

import hashlib

import pytest

from pedrisk_sumo.batch.overrides import RunConfig, apply_overrides
from pedrisk_sumo.controllers.config import ControllerConfig
from pedrisk_sumo.scenario.generator import generate
from pedrisk_sumo.scenario.pedestrians import PedestrianCrowd
from pedrisk_sumo.scenario.spec import load_scenario

LEGACY = [
    *(
        (f"scenario.pedestrians.timing.{kind}.rule", "tta_window")
        for kind in ("crosswalk", "midblock_hidden", "midblock_visible")
    ),
    ("scenario.pedestrians.timing.midblock_hidden.dart_out_share", 0.0),
    ("scenario.pedestrians.running.share", 0.0),
]
#: The counts the old code had (sc2 and sc3 were calibrated later, docs/calibration.md).
OLD_COUNTS = {"sc2": [14, 18], "sc3": [15, 19]}
OLD_FINGERPRINTS = {
    "sc1": "c6a037b0bb4ee7ff9a0b3d501d834e39",
    "sc2": "8cdd61b38b1ba4ed59616db4ff9d1fca",
    "sc3": "a8c0e982f7ea6355e25c928126b45c69",
}


def _h(x):
    return float(x).hex() if isinstance(x, float) else repr(x)


def fingerprint(spec, seeds) -> str:
    digest = hashlib.sha256()
    for seed in seeds:
        layout = generate(spec, seed)
        for c in layout.parked:
            digest.update(repr((c.id, c.side, _h(c.s_front), _h(c.length), _h(c.width))).encode())
        for p in layout.pedestrians:
            old_fields = (p.id, p.kind, p.s, p.l, p.speed, p.trigger_tta_s, p.target_l)
            old_fields += (p.direction, p.hidden_by)
            digest.update(repr(tuple(_h(f) for f in old_fields)).encode())
        crowd = PedestrianCrowd(
            layout.pedestrians,
            spec.street,
            spec.pedestrians.trigger_min_ego_speed_mps,
            spec.pedestrians.radius_m,
        )
        s, v, dt = 5.0, 25.0 / 3.0, 0.1
        for k in range(500):
            t = round(k * dt, 9)
            crowd.advance(t, dt, s, v, 4.5)
            for q in crowd.positions():
                digest.update(repr((q.id, _h(q.s), _h(q.l))).encode())
            a = -2.5 if 3.0 <= t < 7.0 else (0.0 if t < 9.0 else 1.5)
            v = min(max(v + a * dt, 0.0), 25.0 / 3.0)
            s += v * dt
        started = {out.pedestrian: out.time for out in crowd.step_outs}
        starts = [_h(started[p.id]) if p.id in started else None for p in layout.pedestrians]
        digest.update(repr(starts).encode())
    return digest.hexdigest()[:32]


@pytest.mark.parametrize("name", sorted(OLD_FINGERPRINTS))
def test_tta_window_everywhere_remakes_the_old_episodes(name):
    base = RunConfig(load_scenario(name), ControllerConfig())
    counts = [("scenario.pedestrians.count", OLD_COUNTS[name])] if name in OLD_COUNTS else []
    spec = apply_overrides(base, [*LEGACY, *counts]).scenario
    assert fingerprint(spec, range(12)) == OLD_FINGERPRINTS[name]


def test_the_fingerprint_sees_the_new_model():
    assert fingerprint(load_scenario("sc2"), range(12)) != OLD_FINGERPRINTS["sc2"]
