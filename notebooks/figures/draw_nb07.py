"""Draw notebook 07's diagram, the comparison design: equal budgets, several seeds, a rank test.

Run from the repository's root: ``python notebooks/figures/draw_nb07.py`` writes
``notebooks/figures/nb07-comparison.svg`` (deterministic output).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch

OUT = Path(__file__).with_name("nb07-comparison.svg")


def box(ax, x, y, w, h, text, color, size=8.5):
    ax.add_patch(FancyBboxPatch((x, y), w, h, boxstyle="round,pad=0.015", facecolor=color, edgecolor="black"))
    ax.text(x + w / 2, y + h / 2, text, ha="center", va="center", fontsize=size)


def arrow(ax, start, end):
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=11, color="black"))


def main() -> None:
    plt.rcParams["svg.hashsalt"] = "quadlib"
    fig, ax = plt.subplots(figsize=(10, 4.4))
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.axis("off")
    methods = [("the paper's GA\n(30, then 28 per generation)", "#dbe9f6"),
               ("CMA-ES\n(13 per generation)", "#fde2c8"),
               ("random search\n(30 per batch)", "#e8e8e8")]
    for i, (label, color) in enumerate(methods):
        y = 0.72 - 0.3 * i
        box(ax, 0.0, y, 0.22, 0.18, label, color)
        for s in range(3):
            box(ax, 0.3 + 0.09 * s, y + 0.03, 0.08, 0.12, f"seed {s + 1}", color, 7.5)
        arrow(ax, (0.22, y + 0.09), (0.3, y + 0.09))
        arrow(ax, (0.57, y + 0.09), (0.63, 0.5))
    ax.text(0.43, 0.95, "run_budget: every run stops at the same number of simulations",
            ha="center", fontsize=9, weight="bold")
    ax.text(0.43, 0.02, "the same bounds (frequency 0.12), the same world and fitness", ha="center", fontsize=8)
    box(ax, 0.63, 0.38, 0.16, 0.24, "best fitness\nof each run\n(one number\nper seed)", "#d9f0d3")
    arrow(ax, (0.79, 0.5), (0.83, 0.5))
    box(ax, 0.83, 0.3, 0.16, 0.4, "median and range\nover seeds;\n\nMann-Whitney U\nfor two methods:\n"
                                  "pairs won,\nties count half", "#f6e0f0")
    fig.savefig(OUT, metadata={"Date": None}, bbox_inches="tight")


if __name__ == "__main__":
    main()
