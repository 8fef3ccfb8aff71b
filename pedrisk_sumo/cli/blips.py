"""``blips.py``: replay a run's emergency blips and say how each one ended.

An emergency blip is a pedestrian failed with a single emergency step
(``docs/metrics.md``). For every episode of a results folder whose
``emergency_blips`` is not 0, the episode is replayed from run.json's scenario,
configuration and the row's seed (an episode replays step for step; a replay
that gives another count than the row is reported and makes the exit status 1).
Each blip is printed with the ego's speed when it was decided, the pedestrian's
step-out (kind, timing rule, the ego's distance to its crossing line and speed
then) and how the step ended (``pedrisk_sumo.metrics.blip_ends``): the ego stood
still, the pedestrian was no longer to be yielded (it left the corridor or
passed behind the front bumper), or the emergency was released with the ego
moving and the pedestrian still ahead. Then the tally per controller.

Exit status: 0, 1 if a replay disagrees with its row, 2 for bad input (one line).
"""

from __future__ import annotations

import csv
import functools
import json
import sys
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

from pedrisk_sumo.batch.overrides import RunConfig
from pedrisk_sumo.cli.common import BAD_INPUT, Parser, UsageError, usage_error
from pedrisk_sumo.controllers import make_controller
from pedrisk_sumo.episode import run
from pedrisk_sumo.metrics import blip_ends

PROG = "blips.py"


def load_run(folder: Path) -> tuple[dict, list[dict]]:
    """A results folder's run.json and its episodes.csv rows with blips."""
    manifest_path, episodes_path = folder / "run.json", folder / "episodes.csv"
    for path in (manifest_path, episodes_path):
        if not path.is_file():
            raise UsageError(f"{folder}: no {path.name} (not a run_sumo.py results folder)")
    manifest = json.loads(manifest_path.read_text())
    if manifest.get("backend") not in ("libsumo", "traci"):
        raise UsageError(f"{folder}: not a SUMO run (backend {manifest.get('backend')!r})")
    with open(episodes_path, newline="") as handle:
        rows = [r for r in csv.DictReader(handle) if int(r["emergency_blips"]) > 0]
    return manifest, rows


def main(argv: Sequence[str] | None = None) -> int:
    from pedrisk_sumo.sumo.session import SumoSession
    from pedrisk_sumo.sumo.world import open_street

    p = Parser(prog=PROG, description=__doc__.splitlines()[0])
    p.add_argument("folder", type=Path, help="a run_sumo.py results folder (one scenario)")
    p.add_argument("--controllers", default=None, help="comma list (default: all in the file)")
    try:
        args = p.parse_args(argv)
        manifest, rows = load_run(args.folder)
        config = RunConfig.from_dict(manifest["config"])
        if args.controllers:
            wanted = {c.strip() for c in args.controllers.split(",") if c.strip()}
            rows = [r for r in rows if r["controller"] in wanted]
        net_file = Path(manifest["net_file"]) if manifest.get("net_file") else None
    except (*BAD_INPUT, OSError, KeyError, ValueError) as exc:
        return usage_error(PROG, exc)
    tally: Counter[tuple[str, str]] = Counter()
    disagree = 0
    with SumoSession(manifest["backend"]) as session:
        world = functools.partial(
            open_street, session=session, sumo_args=manifest["sumo_args"], net_file=net_file
        )
        for row in rows:
            name = row["controller"]
            controller = make_controller(name, config.controller)
            result = run(config.scenario, controller, int(row["seed"]), world)
            ends = blip_ends(result)
            if len(ends) != int(row["emergency_blips"]):
                disagree += 1
                print(f"{name} episode {row['episode']}: replay has {len(ends)} blips, "
                      f"the row {row['emergency_blips']}")  # fmt: skip
            outs = {o.pedestrian: o for o in result.step_outs}
            for pid, end in ends:
                tally[name, end] += 1
                at = next(s for s in result.steps if s.emergency and s.target == pid)
                out = outs.get(pid)
                seen = (
                    f"{out.kind} {out.timing} stepped out {at.time - out.time:.1f} s before, "
                    f"{out.distance:.2f} m ahead of an ego at {out.ego_speed:.2f} m/s"
                    if out is not None
                    else "no step-out recorded"
                )
                print(f"{name} episode {row['episode']} {pid}: {end}; ego at "
                      f"{at.start_speed:.2f} m/s, closest {at.min_ped_gap:.2f} m; {seen}")  # fmt: skip
    print(f"\n{len(rows)} episodes with blips replayed ({args.folder})")
    for name in sorted({n for n, _ in tally}):
        ends = ", ".join(f"{end} {k}" for (n, end), k in sorted(tally.items()) if n == name)
        print(f"  {name}: {sum(k for (n, _), k in tally.items() if n == name)} blips: {ends}")
    return 1 if disagree else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
