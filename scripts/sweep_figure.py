#!/usr/bin/env python3
"""mt3 and mt4 of every controller against one swept parameter (see --help)."""

import sys

from pedrisk_sumo.cli.sweep_figure import main

if __name__ == "__main__":
    sys.exit(main())
