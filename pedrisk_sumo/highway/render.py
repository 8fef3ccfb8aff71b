"""highway-env's viewer for the street, with the controller's view drawn on top.

:class:`StreetViewer` is highway-env's :class:`~highway_env.envs.common.graphics.EnvViewer`
with a fixed window on the whole street and its own drawing order: road and
lanes (highway-env's), sidewalks and the crosswalk, what the controller perceived
(its ``Annotation``; a plain render: the default sensor's), the risk zones ahead of the
ego coloured by their risk, the parked cars and the ego (highway-env's vehicle
graphics), the pedestrians as discs, and a line of text (time, speed, FSM
state, risks). Everything is drawn through the viewer's
:class:`~highway_env.road.graphics.WorldSurface` transforms, in highway-env's
plane (network y mirrored).

Headless: when no display is configured, the SDL video driver is set to
``offscreen`` at the moment a viewer is made (not at import). Not ``dummy``:
highway-env's viewer switches itself off under the ``dummy`` driver.
"""

from __future__ import annotations

import os

import numpy as np
import pygame
from highway_env.envs.common.graphics import EnvViewer
from highway_env.road.graphics import RoadGraphics, WorldSurface
from highway_env.vehicle.graphics import VehicleGraphics

from pedrisk_sumo.core import fsm
from pedrisk_sumo.core.perception import SensorParams, perceive
from pedrisk_sumo.highway.frames import network_xy, to_highway
from pedrisk_sumo.highway.objects import PEDESTRIAN_COLOR

#: Colours (RGB, RGBA with alpha); chosen here.
SIDEWALK_COLOR = (175, 175, 165)
ZEBRA_COLOR = (235, 235, 235)
VISIBLE_COLOR = (80, 170, 255, 70)
TEXT_COLOR = (255, 255, 255)
STATE_COLORS = {
    fsm.NORMAL: (80, 200, 80),
    fsm.STEADY: (230, 200, 40),
    fsm.CAUTIOUS: (240, 140, 30),
    fsm.YIELDING: (120, 120, 255),
    fsm.EMERGENCY: (255, 40, 40),
}
#: Smallest drawn pedestrian radius [px]; chosen here: a 0.25 m body is 2 px at the default scale.
MIN_PEDESTRIAN_PX = 4
#: Height of the risk-zone band drawn on the travel lane [m]; chosen here.
ZONE_BAND_M = 0.6


def _headless_video_driver() -> None:
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        os.environ.setdefault("SDL_VIDEODRIVER", "offscreen")


class StreetViewer(EnvViewer):
    """The viewer of a :class:`~pedrisk_sumo.highway.env.PedRiskStreetEnv`."""

    def __init__(self, env, config: dict | None = None) -> None:
        _headless_video_driver()
        super().__init__(env, config)
        if self.offscreen:
            self.enabled = True  # images were asked for, whatever the video driver
        self._font = pygame.font.Font(None, 20)  # pygame's bundled font
        self._sensor = SensorParams()

    def window_position(self) -> np.ndarray:
        """The whole street in view: centred on its middle."""
        street = self.env.spec.street
        return np.array(to_highway(*network_xy(street, 0.5 * street.length_m, 0.0)))

    def display(self) -> None:
        if not self.enabled:
            return
        env, surface = self.env, self.sim_surface
        surface.move_display_window_to(self.window_position())
        RoadGraphics.display(env.road, surface)
        self._draw_street(surface)
        annotation = env.annotation
        if annotation is None:  # a plain render: the default sensor's view
            perception = perceive(env.snapshot, self._sensor)
        else:  # what the controller perceived (None: it perceives nothing)
            perception = annotation.perception
        if perception is not None:
            self._draw_polygon(surface, perception.visible, VISIBLE_COLOR)
        if annotation is not None:
            self._draw_zones(surface, annotation)
        for car in env.parked_cars:
            VehicleGraphics.display(car, surface, offscreen=self.offscreen)
        for p in env.pedestrians.values():
            centre = surface.vec2pix(p.position)
            radius = max(surface.pix(p.radius), MIN_PEDESTRIAN_PX)
            pygame.draw.circle(surface, PEDESTRIAN_COLOR, centre, radius)
            pygame.draw.circle(surface, (40, 40, 40), centre, radius, 1)
        VehicleGraphics.display(env.vehicle, surface, offscreen=self.offscreen)
        self._draw_text(surface, annotation)
        if not self.offscreen:
            self.screen.blit(surface, (0, 0))
            pygame.display.flip()

    # -- pieces ----------------------------------------------------------------
    def _rect(self, surface: WorldSurface, s0: float, s1: float, l0: float, l1: float, color):
        street = self.env.spec.street
        corners = [
            to_highway(*network_xy(street, s, lat))
            for s, lat in ((s0, l0), (s1, l0), (s1, l1), (s0, l1))
        ]
        pygame.draw.polygon(surface, color, [surface.vec2pix(c) for c in corners])

    def _draw_street(self, surface: WorldSurface) -> None:
        street = self.env.spec.street
        k, w = street.kerb_l_m, street.sidewalk_width_m
        for side in (-1, 1):
            self._rect(surface, 0.0, street.length_m, side * k, side * (k + w), SIDEWALK_COLOR)
        s0, s1 = street.crosswalk_interval
        stripe = 0.5  #: [m] zebra stripe width, chosen here
        l = -k  # noqa: E741
        while l < k:
            self._rect(surface, s0, s1, l, min(l + stripe, k), ZEBRA_COLOR)
            l += 2 * stripe  # noqa: E741

    def _draw_polygon(self, surface: WorldSurface, geometry, color) -> None:
        layer = pygame.Surface(surface.get_size(), pygame.SRCALPHA)
        for poly in getattr(geometry, "geoms", [geometry]):
            exterior = getattr(poly, "exterior", None)
            if exterior is None or poly.is_empty:
                continue
            points = [surface.vec2pix(to_highway(x, y)) for x, y in exterior.coords]
            if len(points) >= 3:
                pygame.draw.polygon(layer, color, points)
        surface.blit(layer, (0, 0))

    def _draw_zones(self, surface: WorldSurface, annotation) -> None:
        """Danger zone [0, d_stop_min] and discomfort zone up to d_stop_comfort ahead of the
        ego, on the travel lane's centreline, shaded by the risk found in each."""
        d = annotation.diagnostics
        if "d_stop_min" not in d:
            return
        s = self.env.snapshot.ego.s
        half = 0.5 * ZONE_BAND_M
        for start, end, risk in (
            (0.0, d["d_stop_min"], d.get("risk_danger", 0.0)),
            (d["d_stop_min"], d["d_stop_comfort"], d.get("risk_discomfort", 0.0)),
        ):
            shade = int(255 * float(np.clip(risk, 0.0, 1.0)))
            self._rect(surface, s + start, s + end, -half, half, (shade, 255 - shade, 60))

    def _draw_text(self, surface: WorldSurface, annotation) -> None:
        snap = self.env.snapshot
        parts = [f"t {snap.time:5.1f} s", f"v {snap.ego.speed * 3.6:4.1f} km/h"]
        color = TEXT_COLOR
        if annotation is not None and annotation.state is not None:
            parts.append(annotation.state)
            color = STATE_COLORS.get(annotation.state, TEXT_COLOR)
            d = annotation.diagnostics
            if "risk_danger" in d:
                parts.append(f"risk {d['risk_danger']:.2f} / {d['risk_discomfort']:.2f}")
            if annotation.target:
                parts.append(f"-> {annotation.target}")
        text = self._font.render("   ".join(parts), True, color, (40, 40, 40))
        surface.blit(text, (6, 4))
