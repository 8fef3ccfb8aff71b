"""``run_sumo.py``: evaluate controllers on the street in SUMO (the paper's experiment).

Writes ``episodes.csv`` (one row per controller and episode, appended as they
finish), ``errors.csv``, ``summary.json``, ``table.md`` and figures to
``--out`` (default ``results/<scenario>/``), and prints the table.

Exit status: 0 success, 1 some episode failed (recorded in errors.csv with its
seed and traceback; the run goes on), 2 bad input (one line, no traceback).
"""

from __future__ import annotations

import argparse
import shlex
import sys
from collections.abc import Sequence
from pathlib import Path

from pedrisk_sumo.batch.jobs import SUMO, SumoOptions
from pedrisk_sumo.batch.runner import Evaluation
from pedrisk_sumo.cli.common import (
    BAD_INPUT,
    Parser,
    UsageError,
    add_run_arguments,
    default_out_root,
    plan_runs,
    run_plan,
    usage_error,
    versions,
)
from pedrisk_sumo.sumo.net import NetFileError, check_net_file
from pedrisk_sumo.sumo.session import BACKENDS

PROG = "run_sumo.py"


def build_parser() -> argparse.ArgumentParser:
    p = Parser(prog=PROG, description=__doc__.splitlines()[0])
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
    except (*BAD_INPUT, NetFileError) as exc:
        return usage_error(PROG, exc)

    net = str(args.net.resolve()) if args.net is not None else None

    def evaluation(run, scenario: str, k: int) -> Evaluation:
        fcd = (
            None
            if args.fcd is None
            else str(args.fcd / scenario / (f"point_{k:03d}" if len(plan.points) > 1 else ""))
        )
        sumo = SumoOptions(args.backend, sumo_args, fcd, net)
        return Evaluation(run, tuple(plan.names), args.episodes, args.seed, SUMO, sumo)

    out_root = default_out_root(args, plan, Path("results"))
    return run_plan(PROG, args, plan, out_root, evaluation, versions(SUMO))


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
