"""Draw notebook 01's diagram: one joint's sinusoid with its offset, amplitude, phase and period labelled.

Run from the repository root: ``python notebooks/figures/draw_nb01.py`` (deterministic SVG output).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

plt.rcParams["svg.hashsalt"] = "quadlib"
HERE = Path(__file__).parent

OFFSET, AMPLITUDE, PHASE, FREQUENCY = 10.0, 20.0, 60.0, 0.06  # deg, deg, deg, rad/step


def draw_sinusoid(path: Path) -> None:
    """offset + max_angle * sin(frequency * t + phase) over two cycles, each parameter marked."""
    period = 2 * np.pi / FREQUENCY  # steps
    t = np.linspace(-10, 2.1 * period, 600)
    target = OFFSET + AMPLITUDE * np.sin(FREQUENCY * t + np.radians(PHASE))
    plain = OFFSET + AMPLITUDE * np.sin(FREQUENCY * t)
    fig, ax = plt.subplots(figsize=(8, 3.6), layout="constrained")
    ax.plot(t, plain, color="grey", linestyle="--", linewidth=1, label="phase 0")
    ax.plot(t, target, color="tab:orange", linewidth=2, label="phase 60°")
    ax.axhline(OFFSET, color="black", linestyle=":", linewidth=1)
    ax.axhline(0, color="black", linewidth=0.5)
    ax.axvline(0, color="black", linewidth=0.5)
    ax.text(2 * period + 2, OFFSET + 1.5, "offset", ha="right")
    first_peak = (np.pi / 2 - np.radians(PHASE)) / FREQUENCY
    plain_peak = (np.pi / 2) / FREQUENCY
    ax.annotate("", xy=(first_peak, OFFSET + AMPLITUDE), xytext=(first_peak, OFFSET),
                arrowprops=dict(arrowstyle="<->", color="tab:blue"))
    ax.text(first_peak + 2, OFFSET + AMPLITUDE / 2, "max_angle", color="tab:blue")
    ax.annotate("", xy=(first_peak, OFFSET + AMPLITUDE + 4), xytext=(plain_peak, OFFSET + AMPLITUDE + 4),
                arrowprops=dict(arrowstyle="<->", color="tab:red"))
    ax.text((first_peak + plain_peak) / 2, OFFSET + AMPLITUDE + 6, "shift: phase / frequency steps\n(a larger phase peaks earlier)",
            color="tab:red", ha="center")
    ax.annotate("", xy=(first_peak + period, OFFSET - AMPLITUDE - 4), xytext=(first_peak, OFFSET - AMPLITUDE - 4),
                arrowprops=dict(arrowstyle="<->", color="tab:green"))
    ax.text(first_peak + period / 2, OFFSET - AMPLITUDE - 9, "one cycle: 2π / frequency steps", color="tab:green",
            ha="center")
    ax.set(xlabel="t (simulation steps since control started)", ylabel="target (deg)", ylim=(-22, 45),
           title="target = offset + max_angle · sin(frequency · t + phase)")
    ax.legend(loc="upper right", fontsize="small")
    fig.savefig(path, metadata={"Date": None})
    plt.close(fig)


if __name__ == "__main__":
    draw_sinusoid(HERE / "nb01-sinusoid.svg")
