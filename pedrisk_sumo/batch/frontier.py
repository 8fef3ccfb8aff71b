"""The safety-efficiency frontier: families of controllers, each traced by one
parameter, on common seeds (docs/results/frontier).

A families file (TOML, strict) names the families: a controller, the key it
is swept along and its values, and assignments that make the family (an
ablation's switch). :func:`run_frontier` runs every family on every scenario
through the run API (``<out>/<scenario>/<family>/point_NNN/``, all on the same
seeds, so that every point pairs with every other episode by episode) and
:func:`collect` reads each point's summary back: its efficiency (the progress
speed over every episode: distance driven over time, collided and timed-out
episodes included), its collision rate and its injury-weighted risk per 1000
passes (``docs/metrics.md``), each with a 95 % interval, and its paired
differences from the reference point (McNemar for collisions, paired t for
the injury risk and the progress speed). :func:`pareto` marks the points no
other point beats on both efficiency and injury risk; :func:`report` writes
frontier.json, frontier.md and one figure per scenario.
"""

from __future__ import annotations

import csv
import json
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pedrisk_sumo.batch.experiment import ExecutorSpec, plan, run_experiment
from pedrisk_sumo.batch.overrides import parse_assignment
from pedrisk_sumo.batch.paired import mcnemar, paired_mean, wilson_interval
from pedrisk_sumo.batch.report import metrics_from_row
from pedrisk_sumo.config import ConfigError, build, read_toml
from pedrisk_sumo.scenario.spec import load_scenario

#: What a family's key means, for the figures and the table: the parameter's
#: name and how a value reads (the speed fractions of the limit as km/h).
_PARAMETERS = {
    "constant_fraction": ("reference speed", "speed"),
    "alpha1": ("steady speed", "speed"),
    "alpha2": ("cautious speed", "speed"),
    "threshold_scale": ("risk thresholds' scale", "times"),
    "speed_mps": ("phantom's speed", "m/s"),
    "constant_probability": ("emergence probability", "p"),
}


def _parameter(key: str) -> tuple[str, str]:
    """The swept parameter's name and kind (the key's last part and no kind if unknown)."""
    leaf = key.rsplit(".", 1)[-1]
    return _PARAMETERS.get(leaf, (leaf, ""))


def parameter_name(key: str) -> str:
    """The swept parameter's name, for a legend (the key's last part if unknown)."""
    return _parameter(key)[0]


def value_label(key: str, value: float, limit_kmh: float) -> str:
    """A family's value as a reader reads it: a fraction of the speed limit in
    km/h, a speed in m/s, a scale as a factor, a probability as p."""
    kind = _parameter(key)[1]
    if kind == "speed":
        return f"{value * limit_kmh:.0f} km/h"
    if kind == "m/s":
        return f"{value:g} m/s"
    if kind == "times":
        return f"x{value:g}"
    if kind == "p":
        return f"p {value:g}"
    return f"{value:g}"


@dataclass(frozen=True)
class Family:
    """One family: ``controller`` with ``key`` swept over ``values``, and
    ``set`` (KEY=VALUE assignments, as ``--set``) applied to every point, on
    top of ``config`` (a controller configuration TOML, relative to the
    families file; e.g. learned weights)."""

    name: str
    controller: str
    key: str
    values: tuple[float, ...]
    set: tuple[str, ...] = ()
    config: str | None = None

    def __post_init__(self) -> None:
        if not self.values:
            raise ValueError(f"family {self.name!r}: give at least one value")

    @property
    def slug(self) -> str:
        return re.sub(r"[^a-z0-9]+", "_", self.name.lower()).strip("_")


@dataclass(frozen=True)
class Families:
    """A families file: the families, the reference point (a family's name and
    one of its values) every point is paired with, episodes and base seed."""

    family: tuple[Family, ...]
    reference: tuple[str, float]
    episodes: int = 500
    #: Chosen here: a base seed no fit of this project used (the calibration
    #: and the estimator's fit use seed 0), so the frontier is out of sample.
    seed: int = 7

    def __post_init__(self) -> None:
        names = [f.name for f in self.family]
        if len(set(names)) != len(names):
            raise ValueError("family names must differ")
        name, value = self.reference
        fam = next((f for f in self.family if f.name == name), None)
        if fam is None or float(value) not in fam.values:
            raise ValueError(f"reference {name!r} at {value!r}: not a family's point")


