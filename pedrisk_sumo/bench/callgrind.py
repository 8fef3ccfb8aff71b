"""Instruction counts under valgrind's callgrind: the bare loop's step and a controller's act.

Two workloads on the street's episodes (seeds ``episode_seed(seed, i)``, as
``bench.py``'s):

- ``bare``: ``cruise`` driving each episode to its end, through the
  pedestrians it hits (the street benchmark's bare loop). Counted: the
  episode loop after the set-up (``Episode.start``): read, act, apply, step.
- ``act``: the episodes driven by ``--controller`` (``proposed``) with their
  snapshots recorded; counted: the controller's ``act`` replayed on them in
  order, a fresh controller for each episode. Before each act, outside the
  count, the snapshot's pedestrian discs are made (the reader hands them over
  in the loop), where the package shares them (``core.snapshot.pedestrian_discs``).
  The snapshots are recorded in the process, though under valgrind that is
  most of the run's time: unpickled ones are not the reader's objects (their
  attributes sit in a dict of their own, slower to read: 4 % more
  instructions an act at the newest lever commit, 4 sc3 episodes).

Everything else (imports, a warm-up episode that loads the compiled kernels,
the set-ups, the recording) runs uncounted: each counted call goes through
``sys.call_tracing``, whose C function (``sys_call_tracing``) callgrind
toggles its collection on::

    valgrind --tool=callgrind --collect-atstart=no --toggle-collect=sys_call_tracing \\
        --callgrind-out-file=bare.out python -m pedrisk_sumo.bench.callgrind bare

The last line printed is JSON (the workload, the seeds, the steps or acts);
instructions per step or act = callgrind's total (:func:`total_instructions`,
or ``callgrind_annotate bare.out``) / that count. Natively nothing is counted
(a check of the workload). The file runs against older checkouts of the
package (``PYTHONPATH=<checkout> python pedrisk_sumo/bench/callgrind.py``): it
uses only the episode loop's API that they share. Benchmarks are not tests.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from pedrisk_sumo.controllers import make_controller
from pedrisk_sumo.core import snapshot as snapshot_module
from pedrisk_sumo.episode import Episode, Observer, drive
from pedrisk_sumo.scenario.generator import generate
from pedrisk_sumo.scenario.spec import ScenarioSpec, load_scenario
from pedrisk_sumo.seeding import episode_seed
from pedrisk_sumo.sumo.session import SumoSession
from pedrisk_sumo.sumo.world import SumoStreetWorld

#: The C function a counted call runs in: ``valgrind --toggle-collect=`` this.
TOGGLE = "sys_call_tracing"


def counted(fn, *args):
    """``fn(*args)``, inside the function callgrind toggles its count on."""
    return sys.call_tracing(fn, args)


def _loop(episode: Episode, controller) -> int:
    steps = 0
    while not episode.done:
        episode.advance(controller.act(episode.snapshot))
        steps += 1
    return steps


def bare(world: SumoStreetWorld, spec: ScenarioSpec, seeds: Sequence[int]) -> int:
    """Steps of ``cruise`` over ``seeds``, each episode's loop counted (its set-up not)."""
    steps = 0
    for seed in seeds:
        episode = Episode.start(world, generate(spec, seed), spec, end_on_collision=False)
        controller = make_controller("cruise")
        controller.reset()
        steps += counted(_loop, episode, controller)
    return steps


class _Snapshots(Observer):
    """Keeps every snapshot the controller is asked about."""

    def __init__(self) -> None:
        self.snapshots: list = []

    def decided(self, snapshot, decision) -> None:
        self.snapshots.append(snapshot)


def record(world: SumoStreetWorld, spec: ScenarioSpec, name: str, seeds: Sequence[int]) -> list:
    """Each seed's snapshots (a list an episode) as controller ``name`` is asked
    about them (the episode ends on a collision, as in the batch runs)."""
    episodes = []
    for seed in seeds:
        kept = _Snapshots()
        drive(world, generate(spec, seed), spec, make_controller(name), name, observers=[kept])
        episodes.append(kept.snapshots)
    return episodes


def act(name: str, episodes: Sequence[Sequence]) -> int:
    """Acts of a fresh controller ``name`` on each episode's snapshots, each act counted."""
    discs = getattr(snapshot_module, "pedestrian_discs", None)  # shared since the bare-loop levers
    acts = 0
    for snapshots in episodes:
        controller = make_controller(name)
        controller.reset()
        for snap in snapshots:
            if discs is not None:
                discs(snap.pedestrians)
            counted(controller.act, snap)
            acts += 1
    return acts


def total_instructions(path: str | Path) -> int:
    """The instructions counted in a callgrind output file (its ``summary:``
    or ``totals:`` line; the first event when several were collected)."""
    for line in Path(path).read_text().splitlines():
        if line.startswith(("summary:", "totals:")):
            return int(line.split()[1])
    raise ValueError(f"{path}: no summary or totals line")


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="callgrind.py", description=__doc__.splitlines()[0])
    p.add_argument("workload", choices=("bare", "act"))
    p.add_argument("--scenario", default="sc3")
    p.add_argument("--episodes", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--controller", default="proposed", help="the act workload's controller")
    args = p.parse_args(argv)
    spec = load_scenario(args.scenario)
    seeds = [episode_seed(args.seed, i) for i in range(args.episodes)]
    doc = {"workload": args.workload, "scenario": spec.name, "seeds": seeds}
    with SumoSession() as session:
        world = SumoStreetWorld(session, spec)
        if args.workload == "bare":
            record(world, spec, "cruise", seeds[:1])  # warm-up: imports, compiled kernels
            doc["steps"] = bare(world, spec, seeds)
        else:
            episodes = record(world, spec, args.controller, seeds)  # the warm-up as well
            doc.update(controller=args.controller, acts=act(args.controller, episodes))
    print(json.dumps(doc))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
