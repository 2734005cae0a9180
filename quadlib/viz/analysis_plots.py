"""Pictures of a gait analysis: the footfall diagram, the legs' phase clock and the coupling table.

Every function draws into the ``ax`` it is given (or a new figure) and returns it.
Colours per leg match ``quadlib.viz.gait_plots`` (LH blue, LF orange, RH green, RF red).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

from quadlib.analysis.phases import PATTERNS, PHASE_TOLERANCE_DEG, Coupling, classify, wrap_deg
from quadlib.analysis.footfalls import contact_runs, duty_factors
from quadlib.analysis.sampling import TRANSIENT_STEPS, warn_sampling
from quadlib.gait import LEGS, GaitError
from quadlib.viz.gait_plots import clock_axes

LEG_COLORS = dict(zip(LEGS, ("tab:blue", "tab:orange", "tab:green", "tab:red")))  # as quadlib.viz.gait_plots
MATCH_COLOUR, MISMATCH_COLOUR = "#c7e9c0", "#fcbba1"


def _title(rollout) -> str:
    name = rollout.gait.name
    return name.replace("_", " ").title() if name else "gait"


def plot_footfalls(rollout, cycles: float = 4.0, start_s: float | None = None, ax=None):
    """Hildebrand's footfall diagram: one row per foot (LH, LF, RH, RF), dark while it touches the ground.

    Shows ``cycles`` commanded cycles from ``start_s`` seconds after control started
    (default: after the 1 s transient the analysis skips). Thin vertical lines mark
    the commanded cycles; each row is labelled with its duty factor over the window.
    """
    frequency = rollout.gait.frequency
    if frequency > 0:
        warn_sampling(rollout, frequency, what="a footfall diagram")
    period_s = 2 * math.pi / frequency * rollout.dt if frequency > 0 else 1.0
    start_s = TRANSIENT_STEPS * rollout.dt if start_s is None else float(start_s)
    since = rollout.time - rollout.settle_steps * rollout.dt
    mask = (since >= start_s) & (since <= start_s + cycles * period_s)
    if mask.sum() < 2:
        raise GaitError(f"no samples between {start_s:g} s and {start_s + cycles * period_s:g} s of control")
    t, contacts = since[mask], rollout.foot_contacts[mask]
    spacing = rollout.sample_every * rollout.dt
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 2.4))
    duty = duty_factors(contacts)
    for row, leg in enumerate(LEGS):
        y = len(LEGS) - 1 - row
        bars = [(t[a], (b - a) * spacing) for a, b in contact_runs(contacts[:, row])]
        ax.broken_barh(bars, (y - 0.35, 0.7), facecolors=LEG_COLORS[leg], edgecolor="none")
    for k in range(int(math.floor(cycles)) + 1):
        ax.axvline(start_s + k * period_s, color="grey", linewidth=0.6, alpha=0.6)
    ax.set_yticks(range(len(LEGS)))
    ax.set_yticklabels([f"{leg}  {d:.2f}" for leg, d in zip(LEGS[::-1], duty[::-1])])
    ax.set_ylim(-0.6, len(LEGS) - 0.4)
    ax.set_xlim(start_s, start_s + cycles * period_s)
    ax.set_xlabel("time since control started (s); grey lines: commanded cycles")
    ax.set_ylabel("foot, duty factor")
    ax.set_title(f"{_title(rollout)}: footfalls (dark = on the ground)", fontsize="medium")
    return ax


def _deg(value: float) -> str:
    """Whole degrees, with no "-0" for a value that rounds to zero."""
    return f"{round(float(value)) + 0:.0f}"


def plot_leg_clock(cp: Coupling, ax=None, title: str | None = None):
    """Polar clock of the measured rhythm: one hand per leg, angle = phase relative to LH, length = amplitude.

    Like ``quadlib.viz.gait_plots.plot_phase_clock`` (0 at the top, clockwise) but for what
    the legs did, not what they were told. ``ax`` must be polar.
    """
    ax = clock_axes(ax, "plot_leg_clock")
    scale, unit = (1000.0, "mm") if cp.unit == "m" else (1.0, "" if cp.unit == "1" else cp.unit)
    relative = cp.relative_phases("LH")
    for leg in LEGS:
        theta = math.radians(relative[leg])
        amplitude = cp.legs[leg].amplitude * scale
        ax.plot([theta, theta], [0, amplitude], color=LEG_COLORS[leg], linewidth=2.5, marker="o", markevery=[1],
                label=f"{leg} {_deg(relative[leg])} deg")
    ax.set_rlim(0, 1.15 * max(cp.legs[leg].amplitude * scale for leg in LEGS) or 1.0)
    ax.tick_params(labelsize="x-small")
    ax.legend(loc="upper left", bbox_to_anchor=(1.05, 1.0), fontsize="x-small")
    ax.set_title(title or f"{cp.signal} rhythm: phase vs LH,\namplitude ({unit})", fontsize="small")
    return ax


def plot_coupling_table(cp: Coupling, ax=None, title: str | None = None):
    """The coupling table as a figure: each pair's measured phase difference and coherence, and what each
    textbook pattern expects there (green when the measurement is within the tolerance, red when not)."""
    if ax is None:
        _, ax = plt.subplots(figsize=(7.5, 2.6))
    ax.axis("off")
    columns = ["pair", "kind", "diff (deg)", "coherence"] + list(PATTERNS)
    cells, colours = [], []
    for pc in cp.pairs:
        row = [pc.label, pc.kind, _deg(pc.phase_diff_deg), f"{pc.coherence:.2f}"]
        shade = ["white"] * 4
        for name, expected in PATTERNS.items():
            ok = abs(wrap_deg(pc.phase_diff_deg - expected[pc.kind])) <= PHASE_TOLERANCE_DEG
            row.append(_deg(expected[pc.kind]))
            shade.append(MATCH_COLOUR if ok else MISMATCH_COLOUR)
        cells.append(row)
        colours.append(shade)
    table = ax.table(cellText=cells, cellColours=colours, colLabels=columns, loc="center", cellLoc="center")
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    table.scale(1.0, 1.3)
    verdict = classify(cp)
    ax.set_title(title or f"{cp.signal} coupling: classified '{verdict.name}' (tolerance {PHASE_TOLERANCE_DEG:g} deg)",
                 fontsize="small")
    return ax


def plot_coupling(cp: Coupling, gait_title: str = "gait"):
    """Phase clock and coupling table side by side, titled with the classifier's name. Returns the Figure."""
    fig = plt.figure(figsize=(11, 2.9), layout="constrained")
    grid = fig.add_gridspec(1, 2, width_ratios=(1, 2.8))
    plot_leg_clock(cp, ax=fig.add_subplot(grid[0], projection="polar"))
    plot_coupling_table(cp, ax=fig.add_subplot(grid[1]))
    verdict = classify(cp)
    fig.suptitle(f"{gait_title}: the classifier says '{verdict.name}'", fontsize="medium")
    return fig


def plot_distance_spread(distances, reference: float | None = None, ax=None, label: str = "perturbed runs",
                         title: str | None = None):
    """Histogram of final distances (m) from perturbed runs, with the unperturbed one marked."""
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 3))
    distances = np.asarray(distances, dtype=float)
    ax.hist(distances, bins=max(5, min(30, len(distances) // 2)), color="tab:blue", alpha=0.7, label=label)
    if reference is not None:
        ax.axvline(reference, color="black", linestyle="--", label=f"unperturbed {reference:.2f} m")
    ax.set_xlabel("net distance travelled (m)")
    ax.set_ylabel("runs")
    ax.legend(fontsize="small")
    if title:
        ax.set_title(title, fontsize="medium")
    return ax