def load_families(path: Path) -> Families:
    """A families file; a family's ``config`` is resolved against its folder."""
    path = Path(path)
    data = dict(read_toml(path))
    for fam in data.get("family", []):
        if isinstance(fam, dict) and isinstance(fam.get("config"), str):
            fam["config"] = str((path.parent / fam["config"]).resolve())
    try:
        return build(Families, data)
    except ConfigError as exc:
        raise ConfigError(f"{path.name}: {exc}") from None


def _folder(scenario: str, family: Family) -> str:
    return f"{scenario}/{family.slug}"


def run_frontier(
    families: Families,
    scenarios: Sequence[str],
    out: Path,
    executor: ExecutorSpec | None = None,
    *,
    episodes: int | None = None,
    progress=None,
) -> int:
    """Run every family on every scenario (missing episodes only: a second run
    completes or extends the first); the episodes that failed."""
    n = episodes or families.episodes
    errors = 0
    for scenario in scenarios:
        for fam in families.family:
            experiment = plan(
                [scenario],
                [fam.controller],
                episodes=n,
                seed=families.seed,
                config=fam.config,
                assignments=[parse_assignment(a) for a in fam.set],
                points=[((fam.key, v),) for v in fam.values],
            )
            root = Path(out) / _folder(scenario, fam)
            result = run_experiment(experiment, root, executor, resume=True, progress=progress)
            errors += result.errors
    return errors


def _rows(folder: Path, episodes: int) -> list:
    with open(folder / "episodes.csv", newline="") as handle:
        return sorted(
            (metrics_from_row(r) for r in csv.DictReader(handle) if int(r["episode"]) < episodes),
            key=lambda e: e.seed,
        )


def collect(
    families: Families, scenarios: Sequence[str], out: Path, episodes: int | None = None
) -> dict:
    """Every point of every family and scenario, with its paired differences
    from the reference point (families.reference)."""
    n = episodes or families.episodes
    doc: dict = {"episodes": n, "seed": families.seed, "reference": list(families.reference),
                 "scenarios": {}}  # fmt: skip
    ref_name, ref_value = families.reference
    for scenario in scenarios:
        limit_kmh = 3.6 * load_scenario(scenario).street.speed_limit_mps
        points, rows = [], {}
        for fam in families.family:
            for k, value in enumerate(fam.values):
                folder = Path(out) / _folder(scenario, fam)
                if len(fam.values) > 1:
                    folder = folder / f"point_{k:03d}"
                summary = json.loads((folder / "summary.json").read_text())
                s = summary["controllers"][fam.controller]
                eps = _rows(folder, n)
                rows[(fam.name, value)] = eps
                points.append(_point(fam, value, s, eps))
                points[-1]["label"] = value_label(fam.key, value, limit_kmh)
        ref = rows[(ref_name, float(ref_value))]
        for p in points:
            eps = rows[(p["family"], p["value"])]
            p["paired"] = {
                "collision": mcnemar([e.collision for e in eps], [e.collision for e in ref]),
                "injury_per_1000": _scaled(
                    paired_mean([e.injury_risk for e in eps], [e.injury_risk for e in ref]), 1000.0
                ),  # fmt: skip
                "progress_speed_kmh": _scaled(
                    paired_mean(
                        [e.progress_speed_mps for e in eps], [e.progress_speed_mps for e in ref]
                    ),
                    3.6,
                ),
            }
        mark_pareto(points)
        doc["scenarios"][scenario] = {
            "speed_limit_kmh": limit_kmh,
            "points": points,
            "at_reference": at_reference(points, families),
        }
    return doc


def _scaled(d: dict, factor: float) -> dict:
    out = dict(d)
    for key in ("difference", "mean_x", "mean_y"):
        if key in out and out[key] is not None:
            out[key] = out[key] * factor
    if out.get("ci95") is not None:
        out["ci95"] = [c * factor for c in out["ci95"]]
    return out


