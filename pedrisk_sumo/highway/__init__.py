"""The highway-env backend: the street as an ``AbstractEnv`` and the episode loop's adapter.

Importing this package imports highway-env (and pygame); the pure core never does.
"""
