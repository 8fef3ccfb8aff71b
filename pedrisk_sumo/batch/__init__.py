"""The batch layer: many episodes, process pools and Dask, files and figures.

Everything with I/O, processes or progress bars lives here; the episode itself
is :func:`pedrisk_sumo.episode.run_episode`.
"""
