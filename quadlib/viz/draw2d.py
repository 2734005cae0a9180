"""Pictures of the 2D walker with plain matplotlib: a frame, a GIF, a filmstrip.

pymunk's own matplotlib helper is deprecated, and knows nothing of which leg is
which; this one draws the walker from two plain things:

- a geometry: each body's outline in its own frame (``walker2d.body_geometry``,
  also saved in ``rollout.extras["geometry"]``);
- poses: x, y (up), angle of each body (``rollout.extras["segment_poses"]``,
  or ``Walker2D.poses()`` for a live walker).

The view is the walker's right-hand side: the left legs are drawn behind the
torso in a light colour, the right legs in front in a dark one; a foot on the
ground is outlined in red. GIFs are encoded with Pillow (``quadlib.viz.render.gif_bytes``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

from quadlib.analysis.footfalls import contact_runs, duty_factors
from quadlib.gait import JOINT_NAMES, LEGS

LEFT_COLOR = "#9ecae1"  # left legs, behind the torso
RIGHT_COLOR = "#08519c"  # right legs, in front
TORSO_COLOR = "#fdae6b"
CONTACT_COLOR = "#d62728"  # outline of a foot on the ground
GROUND_COLOR = "#555555"
_DRAW_ORDER = ([n for n in JOINT_NAMES if n.startswith("L")] + ["torso"]
               + [n for n in JOINT_NAMES if n.startswith("R")])  # back to front
_FOOT_OF_LEG = {leg: f"{leg}-dist" for leg in LEGS}


# -- outlines ----------------------------------------------------------------------------
def capsule_outline(a, b, radius: float, arc_points: int = 11) -> np.ndarray:
    """Polygon (m, 2) of a capsule: the segment a-b swept by a disc of ``radius``."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    axis = b - a
    heading = np.arctan2(axis[1], axis[0]) if np.any(axis) else 0.0
    around_b = heading + np.linspace(-np.pi / 2, np.pi / 2, arc_points)
    around_a = heading + np.linspace(np.pi / 2, 3 * np.pi / 2, arc_points)
    cap_b = b + radius * np.stack([np.cos(around_b), np.sin(around_b)], axis=1)
    cap_a = a + radius * np.stack([np.cos(around_a), np.sin(around_a)], axis=1)
    return np.vstack([cap_b, cap_a])


def box_outline(length: float, height: float) -> np.ndarray:
    """Polygon (4, 2) of a box centred on its frame."""
    x, y = length / 2, height / 2
    return np.array([(-x, -y), (x, -y), (x, y), (-x, y)])


def local_outlines(geometry: dict) -> dict:
    """Every body's polygon in its own frame, from a geometry dict."""
    out = {}
    for name, shape in geometry.items():
        if "box" in shape:
            out[name] = box_outline(*shape["box"])
        else:
            a, b, radius = shape["capsule"]
            out[name] = capsule_outline(a, b, radius)
    return out


def place(points: np.ndarray, pose) -> np.ndarray:
    """Points of a body's frame moved to a pose (x, y, angle)."""
    x, y, angle = pose
    c, s = np.cos(angle), np.sin(angle)
    return points @ np.array([[c, s], [-s, c]]) + (x, y)


