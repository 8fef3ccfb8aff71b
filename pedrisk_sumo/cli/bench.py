"""``bench.py``: the cost of a step, per controller, against the bare SUMO loop.

Runs, in one process and one run (so the figures are comparable), the same
seeds with ``cruise`` (the bare SUMO loop: adapter, pedestrians, SUMO, no
perception; it drives every episode to the end, through the pedestrians it
hits) and with each controller. ``ratio`` is a controller's full step
cost over the bare step cost, in wall time and in this process's CPU time
(``cpu_ratio``: less disturbed by other work on a shared machine);
``--repeat N`` measures everything N times, interleaved, and keeps each best.
The compiled kernels' start-up (numba's import and the first call, which
loads the machine code from the on-disk cache or compiles it) is measured in a
fresh process and reported apart. ``--profile`` prints where the time goes.
Benchmarks are not tests: nothing asserts a time.
"""

from __future__ import annotations

import cProfile
import io
import json
import os
import pstats
import resource
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence

from pedrisk_sumo.cli.common import (
    BAD_INPUT,
    Parser,
    controller_names,
    int_at_least,
    usage_error,
)
from pedrisk_sumo.controllers import make_controller
from pedrisk_sumo.episode import drive, run_episode
from pedrisk_sumo.scenario.generator import generate
from pedrisk_sumo.scenario.spec import load_scenario
from pedrisk_sumo.seeding import episode_seed
from pedrisk_sumo.sumo.session import SumoSession
from pedrisk_sumo.sumo.world import SumoStreetWorld

PROG = "bench.py"


def _measure(
    session, spec, name: str, seeds: Sequence[int], *, end_on_collision: bool = True
) -> tuple[float, int, int, float]:
    """(seconds, steps, episodes, CPU seconds) of running every seed with controller ``name``."""
    world = SumoStreetWorld(session, spec)
    steps = 0
    start, cpu = time.perf_counter(), time.process_time()
    for seed in seeds:
        result = drive(
            world,
            generate(spec, seed),
            spec,
            make_controller(name),
            name,
            end_on_collision=end_on_collision,
        )
        steps += len(result.steps)
    return time.perf_counter() - start, steps, len(seeds), time.process_time() - cpu


def _reset_cost(session, spec, seeds: Sequence[int]) -> tuple[float, float]:
    """Mean (wall, CPU) seconds of an episode's set-up (SUMO load and layout),
    excluded from step costs."""
    world = SumoStreetWorld(session, spec)
    start, cpu = time.perf_counter(), time.process_time()
    for seed in seeds:
        world.reset(generate(spec, seed))
    return (time.perf_counter() - start) / len(seeds), (time.process_time() - cpu) / len(seeds)


#: Run in a fresh interpreter: numba's import, then the first perception and
#: estimate on a small scene (the kernels loaded from the cache or compiled).
_JIT_PROBE = """
import json, time
t0 = time.perf_counter()
import numba
t1 = time.perf_counter()
import numpy as np
from pedrisk_sumo.core import jit
from pedrisk_sumo.core.estimator import EstimatorParams, path_risk
from pedrisk_sumo.core.geometry import Footprint, PathFrame
from pedrisk_sumo.core.perception import SensorParams, perceive
from pedrisk_sumo.core.snapshot import EgoView, PedestrianView, RoadView, Snapshot, VehicleView
road = RoadView(PathFrame(((0.0, 0.0), (96.0, 0.0))), 3.0, (-4.5, 4.5), 8.33, 96.0)
car = VehicleView("car", Footprint(30.0, -3.0, 0.0, 4.5, 1.8), 0.0, True)
ego = EgoView("ego", Footprint.from_front(10.0, 0.0, 0.0, 4.5, 1.8), 10.0, 8.0, 0.0)
ped = PedestrianView("ped", 40.0, -3.0, 0.0, 0.0, 0.25)
snap = Snapshot(0.0, 0.1, ego, (car,), (ped,), road, ())
t2 = time.perf_counter()
for occlusion, fov in ((True, 120.0), (False, 360.0)):
    seen = perceive(snap, SensorParams(fov_deg=fov), occlusion=occlusion)
    path_risk(np.arange(10.0, 40.0, 0.5), seen, road, 50.0, EstimatorParams())
t3 = time.perf_counter()
print(json.dumps({"compiled": jit.COMPILED, "import_numba_s": t1 - t0, "first_call_s": t3 - t2}))
"""


