"""Plots of a gait's sinusoids: joint-angle curves and a phase "clock" of the legs.

These draw what a gait *commands* (``Gait.targets``), not what a body does; the
trajectory plots of a run are in ``quadlib.viz.render``. Angles are shown in degrees,
the unit of the paper's genes; time in simulation steps since control started
(the paper's ``t = i - 200``), 240 steps per second.

Every function takes a ``Gait`` or the name of a shipped gait, draws into the
``ax`` it is given (or a new figure) and returns it, so notebooks can lay plots
out as they like.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

from quadlib.gait import JOINT_NAMES, LEGS, GaitError, as_gait, hz

SEGMENTS = ("prox", "dist")  # the hip joint (torso-proximal) and the knee joint (proximal-distal)
SEGMENT_NAMES = {"prox": "hips", "dist": "knees"}
SEGMENT_LABELS = {"prox": "hips (proximal joints)", "dist": "knees (distal joints)"}
# One colour per leg, the same in every plot (matplotlib's default cycle, in leg order).
LEG_COLORS = dict(zip(LEGS, ("tab:blue", "tab:orange", "tab:green", "tab:red")))

# The leg pairs whose timing names a gait: a pace moves the lateral pairs together,
# a trot the diagonal pairs, a bound the left-right pairs (front together, hind together).
LEG_PAIRS = {
    "lateral": (("LH", "LF"), ("RH", "RF")),
    "diagonal": (("LH", "RF"), ("LF", "RH")),
    "left-right": (("LH", "RH"), ("LF", "RF")),
}


def gait_title(gait) -> str:
    """``'Speed Boat'`` from the gait's name, ``'gait'`` when it has none."""
    name = as_gait(gait).name
    return name.replace("_", " ").title() if name else "gait"


def period_steps(frequency: float) -> float:
    """Steps in one cycle of a sinusoid at ``frequency`` rad/step: 2 pi / frequency."""
    if frequency <= 0:
        raise GaitError(f"frequency must be positive to have a period, got {frequency} rad/step")
    return 2 * math.pi / frequency


def segment_joints(segment: str) -> list[str]:
    """The four joints of one segment in leg order, e.g. ``['LH-prox', 'LF-prox', ...]``."""
    if segment not in SEGMENTS:
        raise GaitError(f"segment is 'prox' (hips) or 'dist' (knees), got {segment!r}")
    return [f"{leg}-{segment}" for leg in LEGS]


def plot_joint_targets(gait, joints=None, cycles: float = 2.0, ax=None, legend: bool = True,
                       n_points: int = 400):
    """Target angle (deg) of each joint against time, over ``cycles`` periods.

    ``joints``: joint names (default all 8), or ``"prox"`` / ``"dist"`` for the four
    hips / knees. Colour is the leg; hips are solid lines, knees dashed. The x axis
    counts simulation steps since control started. Returns the Axes.
    """
    gait = as_gait(gait)
    title = f"{gait_title(gait)}: {gait.frequency:.3g} rad/step = {hz(gait.frequency):.3g} Hz"
    if isinstance(joints, str):
        title += f", {SEGMENT_LABELS.get(joints, joints)}"
        joints = segment_joints(joints)
    joints = list(JOINT_NAMES if joints is None else joints)
    for name in joints:
        gait.joint(name)  # names an unknown joint
    t = np.linspace(0.0, cycles * period_steps(gait.frequency), n_points)
    angles = np.degrees(gait.targets(t))
    if ax is None:
        _, ax = plt.subplots(figsize=(7, 3))
    for name in joints:
        leg, segment = name.split("-")
        j = JOINT_NAMES.index(name)
        ax.plot(t, angles[:, j], color=LEG_COLORS[leg], linestyle="-" if segment == "prox" else "--",
                label=name)
    ax.set_xlabel("steps since control started (240 steps = 1 s)")
    ax.set_ylabel("target angle (deg)")
    ax.set_title(title, fontsize="medium")
    if legend:
        ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize="small")
    ax.grid(alpha=0.3)
    return ax


def clock_axes(ax=None, caller: str = "a clock plot"):
    """A polar Axes set up as a clock (0 at the top, clockwise); a new one if ``ax`` is None."""
    if ax is None:
        _, ax = plt.subplots(figsize=(3.2, 3.2), subplot_kw={"projection": "polar"})
    elif ax.name != "polar":
        raise ValueError(f"{caller} needs a polar Axes: plt.subplots(subplot_kw={{'projection': 'polar'}})")
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)
    return ax


