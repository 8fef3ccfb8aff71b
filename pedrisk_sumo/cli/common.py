"""What the command-line front ends share: the parser, exit statuses, the run plan,
the runner, the progress bar and the versions.

- :class:`Parser`: argparse whose errors are :class:`UsageError`; every front end
  prints bad input as one line, ``<prog>: error: <message>``, and exits with
  :data:`EXIT_USAGE` (:func:`usage_error`; :data:`BAD_INPUT` are the exceptions
  that mean bad input).
- :func:`add_run_arguments`, :func:`plan_runs` and :func:`run_plan`: the flags
  of the evaluation front ends (``run_sumo.py``, ``run_highway.py``), what they
  ask for, and running it (episodes.csv, errors.csv, summary.json, table.md,
  figures; sweeps; ``--resume``).
- :func:`progress` and :func:`versions`.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import os
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from pedrisk_sumo.batch.executors import open_executor
from pedrisk_sumo.batch.overrides import RunConfig, apply_overrides, load_sweep, parse_assignment
from pedrisk_sumo.batch.runner import Evaluation, OutputDirError, evaluate
from pedrisk_sumo.config import ConfigError, UnknownNameError
from pedrisk_sumo.controllers import as_controller_config, make_controller
from pedrisk_sumo.scenario.spec import ScenarioSpec, load_scenario, scenario_names

EXIT_OK, EXIT_EPISODE_ERRORS, EXIT_USAGE = 0, 1, 2
#: Exit status of a run stopped with Ctrl-C (128 + SIGINT, as a shell reports it).
EXIT_INTERRUPTED = 130
DEFAULT_CONTROLLERS = "b1,b2,b3,proposed"  # the paper's Table II


class UsageError(Exception):
    """Bad command-line input: printed as one line, exit status 2."""


#: Exceptions that mean bad input (one line, exit status 2), not a failure.
BAD_INPUT = (UsageError, ConfigError, UnknownNameError)


class Parser(argparse.ArgumentParser):
    """argparse, with errors raised as :class:`UsageError` (one line, not usage + error)."""

    def error(self, message: str) -> None:
        raise UsageError(message)


def usage_error(prog: str, exc: BaseException) -> int:
    """Print ``exc`` as the one line of bad input; returns :data:`EXIT_USAGE`."""
    print(f"{prog}: error: {exc}", file=sys.stderr)
    return EXIT_USAGE


def int_at_least(minimum: int) -> Callable[[str], int]:
    """An argparse type: a whole number of at least ``minimum`` (0 or 1)."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(
                f"must be at least {minimum}, got {value}"
                if minimum > 0
                else f"must be non-negative, got {value}"
            )
        return value

    return parse


def non_negative(text: str) -> float:
    """An argparse type: a number >= 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not value >= 0.0:
        raise argparse.ArgumentTypeError(f"must be non-negative, got {text}")
    return value


@contextlib.contextmanager
def progress(total: int, quiet: bool, label: str = "episodes") -> Iterator[Callable | None]:
    """A progress bar on a terminal's stderr for a ``with`` block: its ``tick(n)``
    (None when ``quiet`` or stderr is not a terminal)."""
    if quiet or not sys.stderr.isatty():
        yield None
        return
    from tqdm import tqdm

    bar = tqdm(total=total, desc=label, unit="ep", file=sys.stderr, smoothing=0.1)
    try:
        yield bar.update
    finally:
        bar.close()


def versions(simulator: str) -> dict[str, str]:
    """The versions a run's summary.json records: this package's and the
    simulator's (``sumo`` or ``highway``)."""
    out = {"pedrisk_sumo": _version("pedrisk_sumo")}
    if simulator == "sumo":
        from pedrisk_sumo.sumo.binaries import sumo_version

        out["sumo"] = sumo_version()
    else:
        out["highway_env"] = _version("highway-env")
    return out


def _version(dist: str) -> str:
    try:
        return version(dist)
    except PackageNotFoundError:  # pragma: no cover - running from a source tree
        return "unknown"


