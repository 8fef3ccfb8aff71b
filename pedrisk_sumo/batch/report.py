"""summary.json, table.md and the figures, from episodes.csv rows."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from pedrisk_sumo.metrics import EpisodeMetrics, summarize

#: Bootstrap resamples for the confidence intervals of means; chosen here.
BOOTSTRAP_RESAMPLES = 1000
Z95 = 1.959963984540054


def metrics_from_row(row: dict) -> EpisodeMetrics:
    """An episodes.csv row (strings) back to :class:`EpisodeMetrics`."""

    def f(key: str) -> float:
        return float(row[key])

    return EpisodeMetrics(
        scenario=row["scenario"],
        controller=row["controller"],
        seed=int(row["seed"]),
        outcome=row["outcome"],
        finished=row["finished"] == "1",
        collision=row["collision"] == "1",
        collided_with=row["collided_with"] or None,
        yields_ok=int(row["yields_ok"]),
        yields_failed=int(row["yields_failed"]),
        decel_n=int(row["decel_n"]),
        decel_sum=f("decel_sum"),
        decel_sumsq=f("decel_sumsq"),
        ebrake_time_s=f("ebrake_time_s"),
        travel_time_s=f("travel_time_s"),
        min_ped_distance_m=f("min_ped_distance_m"),
        end_time_s=f("end_time_s"),
        n_parked=int(row["n_parked"]),
        n_pedestrians=int(row["n_pedestrians"]),
        n_crossing=int(row["n_crossing"]),
    )


def wilson(k: int, n: int) -> list[float]:
    """95 % Wilson score interval of a proportion k/n."""
    if n == 0:
        return [math.nan, math.nan]
    p = k / n
    denom = 1 + Z95**2 / n
    centre = (p + Z95**2 / (2 * n)) / denom
    half = Z95 * math.sqrt(p * (1 - p) / n + Z95**2 / (4 * n * n)) / denom
    return [max(centre - half, 0.0), min(centre + half, 1.0)]


def bootstrap_mean(values: Sequence[float], seed: int = 0) -> list[float]:
    """95 % percentile-bootstrap interval of a mean (fixed RNG: reproducible)."""
    x = np.asarray([v for v in values if not math.isnan(v)], dtype=float)
    if len(x) == 0:
        return [math.nan, math.nan]
    rng = np.random.default_rng(seed)
    means = x[rng.integers(0, len(x), size=(BOOTSTRAP_RESAMPLES, len(x)))].mean(axis=1)
    return [float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5))]


def bootstrap_pooled_decel(eps: Sequence[EpisodeMetrics], seed: int = 0) -> list[float]:
    """Bootstrap over episodes of mt2's pooled mean deceleration."""
    n = np.array([e.decel_n for e in eps], dtype=float)
    s = np.array([e.decel_sum for e in eps], dtype=float)
    if n.sum() == 0:
        return [math.nan, math.nan]
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(eps), size=(BOOTSTRAP_RESAMPLES, len(eps)))
    with np.errstate(invalid="ignore", divide="ignore"):
        means = s[idx].sum(axis=1) / n[idx].sum(axis=1)
    means = means[~np.isnan(means)]
    return [float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5))]


def controller_summary(eps: Sequence[EpisodeMetrics]) -> dict:
    s = summarize(eps)
    done = [e for e in eps if e.finished]
    yields = s["mt1"]["successful"] + s["mt1"]["unsuccessful"]
    s["ci95"] = {
        "mt1_success_rate": wilson(s["mt1"]["successful"], yields),
        "mt2_mean": bootstrap_pooled_decel(eps),
        "mt3_rate": wilson(s["mt3"], len(eps)),
        "mt4_mean": bootstrap_mean([e.ebrake_time_s for e in done]),
        "travel_time_mean": bootstrap_mean([e.travel_time_s for e in done]),
        "collision_rate": wilson(s["collisions"], len(eps)),
    }
    return s


def _clean(obj):
    """JSON without NaN/inf (as null / strings)."""
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_clean(v) for v in obj]
    if isinstance(obj, float):
        if math.isnan(obj):
            return None
        if math.isinf(obj):
            return "inf" if obj > 0 else "-inf"
    return obj


def summary_document(
    scenario: str, episodes: int, seed: int, per_controller: dict, config: dict, versions: dict
) -> dict:
    return _clean(
        {
            "scenario": scenario,
            "episodes": episodes,
            "seed": seed,
            "controllers": per_controller,
            "config": config,
            "versions": versions,
        }
    )


def figures(per_controller: dict, scenario: str, out_dir: Path) -> list[Path]:
    """The paper's Figs. 4-6 (mt1, mt3, mt4) and safety against travel time."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(per_controller)
    x = np.arange(len(names))
    paths = []

    def save(fig, name):
        path = out_dir / name
        fig.tight_layout()
        fig.savefig(path, dpi=120)
        plt.close(fig)
        paths.append(path)

    fig, ax = plt.subplots(figsize=(5, 3.5))
    ok = [per_controller[c]["mt1"]["successful"] for c in names]
    bad = [per_controller[c]["mt1"]["unsuccessful"] for c in names]
    ax.bar(x - 0.2, ok, 0.4, label="successful")
    ax.bar(x + 0.2, bad, 0.4, label="unsuccessful")
    ax.set(xticks=x, xticklabels=names, ylabel="yields", title=f"mt1: yields ({scenario})")
    ax.legend()
    save(fig, "mt1_yields.png")

    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.bar(x, [per_controller[c]["mt3"] for c in names])
    ax.set(
        xticks=x,
        xticklabels=names,
        ylabel="episodes",
        title=f"mt3: successful finishes ({scenario})",
    )
    save(fig, "mt3_finishes.png")

    fig, ax = plt.subplots(figsize=(5, 3.5))
    means = [per_controller[c]["mt4"]["mean"] or 0.0 for c in names]
    stds = [per_controller[c]["mt4"]["std"] or 0.0 for c in names]
    ax.bar(x, means, yerr=stds, capsize=4)
    ax.set(
        xticks=x,
        xticklabels=names,
        ylabel="s",
        title=f"mt4: emergency braking per episode ({scenario})",
    )
    save(fig, "mt4_ebrake.png")

    fig, ax = plt.subplots(figsize=(5, 3.5))
    for c in names:
        s = per_controller[c]
        unsafe = (s["mt1_all"]["unsuccessful"] + s["collisions"]) / max(s["episodes"], 1)
        travel = s["travel_time"]["mean"]
        travel = np.nan if travel is None else travel
        ax.scatter(travel, unsafe)
        ax.annotate(c, (travel, unsafe), textcoords="offset points", xytext=(4, 4))
    ax.set(
        xlabel="mean travel time of finished episodes [s]",
        ylabel="(failed yields + collisions) / episode",
        title=f"safety against travel time ({scenario})",
    )
    save(fig, "safety_vs_travel_time.png")
    return paths
