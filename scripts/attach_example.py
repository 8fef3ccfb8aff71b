#!/usr/bin/env python3
"""Drive an example's ego with a controller attached to SUMO, and with SUMO's own driver.

The worked examples of ``pedrisk_sumo.attach_controller`` (docs/attach.md):
``grid`` (a 3 x 3 grid with a curved road, parked cars, zebra crossings and
pedestrians), ``hersfeld`` (a district of Bad Hersfeld from OpenStreetMap:
signals, traffic ahead and across, SUMO's pedestrians on sidewalks and
crossings, and four pedestrians stepping off the kerb mid-block),
``hersfeld-rush`` (the same at rush hour) and ``berlin`` (Berlin-Mitte from
OpenStreetMap at rush hour). The
simulation is the user's own loop; the controller rides along as a TraCI
StepListener. Prints the ego once per simulated second, then a summary: steps
per FSM state and per traffic bound, the closest pedestrian, contacts with
pedestrians, SUMO's collisions, red lights passed, the longest stand and why,
the stands beyond the bound on standing that nothing explains, the SUMO
persons walking, the travel time beside that of SUMO's own driver on the same
scenario with its contacts with pedestrians (from SUMO's positions), and the
cost of a step.

Exit status: 0 the ego arrived, 1 it did not within --max-steps, 2 bad input.
"""

from __future__ import annotations

import dataclasses
import sys

from pedrisk_sumo.cli.common import BAD_INPUT, Parser, UsageError, int_at_least, usage_error
from pedrisk_sumo.controllers import as_controller_config, make_controller
from pedrisk_sumo.core.standing import STANDING_BOUND_S
from pedrisk_sumo.examples import EXAMPLES, ExampleResult, example, run_example
from pedrisk_sumo.sumo.session import BACKENDS, SumoSession

PROG = "attach_example.py"


def build_parser() -> Parser:
    p = Parser(prog=PROG, description=__doc__.splitlines()[0])
    p.add_argument("--net", default="grid", help=f"one of {', '.join(sorted(EXAMPLES))}")
    p.add_argument("--backend", default="libsumo", help=f"one of {', '.join(BACKENDS)}")
    p.add_argument("--controller", default="proposed", help="a registered controller name")
    p.add_argument("--config", default=None, help="controller TOML file (strict)")
    p.add_argument("--seed", type=int_at_least(0), default=0, help="SUMO's seed (default 0)")
    p.add_argument(
        "--max-steps",
        type=int_at_least(1),
        default=None,
        help="give up this many steps after departure",
    )
    p.add_argument("--quiet", action="store_true", help="the summary only")
    return p


def _printer(every: int):
    count = [0]

    def on_step(conn, handle) -> None:
        count[0] += 1
        if count[0] % every:
            return
        snap = handle.snapshot
        bound = f"  ({handle.limited_by})" if handle.limited_by else ""
        print(
            f"t={snap.time:5.1f} s  s={snap.ego.s:6.1f} m  v={snap.ego.speed:5.2f} m/s  "
            f"lane {conn.vehicle.getLaneID(handle.ego_id):<14} {handle.state:<9} "
            f"risk {handle.risk:.2f}  a={handle.acceleration:+.2f} m/s^2{bound}"
        )

    return on_step


def _counts(counter) -> str:
    return ", ".join(f"{k} {n}" for k, n in counter.most_common()) or "none"


def _contacts(counter) -> str:
    n = sum(counter.values())
    return f"{n} ({', '.join(sorted(counter))})" if n else "0"


def _stand(res: ExampleResult) -> str:
    seconds, reason, who = res.longest_stand
    if seconds <= 0.0:
        return "longest stand: none"
    why = " ".join(str(w) for w in (reason, who) if w) or "moving off"
    return f"longest stand: {seconds:.1f} s ({why})"


def summary(res: ExampleResult, sumo: ExampleResult) -> list[str]:
    """The summary lines of a run beside SUMO's driver's."""
    who, gap = res.closest
    lines = [
        f"net {res.example}, controller {res.driver} on {res.backend}, seed {res.seed}",
        f"steps per state: {_counts(res.states)}",
        f"steps bounded by the traffic: {_counts(res.limited_by)}",
        f"closest pedestrian: {gap:.2f} m ({who})" if who else "no pedestrian came within range",
        f"contacts with pedestrians: {sum(res.contacts_moving.values())} moving, "
        f"{sum(res.contacts_standing.values())} standing",
        f"SUMO's collisions: {res.vehicle_collisions} with vehicles, "
        f"{res.person_collisions} with persons",
        f"red lights passed: {res.red_lights_passed}",
        _stand(res),
        f"stands longer than {STANDING_BOUND_S:g} s that nothing explains: "
        f"{len(res.unexplained_stands)}",
        f"SUMO persons walking: {res.persons_walking[0]}-{res.persons_walking[1]}",
    ]
    if res.arrived:
        ratio = res.travel_time / sumo.travel_time if sumo.arrived else float("nan")
        lines.append(
            f"ego arrived at t = {res.end_time:.1f} s: travel time {res.travel_time:.1f} s "
            f"(SUMO's own driver: {sumo.travel_time:.1f} s, {ratio:.2f}x)"
        )
    else:
        lines.append(f"ego did not arrive (gave up at t = {res.end_time:.1f} s)")
    why = (
        " (it does not see a person SUMO does not walk, and SUMO reports no collision with one)"
        if sumo.contacts_moving or sumo.contacts_standing
        else ""
    )
    lines.append(
        f"SUMO's own driver's contacts with pedestrians: {_contacts(sumo.contacts_moving)} moving, "
        f"{_contacts(sumo.contacts_standing)} standing{why}"
    )
    lines.append(
        f"ms per step: {res.ms_per_step:.2f} attached, {sumo.ms_per_step:.2f} with SUMO's driver "
        f"({res.ms_per_step / sumo.ms_per_step:.1f}x); attaching took "
        f"{1000 * res.attach_seconds:.0f} ms"
    )
    return lines


def main(argv: list[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
        ex = example(args.net)
        make_controller(args.controller)  # an unknown name lists the valid ones
        if args.backend not in BACKENDS:
            raise UsageError(f"--backend: unknown {args.backend!r}; valid: {', '.join(BACKENDS)}")
        config = as_controller_config(args.config, "--config")  # None: the defaults
    except BAD_INPUT as exc:
        return usage_error(PROG, exc)
    if args.max_steps is not None:
        ex = dataclasses.replace(ex, max_steps=args.max_steps)
    with SumoSession(args.backend) as session:
        every = 10  # steps per printed line: one simulated second at the examples' 0.1 s
        on_step = None if args.quiet else _printer(every)
        res = run_example(ex, session, args.controller, config, args.seed, on_step)
        sumo = run_example(ex, session, None, seed=args.seed)
    print("\n".join(summary(res, sumo)))
    return 0 if res.arrived else 1


if __name__ == "__main__":
    sys.exit(main())
