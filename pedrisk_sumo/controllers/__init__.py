"""Controllers (pure): everything behind ``reset()`` / ``act(snapshot)``.

Look one up by name with :func:`make_controller`; :func:`controller_names`
lists what is registered.
"""

from pedrisk_sumo.controllers.base import (
    Controller,
    Decision,
    UnknownNameError,
    controller_names,
    make_controller,
    register,
)
from pedrisk_sumo.controllers.cruise import CruiseController

register("cruise", CruiseController)

__all__ = [
    "Controller",
    "CruiseController",
    "Decision",
    "UnknownNameError",
    "controller_names",
    "make_controller",
    "register",
]
