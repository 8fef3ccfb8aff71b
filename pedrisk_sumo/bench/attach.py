"""``bench_attach.py``: benchmark attach_controller: the cost of a step and of attaching (not a test).

On example nets (default: the grid, Bad Hersfeld at rush hour and
Berlin-Mitte), for each backend, runs each example ``--repeat`` times with
SUMO's own driver, with ``cruise`` attached (the reader and the traffic rules
with the thinnest controller) and with ``proposed`` attached, interleaved,
and prints the wall time of a ``simulationStep`` over the ego's trip (the
listener's work included) as the fastest run and the slowest, the overhead
of attaching per step (attached minus SUMO's own driver, of the fastest
runs) and this process's CPU time (SUMO's too on libsumo). Attaching is
timed warm (the controller's one-time costs paid) in those runs, and cold in
a fresh process: right away, and after :func:`pedrisk_sumo.warm_up` (timed
apart). ``--big-net`` also times attaching to a vehicle on any other net (a
route across it). The machine's load average is printed with the results.

Exit status: 0, or 2 on bad input. Nothing here asserts a time.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

from pedrisk_sumo.cli.common import BAD_INPUT, Parser, int_at_least, usage_error
from pedrisk_sumo.controllers.warmup import warm_up
from pedrisk_sumo.examples import EXAMPLES, example, run_example
from pedrisk_sumo.sumo.net import NetFileError, check_net_file
from pedrisk_sumo.sumo.session import BACKENDS, SumoSession

_COLD = """
import json, time
from pedrisk_sumo.examples import example, sumo_args
from pedrisk_sumo.sumo.session import SumoSession
ex = example({name!r})
with SumoSession({backend!r}) as session:
    conn = session.load(sumo_args(ex, 0))
    while ex.ego not in conn.vehicle.getIDList():
        conn.simulationStep()
    warm = None
    if {warm!r}:
        started = time.perf_counter()
        import pedrisk_sumo
        pedrisk_sumo.warm_up("proposed", step_length=conn.simulation.getDeltaT())
        warm = time.perf_counter() - started
    started = time.perf_counter()
    from pedrisk_sumo import attach_controller
    handle = attach_controller(conn, ex.ego, "proposed")
    print(json.dumps({{"warm_up_s": warm, "attach_s": time.perf_counter() - started}}))
    handle.detach()
"""

PROG = "bench_attach.py"
DRIVERS = ("sumo", "cruise", "proposed")
DEFAULT_NETS = ("grid", "hersfeld-rush", "berlin")


def bench_steps(name: str, backend: str, repeat: int) -> dict[str, list[float]]:
    """``repeat`` runs of each driver, interleaved: wall and CPU ms per step
    with SUMO's driver, cruise and proposed, and the warm attach [ms], per run."""
    out: dict[str, list[float]] = {}
    warm_up("proposed")  # warm: one-time costs paid
    warm_up("cruise")
    with SumoSession(backend) as session:
        for _ in range(repeat):
            for driver in DRIVERS:
                res = run_example(
                    example(name), session, None if driver == "sumo" else driver,
                    sumo_contacts=False,  # SUMO's own step, without the observer's subscription
                )  # fmt: skip
                out.setdefault(driver, []).append(res.ms_per_step)
                out.setdefault(f"{driver}_cpu", []).append(res.cpu_ms_per_step)
                if driver == "proposed":
                    out.setdefault("attach_ms", []).append(1000.0 * res.attach_seconds)
    return out


