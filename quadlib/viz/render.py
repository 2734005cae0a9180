"""Headless pictures of 3D rollouts: TinyRenderer frames, GIFs, trajectory plots.

PyBullet's TinyRenderer is a software rasteriser: it needs no display and no
GPU, so it works in CI and in a headless Jupyter kernel. GIFs are written with
Pillow (no ffmpeg here) and shown in a notebook with ``IPython.display.Image``.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from quadlib.worlds.camera import Camera  # noqa: F401  (frames come from the world's camera)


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
