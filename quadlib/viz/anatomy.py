"""The anatomy figure: the body's kinematic chain (``quadlib.body.kinematics``) drawn, side and rear views."""

from __future__ import annotations

import numpy as np

from quadlib.body.kinematics import leg_pose
from quadlib.body.morphology import CONVENTIONAL_BODY, PAPER_BODY, Morphology
from quadlib.gait import LEGS, GaitError


# -- drawing -------------------------------------------------------------------------------
LEFT_COLOUR, RIGHT_COLOUR = "tab:blue", "tab:red"  # left legs blue, right legs red (as the URDF's colours)
MASS_SCALE = 900.0  # marker area (points^2) per kg


def _stadium(p0, p1, radius, n: int = 24) -> np.ndarray:
    """Outline (2D) of a capsule with cylinder ends p0, p1 (2D points) seen side-on."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    d = p1 - p0
    base = np.arctan2(d[1], d[0]) if np.hypot(*d) > 0 else -np.pi / 2
    a1 = base + np.linspace(-np.pi / 2, np.pi / 2, n)
    a0 = base + np.linspace(np.pi / 2, 3 * np.pi / 2, n)
    cap1 = p1 + radius * np.stack([np.cos(a1), np.sin(a1)], 1)
    cap0 = p0 + radius * np.stack([np.cos(a0), np.sin(a0)], 1)
    return np.vstack([cap1, cap0, cap1[:1]])


def _plane(view: str):
    if view == "side":
        return (0, 2), "x (m, forward)"
    if view == "front":
        return (1, 2), "y (m, left)"
    raise GaitError(f"view is 'side' or 'front', got {view!r}")


def draw_body(morphology: Morphology = PAPER_BODY, view: str = "side", ax=None, hip_angle_deg: float = 0.0,
              knee_angle_deg: float = 0.0, sweep_deg: float = 25.0, legend: bool = True):
    """Draw the body from the side (x-z, seen from its left) or the front (y-z, seen from ahead).

    Marks the torso, the capsule outlines, the hip and knee axes (in a side view an
    axis along y is a point, drawn as a circled cross; in a front view a line) and
    the mass points (area proportional to mass). ``sweep_deg``: also draw, dotted,
    the arc a foot tip sweeps when the hip turns by +/- that angle. Returns the Axes.
    """
    import matplotlib.pyplot as plt

    (i, j), xlabel = _plane(view)
    m = morphology
    if ax is None:
        _, ax = plt.subplots(figsize=(5, 4))
    hip, knee = np.radians(hip_angle_deg), np.radians(knee_angle_deg)
    half = np.array([m.torso_length, m.torso_width, m.torso_height]) / 2
    ax.add_patch(plt.Rectangle((-half[i], -half[j]), 2 * half[i], 2 * half[j], facecolor="wheat",
                               edgecolor="peru", zorder=1, label="torso"))
    # draw the far side first: right legs in a side view from the left, hind legs in a front view
    order = ("RH", "RF", "LH", "LF") if view == "side" else ("LH", "RH", "LF", "RF")
    for leg in order:
        pose = leg_pose(m, leg, hip, knee)
        colour = LEFT_COLOUR if leg.startswith("L") else RIGHT_COLOUR
        for ends, radius, fill in ((pose.prox_ends, m.prox_radius, 0.35), (pose.dist_ends, m.dist_radius, 0.2)):
            outline = _stadium(ends[0][[i, j]], ends[1][[i, j]], radius)
            ax.fill(outline[:, 0], outline[:, 1], color=colour, alpha=fill, zorder=2)
            ax.plot(outline[:, 0], outline[:, 1], color=colour, linewidth=1, zorder=2)
        if sweep_deg:
            arc = np.radians(np.linspace(-sweep_deg, sweep_deg, 41))
            tips = np.array([leg_pose(m, leg, hip + a, knee).foot for a in arc])
            ax.plot(tips[:, i], tips[:, j], ":", color="dimgray", linewidth=1.2, zorder=2,
                    label=f"foot tip path, hip +/-{sweep_deg:g} deg" if leg == order[-1] else None)
    _draw_axes_and_masses(ax, m, view, hip, knee)
    ax.set_aspect("equal")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("z (m, up)")
    ax.set_title(f"{m.hip_mode} body, {view} view", fontsize="medium")
    ax.grid(alpha=0.25)
    ax.autoscale_view()
    if legend:
        ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize="small")
    return ax


def _draw_axes_and_masses(ax, m: Morphology, view: str, hip: float, knee: float):
    (i, j), _ = _plane(view)
    poses = [leg_pose(m, leg, hip, knee) for leg in LEGS]
    masses = [(np.zeros(3), m.torso_mass)] + [(pt, mass) for pose in poses for pt, mass in
                                             ((pose.prox_mass, m.prox_mass), (pose.dist_mass, m.dist_mass))]
    labelled = set()

    def once(label):
        if label in labelled:
            return None
        labelled.add(label)
        return label

    for pose in poses:
        y_leg = m.leg_xy(pose.leg)[1]
        for point, label, colour in ((pose.hip, "hip axis", "black"), (pose.knee, "knee axis", "darkgreen")):
            if view == "side":
                ax.plot(point[i], point[j], marker="$\\otimes$", markersize=13, color=colour, linestyle="none",
                        zorder=5, label=once(label))
            else:  # the axis runs along y: drawn as a line across the leg, at the axis' height
                ax.plot([y_leg - 2 * m.prox_radius, y_leg + 2 * m.prox_radius], [point[2], point[2]], "-.",
                        color=colour, linewidth=2, zorder=5, label=once(label))
    groups = {}
    for point, mass in masses:
        groups.setdefault((round(point[i], 6), round(point[j], 6)), []).append(mass)
    for (u, v), group in groups.items():
        ax.scatter([u], [v], s=MASS_SCALE * sum(group), facecolors="none", edgecolors="black", linewidths=1.5,
                   zorder=6, label=once("mass point (area ~ kg)"))
        ax.annotate(_mass_label(group), (u, v), textcoords="offset points", xytext=(7, -11), fontsize="x-small",
                    zorder=7)


def _mass_label(group) -> str:
    """'0.3 + 4 x 0.2 = 1.1 kg': the masses that share one point of a view."""
    counts = {}
    for mass in group:
        counts[mass] = counts.get(mass, 0) + 1
    parts = [f"{n} x {mass:g}" if n > 1 else f"{mass:g}" for mass, n in counts.items()]
    text = " + ".join(parts)
    return f"{text} = {sum(group):.2g} kg" if len(group) > 1 else f"{text} kg"


def plot_anatomy(bodies=(PAPER_BODY, CONVENTIONAL_BODY), sweep_deg: float = 25.0):
    """Side and front views of each body, one row per body (paper above conventional). Returns the Figure."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(bodies), 2, figsize=(12, 3.6 * len(bodies)), layout="constrained",
                             squeeze=False)
    for k, body in enumerate(bodies):
        draw_body(body, "side", ax=axes[k, 0], sweep_deg=sweep_deg, legend=False)
        draw_body(body, "front", ax=axes[k, 1], sweep_deg=0, legend=False)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    more = dict(zip(*axes[0, 1].get_legend_handles_labels()[::-1]))
    for label, handle in more.items():
        if label not in labels:
            handles.append(handle)
            labels.append(label)
    fig.legend(handles, labels, loc="outside right upper", fontsize="small")
    return fig


