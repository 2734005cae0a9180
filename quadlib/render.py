"""Headless pictures of 3D rollouts: TinyRenderer frames, GIFs, trajectory plots.

PyBullet's TinyRenderer is a software rasteriser: it needs no display and no
GPU, so it works in CI and in a headless Jupyter kernel. GIFs are written with
Pillow (no ffmpeg here) and shown in a notebook with ``IPython.display.Image``.
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._pybullet import p


@dataclass(frozen=True)
class Camera:
    """A camera that looks at the torso from a fixed direction and follows it.

    ``yaw`` and ``pitch`` in degrees (pybullet's convention: yaw 0 looks along
    +y, -90 along... see ``computeViewMatrixFromYawPitchRoll``), ``distance`` in m.
    """

    width: int = 320
    height: int = 240
    distance: float = 0.9
    yaw: float = 30.0
    pitch: float = -25.0
    fov: float = 60.0  # deg
    follow: bool = True

    def capture(self, client: int, target) -> np.ndarray:
        """One RGB frame (height, width, 3) uint8 looking at ``target`` (torso position)."""
        if not self.follow:
            target = (0.0, 0.0, 0.1)
        view = p.computeViewMatrixFromYawPitchRoll(cameraTargetPosition=[target[0], target[1], 0.1],
                                                   distance=self.distance, yaw=self.yaw, pitch=self.pitch,
                                                   roll=0, upAxisIndex=2, physicsClientId=client)
        proj = p.computeProjectionMatrixFOV(fov=self.fov, aspect=self.width / self.height, nearVal=0.01,
                                            farVal=20.0, physicsClientId=client)
        _, _, rgba, _, _ = p.getCameraImage(self.width, self.height, view, proj, renderer=p.ER_TINY_RENDERER,
                                            physicsClientId=client)
        rgba = np.asarray(rgba, dtype=np.uint8).reshape(self.height, self.width, 4)
        return rgba[:, :, :3].copy()


def gif_bytes(frames, fps: float = 20.0, loop: int = 0) -> bytes:
    """Encode RGB frames as an animated GIF (Pillow)."""
    from PIL import Image

    if not len(frames):
        raise ValueError("no frames to encode: render the rollout with frame_every set")
    images = [Image.fromarray(np.asarray(f, dtype=np.uint8)) for f in frames]
    # one shared palette keeps the file small and the colours steady between frames
    palette = images[0].quantize(colors=128, method=Image.Quantize.MEDIANCUT)
    quantized = [im.quantize(palette=palette, dither=Image.Dither.NONE) for im in images]
    buffer = io.BytesIO()
    quantized[0].save(buffer, format="GIF", save_all=True, append_images=quantized[1:],
                      duration=int(round(1000 / fps)), loop=loop, optimize=False)
    return buffer.getvalue()


def save_gif(frames, path, fps: float = 20.0) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(gif_bytes(frames, fps=fps))
    return path


def show_gif(frames_or_bytes, fps: float = 20.0):
    """An ``IPython.display.Image`` of a GIF, for the last line of a notebook cell."""
    from IPython.display import Image

    data = frames_or_bytes if isinstance(frames_or_bytes, (bytes, bytearray)) else gif_bytes(frames_or_bytes, fps)
    return Image(data=bytes(data), format="gif")


def frame_fps(rollout, frame_every: int) -> float:
    """Playback rate that shows the rollout in real time."""
    return 1.0 / (rollout.dt * frame_every)


def plot_trajectory(rollouts, ax_side=None, ax_top=None, labels=None):
    """Top view (x, y) and side view (x, z) of torso paths; accepts one rollout or several.

    Returns the matplotlib figure.
    """
    import matplotlib.pyplot as plt

    if not isinstance(rollouts, (list, tuple)):
        rollouts = [rollouts]
    if ax_side is None or ax_top is None:
        fig, (ax_top, ax_side) = plt.subplots(1, 2, figsize=(11, 4))
    else:
        fig = ax_top.figure
    for i, r in enumerate(rollouts):
        label = labels[i] if labels else (r.gait.name or f"gait {i}")
        x, y, z = r.base_position.T
        line, = ax_top.plot(x, y, label=label)
        ax_top.plot(x[-1], y[-1], "o", color=line.get_color())
        ax_side.plot(x, z, color=line.get_color(), label=label)
    ax_top.plot(0, 0, "k+", markersize=12)
    ax_top.set(title="top view", xlabel="x (m, forward)", ylabel="y (m, left)")
    ax_top.set_aspect("equal", adjustable="datalim")
    ax_side.set(title="side view", xlabel="x (m, forward)", ylabel="torso height z (m)")
    ax_top.legend(loc="best", fontsize="small")
    fig.tight_layout()
    return fig
