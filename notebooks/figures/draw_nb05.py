"""Draw notebook 05's diagram: how to read a footfall diagram (its legend, on a schematic trot).

Run from the repository root: ``python notebooks/figures/draw_nb05.py``. Writes
``notebooks/figures/nb05-footfall-legend.svg``. The pattern is made up (a trot with duty factor
0.6), not a measured run.
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

OUT = Path("notebooks/figures/nb05-footfall-legend.svg")
LEGS = ("LH", "LF", "RH", "RF")
TOUCHDOWN = {"LH": 0.0, "LF": 0.5, "RH": 0.5, "RF": 0.0}  # cycles: a trot, diagonals together
DUTY = 0.6


def main():
    plt.rcParams["svg.hashsalt"] = "quadlib"
    fig, ax = plt.subplots(figsize=(9, 3.6))
    for row, leg in enumerate(LEGS):
        y = len(LEGS) - 1 - row
        for cycle in range(-1, 3):
            start = cycle + TOUCHDOWN[leg]
            ax.broken_barh([(start, DUTY)], (y - 0.35, 0.7), facecolors="black")
        ax.text(-0.06, y, leg, ha="right", va="center", fontsize=10)
    ax.set_xlim(0, 2.0)
    ax.set_ylim(-0.9, 4.6)
    ax.set_yticks([])
    ax.set_xlabel("time (cycles of the gait; one cycle = 2π / frequency steps)")
    for side in ("left", "right", "top"):
        ax.spines[side].set_visible(False)
    # stance and swing, on the LH row
    y = 3
    ax.annotate("", (DUTY, y + 0.5), (0.0, y + 0.5), arrowprops=dict(arrowstyle="<->"))
    ax.text(DUTY / 2, y + 0.62, "stance: foot on the ground (dark)", ha="center", va="bottom", fontsize=9)
    ax.annotate("", (1.0, y + 0.5), (DUTY, y + 0.5), arrowprops=dict(arrowstyle="<->", color="gray"))
    ax.text((1 + DUTY) / 2 + 0.12, y + 0.62, "swing: in the air", ha="center", va="bottom", fontsize=9,
            color="gray")
    ax.annotate("", (1.0, -0.6), (0.0, -0.6), arrowprops=dict(arrowstyle="<->"))
    ax.text(0.5, -0.55, "one cycle", ha="center", va="bottom", fontsize=9)
    ax.text(2.04, 3, f"duty factor = stance / cycle = {DUTY:g}", va="center", fontsize=9)
    ax.text(2.04, 2, "LF lands half a cycle after LH:\nphase difference 180°", va="center", fontsize=9)
    ax.text(2.04, 0, "RF lands with LH:\nthe diagonal pair, 0°", va="center", fontsize=9)
    ax.axvline(1.0, color="tab:red", linewidth=0.8, linestyle=":")
    ax.axvline(1.5, color="tab:red", linewidth=0.8, linestyle=":")
    fig.savefig(OUT, format="svg", metadata={"Date": None}, bbox_inches="tight")


if __name__ == "__main__":
    main()
