"""The street's actors as highway-env road objects.

- :class:`EgoVehicle`: highway-env's :class:`~highway_env.vehicle.kinematics.Vehicle`
  driven by longitudinal acceleration only, integrated the way SUMO integrates
  ``setAcceleration`` (see :meth:`EgoVehicle.step`).
- :class:`ParkedCar`: a solid :class:`~highway_env.vehicle.objects.Obstacle`
  with the scenario's car footprint.
- :class:`Pedestrian`: a road object that walks (placed every step from the
  pure pedestrian model) and can be hit: not solid, so highway-env marks it
  ``hit`` instead of pushing the ego aside.

All positions here are in highway-env's plane (see :mod:`pedrisk_sumo.highway.frames`).
"""

from __future__ import annotations

import numpy as np
from highway_env.road.road import Road
from highway_env.vehicle.kinematics import Vehicle
from highway_env.vehicle.objects import Obstacle, RoadObject

#: Colours on highway-env's viewer (RGB); chosen here to tell the actors apart.
EGO_COLOR = (50, 200, 0)
PARKED_COLOR = (120, 140, 170)
PEDESTRIAN_COLOR = (230, 60, 60)


class EgoVehicle(Vehicle):
    """The ego: highway-env's vehicle with SUMO's update of a commanded acceleration.

    SUMO (default Euler integration, ``setAcceleration`` over one step, speed
    mode 32) does ``v' = max(v + a dt, 0)`` and then moves the vehicle by
    ``v' dt``; highway-env's :meth:`Vehicle.step` moves by ``v dt`` first and
    lets the speed go negative. This class keeps highway-env's action clipping
    and crash handling and does SUMO's update, so that the same commands give
    the same trajectory on both backends (a test checks the closed form).
    """

    def __init__(
        self, road: Road, position, heading: float, speed: float, length: float, width: float
    ) -> None:
        self.LENGTH, self.WIDTH = length, width  # before RoadObject sizes its diagonal
        super().__init__(road, position, heading, speed)
        self.color = EGO_COLOR
        #: the acceleration realised over the last step [m/s^2] (SUMO's getAcceleration)
        self.realised_acceleration = 0.0

    def step(self, dt: float) -> None:
        self.clip_actions()
        speed = max(self.speed + self.action["acceleration"] * dt, 0.0)
        self.realised_acceleration = (speed - self.speed) / dt
        self.speed = speed
        self.position = self.position + speed * dt * self.direction
        if self.impact is not None:  # highway-env's push out of a solid obstacle
            self.position = self.position + self.impact
            self.crashed = True
            self.impact = None
        self.on_state_update()

    @property
    def front(self) -> np.ndarray:
        """Front-bumper centre in highway-env's plane [m]."""
        return self.position + 0.5 * self.LENGTH * self.direction


class ParkedCar(Obstacle):
    """A parked car: a solid obstacle of the scenario's footprint."""

    def __init__(
        self, road: Road, vid: str, position, heading: float, length: float, width: float
    ) -> None:
        self.LENGTH, self.WIDTH = length, width
        super().__init__(road, position, heading)
        self.id = vid
        self.color = PARKED_COLOR
        self.check_collisions = False  # only the ego checks its collisions


class Pedestrian(RoadObject):
    """A walking pedestrian: a body of ``radius`` placed every step.

    highway-env checks collisions between rectangles, so its polygon is the
    square around the body; the project's collision rule (the ego's outline
    against the body's circle, :func:`pedrisk_sumo.episode.nearest_pedestrian`)
    is the one the episode loop applies. ``velocity_xy`` is the last step's
    displacement over the step length, as the SUMO adapter reports it.
    """

    def __init__(self, road: Road, pid: str, position, radius: float) -> None:
        self.LENGTH = self.WIDTH = 2.0 * radius
        super().__init__(road, position, 0.0, 0.0)
        self.id = pid
        self.radius = radius
        self.solid = False  # a hit is recorded (self.hit), nobody is pushed
        self.check_collisions = False
        self.velocity_xy = np.zeros(2)

    def place(self, x: float, y: float, dt: float) -> None:
        """Move to (x, y) in highway-env's plane; the velocity is the displacement over dt."""
        new = np.array([x, y], dtype=float)
        self.velocity_xy = (new - self.position) / dt
        self.position = new
        self.speed = float(np.hypot(*self.velocity_xy))
        if self.speed > 0.0:
            self.heading = float(np.arctan2(self.velocity_xy[1], self.velocity_xy[0]))
