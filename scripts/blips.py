#!/usr/bin/env python3
"""Replay a run's emergency blips and say how each one ended (see --help)."""

import sys

from pedrisk_sumo.cli.blips import main

if __name__ == "__main__":
    sys.exit(main())
