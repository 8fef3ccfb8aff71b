"""pedrisk-highway-v0: the same environment on highway-env's street world."""

import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import pedrisk_sumo  # noqa: F401  (registers the ids)

pytest.importorskip(
    "pedrisk_sumo.highway.world",
    reason="the highway-env adapter pedrisk_sumo.highway (HighwayStreetWorld) is not installed",
)

ENV_ID = "pedrisk_sumo:pedrisk-highway-v0"


def test_passes_gymnasium_check_env():
    env = gymnasium.make(ENV_ID, scenario="sc2")
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            check_env(env.unwrapped)
    finally:
        env.close()
    assert [str(w.message) for w in caught if "normalized" not in str(w.message)] == []


def test_same_seed_same_observations():
    env = gymnasium.make(ENV_ID, scenario="sc2")
    try:
        runs = []
        for _ in range(2):
            obs, _ = env.reset(seed=4)
            seq = [obs]
            for a in [1.0, -1.0, 0.0] * 5:
                obs, *_ = env.step(np.array([a], dtype=np.float32))
                seq.append(obs)
            runs.append(np.array(seq))
    finally:
        env.close()
    assert np.array_equal(runs[0], runs[1])


def test_the_proposed_controller_drives_the_env_exactly_as_run_highway_episode():
    from pedrisk_sumo.controllers import make_controller
    from pedrisk_sumo.highway.world import run_highway_episode

    env = gymnasium.make(ENV_ID, scenario="sc2")
    try:
        controller = make_controller("proposed")
        _, info = env.reset(seed=21)
        controller.reset()
        done = False
        while not done:
            decision = controller.act(env.unwrapped.snapshot)
            _, _, terminated, truncated, info = env.step(np.array([decision.acceleration]))
            done = terminated or truncated
        mine = env.unwrapped.result
    finally:
        env.close()
    ref = run_highway_episode("sc2", "proposed", info["seed"])

    def trajectory(result):
        return [
            (s.time, s.s, s.speed, s.acceleration, s.commanded, s.min_ped_gap) for s in result.steps
        ]

    assert (mine.outcome, mine.end_time) == (ref.outcome, ref.end_time)
    assert trajectory(mine) == trajectory(ref)
