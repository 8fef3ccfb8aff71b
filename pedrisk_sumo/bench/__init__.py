"""Benchmarks (not tests: nothing asserts a time).

- :mod:`~pedrisk_sumo.bench.street`: the street's episodes (the cost of a
  step per controller against the bare loop and SUMO alone, memory, profile;
  ``scripts/bench.py``).
- :mod:`~pedrisk_sumo.bench.callgrind`: instruction counts under valgrind's
  callgrind (the bare loop's step, a controller's act on recorded snapshots),
  also against older checkouts of the package.
- :mod:`~pedrisk_sumo.bench.attach`: ``attach_controller`` on the example nets
  (the cost of a step beside SUMO's own, attaching cold and warm).
"""
