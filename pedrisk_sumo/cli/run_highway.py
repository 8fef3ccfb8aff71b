"""``run_highway.py``: evaluate controllers on the street in highway-env.

The same flags (where they apply) and the same output contract as
``run_sumo.py``: ``episodes.csv``, ``errors.csv``, ``summary.json``,
``table.md`` and figures in ``--out`` (default ``results/highway/<scenario>/``),
and the table on standard output. ``--record PATH`` (.gif, or .mp4 with the
``video`` extra) also saves the first episode of the first controller with
what the controller perceived and its state drawn on top.

Exit status: 0 success, 1 some episode failed (recorded in errors.csv), 2 bad
input (one line, no traceback; a failed recording after the run too, with the
run's files kept).
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

from pedrisk_sumo.batch.jobs import HIGHWAY
from pedrisk_sumo.batch.runner import Evaluation
from pedrisk_sumo.cli import common
from pedrisk_sumo.seeding import episode_seed

PROG = "run_highway.py"


def build_parser() -> common.Parser:
    p = common.Parser(prog=PROG, description=__doc__.splitlines()[0])
    common.add_run_arguments(p, "results/highway/<scenario>/")
    p.add_argument(
        "--record",
        type=Path,
        metavar="PATH",
        help="also save the first episode of the first controller (.gif, or .mp4 with [video])",
    )
    return p


def main(argv: Sequence[str] | None = None) -> int:
    from pedrisk_sumo.highway.video import RecordError, check_recording

    try:
        args = build_parser().parse_args(argv)
        plan = common.plan_runs(args)
        if args.record is not None:
            check_recording(args.record)
    except (*common.BAD_INPUT, RecordError) as exc:
        return common.usage_error(PROG, exc)

    def evaluation(run, scenario: str, k: int) -> Evaluation:
        return Evaluation(run, tuple(plan.names), args.episodes, args.seed, HIGHWAY)

    out_root = common.default_out_root(args, plan, Path("results") / "highway")
    status = common.run_plan(PROG, args, plan, out_root, evaluation, common.versions(HIGHWAY))
    if args.record is None or status not in (0, 1):
        return status
    return max(status, _record(args, plan))


def _record(args, plan) -> int:
    from pedrisk_sumo.highway.video import RecordError, record_episode

    run = next(iter(plan.runs.values()))
    controller, seed = plan.names[0], episode_seed(args.seed, 0)
    try:
        result = record_episode(run.scenario, controller, seed, args.record, run.controller)
    except (RecordError, OSError) as exc:
        return common.usage_error(PROG, f"recording failed: {exc}")
    print(
        f"{PROG}: recorded {run.scenario.name}, {controller}, seed {seed} "
        f"({result.outcome}, {result.end_time:g} s) to {args.record}",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
