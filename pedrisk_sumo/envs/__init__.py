"""gymnasium environments: ``pedrisk_sumo:pedrisk-sumo-v0`` and ``pedrisk_sumo:pedrisk-highway-v0``.

:class:`~pedrisk_sumo.envs.base.PedRiskEnv` drives any
:class:`~pedrisk_sumo.episode.World` one control step per ``step(action)``;
:mod:`pedrisk_sumo.envs.sumo` and :mod:`pedrisk_sumo.envs.highway` open the
backends. Importing this package imports nothing else (``docs/gym.md``).
"""
