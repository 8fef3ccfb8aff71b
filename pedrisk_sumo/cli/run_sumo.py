"""``run_sumo.py``: run episodes of a scenario on SUMO and print the paper's metrics.

Exit status: 0 success, 1 some episode failed (each failure is reported with
its seed), 2 bad input (one line on stderr, no traceback).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from pedrisk_sumo.config import ConfigError, UnknownNameError
from pedrisk_sumo.controllers import make_controller
from pedrisk_sumo.episode import EpisodeError, run_episode
from pedrisk_sumo.metrics import episode_metrics, format_table, summarize
from pedrisk_sumo.scenario.spec import load_scenario
from pedrisk_sumo.seeding import episode_seed
from pedrisk_sumo.sumo.net import NetFileError, check_net_file
from pedrisk_sumo.sumo.session import BACKENDS, SumoSession

EXIT_OK, EXIT_EPISODE_ERRORS, EXIT_USAGE = 0, 1, 2


class UsageError(Exception):
    """Bad command-line input: printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, not usage + error
        raise UsageError(message)


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def _seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be non-negative, got {value}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="run_sumo.py", description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", required=True, help="sc1, sc2, sc3 or a scenario TOML path")
    parser.add_argument("--episodes", type=_positive_int, default=5, help="episodes per controller")
    parser.add_argument("--controllers", default="cruise", help="comma-separated controller names")
    parser.add_argument(
        "--seed", type=_seed, default=0, help="base seed (episode seeds derive from it)"
    )
    parser.add_argument(
        "--backend", choices=BACKENDS, default="libsumo", help="how to talk to SUMO"
    )
    parser.add_argument("--net", type=Path, help="use this street .net.xml instead of building one")
    parser.add_argument("--quiet", action="store_true", help="print only the table")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
        spec = load_scenario(args.scenario)
        names = [c.strip() for c in args.controllers.split(",") if c.strip()]
        if not names:
            raise UsageError("--controllers: give at least one controller name")
        for name in names:
            make_controller(name)  # fail before running anything
        net = check_net_file(args.net) if args.net is not None else None
    except (UsageError, ConfigError, UnknownNameError, NetFileError) as exc:
        print(f"run_sumo.py: error: {exc}", file=sys.stderr)
        return EXIT_USAGE

    failures = 0
    summaries = {}
    with SumoSession(args.backend) as session:
        for name in names:
            metrics = []
            for i in range(args.episodes):
                seed = episode_seed(args.seed, i)
                try:
                    result = run_episode(
                        spec, name, seed, session=session, net_file=net, controller_name=name
                    )
                except EpisodeError as exc:
                    failures += 1
                    print(f"run_sumo.py: {exc}", file=sys.stderr)
                    session.close()  # a failed SUMO is restarted by the next episode
                    continue
                m = episode_metrics(result)
                metrics.append(m)
                if not args.quiet:
                    print(
                        f"{spec.name} {name} episode {i} seed {seed}: {m.outcome}"
                        f"{' (' + m.collided_with + ')' if m.collided_with else ''} at {m.end_time_s:.1f} s, "
                        f"yields {m.yields_ok}/{m.yields_failed}, decel mean {m.decel_mean:.2f} m/s^2, "
                        f"e-brake {m.ebrake_time_s:.1f} s, closest pedestrian {m.min_ped_distance_m:.2f} m"
                    )
            summaries[name] = summarize(metrics)
    print(format_table(summaries, spec.name))
    if failures:
        print(f"run_sumo.py: {failures} episode(s) failed", file=sys.stderr)
        return EXIT_EPISODE_ERRORS
    return EXIT_OK


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
