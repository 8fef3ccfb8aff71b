"""The reward's terms (pure)."""

import pytest

from pedrisk_sumo.envs.reward import RewardConfig, reward_terms

CFG = RewardConfig()
STEADY = dict(
    progress_m=0.833,
    speed=8.33,
    speed_limit=8.33,
    acceleration=0.0,
    previous_acceleration=0.0,
    danger_risk=0.0,
    collision=False,
    dt=0.1,
)


def test_steady_safe_driving_earns_progress_only():
    terms = reward_terms(CFG, **STEADY)
    assert terms.pop("progress") == pytest.approx(0.1 * 0.833)
    assert all(v == 0.0 for v in terms.values())


def steps(n, **change):
    return [reward_terms(CFG, **{**STEADY, **change}) for _ in range(n)]


def test_each_cost_appears_in_its_own_term():
    too_fast = steps(1, speed=10.0)[0]["speeding"]
    assert too_fast == pytest.approx(-1.0 * (10.0 - 8.33 - 0.01) * 0.1)
    # the documented scales: a 4 s stop at 2 m/s^2 costs 0.32 ...
    braking = steps(40, acceleration=-2.0, previous_acceleration=-2.0)
    assert sum(t["comfort"] for t in braking) == pytest.approx(-0.32)
    assert all(t["jerk"] == 0.0 for t in braking)
    # ... a jump from 0 to 2 m/s^2 within one step 0.04
    assert steps(1, acceleration=-2.0)[0]["jerk"] == pytest.approx(-0.04)
    # a metre at risk 1 earns half a metre's progress
    risky = steps(1, progress_m=1.0, danger_risk=1.0)[0]
    assert risky["risk"] + risky["progress"] == pytest.approx(0.5 * risky["progress"])
    assert steps(1, progress_m=0.0, danger_risk=1.0)[0]["risk"] == 0.0  # waiting costs nothing
    assert steps(1, collision=True)[0]["collision"] == -20.0


def test_negative_weights_are_refused():
    with pytest.raises(ValueError, match=">= 0"):
        RewardConfig(collision=-1.0)
