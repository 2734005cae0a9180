"""Draw notebook 06's diagram, the pool's map: genomes -> workers -> fitnesses, in the genomes' order.

Run from the repository's root: ``python notebooks/figures/draw_nb06.py`` writes
``notebooks/figures/nb06-pool.svg`` (deterministic output).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch

OUT = Path(__file__).with_name("nb06-pool.svg")


def box(ax, x, y, w, h, text, color):
    ax.add_patch(FancyBboxPatch((x, y), w, h, boxstyle="round,pad=0.02", facecolor=color, edgecolor="black"))
    ax.text(x + w / 2, y + h / 2, text, ha="center", va="center", fontsize=9)


def arrow(ax, start, end, text=None, dy=0.03):
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=12, color="black"))
    if text:
        ax.text((start[0] + end[0]) / 2, (start[1] + end[1]) / 2 + dy, text, ha="center", fontsize=7.5)


def main() -> None:
    plt.rcParams["svg.hashsalt"] = "quadlib"
    fig, ax = plt.subplots(figsize=(9, 4.2))
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.axis("off")
    genomes = [f"genome {i}" for i in range(4)]
    for i, label in enumerate(genomes):
        box(ax, 0.02, 0.78 - 0.2 * i, 0.14, 0.12, label, "#dbe9f6")
    box(ax, 0.34, 0.6, 0.30, 0.26, "worker 1 (a spawned Python)\nbuilds its world once,\n"
                                   "then fitness_of(spec, genome)\nfor each genome it gets", "#fde2c8")
    box(ax, 0.34, 0.12, 0.30, 0.26, "worker 2 (a spawned Python)\nbuilds its world once,\n"
                                   "then fitness_of(spec, genome)\nfor each genome it gets", "#fde2c8")
    for i in range(4):
        target = (0.34, 0.73) if i % 2 == 0 else (0.34, 0.25)
        arrow(ax, (0.16, 0.84 - 0.2 * i), target, "pool.submit" if i == 0 else None)
    for i in range(4):
        box(ax, 0.82, 0.78 - 0.2 * i, 0.16, 0.12, f"fitness {i} (m)", "#d9f0d3")
        source = (0.64, 0.73) if i % 2 == 0 else (0.64, 0.25)
        arrow(ax, source, (0.82, 0.84 - 0.2 * i), "future.result()" if i == 0 else None)
    ax.text(0.49, 0.95, "one pool for the whole batch (ProcessPoolExecutor, spawn)", ha="center", fontsize=9,
            weight="bold")
    ax.text(0.9, 0.02, "read in the genomes' order,\nwhichever worker finished first", ha="center", fontsize=8)
    ax.text(0.09, 0.02, "rows of a (k, 26) array", ha="center", fontsize=8)
    fig.savefig(OUT, metadata={"Date": None}, bbox_inches="tight")


if __name__ == "__main__":
    main()
