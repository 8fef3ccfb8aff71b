"""The one SUMO reader on real SUMO: context subscriptions, person velocities, laziness."""

import math

import pytest

from pedrisk_sumo import attach_controller
from pedrisk_sumo.sumo.reader import SPEED_MISMATCH_MPS, SumoReader
from pedrisk_sumo.sumo.session import SumoSession
from pedrisk_sumo.sumo.subscriptions import ANCHOR_TYPE
from tests.sumo.helpers import add_ego, grid_args

CROSS_X = 70.0  #: [m] where the jaywalker crosses j00-j10 (the ego drives along y = -1.6)
SIDEWALK_Y, FAR_SIDEWALK_Y = -6.7, 6.7  #: [m] the two sidewalks' centre lines at j00-j10
WALK_MPS = 1.4  #: [m/s]


@pytest.fixture(params=["libsumo", "traci"])
def conn(request):
    with SumoSession(request.param) as session:
        yield session.load(grid_args())


def _jaywalk(conn, handle, trigger_m=35.0, steps=400):
    """A person waits on the sidewalk and, once the ego's front is trigger_m
    before it, is moved straight across the road with moveToXY (SUMO's default
    matching). Returns per step (snapshot velocity, SUMO's speed, state, target,
    clearance)."""
    conn.person.add("jay", "j00-j10", CROSS_X - 7.7)
    conn.person.appendWaitingStage("jay", 1.0e4)
    rows, start = [], None
    for _ in range(steps):
        snap = handle.snapshot
        front_x = snap.ego.footprint.front[0]
        if start is None and CROSS_X - front_x <= trigger_m:
            start = snap.time
        if start is not None:
            y = min(SIDEWALK_Y + WALK_MPS * (snap.time - start + snap.step_length), FAR_SIDEWALK_Y)
            conn.person.moveToXY("jay", "", CROSS_X, y, keepRoute=2)
        conn.simulationStep()
        if not handle.active:
            break
        snap = handle.snapshot
        view = next((p for p in snap.pedestrians if p.id == "jay"), None)
        if view is None:
            continue
        clearance = snap.ego.footprint.distance_to(view.x, view.y) - view.radius
        crossing = start is not None and SIDEWALK_Y < view.y < FAR_SIDEWALK_Y
        rows.append(
            ((view.vx, view.vy), conn.person.getSpeed("jay"), handle.state,
             handle.decision.target, clearance, crossing, snap.ego.speed)
        )  # fmt: skip
    return rows


def test_a_person_moved_across_the_lane_walks_and_the_controller_yields(conn):
    add_ego(conn)
    handle = attach_controller(conn, "ego", "proposed")
    rows = _jaywalk(conn, handle)
    handle.detach()
    crossing = [r for r in rows if r[5]]
    assert crossing
    # SUMO's own speed is the speed along the sidewalk it maps the person to ...
    assert min(r[1] for r in crossing) < WALK_MPS - SPEED_MISMATCH_MPS
    # ... the reader's is the walk: across the road at 1.4 m/s (after its first step)
    for (vx, vy), *_ in crossing[1:]:
        assert vx == pytest.approx(0.0, abs=1e-6) and vy == pytest.approx(WALK_MPS, abs=1e-6)
    braking = [r for r in rows if r[3] == "jay"]  # yielding to him, or braking hard for him
    assert braking and {r[2] for r in braking} <= {"yielding", "emergency"}
    assert min(r[4] for r in rows) > 0.0  # never touched
    assert min(r[6] for r in rows) < 0.5 * braking[0][6]  # it slowed down for him


def test_no_scan_of_the_net_at_attach_or_per_step():
    """Crossings are read junction by junction as the path reaches them, objects
    from the context: nothing asks for every edge, lane, vehicle or person."""
    with SumoSession("libsumo") as session:
        real = session.load(grid_args())
        add_ego(real)
        spy = _Spy(real)
        handle = attach_controller(spy, "ego", "proposed")
        for _ in range(100):
            real.simulationStep()
        handle.detach()
    assert not {"edge.getIDList", "lane.getIDList", "person.getIDList"} & set(spy.calls)
    assert spy.calls.count("vehicle.getIDList") <= 2  # is the ego there, at attach and detach