# -- one picture ---------------------------------------------------------------------------
class Scene:
    """A walker drawn on an axes; ``update`` moves it (fast: for animations).

    ``geometry`` as ``body_geometry``; ``names`` the bodies in pose order
    (``walker2d.BODY_NAMES``); ``ground`` (x_min, x_max) draws the ground too.
    """

    def __init__(self, ax, geometry: dict, names, alpha: float = 1.0, ground: tuple | None = None):
        self.ax, self.names = ax, list(names)
        self.outlines = local_outlines(geometry)
        self.patches = {}
        for z, name in enumerate(_DRAW_ORDER):
            color = TORSO_COLOR if name == "torso" else (LEFT_COLOR if name.startswith("L") else RIGHT_COLOR)
            patch = Polygon(self.outlines[name], closed=True, facecolor=color, edgecolor="black",
                            linewidth=0.6, alpha=alpha, zorder=2 + z)
            ax.add_patch(patch)
            self.patches[name] = patch
        if ground is not None:
            draw_ground(ax, *ground)

    def update(self, poses, feet_down=None):
        """Move the bodies to ``poses`` (n_bodies, 3); outline the feet in ``feet_down`` (4 bools)."""
        for name, pose in zip(self.names, poses):
            self.patches[name].set_xy(place(self.outlines[name], pose))
        if feet_down is not None:
            for leg, down in zip(LEGS, feet_down):
                patch = self.patches[_FOOT_OF_LEG[leg]]
                patch.set_edgecolor(CONTACT_COLOR if down else "black")
                patch.set_linewidth(1.8 if down else 0.6)


def draw_ground(ax, x_min: float, x_max: float, tick: float = 0.1):
    """The ground line with a tick every ``tick`` m (so motion shows when the view follows)."""
    ax.axhline(0.0, color=GROUND_COLOR, linewidth=1.2, zorder=1)
    xs = np.arange(np.floor(x_min / tick) * tick, x_max + tick, tick)
    ticks = [((x, 0.0), (x - 0.03, -0.03)) for x in xs]
    ax.add_collection(LineCollection(ticks, colors=GROUND_COLOR, linewidths=0.6, zorder=1))


def _style(ax, x_centre: float, width: float, height: tuple = (-0.05, 0.6)):
    ax.set_xlim(x_centre - width / 2, x_centre + width / 2)
    ax.set_ylim(*height)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, forward)")
    ax.set_ylabel("height (m)")


def _poses(rollout) -> np.ndarray:
    try:
        return rollout.extras["segment_poses"]
    except KeyError:
        raise ValueError("this rollout has no segment poses: draw2d draws 2D rollouts "
                         "(World2D.rollout / simulate2d)") from None


def _sample_index(rollout, index: int | None, step: int | None) -> int:
    if step is not None:
        return int(np.argmin(np.abs(rollout.step_index - step)))
    n = len(rollout.step_index)
    if not -n <= index < n:
        raise IndexError(f"sample {index} is out of range: the rollout has {n} samples")
    return index % n


def draw_pose(geometry: dict, poses, names, ax=None, feet_down=None, width: float = 1.0, title=None):
    """Draw one pose of the walker; returns the axes. Low-level: see ``draw_frame``."""
    if ax is None:
        import matplotlib.pyplot as plt
        _, ax = plt.subplots(figsize=(6, 3))
    poses = np.asarray(poses, dtype=float)
    x = float(poses[0, 0])
    scene = Scene(ax, geometry, names, ground=(x - 2 * width, x + 2 * width))
    scene.update(poses, feet_down)
    _style(ax, x, width)
    if title:
        ax.set_title(title)
    ax.figure.tight_layout()
    return ax


def draw_frame(rollout, index: int = -1, step: int | None = None, ax=None, width: float = 1.0):
    """One sample of a 2D rollout (the last by default, or the one nearest ``step``)."""
    poses = _poses(rollout)
    i = _sample_index(rollout, index, step)
    t = rollout.step_index[i] * rollout.dt
    return draw_pose(rollout.extras["geometry"], poses[i], rollout.extras["body_names"], ax=ax,
                     feet_down=rollout.foot_contacts[i], width=width,
                     title=f"{rollout.gait.name or 'gait'}: step {rollout.step_index[i]} ({t:.2f} s)")


def draw_walker(walker, morphology, ax=None, width: float = 1.0, title=None):
    """A live ``Walker2D`` as it is now (feet touching the ground outlined)."""
    from quadlib.worlds.walker2d import BODY_NAMES, body_geometry

    feet, _ = walker.touching()
    return draw_pose(body_geometry(morphology), walker.poses(), BODY_NAMES, ax=ax, feet_down=feet,
                     width=width, title=title)