def _point(fam: Family, value: float, s: dict, eps: list) -> dict:
    n = s["episodes"]
    progress = [e.progress_speed_mps for e in eps]
    mean = float(np.mean(progress))
    half = (
        1.96 * float(np.std(progress, ddof=1)) / math.sqrt(len(progress))
        if len(progress) > 1
        else math.nan
    )

    collisions = s["collisions"]
    wil = wilson_interval(collisions, n)
    return {
        "family": fam.name,
        "controller": fam.controller,
        "key": fam.key,
        "value": float(value),
        "episodes": n,
        "finished": s["mt3"],
        "collisions": collisions,
        "timeouts": s["timeouts"],
        "collisions_per_1000": 1000.0 * collisions / n,
        "collisions_per_1000_ci95": [1000.0 * wil[0], 1000.0 * wil[1]],
        "injury_per_1000": s["injury"]["per_1000"],
        "injury_per_1000_ci95": s["injury"]["ci95_per_1000"],
        "progress_speed_kmh": 3.6 * mean,
        "progress_speed_kmh_ci95": [3.6 * (mean - half), 3.6 * (mean + half)],
        "travel_time_s": s["travel_time"]["mean"],
        "mt4_s": s["mt4"]["mean"],
    }


def mark_pareto(points: list[dict]) -> None:
    """``pareto`` True for every point that no other point beats on both axes:
    at least as fast (progress speed) and at most as risky (injury per 1000),
    strictly better on one."""
    for p in points:
        p["pareto"] = not any(
            q is not p
            and q["progress_speed_kmh"] >= p["progress_speed_kmh"]
            and q["injury_per_1000"] <= p["injury_per_1000"]
            and (
                q["progress_speed_kmh"] > p["progress_speed_kmh"]
                or q["injury_per_1000"] < p["injury_per_1000"]
            )  # fmt: skip
            for q in points
        )


def at_reference(points: list[dict], families: Families) -> dict:
    """Each family's collision rate and injury risk at the reference point's
    progress speed, interpolated linearly between the two points of the family
    around it (None where the family does not reach that speed)."""
    ref_name, ref_value = families.reference
    ref = next(p for p in points if p["family"] == ref_name and p["value"] == float(ref_value))
    speed = ref["progress_speed_kmh"]
    out = {"progress_speed_kmh": speed}
    for fam in families.family:
        mine = sorted(
            (p for p in points if p["family"] == fam.name), key=lambda p: p["progress_speed_kmh"]
        )
        xs = [p["progress_speed_kmh"] for p in mine]
        if not mine or not xs[0] <= speed <= xs[-1]:
            out[fam.name] = None
            continue
        out[fam.name] = {
            key: float(np.interp(speed, xs, [p[key] for p in mine]))
            for key in ("collisions_per_1000", "injury_per_1000")
        }
    return out


