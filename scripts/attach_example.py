#!/usr/bin/env python3
"""Drive the ego of the grid example with a controller attached to SUMO.

The worked example of ``pedrisk_sumo.attach_controller`` (docs/attach.md): a
3 x 3 grid with a curved road, parked cars, zebra crossings and pedestrians
(``sumo_nets/grid.*``). The simulation is the user's own loop; the controller
rides along as a TraCI StepListener. Prints the ego once per simulated second
and a summary (steps per FSM state, smallest gap to a pedestrian, arrival).

Exit status: 0 the ego arrived, 1 it did not within --max-steps, 2 bad input.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter

from pedrisk_sumo import attach_controller, paths
from pedrisk_sumo.config import ConfigError, UnknownNameError
from pedrisk_sumo.controllers import make_controller
from pedrisk_sumo.episode import nearest_pedestrian
from pedrisk_sumo.seeding import sumo_seed
from pedrisk_sumo.sumo.attach import controller_config
from pedrisk_sumo.sumo.net import grid_net
from pedrisk_sumo.sumo.session import BACKENDS, SumoSession

EGO = "ego"  #: the ego's ID in sumo_nets/grid.rou.xml


class UsageError(Exception):
    """Bad command-line input: one line on stderr, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, not usage + error
        raise UsageError(message)


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="attach_example.py", description=__doc__.splitlines()[0])
    p.add_argument("--backend", default="libsumo", help=f"one of {', '.join(BACKENDS)}")
    p.add_argument("--controller", default="proposed", help="a registered controller name")
    p.add_argument("--config", default=None, help="controller TOML file (strict)")
    p.add_argument("--seed", type=int, default=0, help="SUMO's seed (default 0)")
    p.add_argument("--max-steps", type=int, default=1200, help="give up after this many steps")
    p.add_argument("--quiet", action="store_true", help="the summary only")
    return p


def main(argv: list[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
        make_controller(args.controller)  # an unknown name lists the valid ones
        if args.backend not in BACKENDS:
            raise UsageError(f"--backend: unknown {args.backend!r}; valid: {', '.join(BACKENDS)}")
        if args.max_steps < 1 or args.seed < 0:
            raise UsageError("--max-steps must be at least 1 and --seed non-negative")
        config = controller_config(args.config)  # None: the defaults
    except (UsageError, ConfigError, UnknownNameError) as exc:
        print(f"attach_example.py: error: {exc}", file=sys.stderr)
        return 2

    sumo_args = [
        "--net-file", str(grid_net()),
        "--route-files", str(paths.nets_dir() / "grid.rou.xml"),
        "--step-length", "0.1",
        "--seed", str(sumo_seed(args.seed)),
        "--collision.action", "none",  # the example reports gaps itself
        "--no-step-log", "true",
        "--no-warnings", "true",
    ]  # fmt: skip
    with SumoSession(args.backend) as session:
        conn = session.load(sumo_args)
        while EGO not in conn.vehicle.getIDList():  # the ego departs at 1 s
            conn.simulationStep()
        handle = attach_controller(conn, EGO, args.controller, config)
        states: Counter[str] = Counter()
        min_gap, min_gap_to = float("inf"), None
        every = round(1.0 / conn.simulation.getDeltaT())  # steps per simulated second
        for k in range(args.max_steps):
            conn.simulationStep()  # the listener decides after every step
            if not handle.active:
                break
            snap = handle.snapshot
            states[handle.state] += 1
            who, gap = nearest_pedestrian(snap)
            if gap < min_gap:
                min_gap, min_gap_to = gap, who
            if k % every == 0 and not args.quiet:
                print(
                    f"t={snap.time:5.1f} s  s={snap.ego.s:6.1f} m  v={snap.ego.speed:5.2f} m/s  "
                    f"lane {conn.vehicle.getLaneID(EGO):<12} {handle.state:<9} "
                    f"risk {handle.risk:.2f}  a={handle.acceleration:+.2f} m/s^2"
                )
        arrived = handle.stop_reason == "arrived"
        end = conn.simulation.getTime()
        handle.detach()
    visited = ", ".join(f"{s} {n}" for s, n in states.most_common())
    print(f"controller {args.controller} on {args.backend}: steps per state: {visited}")
    print(
        f"closest pedestrian: {min_gap:.2f} m ({min_gap_to})"
        if min_gap_to
        else "no pedestrian came within sensor range"
    )
    print(f"ego {'arrived' if arrived else 'did not arrive'} at t = {end:.1f} s")
    return 0 if arrived else 1


if __name__ == "__main__":
    sys.exit(main())
