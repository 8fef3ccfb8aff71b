"""``reaction_chain.py``: how long a controller takes to react to a pedestrian stepping out.

For every crossing pedestrian of the episodes: when it first moved (the start
of the step during which SUMO's position of it first left its waiting spot),
when SUMO showed it displaced, when the snapshot's velocity of it became
non-zero, when the controller's (delayed) perception first held it moving, and
when a decision first named it (yielding or emergency). The differences are
the links of the chain: the simulation step, the velocity estimate, occlusion,
the sensing delay, and the corridor prediction with the FSM. Prints the
medians and quartiles per controller and pedestrian kind; ``docs/controller.md``
quotes them.

Exit status: 0, or 2 for bad input (one line).
"""

from __future__ import annotations

import math
import statistics
import sys
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass

from pedrisk_sumo.cli.common import BAD_INPUT, Parser, int_at_least, usage_error
from pedrisk_sumo.config import ConfigError
from pedrisk_sumo.controllers import make_controller
from pedrisk_sumo.controllers.config import ControllerConfig
from pedrisk_sumo.episode import Episode, World
from pedrisk_sumo.scenario.generator import MIDBLOCK, EpisodeLayout, generate
from pedrisk_sumo.scenario.spec import ScenarioSpec, load_scenario
from pedrisk_sumo.seeding import episode_seed

#: A pedestrian has moved once SUMO shows it this far from its waiting spot [m];
#: chosen here: well above SUMO's position rounding, well below one step's walk.
MOVED_M = 0.01


@dataclass(frozen=True)
class Reaction:
    """The chain for one crossing pedestrian; times from the episode's start [s], None if never."""

    pedestrian: str
    kind: str  #: crosswalk, midblock (hidden behind a parked car) or midblock_visible
    moved: float  #: start of the step during which it first moved
    displaced: float  #: first snapshot showing it off its waiting spot
    velocity: float | None  #: first snapshot with a non-zero velocity of it
    perceived: float | None  #: first step whose perception holds it moving
    named: float | None  #: first decision naming it (yielding or emergency)


def _kind(plan) -> str:
    if plan.kind == MIDBLOCK and plan.hidden_by is None:
        return "midblock_visible"
    return plan.kind


def episode_reactions(
    world: World, layout: EpisodeLayout, spec: ScenarioSpec, controller
) -> list[Reaction]:
    """Drive one episode with an occlusion-aware ``controller`` and time its reactions."""
    episode = Episode.start(world, layout, spec)
    controller.reset()
    t0, dt = episode.snapshot.time, spec.simulation.step_length_s
    plans = {p.id: p for p in layout.pedestrians if p.crosses}
    home = {q.id: (q.x, q.y) for q in episode.snapshot.pedestrians if q.id in plans}
    first: dict[str, dict[str, float]] = {pid: {} for pid in plans}

    def note(pid: str, key: str, t: float) -> None:
        first[pid].setdefault(key, round(t - t0, 9))

    while not episode.done:
        snap = episode.snapshot
        decision = controller.act(snap)
        for q in snap.pedestrians:
            if q.id not in plans:
                continue
            x0, y0 = home[q.id]
            if math.hypot(q.x - x0, q.y - y0) > MOVED_M:
                note(q.id, "displaced", snap.time)
                note(q.id, "moved", snap.time - dt)
            if "displaced" in first[q.id] and (q.vx or q.vy):
                note(q.id, "velocity", snap.time)
        for q in controller.last_perception.pedestrians:
            if q.id in plans and "displaced" in first[q.id] and (q.vx or q.vy):
                note(q.id, "perceived", snap.time)
        if decision.target in plans and "displaced" in first[decision.target]:
            note(decision.target, "named", snap.time)
        episode.advance(decision)
    return [
        Reaction(
            pid,
            _kind(plans[pid]),
            f["moved"],
            f["displaced"],
            f.get("velocity"),
            f.get("perceived"),
            f.get("named"),
        )  # fmt: skip
        for pid, f in first.items()
        if "moved" in f
    ]


#: The links of the chain: (label, from, to).
LINKS = (
    ("simulation step", "moved", "displaced"),
    ("velocity estimate", "displaced", "velocity"),
    ("occlusion + sensing delay", "velocity", "perceived"),
    ("corridor prediction + FSM", "perceived", "named"),
    ("first move to first decision", "moved", "named"),
)


def _quartiles(values: Sequence[float]) -> str:
    if not values:
        return "-"
    if len(values) == 1:
        return f"{values[0]:.2f}"
    q1, q2, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return f"{q2:.2f} [{q1:.2f}, {q3:.2f}]"


def summarize(reactions: Sequence[Reaction]) -> list[tuple[str, int, str]]:
    """(link, pedestrians, 'median [q1, q3]' in seconds) over reactions named at all."""
    named = [r for r in reactions if r.named is not None]
    rows = []
    for label, a, b in LINKS:
        values = [
            getattr(r, b) - getattr(r, a)
            for r in named
            if getattr(r, a) is not None and getattr(r, b) is not None
        ]
        rows.append((label, len(values), _quartiles([round(v, 9) for v in values])))
    return rows


PROG = "reaction_chain.py"


def main(argv: Sequence[str] | None = None) -> int:
    from pedrisk_sumo.sumo.session import SumoSession
    from pedrisk_sumo.sumo.world import SumoStreetWorld

    p = Parser(prog=PROG, description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="sc2")
    p.add_argument("--episodes", type=int_at_least(1), default=40)
    p.add_argument("--controllers", default="b1,proposed,oracle")
    p.add_argument("--seed", type=int_at_least(0), default=0)
    try:
        args = p.parse_args(argv)
        spec = load_scenario(args.scenario)
        names = [c.strip() for c in args.controllers.split(",") if c.strip()]
        for name in names:
            if not hasattr(make_controller(name), "last_perception"):
                raise ConfigError(
                    f"{name}: not an occlusion-aware controller (it perceives nothing)"
                )
    except BAD_INPUT as exc:
        return usage_error(PROG, exc)
    cfg = ControllerConfig()
    print(
        f"{spec.name}, {args.episodes} episodes, seed {args.seed}; step "
        f"{spec.simulation.step_length_s:g} s, sensing delay {cfg.sensor.sensing_delay_s:g} s"
    )
    with SumoSession() as session:
        world = SumoStreetWorld(session, spec)
        for name in names:
            by_kind: dict[str, list[Reaction]] = defaultdict(list)
            for i in range(args.episodes):
                layout = generate(spec, episode_seed(args.seed, i))
                for r in episode_reactions(world, layout, spec, make_controller(name)):
                    by_kind[r.kind].append(r)
            for kind in sorted(by_kind):
                rs = by_kind[kind]
                named = sum(r.named is not None for r in rs)
                print(f"\n{name}, {kind}: {len(rs)} pedestrians moved, {named} named")
                for label, n, text in summarize(rs):
                    print(f"  {label:<30} {text:>20} s  (n={n})")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
