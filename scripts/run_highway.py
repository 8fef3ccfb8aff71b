#!/usr/bin/env python3
"""Run scenario episodes on highway-env and print the paper's metrics (see --help)."""

import sys

from pedrisk_sumo.cli.run_highway import main

if __name__ == "__main__":
    sys.exit(main())
