"""Scenarios (pure): the TOML schema, the street, the layout generator and
the pedestrians' motion."""

from pedrisk_sumo.scenario.generator import EpisodeLayout, generate, parking_slots
from pedrisk_sumo.scenario.pedestrians import PedestrianCrowd
from pedrisk_sumo.scenario.spec import ScenarioSpec, load_scenario, scenario_names
from pedrisk_sumo.scenario.street import StreetGeometry

__all__ = [
    "EpisodeLayout",
    "PedestrianCrowd",
    "ScenarioSpec",
    "StreetGeometry",
    "generate",
    "load_scenario",
    "parking_slots",
    "scenario_names",
]
