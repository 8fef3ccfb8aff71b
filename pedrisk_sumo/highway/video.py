"""Record one episode on highway-env as a GIF (Pillow) or an MP4 (imageio-ffmpeg).

The controller drives through :func:`pedrisk_sumo.episode.drive` unchanged.
At every decision the viewer draws the street as the controller decided on
it, with what the controller perceived then on top (its ``last_perception``:
the delayed, occluded view of the occlusion-aware controllers, the oracle's
full one; nothing for a controller that perceives nothing), its FSM state and
its risk zones (:mod:`pedrisk_sumo.highway.render`); a last frame shows the
end. One frame per control step, played in real time.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from pedrisk_sumo.controllers import ControllerConfig, Decision, make_controller
from pedrisk_sumo.core.perception import Perception
from pedrisk_sumo.core.record import EpisodeResult
from pedrisk_sumo.core.snapshot import Snapshot
from pedrisk_sumo.episode import drive
from pedrisk_sumo.highway.env import Annotation
from pedrisk_sumo.highway.world import HighwayStreetWorld, make_env
from pedrisk_sumo.scenario.generator import generate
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

    @property
    def perception(self) -> Perception | None:
        """What the controller perceived for its last decision (None: it perceives nothing)."""
        return getattr(self.inner, "last_perception", None)


class _FilmedWorld(HighwayStreetWorld):
    """The world adapter, rendering a frame at every decision (:meth:`apply`
    comes right after the controller decided on the world as it is)."""

    def __init__(self, env, controller: _Observed) -> None:
        super().__init__(env)
        self.controller = controller
        self.frames: list[np.ndarray] = []

    def film(self) -> None:
        d = self.controller.last
        self.env.annotate(
            Annotation(
                state=d.state if d else None,
                perception=self.controller.perception,
                diagnostics=dict(d.diagnostics) if d else {},
                target=d.target if d else None,
            )
        )
        self.frames.append(self.env.render())

    def apply(self, acceleration: float) -> None:
        self.film()
        super().apply(acceleration)


def record_episode(
    spec: ScenarioSpec,
    controller: str,
    seed: int,
    path: Path,
    config: ControllerConfig | None = None,
) -> EpisodeResult:
    """Drive one episode with the overlay and write it to ``path`` (.gif or .mp4)."""
    check_recording(path)
    observed = _Observed(make_controller(controller, config))
    env = make_env(spec, render_mode="rgb_array")
    try:
        world = _FilmedWorld(env, observed)
        result = drive(world, generate(spec, seed), spec, observed, controller)
        world.film()  # the end: the ego leaving, stopped, or at the time limit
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
