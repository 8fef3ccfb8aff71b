"""``run_sumo.py``: evaluate controllers on the street in SUMO (the paper's experiment).

Writes ``episodes.csv`` (one row per controller and episode, appended as they
finish), ``errors.csv``, ``summary.json``, ``table.md`` and figures to
``--out`` (default ``results/<scenario>/``), and prints the table.

Exit status: 0 success, 1 some episode failed (recorded in errors.csv with its
seed and traceback; the run goes on), 2 bad input (one line, no traceback).
"""

from __future__ import annotations

import argparse
import os
import shlex
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from pedrisk_sumo.batch.executors import make_executor
from pedrisk_sumo.batch.overrides import RunConfig, apply_overrides, load_sweep, parse_assignment
from pedrisk_sumo.batch.runner import Evaluation, OutputDirError, evaluate
from pedrisk_sumo.config import ConfigError, UnknownNameError
from pedrisk_sumo.controllers import ControllerConfig, make_controller
from pedrisk_sumo.scenario.spec import load_scenario, scenario_names
from pedrisk_sumo.sumo.net import NetFileError, check_net_file
from pedrisk_sumo.sumo.session import BACKENDS

EXIT_OK, EXIT_EPISODE_ERRORS, EXIT_USAGE = 0, 1, 2
DEFAULT_CONTROLLERS = "b1,b2,b3,proposed"  # the paper's Table II


class UsageError(Exception):
    """Bad command-line input: printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, not usage + error
        raise UsageError(message)


def _int_at_least(minimum: int):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(
                f"must be at least 1, got {value}"
                if minimum == 1
                else f"must be non-negative, got {value}"
            )
        return value

    return parse


def add_run_arguments(p: argparse.ArgumentParser, default_out: str) -> None:
    """The flags every backend's runner shares (scenario, episodes, controllers, output, ...)."""
    p.add_argument("--scenario", required=True, help="sc1, sc2, sc3, all, or a scenario TOML path")
    p.add_argument(
        "--episodes",
        type=_int_at_least(1),
        default=1000,
        help="episodes per controller (default 1000)",
    )
    p.add_argument(
        "--controllers",
        default=DEFAULT_CONTROLLERS,
        help=f"comma list (default {DEFAULT_CONTROLLERS})",
    )
    p.add_argument(
        "--seed",
        type=_int_at_least(0),
        default=0,
        help="base seed; episode i of every controller gets the same derived seed",
    )
    p.add_argument(
        "--workers",
        type=_int_at_least(1),
        default=os.cpu_count() or 1,
        help="local worker processes (default: the cores)",
    )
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


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="run_sumo.py", description=__doc__.splitlines()[0])
    add_run_arguments(p, "results/<scenario>/")
    p.add_argument(
        "--fcd", type=Path, metavar="DIR", help="keep SUMO's FCD trajectory of every episode here"
    )
    p.add_argument("--sumo-args", default="", help="further SUMO options, quoted")
    p.add_argument("--backend", choices=BACKENDS, default="libsumo", help="how to talk to SUMO")
    p.add_argument(
        "--net", type=Path, help="check a street .net.xml before the run (must be readable)"
    )
    return p


@dataclass(frozen=True)
class RunPlan:
    """What the shared flags ask for: controllers, scenarios, sweep points and their runs."""

    names: list[str]
    specs: list
    points: tuple
    runs: dict  #: (scenario name, sweep point index) -> RunConfig


def plan_runs(args: argparse.Namespace) -> RunPlan:
    """Check the shared flags; bad input raises UsageError, ConfigError or UnknownNameError."""
    names = [c.strip() for c in args.controllers.split(",") if c.strip()]
    if not names:
        raise UsageError("--controllers: give at least one controller name")
    for name in names:
        make_controller(name)  # unknown names fail before anything runs
    scenarios = list(scenario_names()) if args.scenario == "all" else [args.scenario]
    specs = [load_scenario(s) for s in scenarios]
    if args.config is not None:
        from pedrisk_sumo.controllers.config import load_controller_config

        controller_config = load_controller_config(args.config)
    else:
        controller_config = ControllerConfig()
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


def _versions() -> dict:
    from importlib.metadata import PackageNotFoundError, version

    from pedrisk_sumo.sumo.binaries import sumo_version

    try:
        ours = version("pedrisk_sumo")
    except PackageNotFoundError:  # pragma: no cover - running from a source tree
        ours = "unknown"
    return {"pedrisk_sumo": ours, "sumo": sumo_version()}


def _progress(total: int, quiet: bool, label: str):
    if quiet or not sys.stderr.isatty():
        return None, None
    from tqdm import tqdm

    bar = tqdm(total=total, desc=label, unit="ep", file=sys.stderr, smoothing=0.1)
    return bar, bar.update


def main(argv: Sequence[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
        plan = plan_runs(args)
        if args.net is not None:
            check_net_file(args.net)
        try:
            sumo_args = tuple(shlex.split(args.sumo_args))
        except ValueError as exc:
            raise UsageError(f"--sumo-args: {exc}") from None
    except (UsageError, ConfigError, UnknownNameError, NetFileError) as exc:
        print(f"run_sumo.py: error: {exc}", file=sys.stderr)
        return EXIT_USAGE

    net = str(args.net.resolve()) if args.net is not None else None

    def evaluation(run, scenario: str, k: int) -> Evaluation:
        fcd = (
            None
            if args.fcd is None
            else str(args.fcd / scenario / (f"point_{k:03d}" if len(plan.points) > 1 else ""))
        )
        return Evaluation(
            run, tuple(plan.names), args.episodes, args.seed, args.backend, sumo_args, fcd, net
        )

    return run_plan(
        "run_sumo.py",
        args,
        plan,
        default_out_root(args, plan, Path("results")),
        evaluation,
        _versions(),
    )


def run_plan(prog: str, args, plan: RunPlan, out_root: Path, evaluation, versions: dict) -> int:
    """Run every evaluation of ``plan`` (``evaluation(run, scenario, k)`` makes each one),
    write the reports and print the tables; returns the exit status."""
    names, points, runs = plan.names, plan.points, plan.runs
    total = len(runs) * len(names) * args.episodes
    bar, tick = _progress(total, args.quiet, "episodes")
    executor = make_executor(args.workers, args.dask)
    failures, tables, sweep_rows = 0, [], []
    try:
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
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(
            f"{prog}: interrupted; finished episodes are in episodes.csv, --resume completes the run",
            file=sys.stderr,
        )
        return 130
    finally:
        if bar is not None:
            bar.close()
        executor.close()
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
    import csv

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


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