def test_a_vehicle_and_a_person_sharing_an_id_are_both_read(conn):
    add_ego(conn, speed=0.0)
    conn.vehicle.add("twin", "ego_route", departLane="2", departPos="40", departSpeed="0")
    conn.person.add("twin", "j00-j10", 30.0)
    conn.person.appendWaitingStage("twin", 1.0e4)
    conn.simulationStep()
    reader = SumoReader(conn, "ego", 50.0, traffic=False)
    conn.simulationStep()
    reader.status()
    snap = reader.snapshot()
    (car,) = [v for v in snap.vehicles if v.id == "twin"]
    (walker,) = [p for p in snap.pedestrians if p.id == "twin"]
    assert car.footprint.front == pytest.approx(conn.vehicle.getPosition("twin"))
    assert (walker.x, walker.y) == pytest.approx(conn.person.getPosition("twin"))
    reader.close()


def test_objects_beyond_the_range_are_not_reported(conn):
    add_ego(conn, speed=0.0)
    conn.person.add("near", "j00-j10", 40.0)
    conn.person.add("far", "j10-j11", 80.0)
    for pid in ("near", "far"):
        conn.person.appendWaitingStage(pid, 1.0e4)
    conn.simulationStep()
    reader = SumoReader(conn, "ego", 50.0, traffic=False)
    conn.simulationStep()
    reader.status()
    front = reader.snapshot().ego.footprint.front
    ids = {p.id for p in reader.snapshot().pedestrians}
    assert "near" in ids and "far" not in ids
    assert math.dist(conn.person.getPosition("far"), front) > 50.0
    reader.close()


def test_detach_removes_the_anchor_and_the_ego_can_then_be_removed(conn):
    add_ego(conn)
    handle = attach_controller(conn, "ego", "cruise")
    anchors = [p for p in conn.poi.getIDList() if conn.poi.getType(p) == ANCHOR_TYPE]
    assert len(anchors) == 1
    conn.simulationStep()
    handle.detach()
    assert not [p for p in conn.poi.getIDList() if conn.poi.getType(p) == ANCHOR_TYPE]
    conn.vehicle.remove("ego")
    conn.simulationStep()  # SUMO 1.28 fails here if a subscribed object was removed
    assert "ego" not in conn.vehicle.getIDList()


def test_libsumo_closed_stops_the_handle_and_a_new_simulation_is_left_alone():
    session = SumoSession("libsumo")
    conn = session.load(grid_args())
    add_ego(conn)
    handle = attach_controller(conn, "ego", "proposed")
    conn.simulationStep()
    session.close()  # libsumo keeps its step listeners across close()
    assert not handle.active and handle.stop_reason == "simulation closed"
    steps = handle.steps
    with SumoSession("libsumo") as again:
        conn = again.load(grid_args())
        add_ego(conn)  # a new vehicle of the same ID
        for _ in range(20):
            conn.simulationStep()
        assert handle.steps == steps
        assert conn.vehicle.getSpeedMode("ego") == 31  # SUMO's own, untouched


class _Spy:
    """A connection that records which domain functions are called."""

    def __init__(self, conn):
        self._conn = conn
        self.calls = []

    def __getattr__(self, name):
        target = getattr(self._conn, name)
        if name in ("vehicle", "person", "edge", "lane", "junction", "poi", "simulation"):
            return _SpyDomain(target, name, self.calls)
        return target


class _SpyDomain:
    def __init__(self, domain, name, calls):
        self._domain, self._name, self._calls = domain, name, calls

    def __getattr__(self, attr):
        target = getattr(self._domain, attr)
        if not callable(target):
            return target

        def call(*args, **kwargs):
            self._calls.append(f"{self._name}.{attr}")
            return target(*args, **kwargs)

        return call