# -- animations ------------------------------------------------------------------------------
def frame_stride(rollout, fps: float, speed: float = 1.0) -> int:
    """Samples between two GIF frames so that it plays at ``speed`` x real time."""
    seconds_per_sample = rollout.sample_every * rollout.dt
    return max(1, int(round(speed / (fps * seconds_per_sample))))


def frames(rollout, fps: float = 20.0, speed: float = 1.0, width: float = 1.0, size=(480, 200),
           start: int | None = None, stop: int | None = None) -> list:
    """RGB frames (H, W, 3) uint8 of a 2D rollout, the view following the torso.

    ``start`` and ``stop`` are simulation steps (default: the whole record).
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    poses = _poses(rollout)
    steps = rollout.step_index
    keep = np.ones(len(steps), dtype=bool)
    if start is not None:
        keep &= steps >= start
    if stop is not None:
        keep &= steps <= stop
    chosen = np.flatnonzero(keep)[::frame_stride(rollout, fps, speed)]
    if not len(chosen):
        raise ValueError(f"no samples between steps {start} and {stop}")
    dpi = 100
    fig = Figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_axis_off()
    xs = poses[chosen, 0, 0]
    xs = xs[np.isfinite(xs)] if np.isfinite(xs).any() else np.zeros(1)  # a run that blew up: keep the ground
    scene = Scene(ax, rollout.extras["geometry"], rollout.extras["body_names"],
                  ground=(float(xs.min()) - width, float(xs.max()) + width))
    label = ax.text(0.01, 0.95, "", transform=ax.transAxes, fontsize=8, va="top")
    aspect = size[1] / size[0]
    out = []
    for i in chosen:
        scene.update(poses[i], rollout.foot_contacts[i])
        x = float(poses[i, 0, 0]) if np.isfinite(poses[i, 0, 0]) else 0.0
        ax.set_xlim(x - width / 2, x + width / 2)
        ax.set_ylim(-0.05, -0.05 + width * aspect)
        label.set_text(f"{rollout.gait.name or 'gait'}  t = {steps[i] * rollout.dt:5.2f} s  x = {x:+.2f} m")
        canvas.draw()
        out.append(np.asarray(canvas.buffer_rgba())[:, :, :3].copy())
    return out


def rollout_gif_bytes(rollout, fps: float = 20.0, speed: float = 1.0, **frame_options) -> bytes:
    """An animated GIF of a 2D rollout (bytes), playing at ``speed`` x real time."""
    from quadlib.viz.render import gif_bytes as encode

    return encode(frames(rollout, fps=fps, speed=speed, **frame_options), fps=fps)


def save_rollout_gif(rollout, path, fps: float = 20.0, **options) -> Path:
    """Write the GIF of a 2D rollout to ``path``; returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(rollout_gif_bytes(rollout, fps=fps, **options))
    return path


def show_rollout_gif(rollout, fps: float = 20.0, **options):
    """An ``IPython.display.Image`` of the GIF, for the last line of a notebook cell."""
    from IPython.display import Image

    return Image(data=rollout_gif_bytes(rollout, fps=fps, **options), format="gif")


