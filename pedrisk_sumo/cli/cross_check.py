"""``cross_check.py``: the same seeds on SUMO and on highway-env, and how far they agree.

Runs one controller (default ``proposed``) on ``--episodes`` seeds (episode i
gets the seed run_sumo.py and run_highway.py give it) on both backends and
writes ``pairs.csv`` (one row per seed) and ``summary.json`` to ``--out``
(default ``results/cross_check/<scenario>/``), and prints the agreement
rates (outcome, collision, FSM state sequence, per-step state) and the seeds
whose outcomes differ (see :mod:`pedrisk_sumo.cross_check`).

Exit status: 0, or 2 on bad input (one line).
"""

from __future__ import annotations

import csv
import json
import os
import sys
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

from pedrisk_sumo.batch.executors import completed, open_executor
from pedrisk_sumo.cli.common import BAD_INPUT, EXIT_OK, Parser, int_at_least, usage_error
from pedrisk_sumo.controllers import make_controller
from pedrisk_sumo.scenario.spec import ScenarioSpec, load_scenario
from pedrisk_sumo.seeding import episode_seed

PROG = "cross_check.py"
ROW_COLUMNS = (
    "seed", "episode", "sumo_outcome", "highway_outcome", "outcome_agrees",
    "collision_agrees", "sequence_agrees", "step_agreement", "sumo_end_time_s",
    "highway_end_time_s", "first_state_difference", "first_position_difference",
    "sumo_misplacement_m", "highway_misplacement_m", "sumo_sequence", "highway_sequence",
)  # fmt: skip


def build_parser() -> Parser:
    p = Parser(prog=PROG, description=__doc__.splitlines()[0])
    p.add_argument("--scenario", required=True, help="sc1, sc2, sc3 or a scenario TOML path")
    p.add_argument("--episodes", type=int_at_least(1), default=200, help="seeds (default 200)")
    p.add_argument("--seed", type=int_at_least(0), default=0, help="base seed (as run_sumo.py)")
    p.add_argument("--controller", default="proposed", help="controller name (default proposed)")
    p.add_argument("--workers", type=int_at_least(1), default=os.cpu_count() or 1, help="processes")
    p.add_argument(
        "--out", type=Path, help="output folder (default results/cross_check/<scenario>/)"
    )
    return p


@dataclass(frozen=True)
class SeedJob:
    spec: ScenarioSpec
    controller: str
    episode: int
    seed: int


def run_seed(job: SeedJob):
    """One seed on both backends (in a worker process, in its SUMO session):
    (episode, comparison)."""
    from pedrisk_sumo.batch.worker import worker_session
    from pedrisk_sumo.cross_check import cross_check_seed

    return job.episode, cross_check_seed(job.spec, job.controller, job.seed, worker_session())


def main(argv: Sequence[str] | None = None) -> int:
    from pedrisk_sumo.cross_check import Agreement

    try:
        args = build_parser().parse_args(argv)
        make_controller(args.controller)
        spec = load_scenario(args.scenario)
    except BAD_INPUT as exc:
        return usage_error(PROG, exc)
    out = args.out or Path("results") / "cross_check" / spec.name
    out.mkdir(parents=True, exist_ok=True)
    jobs = [
        SeedJob(spec, args.controller, i, episode_seed(args.seed, i)) for i in range(args.episodes)
    ]
    with open_executor(args.workers) as executor:
        results = dict(completed(executor, run_seed, jobs))
    pairs = [results[episode] for episode in sorted(results)]
    with open(out / "pairs.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, ROW_COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows({"episode": e, **results[e].as_row()} for e in sorted(results))
    summary = {
        "scenario": spec.name,
        "controller": args.controller,
        "episodes": args.episodes,
        "seed": args.seed,
        "agreement": asdict(Agreement.of(pairs)),
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    print(format_summary(summary, pairs))
    return EXIT_OK


def format_summary(summary: dict, pairs: Sequence) -> str:
    a = summary["agreement"]
    lines = [
        f"## Cross-check {summary['scenario']}, {summary['controller']}, "
        f"{summary['episodes']} seeds (base {summary['seed']})",
        "",
        "| outcome | collision | FSM sequence | per-step state | collisions (SUMO/hw) "
        "| finishes (SUMO/hw) | pedestrians misplaced (SUMO/hw) | sequence differences with SUMO misplacing |",
        "|---|---|---|---|---|---|---|---|",
        f"| {a['outcome']:.1%} | {a['collision']:.1%} | {a['sequence']:.1%} | "
        f"{a['step']:.1%} | {a['sumo_collisions']}/{a['highway_collisions']} | "
        f"{a['sumo_finishes']}/{a['highway_finishes']} | "
        f"{a['sumo_misplaced']}/{a['highway_misplaced']} | "
        f"{a['sequence_differences_misplaced']} of "
        f"{round((1 - a['sequence']) * a['episodes'])} |",
    ]
    differing = [p for p in pairs if not p.outcome_agrees]
    if differing:
        lines += ["", "Seeds whose outcomes differ:", ""]
        for p in differing:
            lines.append(
                f"- seed {p.seed}: SUMO {p.sumo_outcome} at {p.sumo_end_time:g} s, "
                f"highway-env {p.highway_outcome} at {p.highway_end_time:g} s; states first "
                f"differ at step {p.first_state_difference}, positions at step "
                f"{p.first_position_difference}"
            )
    return "\n".join(lines)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
