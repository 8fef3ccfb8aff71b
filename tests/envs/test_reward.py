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


def test_each_cost_appears_in_its_own_term():
    assert reward_terms(CFG, **{**STEADY, "speed": 10.0})["speeding"] == pytest.approx(
        -1.0 * (10.0 - 8.33 - 0.01) * 0.1
    )
    braking = reward_terms(CFG, **{**STEADY, "acceleration": -2.0, "previous_acceleration": -2.0})
    assert braking["comfort"] == pytest.approx(-0.05 * 4.0 * 0.1) and braking["jerk"] == 0.0
    onset = reward_terms(CFG, **{**STEADY, "acceleration": -2.0})
    assert onset["jerk"] == pytest.approx(-0.01 * 20.0**2 * 0.1)
    assert reward_terms(CFG, **{**STEADY, "danger_risk": 0.5})["risk"] == pytest.approx(-0.05)
    assert reward_terms(CFG, **{**STEADY, "collision": True})["collision"] == -20.0


def test_negative_weights_are_refused():
    with pytest.raises(ValueError, match=">= 0"):
        RewardConfig(collision=-1.0)