def markdown(doc: dict) -> str:
    lines = [f"{doc['episodes']} episodes a point, base seed {doc['seed']}; paired against "
             f"{doc['reference'][0]} at {doc['reference'][1]:g} (McNemar for collisions, paired t "
             "for the injury risk and the progress speed; * resolved at 95 %); "
             "P: on the Pareto set (progress speed, injury risk)", ""]  # fmt: skip
    for scenario, block in doc["scenarios"].items():
        lines += [f"## {scenario}", "",
                  "| family | value | progress speed [km/h] | collisions per 1000 | injury per 1000 "
                  "| finished | timeouts | travel time [s] | collisions vs ref. | injury vs ref. "
                  "| speed vs ref. [km/h] | P |", "|---" * 12 + "|"]  # fmt: skip
        for p in block["points"]:
            pc, pi, ps = (
                p["paired"][k] for k in ("collision", "injury_per_1000", "progress_speed_kmh")
            )
            lines.append(
                f"| {p['family']} | {_value_cell(p)} | {p['progress_speed_kmh']:.1f} "
                f"[{p['progress_speed_kmh_ci95'][0]:.1f}, {p['progress_speed_kmh_ci95'][1]:.1f}] | "
                f"{p['collisions_per_1000']:.0f} [{p['collisions_per_1000_ci95'][0]:.0f}, "
                f"{p['collisions_per_1000_ci95'][1]:.0f}] | {p['injury_per_1000']:.2f} "
                f"[{_num(p['injury_per_1000_ci95'][0])}, {_num(p['injury_per_1000_ci95'][1])}] | "
                f"{p['finished']} | {p['timeouts']} | {_num(p['travel_time_s'], 1)} | "
                f"{_diff(pc, 1000.0 / p['episodes'])} | {_diff(pi)} | {_diff(ps)} | "
                f"{'P' if p['pareto'] else ''} |"
            )
        at = block["at_reference"]
        lines += ["", f"At the reference's progress speed ({at['progress_speed_kmh']:.1f} km/h), "
                  "interpolated along each family:", ""]  # fmt: skip
        for name, cell in at.items():
            if name == "progress_speed_kmh":
                continue
            lines.append(f"- {name}: " + ("does not reach it" if cell is None else
                         f"{cell['collisions_per_1000']:.0f} collisions and "
                         f"{cell['injury_per_1000']:.2f} injury-weighted per 1000 passes"))  # fmt: skip
        lines.append("")
    return "\n".join(lines)


def _value_cell(p: dict) -> str:
    label = p.get("label")
    value = f"{p['value']:g}"
    return value if label is None or label.endswith(value) else f"{value} ({label})"


def _num(v, digits: int = 2) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def _diff(d: dict, factor: float = 1.0) -> str:
    if d.get("difference") is None:
        return "-"
    lo, hi = d.get("ci95") or (math.nan, math.nan)
    star = "*" if d.get("resolved") else ""
    return f"{d['difference'] * factor:+.2f} [{lo * factor:+.2f}, {hi * factor:+.2f}]{star}"


#: Label offsets [points] by family, so that families meeting at one place
#: keep their labels apart.
_OFFSETS = ((5, 4), (5, -11), (-30, 5), (-30, -11), (5, 12), (-30, 12), (5, -19), (-30, -19))

#: Half-width of the bottom row's window around the reference's progress
#: speed [km/h]; chosen here: the families cross there within about 1 km/h.
_ZOOM_KMH = 1.5


#: Points of one family closer than this in progress speed [km/h] and within
#: 2 % in risk share a label; chosen here: under the figure's resolution
#: (the threshold scales 0.25-1 give the same decisions, 0.02 km/h apart).
_SAME_KMH = 0.1


def _collapsed(mine: list[dict], key: str) -> list[tuple[dict, str]]:
    """A family's points with one label per place: values that give the same
    point (within _SAME_KMH and 2 % risk) share a label, joined by '/'."""
    out: list[tuple[dict, str]] = []
    for p in mine:
        same = next((i for i, (q, _) in enumerate(out)
                     if abs(q["progress_speed_kmh"] - p["progress_speed_kmh"]) < _SAME_KMH
                     and math.isclose(q[key], p[key], rel_tol=0.02)), None)  # fmt: skip
        label = p.get("label") or f"{p['value']:g}"
        if same is None:
            out.append((p, label))
        else:
            out[same] = (out[same][0], f"{out[same][1]}/{label}")
    return out


