"""PNG frames and an animated GIF per step of a run, from a fixed camera, by pybullet's software renderer.

:class:`FrameRecorder` is a scene observer: every ``every`` simulated seconds
it renders the kitchen (640x480 by default) with ``ER_TINY_RENDERER`` (no
GPU, no display) and writes ``frame_00000.png``, ``frame_00001.png``, ...
into its folder; :meth:`FrameRecorder.end_step` writes the frames of the
step just run as ``step_01.gif``, ... (imageio), played at
:data:`GIF_FRAME_SECONDS` a frame. PNG files are written by
:func:`write_png` with zlib alone.
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np
import pybullet as pb

from foonql.sim.scene import KitchenScene

__all__ = ["FrameRecorder", "write_png", "CAMERA_TARGET", "CAMERA_EYE", "GIF_FRAME_SECONDS"]

GIF_FRAME_SECONDS = 0.2
"""How long each frame shows in a step's GIF (frames every 0.5 simulated s play 2.5 times as fast)."""

CAMERA_EYE = (1.05, -0.75, 0.65)
"""Where the fixed camera stands, in metres (in front of the arm, to its right, above)."""

CAMERA_TARGET = (0.45, 0.0, 0.1)
"""Where it looks."""


def write_png(path: str | Path, rgb: np.ndarray) -> Path:
    """Write an image of shape (height, width, 3), dtype uint8, as an 8-bit RGB PNG."""
    rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
    height, width, _ = rgb.shape
    rows = b"".join(b"\x00" + rgb[row].tobytes() for row in range(height))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    path = Path(path)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows, 6))
                     + chunk(b"IEND", b""))
    return path


class FrameRecorder:
    """Writes a PNG of the scene every ``every`` simulated seconds into ``folder``.

    Parameters
    ----------
    folder : path
        Created if missing.
    every : float
        Simulated seconds between frames.
    size : tuple of int
        (width, height) in pixels.
    """

    def __init__(self, folder: str | Path, every: float = 0.5, size: tuple[int, int] = (640, 480)):
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.every = every
        self.size = size
        self.written: list[Path] = []
        self.animations: list[Path] = []
        self._step_frames: list[np.ndarray] = []
        self._next = 0.0
        self._view = pb.computeViewMatrix(CAMERA_EYE, CAMERA_TARGET, (0, 0, 1))
        self._projection = pb.computeProjectionMatrixFOV(50, size[0] / size[1], 0.05, 5.0)

    def __call__(self, scene: KitchenScene) -> None:
        if scene.sim_time + 1e-9 < self._next:
            return
        self._next += self.every
        self.capture(scene)

    def capture(self, scene: KitchenScene) -> Path:
        """Render the scene now and write the next frame; return its path."""
        width, height = self.size
        image = pb.getCameraImage(width, height, self._view, self._projection, renderer=pb.ER_TINY_RENDERER,
                                  physicsClientId=scene.client)[2]
        rgb = np.reshape(np.asarray(image, dtype=np.uint8), (height, width, 4))[:, :, :3]
        path = write_png(self.folder / f"frame_{len(self.written):05d}.png", rgb)
        self.written.append(path)
        self._step_frames.append(rgb)
        return path

    def end_step(self, number: int) -> Path | None:
        """Write the frames captured since the last step as ``step_<number>.gif``; return its path (None: no frames)."""
        import imageio.v3 as iio

        frames, self._step_frames = self._step_frames, []
        if not frames:
            return None
        path = self.folder / f"step_{number:02d}.gif"
        iio.imwrite(path, np.stack(frames), duration=GIF_FRAME_SECONDS * 1000, loop=0)
        self.animations.append(path)
        return path
