"""``calibrate.py``: fit the world's unknowns to Table II's baselines.

Runs ``run_sumo.py --scenario all --controllers b1,b2,b3 --sweep FILE`` (every
flag after ``--`` goes to run_sumo.py, e.g. ``--set`` or ``--resume``), then
scores every sweep point with the loss of ``pedrisk_sumo/batch/calibration.py``
and writes ``OUT/calibration.json`` (every point: its values, loss and the
residual of every cell) and ``OUT/calibration.md`` (the points by loss, the
best point's cells beside the paper's). ``--score-only`` scores an existing
sweep folder without running anything.

Exit status: 0; 1 if some episode failed (see the points' errors.csv); 2 bad input.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Sequence
from pathlib import Path

from pedrisk_sumo.batch.calibration import (
    BASELINES,
    TOLERANCE,
    cells,
    loss,
    paper_cells,
    residuals,
)
from pedrisk_sumo.batch.overrides import load_sweep
from pedrisk_sumo.cli.common import (
    BAD_INPUT,
    EXIT_USAGE,
    Parser,
    int_at_least,
    usage_error,
)
from pedrisk_sumo.config import ConfigError
from pedrisk_sumo.scenario.spec import scenario_names

PROG = "calibrate.py"


def score(out: Path, sweep_file: Path) -> dict:
    """Every point of the sweep run in ``out``, scored."""
    sweep = load_sweep(sweep_file)
    scenarios = scenario_names()
    points = []
    for k, point in enumerate(sweep.points):
        summaries = {}
        for sc in scenarios:
            path = out / sc / f"point_{k:03d}" / "summary.json"
            if not path.exists():
                raise ConfigError(f"{path}: missing (run the sweep first, or --resume it)")
            summaries[sc] = json.loads(path.read_text())["controllers"]
        res = residuals(summaries)
        points.append(
            {
                "point": k,
                "values": dict(point),
                "loss": loss(res),
                "cells": {
                    f"{sc}/{c}/{key}": {
                        "simulated": cells(
                            summaries[sc][c]["mt1"],
                            summaries[sc][c]["mt3"],
                            summaries[sc][c]["mt4"]["mean"],
                            summaries[sc][c]["episodes"],
                        )[key],
                        "paper": paper_cells(sc, c)[key],
                        "residual": res[(sc, c, key)],
                    }
                    for sc in scenarios
                    for c in BASELINES
                    for key in TOLERANCE
                },
            }
        )
    points.sort(key=lambda p: p["loss"])
    return {"tolerance": TOLERANCE, "points": points}


def markdown(doc: dict) -> str:
    keys = sorted({k for p in doc["points"] for k in p["values"]})
    short = [k.rsplit(".", 2)[-2] + "." + k.rsplit(".", 1)[-1] for k in keys]
    lines = ["| point | " + " | ".join(short) + " | loss |", "|---" * (len(keys) + 2) + "|"]
    for p in doc["points"]:
        vals = " | ".join(f"{p['values'][k]!r}" for k in keys)
        lines.append(f"| {p['point']} | {vals} | {p['loss']:.1f} |")
    best = doc["points"][0]
    lines += ["", f"Best point {best['point']}: loss {best['loss']:.1f}", ""]
    lines += ["| cell | simulated | paper | residual |", "|---|---|---|---|"]
    for name, cell in best["cells"].items():
        lines.append(
            f"| {name} | {cell['simulated']:.3f} | {cell['paper']:.3f} | {cell['residual']:+.2f} |"
        )
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    passthrough: list[str] = []
    if "--" in argv:
        cut = argv.index("--")
        argv, passthrough = argv[:cut], argv[cut + 1 :]
    p = Parser(prog=PROG, description=__doc__.splitlines()[0])
    p.add_argument("--sweep", type=Path, required=True, help="the sweep TOML of the unknowns")
    p.add_argument(
        "--episodes",
        type=int_at_least(1),
        default=100,
        help="episodes per point and baseline",
    )
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--workers", type=int_at_least(1), default=2)
    p.add_argument("--score-only", action="store_true", help="score an existing sweep folder")
    try:
        args = p.parse_args(argv)
        load_sweep(args.sweep)
    except BAD_INPUT as exc:
        return usage_error(PROG, exc)
    status = 0
    if not args.score_only:
        from pedrisk_sumo.cli.run_sumo import main as run_sumo

        status = run_sumo(
            [
                "--scenario",
                "all",
                "--controllers",
                ",".join(BASELINES),
                "--sweep",
                str(args.sweep),
                "--episodes",
                str(args.episodes),
                "--workers",
                str(args.workers),
                "--out",
                str(args.out),
                "--quiet",
                *passthrough,
            ]  # fmt: skip
        )
        if status == EXIT_USAGE:
            return EXIT_USAGE
    try:
        doc = score(args.out, args.sweep)
    except ConfigError as exc:
        return usage_error(PROG, exc)
    (args.out / "calibration.json").write_text(json.dumps(doc, indent=1) + "\n")
    text = markdown(doc)
    (args.out / "calibration.md").write_text(text)
    print(text)
    return status


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
