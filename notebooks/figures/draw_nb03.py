"""Draw notebook 03's diagram: one generation of the paper's GA as a flow.

Run from the repository root: python notebooks/figures/draw_nb03.py (writes notebooks/figures/nb03-generation.svg).
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyBboxPatch  # noqa: E402

plt.rcParams["svg.hashsalt"] = "quadlib"
OUT = Path(__file__).resolve().parent / "nb03-generation.svg"
W, H = 2.6, 0.9  # box size, axes units

# name: (x, y, text, colour); x, y the box centre
BOXES = {
    "population": (1.3, 3.0, "population: 30 genomes,\nsorted best first", "#dddddd"),
    "pairs": (4.1, 3.0, "9 pairs by roulette\nweight = fitness − min", "#fdd0a2"),
    "cross": (6.9, 3.0, "two-cut crossover\n2 children a pair: 18", "#fdd0a2"),
    "mutate": (9.7, 3.0, "point mutation\neach child: 1 %", "#fdd0a2"),
    "next": (12.6, 3.0, "next population: 30\n2 + 18 + 10", "#dddddd"),
    "elites": (6.9, 5.0, "2 elites: the best 2\ncopied, fitness kept", "#c6dbef"),
    "immigrants": (6.9, 1.0, "10 immigrants\nrandom in the bounds", "#c7e9c0"),
}
# (from box, its side, to box, its side): sides are "l", "r", "t", "b"
ARROWS = [("population", "r", "pairs", "l"), ("pairs", "r", "cross", "l"), ("cross", "r", "mutate", "l"),
          ("mutate", "r", "next", "l"), ("population", "t", "elites", "l"), ("population", "b", "immigrants", "l"),
          ("elites", "r", "next", "t"), ("immigrants", "r", "next", "b")]


def anchor(name: str, side: str) -> tuple[float, float]:
    x, y, *_ = BOXES[name]
    dx, dy = {"l": (-W / 2, 0), "r": (W / 2, 0), "t": (0, H / 2), "b": (0, -H / 2)}[side]
    return x + dx, y + dy


def main(out=OUT) -> None:
    fig, ax = plt.subplots(figsize=(11, 4.2))
    ax.set(xlim=(-0.5, 14.7), ylim=(-0.8, 6.0))
    ax.axis("off")
    for x, y, text, colour in BOXES.values():
        ax.add_patch(FancyBboxPatch((x - W / 2, y - H / 2), W, H, boxstyle="round,pad=0.05", facecolor=colour,
                                    edgecolor="black", linewidth=1))
        ax.text(x, y, text, ha="center", va="center", fontsize=8.5)
    for a, side_a, b, side_b in ARROWS:
        ax.annotate("", xy=anchor(b, side_b), xytext=anchor(a, side_a),
                    arrowprops=dict(arrowstyle="-|>", color="black", shrinkA=2, shrinkB=4, linewidth=1))
    # the loop: the next population is simulated and sorted, and becomes the population
    (xn, yn), (xp, yp) = anchor("next", "r"), anchor("population", "l")
    ax.plot([xn + 0.1, 14.4, 14.4, -0.3, -0.3], [yn, yn, -0.45, -0.45, yp], color="tab:red", linewidth=1.2)
    ax.annotate("", xy=(xp - 0.05, yp), xytext=(-0.3, yp),
                arrowprops=dict(arrowstyle="-|>", color="tab:red", shrinkA=0, shrinkB=0, linewidth=1.2))
    ax.text(7.0, -0.35, "simulate the 28 new genomes, sort best first: the next generation", color="tab:red",
            fontsize=8.5, ha="center", va="bottom")
    ax.text(7.0, 5.75, "one generator, drawn in this order: all 9 pairs; then per pair its two cuts and its children's "
            "mutations; then the 10 immigrants", fontsize=8, ha="center", style="italic")
    fig.savefig(out, bbox_inches="tight", metadata={"Date": None} if str(out).endswith(".svg") else None)
    plt.close(fig)


if __name__ == "__main__":
    main(*sys.argv[1:])