def plot_phase_clock(gait, segment: str = "prox", ax=None):
    """A polar "clock" of one joint per leg: angle = the joint's phase, length = its amplitude.

    Phase 0 is at 12 o'clock and grows clockwise; the radius is ``max_angle`` in
    degrees, so a joint that hardly moves draws a short hand and its phase
    matters little. Legs whose hands point the same way swing together; opposite
    hands are half a cycle apart. ``ax`` must be polar. Returns the Axes.
    """
    gait = as_gait(gait)
    joints = dict(zip(LEGS, (gait.joint(name) for name in segment_joints(segment))))
    ax = clock_axes(ax, "plot_phase_clock")
    hands = {}  # (phase, amplitude) -> legs: legs whose hands coincide share one label
    for leg, joint in joints.items():
        # a negative amplitude is the same sinusoid half a cycle on
        phase = joint.phase + (180.0 if joint.max_angle < 0 else 0.0)
        amplitude = abs(joint.max_angle)
        theta = math.radians(phase)
        ax.plot([theta, theta], [0.0, amplitude], color=LEG_COLORS[leg], linewidth=2.5, marker="o",
                markevery=[1], label=f"{leg} {phase:.0f} deg")
        hands.setdefault((round(phase % 360, 1), round(amplitude, 1)), []).append(leg)
    for (phase, amplitude), legs in hands.items():
        ax.annotate(" ".join(legs), (math.radians(phase), amplitude), textcoords="offset points",
                    xytext=(4, 4), color=LEG_COLORS[legs[-1]], fontweight="bold")
    r_max = max(amplitude for _, amplitude in hands)
    ax.set_rlim(0, 1.2 * r_max if r_max > 0 else 1.0)
    ax.set_title(f"{gait_title(gait)}, {SEGMENT_NAMES[segment]}:\nphase (deg) and amplitude",
                 fontsize="medium")
    ax.tick_params(labelsize="small")
    return ax


def plot_gait(gait, cycles: float = 2.0):
    """A gait at a glance: hip and knee curves (left), their phase clocks (right). Returns the Figure."""
    gait = as_gait(gait)
    fig = plt.figure(figsize=(10, 5.6), layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=(2.6, 1))
    for row, segment in enumerate(SEGMENTS):
        plot_joint_targets(gait, joints=segment, cycles=cycles, ax=fig.add_subplot(grid[row, 0]))
        plot_phase_clock(gait, segment=segment, ax=fig.add_subplot(grid[row, 1], projection="polar"))
    return fig


def phase_differences(gait, segment: str = "prox") -> dict[str, float]:
    """Phase of the second leg minus the first, for each pair in ``LEG_PAIRS`` (deg).

    Wrapped to [-180, 180): near 0 the two legs swing together, near +/-180 they
    swing in opposition. Keys are like ``'LH-RF'``. The amplitudes are not looked
    at: read a phase only for a joint that moves.
    """
    gait = as_gait(gait)
    phases = {leg: gait.joint(name).phase for leg, name in zip(LEGS, segment_joints(segment))}
    return {f"{a}-{b}": float((phases[b] - phases[a] + 180.0) % 360.0 - 180.0)
            for pairs in LEG_PAIRS.values() for a, b in pairs}


def phase_report(gait) -> str:
    """A text table of ``phase_differences`` for hips and knees, with each joint's amplitude."""
    gait = as_gait(gait)
    diffs = {segment: phase_differences(gait, segment) for segment in SEGMENTS}
    lines = [f"{gait_title(gait)}: phase of the second leg minus the first (deg, -180..180;"
             " 0 = together, +/-180 = opposite)",
             f"{'':22}{'hips':>6}{'knees':>7}"]
    for kind, pairs in LEG_PAIRS.items():
        for i, (a, b) in enumerate(pairs):
            key = f"{a}-{b}"
            lines.append(f"{kind if i == 0 else '':12}{key:10}{diffs['prox'][key]:6.0f}{diffs['dist'][key]:7.0f}")
    for segment in SEGMENTS:
        amplitudes = "  ".join(f"{leg} {gait.joint(f'{leg}-{segment}').max_angle:4.1f}" for leg in LEGS)
        lines.append(f"amplitude of the {SEGMENT_NAMES[segment]:5} (deg): {amplitudes}")
    return "\n".join(lines)
