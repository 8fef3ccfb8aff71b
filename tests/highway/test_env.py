"""The highway-env environment: highway-env's conventions, the street's actors, rendering."""

import dataclasses

import numpy as np
import pytest
from gymnasium import spaces

from pedrisk_sumo.config import ConfigError
from pedrisk_sumo.highway.env import PedRiskStreetEnv
from pedrisk_sumo.highway.objects import ParkedCar, Pedestrian
from pedrisk_sumo.scenario.pedestrians import PedestrianPosition
from pedrisk_sumo.scenario.spec import load_scenario

SC2 = load_scenario("sc2")


def test_reset_and_step_follow_gymnasium_and_highway_env():
    env = PedRiskStreetEnv({"scenario": "sc2"})
    obs, info = env.reset(seed=11)
    assert env.observation_space.contains(obs.astype(env.observation_space.dtype))
    assert isinstance(env.action_space, spaces.Box) and env.action_space.shape == (1,)
    assert env.config["simulation_frequency"] == env.config["policy_frequency"] == 10.0
    obs, reward, terminated, truncated, info = env.step(env.action_for(0.0))
    assert obs.shape == env.observation_space.shape
    # the episode (its reward and end) is the loop's, not the environment's
    assert reward == 0.0 and terminated is False and truncated is False
    assert info["seed"] == 11 and info["s"] == env.snapshot.ego.s
    assert env.snapshot.time == pytest.approx(0.1)
    assert env.snapshot.ego.s == pytest.approx(SC2.ego.start_s_m + SC2.ego.start_speed_mps * 0.1)


def test_the_same_seed_gives_the_same_episode():
    def run(seed):
        env = PedRiskStreetEnv({"scenario": "sc2"})
        env.reset(seed=seed)
        for _ in range(30):
            env.step(env.action_for(-0.5))
        return env.snapshot

    assert run(4) == run(4)
    assert run(4).pedestrians != run(5).pedestrians


def test_parked_cars_and_pedestrians_are_road_objects_where_the_layout_put_them():
    env = PedRiskStreetEnv({"scenario": "sc2"})
    env.reset(seed=5)
    layout, snap = env.layout, env.snapshot
    cars = [o for o in env.road.objects if isinstance(o, ParkedCar)]
    walkers = [o for o in env.road.objects if isinstance(o, Pedestrian)]
    assert len(cars) == len(layout.parked) > 0 and all(c.solid for c in cars)
    assert len(walkers) == len(layout.pedestrians) > 0 and not any(p.solid for p in walkers)
    by_id = {v.id: v for v in snap.vehicles}
    for car in layout.parked:
        s, lat = snap.road.path.project(*by_id[car.id].footprint.front)
        assert (s, lat) == pytest.approx((car.s_front, car.side * SC2.street.parking_lane_l_m))
    for plan in layout.pedestrians:
        (view,) = [p for p in snap.pedestrians if p.id == plan.id]
        assert snap.road.path.project(view.x, view.y) == pytest.approx((plan.s, plan.l))
    # Right-handed snapshot: right-side cars (l < 0) have lower y than the travel lane.
    right = [by_id[c.id] for c in layout.parked if c.side < 0]
    assert all(v.footprint.y < snap.ego.footprint.y for v in right)


def test_pedestrians_stand_until_placed_and_move_where_they_are_placed():
    env = PedRiskStreetEnv({"scenario": "sc2"})
    env.reset(seed=5)
    before = {p.id: (p.x, p.y) for p in env.snapshot.pedestrians}
    for _ in range(20):
        env.step(env.action_for(0.0))
    assert {p.id: (p.x, p.y) for p in env.snapshot.pedestrians} == before  # nobody walks
    plan = env.layout.pedestrians[0]
    env.place_pedestrians([PedestrianPosition(plan.id, plan.s + 0.14, plan.l)])
    env.step(env.action_for(0.0))
    (view,) = [p for p in env.snapshot.pedestrians if p.id == plan.id]
    assert env.snapshot.road.path.project(view.x, view.y) == pytest.approx((plan.s + 0.14, plan.l))
    assert (view.vx, view.vy) == pytest.approx((1.4, 0.0))  # 0.14 m in a 0.1 s step
    with pytest.raises(ValueError, match="no pedestrian 'nobody'"):
        env.place_pedestrians([PedestrianPosition("nobody", 10.0, 0.0)])


def test_the_environment_ends_no_episode_a_pedestrian_hit_included():
    """Collisions, the finish and the time limit are the episode loop's
    (tests/highway/test_world.py): the environment drives on."""
    short = dataclasses.replace(
        SC2, simulation=dataclasses.replace(SC2.simulation, time_limit_s=1.0)
    )
    env = PedRiskStreetEnv({"scenario": short})
    env.reset(seed=5)
    pid = env.layout.pedestrians[0].id
    front = env.snapshot.ego.s
    env.place_pedestrians([PedestrianPosition(pid, front + 0.4, 0.0)])  # 0.15 m ahead, in the lane
    for _ in range(2 * short.simulation.max_steps):
        _, reward, terminated, truncated, _ = env.step(env.action_for(0.0))
        assert (reward, terminated, truncated) == (0.0, False, False)
    assert env.pedestrians[pid].hit  # highway-env's own rectangle test saw it


def test_render_returns_an_rgb_image_of_the_street():
    env = PedRiskStreetEnv({"scenario": "sc2"}, render_mode="rgb_array")
    env.reset(seed=5)
    env.step(env.action_for(0.0))
    frame = env.render()
    env.close()
    assert frame.dtype == np.uint8
    assert frame.shape == (env.config["screen_height"], env.config["screen_width"], 3)
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 10  # street, cars, overlay


@pytest.mark.parametrize(
    ("config", "message"),
    [
        ({"scenaro": "sc2"}, "did you mean scenario"),
        ({"simulation_frequency": 15}, "must be 1 / step_length_s"),
        ({"reward_weights": {"progress": 1.0}}, "reward_weights: unknown key"),
        ({"scenario": "sc9"}, "unknown scenario"),
    ],
)
def test_bad_configuration_is_an_error_that_names_it(config, message):
    with pytest.raises((ConfigError, KeyError), match=message):
        PedRiskStreetEnv(config)


def test_unknown_reset_options_are_errors():
    env = PedRiskStreetEnv({"scenario": "sc1"})
    with pytest.raises(ConfigError, match="laoyut"):
        env.reset(options={"laoyut": None})
