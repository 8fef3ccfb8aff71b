"""Record one episode on highway-env as a GIF (Pillow) or an MP4 (imageio-ffmpeg).

The controller drives through :func:`pedrisk_sumo.episode.drive` unchanged;
after every step the viewer draws the street with the visibility polygon of
the controller's sensor and the controller's FSM state and risk zones on top
(:mod:`pedrisk_sumo.highway.render`). One frame per control step, played in
real time.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from pedrisk_sumo.controllers import ControllerConfig, Decision, make_controller
from pedrisk_sumo.core.perception import perceive
from pedrisk_sumo.core.record import EpisodeResult
from pedrisk_sumo.core.snapshot import Snapshot
from pedrisk_sumo.episode import drive
from pedrisk_sumo.highway.env import Annotation
from pedrisk_sumo.highway.world import HighwayStreetWorld, make_env
from pedrisk_sumo.scenario.generator import EpisodeLayout, generate
from pedrisk_sumo.scenario.spec import ScenarioSpec

FORMATS = (".gif", ".mp4")


class RecordError(ValueError):
    """The recording cannot be made as asked (format, missing encoder)."""


def check_recording(path: Path) -> None:
    """Fail early, with one clear line, on a format that cannot be written here."""
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise RecordError(f"--record: {path}: unsupported format; use {' or '.join(FORMATS)}")
    if suffix == ".mp4" and importlib.util.find_spec("imageio_ffmpeg") is None:
        raise RecordError(
            "--record: .mp4 needs imageio-ffmpeg (pip install 'pedrisk_sumo[video]'); "
            "or record a .gif"
        )


class _Observed:
    """A controller wrapper that remembers the last decision (for the overlay)."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.last: Decision | None = None

    def reset(self) -> None:
        self.inner.reset()
        self.last = None

    def act(self, snapshot: Snapshot) -> Decision:
        self.last = self.inner.act(snapshot)
        return self.last


class _FilmedWorld(HighwayStreetWorld):
    """The world adapter, rendering a frame after the reset and after every step."""

    def __init__(self, env, controller: _Observed, sensor) -> None:
        super().__init__(env)
        self.controller, self.sensor = controller, sensor
        self.frames: list[np.ndarray] = []

    def _film(self) -> None:
        d = self.controller.last
        perception = perceive(self.env.snapshot, self.sensor)
        self.env.annotate(
            Annotation(
                state=d.state if d else None,
                perception=perception,
                diagnostics=dict(d.diagnostics) if d else {},
                target=d.target if d else None,
            )
        )
        self.frames.append(self.env.render())

    def reset(self, layout: EpisodeLayout) -> Snapshot:
        snap = super().reset(layout)
        self._film()
        return snap

    def step(self) -> Snapshot | None:
        snap = super().step()
        self._film()  # the last frame shows the ego leaving, too
        return snap


def record_episode(
    spec: ScenarioSpec,
    controller: str,
    seed: int,
    path: Path,
    config: ControllerConfig | None = None,
) -> EpisodeResult:
    """Drive one episode with the overlay and write it to ``path`` (.gif or .mp4)."""
    check_recording(path)
    config = config or ControllerConfig()
    observed = _Observed(make_controller(controller, config))
    env = make_env(spec, render_mode="rgb_array")
    try:
        world = _FilmedWorld(env, observed, config.sensor)
        result = drive(world, generate(spec, seed), spec, observed, controller)
    finally:
        env.close()
    write_frames(path, world.frames, 1.0 / spec.simulation.step_length_s)
    return result


def write_frames(path: Path, frames: Sequence[np.ndarray], fps: float) -> None:
    """H x W x 3 uint8 frames to a GIF or an MP4 at ``fps`` frames per second."""
    check_recording(path)
    if not frames:
        raise RecordError("no frames to write")
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix.lower() == ".gif":
        from PIL import Image

        images = [Image.fromarray(f) for f in frames]
        images[0].save(
            path,
            save_all=True,
            append_images=images[1:],
            duration=int(round(1000.0 / fps)),  # [ms] per frame
            loop=0,
        )
        return
    import imageio_ffmpeg

    h, w = frames[0].shape[:2]
    even_h, even_w = h + h % 2, w + w % 2  # H.264 wants even sizes
    writer = imageio_ffmpeg.write_frames(
        str(path), (even_w, even_h), fps=fps, macro_block_size=1, quality=7
    )
    writer.send(None)  # start the encoder
    try:
        for frame in frames:
            padded = np.zeros((even_h, even_w, 3), dtype=np.uint8)
            padded[:h, :w] = frame
            writer.send(np.ascontiguousarray(padded))
    finally:
        writer.close()
