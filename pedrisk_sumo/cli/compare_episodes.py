"""``compare_episodes.py``: two episodes.csv files, cell for cell, on the rows they share.

A change that must keep every decision (a faster implementation, a refactor)
must reproduce the committed rows: run the same scenario, seed and controllers
on a few episodes and compare. Rows are matched by (controller, episode);
every differing cell is printed. Exit status: 0 if the files share rows and
all of them agree, 1 otherwise, 2 on bad input.
"""

from __future__ import annotations

import csv
import sys
from collections.abc import Sequence
from pathlib import Path

from pedrisk_sumo.cli.common import Parser, UsageError, usage_error

PROG = "compare_episodes.py"


def read_rows(path: Path) -> dict[tuple[str, int], dict[str, str]]:
    """An episodes.csv's rows by (controller, episode)."""
    with open(path, newline="") as handle:
        return {(r["controller"], int(r["episode"])): r for r in csv.DictReader(handle)}


def differences(
    a: dict[tuple[str, int], dict[str, str]], b: dict[tuple[str, int], dict[str, str]]
) -> tuple[list[tuple[str, int]], list[tuple[tuple[str, int], str, str, str | None]]]:
    """(the shared keys, every (key, column, a's cell, b's cell) that differs)."""
    shared = sorted(set(a) & set(b))
    diff = [(k, c, a[k][c], b[k].get(c)) for k in shared for c in a[k] if a[k][c] != b[k].get(c)]
    return shared, diff


def main(argv: Sequence[str] | None = None) -> int:
    p = Parser(prog=PROG, description=__doc__.splitlines()[0])
    p.add_argument("first", type=Path)
    p.add_argument("second", type=Path)
    try:
        args = p.parse_args(argv)
        a, b = read_rows(args.first), read_rows(args.second)
    except (UsageError, OSError, KeyError, ValueError) as exc:
        return usage_error(PROG, exc)
    shared, diff = differences(a, b)
    for (controller, episode), column, x, y in diff:
        print(f"{controller} episode {episode}: {column} {x} -> {y}")
    print(f"{len(shared)} shared rows ({len(a)} and {len(b)} in all), {len(diff)} differing cells")
    return 0 if shared and not diff else 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
