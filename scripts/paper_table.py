#!/usr/bin/env python3
"""Runs' Table II rows beside the paper's (see --help)."""

import sys

from pedrisk_sumo.cli.paper_table import main

if __name__ == "__main__":
    sys.exit(main())
