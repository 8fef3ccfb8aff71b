#!/usr/bin/env python3
"""Run scenario episodes on SUMO and print the paper's metrics (see --help)."""

import sys

from pedrisk_sumo.cli.run_sumo import main

if __name__ == "__main__":
    sys.exit(main())