def _jit_start_cost() -> dict:
    """numba's import and the kernels' first call in a fresh process [s]:
    with the on-disk cache as it is, and with an empty one (compiling)."""
    doc: dict = {}
    with tempfile.TemporaryDirectory() as empty:
        for key, env in (("cached", {}), ("compiling", {"NUMBA_CACHE_DIR": empty})):
            out = subprocess.run(
                [sys.executable, "-c", _JIT_PROBE],
                capture_output=True,
                text=True,
                check=False,
                env={**os.environ, **env},
            )
            if out.returncode != 0:
                return {"error": out.stderr.strip().splitlines()[-1:]}
            run = json.loads(out.stdout.strip().splitlines()[-1])
            doc["compiled"] = run["compiled"]
            doc[key] = {
                "import_numba_s": run["import_numba_s"],
                "first_call_s": run["first_call_s"],
            }
    return doc


def _rss_mb() -> float:
    """Resident memory of this process now [MB] (Linux /proc; peak RSS elsewhere)."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * resource.getpagesize() / 2**20
    except OSError:
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _memory(session, spec, name: str, seeds: Sequence[int], as_json: bool) -> int:
    """Resident memory along a long run of one controller: is it flat?"""
    world = SumoStreetWorld(session, spec)
    every = max(len(seeds) // 10, 1)
    samples: dict[int, float] = {}
    print(f"{'episode':>8} {'rss MB':>8}")
    for i, seed in enumerate(seeds, start=1):
        drive(world, generate(spec, seed), spec, make_controller(name), name)
        if i % every == 0 or i == 1 or i == len(seeds):
            samples[i] = _rss_mb()
            print(f"{i:>8} {samples[i]:8.1f}")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print(f"peak RSS {peak:.0f} MB")
    if as_json:
        print(
            json.dumps(
                {"scenario": spec.name, "controller": name, "rss_mb": samples, "peak_rss_mb": peak}
            )
        )
    return 0


def _ratio(cost: float, bare: float) -> float:
    """cost / bare; nan when the bare loop's cost is lost in the set-up's (a very short run)."""
    return cost / bare if bare > 0.0 else float("nan")


def main(argv: Sequence[str] | None = None) -> int:
    p = Parser(prog=PROG, description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="sc3")
    p.add_argument("--episodes", type=int_at_least(1), default=20)
    p.add_argument("--controllers", default="proposed,b1,b2,b3,oracle")
    p.add_argument("--seed", type=int_at_least(0), default=0)
    p.add_argument(
        "--repeat",
        type=int_at_least(1),
        default=1,
        help="measure N times, interleaved; keep each best",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object on the last line")
    p.add_argument("--profile", action="store_true", help="profile the first controller (cProfile)")
    p.add_argument(
        "--memory",
        action="store_true",
        help="memory mode: run --episodes episodes of the first controller in one process "
        "and print the resident memory every tenth of the run",
    )
    try:
        args = p.parse_args(argv)
        spec = load_scenario(args.scenario)
        names = controller_names(args.controllers)
    except BAD_INPUT as exc:
        return usage_error(PROG, exc)
    seeds = [episode_seed(args.seed, i) for i in range(args.episodes)]
    load_before = os.getloadavg()
    jit_start = _jit_start_cost() if not (args.memory or args.profile) else {}
    with SumoSession() as session:
        for name in ("cruise", *names):  # warm-up: net build, lazy imports (python-control)
            run_episode(spec, name, seeds[0], session=session)
        if args.memory:
            return _memory(session, spec, names[0], seeds, args.json)
        if args.profile:
            profiler = cProfile.Profile()
            profiler.enable()
            _measure(session, spec, names[0], seeds)
            profiler.disable()
            out = io.StringIO()
            pstats.Stats(profiler, stream=out).sort_stats("cumulative").print_stats(30)
            print(out.getvalue())
            return 0
        best: dict[str, tuple[float, int, int, float]] = {}
        reset_wall = reset_cpu = float("inf")
        for _ in range(args.repeat):
            wall, cpu = _reset_cost(session, spec, seeds)
            reset_wall, reset_cpu = min(reset_wall, wall), min(reset_cpu, cpu)
            # The bare loop drives whole episodes: cruise yields to nobody, so it
            # drives on through the pedestrians it hits (SUMO ignores them).
            runs = {"cruise": _measure(session, spec, "cruise", seeds, end_on_collision=False)}
            runs.update((name, _measure(session, spec, name, seeds)) for name in names)
            for name, run in runs.items():
                old = best.get(name)
                best[name] = run if old is None else (
                    min(old[0], run[0]), run[1], run[2], min(old[3], run[3])
                )  # fmt: skip
    load_after = os.getloadavg()
    wall_ms, cpu_ms = {}, {}
    for name, (wall, steps, _, cpu) in best.items():  # step costs exclude the episodes' set-up
        wall_ms[name] = 1e3 * max(wall - len(seeds) * reset_wall, 0.0) / max(steps, 1)
        cpu_ms[name] = 1e3 * max(cpu - len(seeds) * reset_cpu, 0.0) / max(steps, 1)
    bare_ms, bare_cpu = wall_ms.pop("cruise"), cpu_ms.pop("cruise")
    doc = {
        "scenario": spec.name,
        "episodes": args.episodes,
        "repeat": args.repeat,
        "bare_step_ms": bare_ms,
        "step_ms": wall_ms,
        "ratio": {n: _ratio(v, bare_ms) for n, v in wall_ms.items()},
        "cpu_bare_step_ms": bare_cpu,
        "cpu_step_ms": cpu_ms,
        "cpu_ratio": {n: _ratio(v, bare_cpu) for n, v in cpu_ms.items()},
        "episodes_per_s": {n: best[n][2] / best[n][0] for n in names},
        "reset_ms": 1e3 * reset_wall,
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "jit_start": jit_start,
        "load_average": {"before": load_before, "after": load_after},
    }
    print(
        f"{'controller':<10} {'ms/step':>8} {'ratio':>7} {'cpu ms':>8} {'cpu ratio':>9} {'episodes/s':>11}"
    )
    print(f"{'cruise':<10} {bare_ms:8.3f} {1.0:7.2f} {bare_cpu:8.3f} {1.0:9.2f} "
          f"{args.episodes / best['cruise'][0]:11.2f}")  # fmt: skip
    for n in names:
        print(f"{n:<10} {wall_ms[n]:8.3f} {doc['ratio'][n]:7.2f} {cpu_ms[n]:8.3f} "
              f"{doc['cpu_ratio'][n]:9.2f} {doc['episodes_per_s'][n]:11.2f}")  # fmt: skip
    print(
        f"episode set-up {doc['reset_ms']:.1f} ms (excluded from ms/step); peak RSS {doc['peak_rss_mb']:.0f} MB"
    )
    if "compiled" in jit_start:
        cached, cold = jit_start["cached"], jit_start["compiling"]
        print(
            f"compiled kernels {'on' if jit_start['compiled'] else 'off'}; once per process "
            f"(not in ms/step): numba import {cached['import_numba_s']:.2f} s, first call "
            f"{cached['first_call_s']:.2f} s from the cache, {cold['first_call_s']:.2f} s compiling"
        )
    print(f"load average (1 min) before / after: {load_before[0]:.2f} / {load_after[0]:.2f}")
    if args.json:
        print(json.dumps(doc))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
