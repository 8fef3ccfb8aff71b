"""``bench.py``: the cost of a step, per controller, against the bare SUMO loop.

Runs, in one process and one run (so the figures are comparable), the same
seeds with ``cruise`` (the bare SUMO loop: adapter, pedestrians, SUMO, no
perception; it drives every episode to the end, through the pedestrians it
hits) and with each controller. ``ratio`` is a controller's full step
cost over the bare step cost. ``--profile`` prints where the time goes.
Benchmarks are not tests: nothing asserts a time.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import json
import pstats
import resource
import sys
import time
from collections.abc import Sequence

from pedrisk_sumo.config import ConfigError, UnknownNameError
from pedrisk_sumo.controllers import make_controller
from pedrisk_sumo.episode import drive, run_episode
from pedrisk_sumo.scenario.generator import generate
from pedrisk_sumo.scenario.spec import load_scenario
from pedrisk_sumo.seeding import episode_seed
from pedrisk_sumo.sumo.session import SumoSession
from pedrisk_sumo.sumo.world import SumoStreetWorld


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:
        print(f"bench.py: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def _measure(
    session, spec, name: str, seeds: Sequence[int], *, end_on_collision: bool = True
) -> tuple[float, int, int]:
    """(seconds, steps, episodes) of running every seed with controller ``name``."""
    world = SumoStreetWorld(session, spec)
    steps = 0
    start = time.perf_counter()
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
    return time.perf_counter() - start, steps, len(seeds)


def _reset_cost(session, spec, seeds: Sequence[int]) -> float:
    """Mean seconds of an episode's set-up (SUMO load and layout), excluded from step costs."""
    world = SumoStreetWorld(session, spec)
    start = time.perf_counter()
    for seed in seeds:
        world.reset(generate(spec, seed))
    return (time.perf_counter() - start) / len(seeds)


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


def main(argv: Sequence[str] | None = None) -> int:
    p = _Parser(prog="bench.py", description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="sc3")
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--controllers", default="proposed,b1,b2,b3,oracle")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true", help="print one JSON object on the last line")
    p.add_argument("--profile", action="store_true", help="profile the first controller (cProfile)")
    p.add_argument(
        "--memory",
        action="store_true",
        help="memory mode: run --episodes episodes of the first controller in one process "
        "and print the resident memory every tenth of the run",
    )
    args = p.parse_args(argv)
    try:
        if args.episodes < 1 or args.seed < 0:
            raise ConfigError("--episodes must be >= 1 and --seed >= 0")
        spec = load_scenario(args.scenario)
        names = [c.strip() for c in args.controllers.split(",") if c.strip()]
        for name in names:
            make_controller(name)
    except (ConfigError, UnknownNameError) as exc:
        print(f"bench.py: error: {exc}", file=sys.stderr)
        return 2
    seeds = [episode_seed(args.seed, i) for i in range(args.episodes)]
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
        reset_s = _reset_cost(session, spec, seeds)
        # The bare loop drives whole episodes: cruise yields to nobody, so it
        # drives on through the pedestrians it hits (SUMO ignores them).
        bare_s, bare_steps, _ = _measure(session, spec, "cruise", seeds, end_on_collision=False)
        results = {name: _measure(session, spec, name, seeds) for name in names}
    loop = len(seeds) * reset_s  # step costs exclude the episodes' set-up
    bare_ms = 1e3 * max(bare_s - loop, 0.0) / max(bare_steps, 1)
    step_ms = {n: 1e3 * max(s - loop, 0.0) / max(k, 1) for n, (s, k, _) in results.items()}
    doc = {
        "scenario": spec.name,
        "episodes": args.episodes,
        "bare_step_ms": bare_ms,
        "step_ms": step_ms,
        "ratio": {n: v / bare_ms for n, v in step_ms.items()},
        "episodes_per_s": {n: e / s for n, (s, _, e) in results.items()},
        "reset_ms": 1e3 * reset_s,
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
    }
    print(f"{'controller':<10} {'ms/step':>8} {'ratio':>7} {'episodes/s':>11}")
    print(f"{'cruise':<10} {bare_ms:8.3f} {1.0:7.2f} {args.episodes / bare_s:11.2f}")
    for n in names:
        print(f"{n:<10} {step_ms[n]:8.3f} {doc['ratio'][n]:7.2f} {doc['episodes_per_s'][n]:11.2f}")
    print(
        f"episode set-up {doc['reset_ms']:.1f} ms (excluded from ms/step); peak RSS {doc['peak_rss_mb']:.0f} MB"
    )
    if args.json:
        print(json.dumps(doc))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
