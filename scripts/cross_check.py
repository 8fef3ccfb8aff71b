#!/usr/bin/env python3
"""Run the same seeds on SUMO and highway-env and report how far they agree (see --help)."""

import sys

from pedrisk_sumo.cli.cross_check import main

if __name__ == "__main__":
    sys.exit(main())
