"""Draw notebook 04's diagram: the paper's URDF tree, one leg opened up, with its three quirks.

Run from the repository root: ``python notebooks/figures/draw_nb04.py``. Writes
``notebooks/figures/nb04-urdf-tree.svg``; the numbers are the paper's body (``PAPER_BODY``).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from quadlib.body.morphology import PAPER_BODY, URDF_LINKS  # noqa: E402

OUT = Path("notebooks/figures/nb04-urdf-tree.svg")
LINK, JOINT, QUIRK = "#fdf1d8", "#dbe9f6", "#b2182b"


def box(ax, x, y, text, colour, width=2.9, height=0.9):
    ax.add_patch(plt.Rectangle((x - width / 2, y - height / 2), width, height, facecolor=colour,
                               edgecolor="black", linewidth=0.8))
    ax.text(x, y, text, ha="center", va="center", fontsize=8.5)


def arrow(ax, x0, y0, x1, y1):
    ax.annotate("", (x1, y1), (x0, y0), arrowprops=dict(arrowstyle="->", linewidth=0.8))


def quirk(ax, x, y, text):
    ax.text(x, y, text, ha="left", va="center", fontsize=8.5, color=QUIRK)


def main():
    plt.rcParams["svg.hashsalt"] = "quadlib"
    b = PAPER_BODY
    x, y = b.leg_xy("RF")
    corner = f"({x:g}, {y:g}, {b.prox_center_z:.3f})"
    fig, ax = plt.subplots(figsize=(9.5, 6.2))
    ax.set_xlim(0, 21.5)
    ax.set_ylim(-0.2, 11.6)
    ax.axis("off")
    box(ax, 3.6, 10.8, "link torso\n(the root: no joint)", LINK)
    # the opened leg: RF, the file's first
    rows = [("joint RF-hip  (j = 0)\ncontinuous, axis 0 1 0\norigin 0 0 0", JOINT, 9.0),
            ("link RF-prox\ncapsule 0.05 + 2 x 0.02 m\ncollision origin " + corner, LINK, 7.0),
            ("joint RF-knee  (j = 1)\ncontinuous, axis 0 1 0\norigin " + corner, JOINT, 5.0),
            ("link RF-dist\ncapsule 0.02 + 2 x 0.02 m\ncollision origin (0, 0, "
             f"{b.dist_center_offset:g})", LINK, 3.0)]
    previous = 10.8
    for text, colour, row in rows:
        box(ax, 3.6, row, text, colour, width=6.4, height=1.35)
        arrow(ax, 3.6, previous - (0.45 if previous == 10.8 else 0.68), 3.6, row + 0.68)
        previous = row
    quirk(ax, 7.0, 9.0, "quirk 1: the hip axis runs through\nthe torso's centre, not the leg's top")
    quirk(ax, 7.0, 7.0, f"quirk 3: no <origin> in <inertial>: its {b.prox_mass:g} kg\n"
                        "sit at the link frame, the torso's centre")
    quirk(ax, 7.0, 5.0, "quirk 2: the knee axis runs through the\nmiddle of the upper capsule, not its end")
    quirk(ax, 7.0, 3.0, f"quirk 3 again: its {b.dist_mass:g} kg sit at the knee point")
    # the other three legs, closed
    legs = [name.split("-")[0] for name in URDF_LINKS[::2]]
    for n, leg in enumerate(legs[1:], start=1):
        cx = 15.0 + 2.4 * (n - 1)
        box(ax, cx, 9.0, f"{leg} leg\nj = {2 * n}, {2 * n + 1}", JOINT, width=2.0, height=1.0)
        arrow(ax, 3.6 + 1.45, 10.8, cx, 9.5)
    ax.text(14.0, 7.9, "the file's order: RF, LF, RH, LH\n(the original's FR, FL, HR, HL);\n"
                             "the genes' order: LH, LF, RH, RF", ha="left", va="top", fontsize=8.5)
    ax.text(0.9, 1.3, "every link also carries the torso's <contact> block (friction, inertia scaling);\n"
                      "an arrow goes from a parent to its child: a joint's <origin> is in its parent's frame",
            ha="left", va="top", fontsize=8.5)
    fig.savefig(OUT, format="svg", metadata={"Date": None}, bbox_inches="tight")


if __name__ == "__main__":
    main()
