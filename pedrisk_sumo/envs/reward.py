"""The reward of the gymnasium environments: a sum of named terms.

Pure. Every weight is chosen here (the paper trains nothing and gives no
reward); the reasons are next to each. The terms of a step are reported in
``info["reward_terms"]`` and sum to the step's reward.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class RewardConfig:
    #: Per metre driven along the street [1/m]; chosen here: about 9 for the
    #: whole 96 m street, the scale the other weights are set against.
    progress_per_m: float = 0.1
    #: Per second and m/s above the speed limit [1/m]; chosen here: 1 m/s too
    #: fast costs ten times the progress it gains, so the limit is never worth breaking.
    speeding_per_mps_s: float = 1.0
    #: Speeds this far above the limit are not speeding [m/s]; chosen here: a
    #: centimetre per second, below what a speedometer shows and far above float
    #: rounding, so only real speeding costs.
    speeding_tolerance_mps: float = 0.01
    #: Per second and (m/s^2)^2 of acceleration [s^3/m^2]; chosen here: a 4 s
    #: stop at the comfortable 2 m/s^2 costs 0.32, about three metres of progress.
    comfort_per_mps2_sq_s: float = 0.02
    #: Per second and (m/s^3)^2 of jerk [s^5/m^2]; chosen here: the paper's
    #: comfortable jerk (0.9 m/s^3, sec. III-C) costs next to nothing (0.0008 per
    #: second), a jump from 0 to 2 m/s^2 within one 0.1 s step costs 0.04.
    jerk_per_mps3_sq_s: float = 0.001
    #: Per metre driven at emergence risk 1 inside the danger zone [1/m]
    #: (the risk the ego drives into where it could not stop in time); chosen
    #: here: half the progress of the same metre, so a metre at high risk
    #: earns half of one at none, and slowing (a shorter danger zone) earns
    #: more. Per metre, not per second, so that waiting is not punished.
    risk_per_m: float = 0.05
    #: Once, for hitting a pedestrian; chosen here: twice the progress of the
    #: whole street, so no amount of progress pays for a collision.
    collision: float = 20.0

    def __post_init__(self) -> None:
        if (
            min(
                self.progress_per_m,
                self.speeding_per_mps_s,
                self.comfort_per_mps2_sq_s,
                self.jerk_per_mps3_sq_s,
                self.risk_per_m,
                self.collision,
            )
            < 0
        ):
            raise ValueError("reward weights must be >= 0 (the terms carry the signs)")


def reward_terms(
    cfg: RewardConfig,
    *,
    progress_m: float,
    speed: float,
    speed_limit: float,
    acceleration: float,
    previous_acceleration: float,
    danger_risk: float,
    collision: bool,
    dt: float,
) -> dict[str, float]:
    """The weighted terms of one step of ``dt`` [s]; their sum is the reward."""
    jerk = (acceleration - previous_acceleration) / dt
    return {
        "progress": cfg.progress_per_m * progress_m,
        "speeding": -cfg.speeding_per_mps_s
        * max(speed - speed_limit - cfg.speeding_tolerance_mps, 0.0)
        * dt,
        "comfort": -cfg.comfort_per_mps2_sq_s * acceleration**2 * dt,
        "jerk": -cfg.jerk_per_mps3_sq_s * jerk**2 * dt,
        "risk": -cfg.risk_per_m * danger_risk * progress_m,
        "collision": -cfg.collision if collision else 0.0,
    }