# -- the evaluation front ends -----------------------------------------------
def add_run_arguments(p: argparse.ArgumentParser, default_out: str) -> None:
    """The flags every simulator's runner shares (scenario, episodes, controllers, output, ...)."""
    p.add_argument("--scenario", required=True, help="sc1, sc2, sc3, all, or a scenario TOML path")
    p.add_argument(
        "--controllers",
        default=DEFAULT_CONTROLLERS,
        help=f"comma list (default {DEFAULT_CONTROLLERS})",
    )
    for flag, minimum, default, text in (
        ("--episodes", 1, 1000, "episodes per controller (default 1000)"),
        ("--seed", 0, 0, "base seed; episode i of every controller gets the same derived seed"),
        ("--workers", 1, os.cpu_count() or 1, "local worker processes (default: the cores)"),
    ):
        p.add_argument(flag, type=int_at_least(minimum), default=default, help=text)
    p.add_argument(
        "--dask", metavar="ADDRESS", help="run on an existing Dask cluster (scheduler address)"
    )
    p.add_argument("--out", type=Path, help=f"output folder (default {default_out})")
    p.add_argument("--resume", action="store_true", help="skip episodes already in --out")
    p.add_argument("--set", dest="assignments", action="append", default=[], metavar="KEY=VALUE",
                   help="override a configuration value (scenario.* or controller.*), repeatable")  # fmt: skip
    p.add_argument(
        "--sweep", type=Path, help="TOML sweep file: [values] lists per key, mode grid or zip"
    )
    p.add_argument(
        "--config", type=Path, help="controller configuration TOML (overrides the defaults)"
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def controller_names(text: str) -> list[str]:
    """The names of a ``--controllers`` comma list, each checked (unknown names
    raise :class:`UnknownNameError` listing the valid ones)."""
    names = [c.strip() for c in text.split(",") if c.strip()]
    if not names:
        raise UsageError("--controllers: give at least one controller name")
    for name in names:
        make_controller(name)
    return names


@dataclass(frozen=True)
class RunPlan:
    """What the shared flags ask for: controllers, scenarios, sweep points and their runs."""

    names: list[str]
    specs: list[ScenarioSpec]
    points: tuple
    runs: dict[tuple[str, int], RunConfig]  #: (scenario name, sweep point index) -> its run


def plan_runs(args: argparse.Namespace) -> RunPlan:
    """Check the shared flags; bad input raises one of :data:`BAD_INPUT`."""
    names = controller_names(args.controllers)
    scenarios = list(scenario_names()) if args.scenario == "all" else [args.scenario]
    specs = [load_scenario(s) for s in scenarios]
    controller_config = as_controller_config(args.config, "--config")
    assignments = [parse_assignment(a) for a in args.assignments]
    points = load_sweep(args.sweep).points if args.sweep else ((),)
    runs = {
        (spec.name, k): apply_overrides(RunConfig(spec, controller_config), [*assignments, *point])
        for spec in specs
        for k, point in enumerate(points)
    }
    return RunPlan(names, specs, points, runs)


def default_out_root(args: argparse.Namespace, plan: RunPlan, base: Path) -> Path:
    """``base/<scenario>`` (or ``base/all``) unless --out is given."""
    if args.out is not None:
        return args.out
    return base / (
        args.scenario if args.scenario == "all" or len(plan.specs) > 1 else plan.specs[0].name
    )


def run_plan(
    prog: str,
    args: argparse.Namespace,
    plan: RunPlan,
    out_root: Path,
    evaluation: Callable[[RunConfig, str, int], Evaluation],
    versions: dict,
) -> int:
    """Run every evaluation of ``plan`` (``evaluation(run, scenario, k)`` makes each one),
    write the reports and print the tables; returns the exit status."""
    names, points, runs = plan.names, plan.points, plan.runs
    total = len(runs) * len(names) * args.episodes
    failures, tables, sweep_rows = 0, [], []
    try:
        with (
            progress(total, args.quiet) as tick,
            open_executor(args.workers, args.dask) as executor,
        ):
            for (scenario, k), run in runs.items():
                out = out_root
                if len(plan.specs) > 1:
                    out = out / scenario
                if len(points) > 1:
                    out = out / f"point_{k:03d}"
                ev = evaluation(run, scenario, k)
                result = evaluate(
                    ev, out, executor, resume=args.resume, progress=tick, versions=versions
                )
                failures += result.errors
                heading = (
                    scenario
                    if len(points) == 1
                    else f"{scenario}, point {k}: "
                    + ", ".join(f"{key}={value!r}" for key, value in points[k])
                )
                tables.append(f"## {heading}\n\n{result.table}\n")
                for c in names:
                    s = result.summary["controllers"][c]
                    sweep_rows.append((scenario, k, dict(points[k]), c, s))
    except OutputDirError as exc:
        return usage_error(prog, exc)
    except KeyboardInterrupt:
        print(
            f"{prog}: interrupted; finished episodes are in episodes.csv, --resume completes the run",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    combined = "\n".join(tables)
    if len(runs) > 1:
        out_root.mkdir(parents=True, exist_ok=True)
        (out_root / "table.md").write_text(combined)
        if len(points) > 1:
            _write_sweep_table(out_root / "sweep.csv", sweep_rows)
    print(combined)
    if failures:
        print(f"{prog}: {failures} episode(s) failed; see errors.csv", file=sys.stderr)
        return EXIT_EPISODE_ERRORS
    return EXIT_OK


def _write_sweep_table(path: Path, rows) -> None:
    keys = sorted({key for _, _, point, _, _ in rows for key in point})
    with open(path, "w", newline="") as handle:
        w = csv.writer(handle, lineterminator="\n")
        w.writerow(
            [
                "scenario",
                "point",
                *keys,
                "controller",
                "mt1_successful",
                "mt1_unsuccessful",
                "mt2_mean",
                "mt2_std",
                "mt3",
                "mt4_mean",
                "mt4_std",
                "collisions",
                "travel_time_mean",
            ]
        )
        for scenario, k, point, c, s in rows:
            w.writerow([scenario, k, *[point.get(key, "") for key in keys], c, s["mt1"]["successful"], s["mt1"]["unsuccessful"],
                        s["mt2"]["mean"], s["mt2"]["std"], s["mt3"], s["mt4"]["mean"], s["mt4"]["std"], s["collisions"], s["travel_time"]["mean"]])  # fmt: skip