def _panel(ax, points: list[dict], families: list[str], key: str, window=None) -> None:
    for k, name in enumerate(families):
        mine = sorted(
            (p for p in points if p["family"] == name), key=lambda p: p["progress_speed_kmh"]
        )
        x = np.array([p["progress_speed_kmh"] for p in mine])
        y = np.array([p[key] for p in mine])
        xlo = x - [p["progress_speed_kmh_ci95"][0] for p in mine]
        xhi = [p["progress_speed_kmh_ci95"][1] for p in mine] - x
        ci = [p[f"{key}_ci95"] for p in mine]
        ylo = np.maximum(
            y - [c[0] if c[0] is not None else v for c, v in zip(ci, y, strict=True)], 0
        )
        yhi = np.maximum(
            [c[1] if c[1] is not None else v for c, v in zip(ci, y, strict=True)] - y, 0
        )
        ax.errorbar(x, y, xerr=[xlo, xhi], yerr=[ylo, yhi], marker="o", ms=4, capsize=2,
                    lw=1.2, color=f"C{k}", label=name, alpha=0.9)  # fmt: skip
        for p, label in _collapsed(mine, key):
            xi, yi = p["progress_speed_kmh"], p[key]
            if window is None or window[0] <= xi <= window[1]:
                ax.annotate(label, (xi, yi), textcoords="offset points",
                            xytext=_OFFSETS[k % len(_OFFSETS)], fontsize=7, color=f"C{k}")  # fmt: skip
        if key == "injury_per_1000":
            ring = [(p["progress_speed_kmh"], p[key]) for p in mine if p["pareto"]]
            if ring:
                ax.scatter(*zip(*ring, strict=True), s=110, facecolors="none", edgecolors="black",
                           lw=1.2, zorder=5)  # fmt: skip
    if window is not None:
        inside = [p for p in points if window[0] <= p["progress_speed_kmh"] <= window[1]]
        top = max((p[f"{key}_ci95"][1] or p[key] for p in inside), default=1.0)
        ax.set_xlim(*window)
        ax.set_ylim(0, 1.1 * top if top > 0 else 1.0)
    else:
        ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)


def figure(doc: dict, scenario: str, path: Path, world: str = "") -> Path:
    """Injury risk and collision rate per 1000 passes against the progress
    speed, each family a line through its points (95 % intervals on both
    axes), the Pareto set ringed, each point labelled with its value in the
    parameter's own unit; the bottom row zooms on the reference's speed."""
    from matplotlib.figure import Figure

    block = doc["scenarios"][scenario]
    points = block["points"]
    keys = {p["family"]: p["key"] for p in points}
    families = list(keys)
    ref = doc["reference"]
    speed = block["at_reference"]["progress_speed_kmh"]
    window = (speed - _ZOOM_KMH, speed + _ZOOM_KMH)
    fig = Figure(figsize=(13, 9.5))
    axes = fig.subplots(2, 2)
    ylabels = {
        "injury_per_1000": "injury-weighted risk per 1000 passes\n(Rosén & Sander 2009 fatality risk at the impact speed)",
        "collisions_per_1000": "collisions per 1000 passes",
    }  # fmt: skip
    for col, key in enumerate(ylabels):
        for row, win in enumerate((None, window)):
            ax = axes[row][col]
            _panel(ax, points, families, key, win)
            ax.set_ylabel(ylabels[key])
            if win is not None:
                ax.axvline(speed, color="0.5", lw=0.8, ls=":")
                ax.set_title(f"near the reference's {speed:.1f} km/h (dotted)", fontsize=8)
        axes[1][col].set_xlabel(
            "progress speed over every episode [km/h]\n(distance driven / time; collided and timed-out episodes included)"
        )
    handles, _ = axes[0][0].get_legend_handles_labels()
    handles.append(axes[0][0].scatter([], [], s=110, facecolors="none", edgecolors="black"))
    legend = [f"{name} (by {parameter_name(keys[name])})" for name in families] + ["Pareto set"]
    axes[0][0].legend(handles, legend, fontsize=7, frameon=False, loc="upper left")
    fig.suptitle(
        f"Safety against efficiency, {scenario}{' (' + world + ')' if world else ''}: "
        f"{doc['episodes']} episodes a point on common seeds (base {doc['seed']}); "
        f"labels: each family's parameter; reference {ref[0]} at {ref[1]:g}",
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


def report(doc: dict, out: Path, world: str = "") -> list[Path]:
    out = Path(out)
    (out / "frontier.json").write_text(json.dumps(_clean(doc), indent=1) + "\n")
    (out / "frontier.md").write_text(markdown(doc) + "\n")
    return [
        figure(doc, sc, out / f"frontier_{sc.replace('/', '_')}.png", world)
        for sc in doc["scenarios"]
    ]


def _clean(obj):
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_clean(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, np.floating | np.integer | np.bool_):
        return obj.item()
    return obj
