"""Run an example with a controller attached, or with SUMO's own driver: :func:`run_example`."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from pedrisk_sumo.controllers import ControllerConfig
from pedrisk_sumo.examples.jaywalkers import Jaywalkers
from pedrisk_sumo.examples.nets import Example, sumo_args
from pedrisk_sumo.examples.observer import ExampleResult, Observer
from pedrisk_sumo.sumo.attach import attach_controller


def run_example(
    ex: Example,
    session: Any,
    controller: str | None = "proposed",
    config: ControllerConfig | None = None,
    seed: int = 0,
    on_step: Callable[[Any, Any], None] | None = None,
    sumo_contacts: bool = True,
) -> ExampleResult:
    """Run ``ex`` in ``session`` (a :class:`~pedrisk_sumo.sumo.session.SumoSession`)
    with ``controller`` attached to the ego (None: SUMO's own driver drives it).

    ``on_step(conn, handle)`` is called after every step with the ego in the
    simulation (``handle`` is None for SUMO's driver). ``sumo_contacts``:
    count SUMO's driver's contacts with pedestrians (a context subscription
    of the persons near the ego, which SUMO computes in its step: the
    benchmark leaves it out of SUMO's own step)."""
    conn = session.load(sumo_args(ex, seed))
    res = ExampleResult(ex.name, controller or "sumo", session.backend, seed)
    walkers = Jaywalkers(conn, ex.jaywalkers, ex.ego) if ex.jaywalkers else None
    while ex.ego not in conn.vehicle.getIDList():
        conn.simulationStep()
        if conn.simulation.getTime() > 3600.0:
            raise RuntimeError(f"{ex.name}: the ego {ex.ego!r} did not depart within an hour")
    res.depart_time = conn.simulation.getTime()
    handle = None
    if controller is not None:
        started = time.perf_counter()
        handle = attach_controller(conn, ex.ego, controller, config)
        res.attach_seconds = time.perf_counter() - started
    observer = Observer(conn, ex.ego, res, sumo_contacts=sumo_contacts)
    for _ in range(ex.max_steps):
        if walkers is not None:
            walkers.step(conn.simulation.getTime())
        started, cpu = time.perf_counter(), time.process_time()
        conn.simulationStep()
        res.step_seconds += time.perf_counter() - started
        res.step_cpu_seconds += time.process_time() - cpu
        res.steps += 1
        if ex.ego not in conn.vehicle.getIDList():
            res.arrived = ex.ego in conn.simulation.getArrivedIDList()
            break
        observer.step(handle.snapshot if handle is not None else None, handle)
        if handle is not None:
            res.states[handle.state] += 1
            if handle.limited_by:
                res.limited_by[handle.limited_by] += 1
        if on_step is not None:
            on_step(conn, handle)
    res.end_time = conn.simulation.getTime()
    if handle is not None:
        handle.detach()
    return res