def test_reading_every_object_by_subscription_equals_reading_it_by_context():
    """The street world's reader (no sensor range: one subscription per object,
    parked cars held) reads what a context reader over the same street reads."""
    from pedrisk_sumo.controllers import make_controller
    from pedrisk_sumo.episode import Episode
    from pedrisk_sumo.scenario.generator import generate
    from pedrisk_sumo.scenario.spec import load_scenario
    from pedrisk_sumo.sumo.reader import FixedPath
    from pedrisk_sumo.sumo.world import EGO_ID, SumoStreetWorld

    spec = load_scenario("sc2")
    with SumoSession("libsumo") as session:
        world = SumoStreetWorld(session, spec)
        episode = Episode.start(world, generate(spec, 3), spec)
        first = episode.snapshot
        reader = SumoReader(
            world.conn, EGO_ID, 1.0e4, path=FixedPath(first.road, first.crosswalks),
            person_radius_m=spec.pedestrians.radius_m, trust_sumo_speed=False, traffic=False,
        )  # fmt: skip
        controller = make_controller("proposed")
        compared = 0
        while not episode.done:
            snap = episode.advance(controller.act(episode.snapshot)).snapshot
            if episode.done:
                break
            assert reader.status() == "reading"
            mine = reader.snapshot(world.placed)  # velocities between placements, as the world's
            compared += 1
            assert set(world.conn.vehicle.getAllSubscriptionResults()) == {EGO_ID}  # cars held
            assert (mine.time, mine.step_length, mine.ego) == (
                snap.time,
                snap.step_length,
                snap.ego,
            )
            assert mine.road is snap.road and mine.crosswalks == snap.crosswalks
            assert mine.vehicles == snap.vehicles and len(snap.vehicles) == len(first.vehicles)
            if compared > 1:  # the context reader's first reading has no displacement yet
                assert mine.pedestrians == snap.pedestrians
        reader.close()
    assert compared > 100


def test_placements_give_the_velocity_of_a_person_sumo_shows_off_for_a_step(conn):
    """An adapter that places persons itself passes where it put them: SUMO
    showing one 0.5 m off its placement for a step (as it does on walking
    areas) is no sideways dash; without the placements it reads as one."""
    add_ego(conn)
    conn.person.add("walker", "j00-j10", 40.0)
    conn.person.appendWaitingStage("walker", 1.0e4)
    planned = SumoReader(conn, "ego", None, person_radius_m=0.25, trust_sumo_speed=False, traffic=False)  # fmt: skip
    plain = SumoReader(conn, "ego", None, person_radius_m=0.25, trust_sumo_speed=False, traffic=False)  # fmt: skip
    dt = conn.simulation.getDeltaT()
    velocities = []
    for k in range(6):
        x, y = 40.0 + WALK_MPS * dt * k, SIDEWALK_Y
        off = 0.5 if k == 3 else 0.0  # SUMO's mapping: towards the road, for one step
        conn.person.moveToXY("walker", "", x, y + off, keepRoute=2)
        conn.simulationStep()
        for reader in (planned, plain):
            assert reader.status() == "reading"
        mine = planned.snapshot({"walker": (x, y)})
        theirs = plain.snapshot()
        (p,) = mine.pedestrians
        (q,) = theirs.pedestrians
        assert (p.x, p.y) == (q.x, q.y)  # positions stay SUMO's
        velocities.append(((p.vx, p.vy), (q.vx, q.vy)))
    for (vx, vy), _ in velocities[1:]:
        assert vx == pytest.approx(WALK_MPS, abs=1e-6) and vy == pytest.approx(0.0, abs=1e-6)
    assert velocities[3][1][1] == pytest.approx(0.5 / dt, abs=0.05)  # the plain reader's dash