def cold_attach(name: str, backend: str, warm: bool) -> dict:
    """Attaching in a fresh process [s]: ``attach_s``, and ``warm_up_s`` (the
    warm-up call before it, if ``warm``)."""
    done = subprocess.run(
        [sys.executable, "-c", _COLD.format(name=name, backend=backend, warm=warm)],
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(done.stdout.strip().splitlines()[-1])


def big_net_attach_ms(net: Path, backend: str) -> tuple[float, int]:
    """Attaching to a vehicle on a route across ``net`` [ms] (warm), and the net's edge count."""
    from pedrisk_sumo import attach_controller

    warm_up("proposed")
    with SumoSession(backend) as session:
        conn = session.load(
            ["--net-file", str(net), "--step-length", "0.1", "--no-step-log", "true",
             "--no-warnings", "true"]
        )  # fmt: skip
        edges = [e for e in conn.edge.getIDList() if not e.startswith(":")]
        cars = [e for e in edges if "passenger" in conn.lane.getAllowed(f"{e}_0") or
                not conn.lane.getAllowed(f"{e}_0")]  # fmt: skip
        route = None
        for k in range(len(cars) // 2):
            found = conn.simulation.findRoute(cars[k], cars[-1 - k], vType="DEFAULT_VEHTYPE")
            if len(found.edges) > 10:
                route = found.edges
                break
        if route is None:
            raise SystemExit(f"bench_attach.py: error: {net}: no long route found")
        conn.route.add("bench", route)
        conn.vehicle.add("bench", "bench", departLane="best")
        while "bench" not in conn.vehicle.getIDList():
            conn.simulationStep()
        started = time.perf_counter()
        handle = attach_controller(conn, "bench", "proposed")
        elapsed = time.perf_counter() - started
        handle.detach()
    return 1000.0 * elapsed, len(edges)


def _load() -> str:
    one, five, fifteen = os.getloadavg()
    return f"load average {one:.2f}, {five:.2f}, {fifteen:.2f} on {os.cpu_count()} cores"


def main(argv: list[str] | None = None) -> int:
    p = Parser(prog=PROG, description=__doc__.splitlines()[0])
    p.add_argument(
        "--net",
        action="append",
        help=f"one of {', '.join(sorted(EXAMPLES))}, repeatable (default {', '.join(DEFAULT_NETS)})",
    )
    p.add_argument(
        "--backend", action="append", choices=BACKENDS, help="libsumo or traci (default both)"
    )
    p.add_argument("--repeat", type=int_at_least(1), default=3, help="runs per driver")
    p.add_argument("--big-net", type=Path, default=None, help="a .net.xml to time attaching on")
    try:
        args = p.parse_args(argv)
        nets = args.net or list(DEFAULT_NETS)
        for name in nets:
            example(name)
        if args.big_net is not None:
            check_net_file(args.big_net)
    except (*BAD_INPUT, NetFileError) as exc:
        return usage_error(PROG, exc)
    backends = args.backend or list(BACKENDS)
    print(f"before: {_load()}")
    print(
        f"ms per step over the ego's trip, fastest (slowest) of {args.repeat} runs; "
        "overhead = attached - SUMO's driver, fastest runs"
    )
    print(
        f"{'net':<14} {'backend':<8} {'SUMO':>13} {'cruise':>13} {'proposed':>13} "
        f"{'overhead':>9} {'ratio':>6}  CPU SUMO/proposed  attach warm, cold, cold after warm_up"
    )
    for name in nets:
        for b in backends:
            r = bench_steps(name, b, args.repeat)
            cold = cold_attach(name, b, warm=False)
            warmed = cold_attach(name, b, warm=True)
            cells = "".join(f" {min(r[d]):6.2f} ({max(r[d]):5.2f})" for d in DRIVERS)
            print(
                f"{name:<14} {b:<8}{cells} {min(r['proposed']) - min(r['sumo']):9.2f} "
                f"{min(r['proposed']) / min(r['sumo']):6.2f}  "
                f"{min(r['sumo_cpu']):5.2f} / {min(r['proposed_cpu']):5.2f}  "
                f"{min(r['attach_ms']):.0f} ms, {1000 * cold['attach_s']:.0f} ms, "
                f"{1000 * warmed['attach_s']:.0f} ms (warm_up {1000 * warmed['warm_up_s']:.0f} ms)"
            )
    if args.big_net is not None:
        for b in backends:
            ms, n = big_net_attach_ms(args.big_net, b)
            print(f"attach on {args.big_net.name} ({n} edges), {b}: {ms:.0f} ms (warm)")
    print(f"after: {_load()}")
    return 0