def settled_still(morphology: Morphology = PAPER_BODY, camera=None) -> np.ndarray:
    """A TinyRenderer picture (H, W, 3) of the body after its 200-step drop, before any command."""
    from quadlib.worlds.camera import Camera
    from quadlib.worlds.world3d import SETTLE_STEPS, simulate

    camera = camera or Camera(width=400, height=300, distance=0.8, yaw=35.0, pitch=-20.0)
    rollout = simulate("boogie", steps=SETTLE_STEPS, morphology=morphology, frame_every=1, camera=camera)
    return rollout.frames[0]


def draw_joint_angles(hip_deg: float = 0.0, knee_deg: float = 0.0, bodies=(PAPER_BODY, CONVENTIONAL_BODY)):
    """Side views of ``bodies`` with every hip at ``hip_deg`` and every knee at ``knee_deg`` (deg, pybullet's sign).

    The slider of notebook 04: each title gives the LF and LH foot tips' heights (m, torso frame), so
    the reader sees one hip turn lift one foot and lower the other on the paper's body. Fixed axes,
    so the picture does not jump as the angles change. Returns the Figure.
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(bodies), figsize=(5 * len(bodies), 3.3), layout="constrained", squeeze=False)
    hip, knee = np.radians(hip_deg), np.radians(knee_deg)
    for ax, body in zip(axes[0], bodies):
        draw_body(body, "side", ax=ax, hip_angle_deg=hip_deg, knee_angle_deg=knee_deg, sweep_deg=0, legend=False)
        z = {leg: leg_pose(body, leg, hip, knee).foot[2] for leg in ("LF", "LH")}
        ax.set_title(f"{body.hip_mode}: LF foot z = {z['LF']:+.3f} m, LH foot z = {z['LH']:+.3f} m",
                     fontsize="medium")
        reach = body.torso_length / 2 + body.prox_height + body.dist_height + 0.02
        ax.set_xlim(-reach, reach)
        ax.set_ylim(-body.prox_height - body.dist_height - 0.1, body.torso_height / 2 + 0.08)
    return fig