# -- stroboscope -------------------------------------------------------------------------------
def filmstrip(rollout, count: int = 8, start: int | None = None, stop: int | None = None,
              spread: float | None = None, ax=None):
    """Stroboscopic picture: ``count`` poses between steps ``start`` and ``stop``, faint to bold.

    With ``spread`` (m) each pose is shifted that far right of the one before,
    for gaits that barely move. Returns the axes.
    """
    if count < 1:
        raise ValueError(f"count must be >= 1, got {count}")
    poses, steps = _poses(rollout), rollout.step_index
    start = rollout.settle_steps if start is None else start
    stop = int(steps[-1]) if stop is None else stop
    wanted = np.linspace(start, stop, count)
    chosen = [int(np.argmin(np.abs(steps - s))) for s in wanted]
    if ax is None:
        import matplotlib.pyplot as plt
        _, ax = plt.subplots(figsize=(10, 2.8))
    geometry, names = rollout.extras["geometry"], rollout.extras["body_names"]
    shifted = []
    for k, i in enumerate(chosen):
        pose = poses[i].copy()
        if spread:
            pose[:, 0] += k * spread
        shifted.append(pose)
    xs = np.array([p[0, 0] for p in shifted])
    xs = xs[np.isfinite(xs)] if np.isfinite(xs).any() else np.zeros(1)
    lo, hi = float(xs.min()) - 0.3, float(xs.max()) + 0.3
    for k, (i, pose) in enumerate(zip(chosen, shifted)):
        alpha = 0.25 + 0.75 * (k + 1) / count
        scene = Scene(ax, geometry, names, alpha=alpha, ground=(lo, hi) if k == 0 else None)
        scene.update(pose, rollout.foot_contacts[i])
        if spread:
            ax.text(pose[0, 0], pose[0, 1] + 0.1, f"{steps[i] * rollout.dt:.2f} s", ha="center", fontsize=7)
    ax.set_xlim(lo, hi)
    ax.set_ylim(-0.05, 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, forward)" + (f"; poses shifted {spread} m apart" if spread else ""))
    ax.set_ylabel("height (m)")
    t0, t1 = start * rollout.dt, stop * rollout.dt
    ax.set_title(f"{rollout.gait.name or 'gait'}: {count} poses from {t0:.2f} s to {t1:.2f} s (faint to bold)")
    ax.figure.tight_layout()
    return ax



# -- footfalls -------------------------------------------------------------------------------
def contact_intervals(times, down) -> list[tuple[float, float]]:
    """(start, duration) of each run of True in ``down`` (bools sampled at ``times``, s)."""
    down = np.asarray(down, dtype=bool)
    times = np.asarray(times, dtype=float)
    if not len(times):
        return []
    dt = float(np.median(np.diff(times))) if len(times) > 1 else 0.0
    return [(times[a], times[b - 1] - times[a] + dt) for a, b in contact_runs(down)]


def plot_footfall_steps(rollout, start: int | None = None, stop: int | None = None, ax=None):
    """Which feet touch the ground when: one bar per leg (LH, LF, RH, RF), dark where the foot is down.

    ``start``/``stop`` in simulation steps (default: the control phase). Works for 2D and 3D rollouts.
    """
    if ax is None:
        import matplotlib.pyplot as plt
        _, ax = plt.subplots(figsize=(10, 2.4))
    steps = rollout.step_index
    keep = (steps >= (rollout.settle_steps if start is None else start)) & \
        (steps <= (steps[-1] if stop is None else stop))
    times = steps[keep] * rollout.dt
    for row, leg in enumerate(LEGS):
        color = LEFT_COLOR if leg.startswith("L") else RIGHT_COLOR
        ax.broken_barh(contact_intervals(times, rollout.foot_contacts[keep, row]), (row - 0.4, 0.8),
                       facecolors=color, edgecolor="none")
    ax.set_yticks(range(len(LEGS)), LEGS)
    ax.set_ylim(len(LEGS) - 0.5, -0.5)
    if len(times):
        ax.set_xlim(times[0], times[-1])
    ax.set_xlabel("time (s)")
    duty = duty_factors(rollout.foot_contacts[keep]) if keep.any() else np.zeros(len(LEGS))
    ax.set_title(f"{rollout.gait.name or 'gait'} ({rollout.world}): feet on the ground; share of time down "
                 + ", ".join(f"{leg} {d:.0%}" for leg, d in zip(LEGS, duty)), fontsize="medium")
    ax.figure.tight_layout()
    return ax
