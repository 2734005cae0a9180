"""Draw notebook 02's diagrams: the leg's bodies, pivots and motors on the test bench, and one pymunk step.

Run from the repository root: ``python notebooks/figures/draw_nb02.py`` (deterministic SVG output).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches
import matplotlib.pyplot as plt

plt.rcParams["svg.hashsalt"] = "quadlib"
HERE = Path(__file__).parent

HIP, THIGH, SHIN, RADIUS = (0.0, 0.4), 0.1, 0.1, 0.02  # m: the bench's hip and build_leg's defaults


def _capsule(ax, top, length, colour):
    x, y = top
    ax.add_patch(patches.FancyBboxPatch((x - RADIUS, y - length - RADIUS), 2 * RADIUS, length + 2 * RADIUS,
                                        boxstyle=f"round,pad=0,rounding_size={RADIUS}", color=colour, alpha=0.6))


def draw_leg(path: Path) -> None:
    """The torso, thigh and shin with their origins, the two pivots and the two motors, labelled."""
    knee = (HIP[0], HIP[1] - THIGH)
    foot = (HIP[0], knee[1] - SHIN)
    fig, ax = plt.subplots(figsize=(9, 4.4), layout="constrained")
    ax.add_patch(patches.Rectangle((-0.15, 0.4), 0.3, 0.1, color="tab:grey", alpha=0.5))
    ax.text(0.0, 0.45, "torso (cannot turn on the bench)", ha="center", va="center")
    _capsule(ax, HIP, THIGH, "tab:blue")
    _capsule(ax, knee, SHIN, "tab:cyan")
    ax.plot([-0.6, 0.6], [0.0, 0.0], color="black", linewidth=3)
    ax.text(0.3, 0.01, "ground (static Segment)", va="bottom")
    for point, name in ((HIP, "hip"), (knee, "knee")):
        ax.plot(*point, "o", color="white", markeredgecolor="black", markersize=9, zorder=5)
    label = dict(fontsize=9, va="center")
    ax.annotate("1. bodies: thigh = Body(mass, moment_for_segment(...)),\n    origin at the hip; Segment (0, 0)->(0, -length)",
                xy=(0.02, 0.35), xytext=(0.1, 0.34), arrowprops=dict(arrowstyle="->"), **label)
    ax.annotate("    shin: origin at the knee, the same rule;\n    friction 1.0, ShapeFilter(group=group)",
                xy=(0.02, 0.25), xytext=(0.1, 0.24), arrowprops=dict(arrowstyle="->"), **label)
    ax.annotate("2. pivots (world points):\n    PivotJoint(torso, thigh, hip)",
                xy=HIP, xytext=(-0.62, 0.42), arrowprops=dict(arrowstyle="->"), **label)
    ax.annotate("    PivotJoint(thigh, shin, knee)", xy=knee, xytext=(-0.62, 0.3), arrowprops=dict(arrowstyle="->"),
                **label)
    ax.add_patch(patches.Arc(HIP, 0.09, 0.09, theta1=200, theta2=340, color="tab:red", linewidth=2))
    ax.add_patch(patches.Arc(knee, 0.09, 0.09, theta1=200, theta2=340, color="tab:red", linewidth=2))
    ax.annotate("3. motors: GearJoint(torso, thigh, 0, 1), GearJoint(thigh, shin, 0, 1):\n"
                "    drive child.angle - parent.angle to the motor's phase (the target)",
                xy=(0.03, knee[1] - 0.03), xytext=(-0.62, 0.1), color="tab:red",
                arrowprops=dict(arrowstyle="->", color="tab:red"), **label)
    ax.text(foot[0] + 0.03, foot[1], "foot", **label)
    ax.set(xlim=(-0.65, 0.65), ylim=(-0.02, 0.52), aspect="equal", xlabel="x (m)", ylabel="y (m)",
           title="build_leg on the bench: two bodies, two pivots, two motors")
    fig.savefig(path, metadata={"Date": None})
    plt.close(fig)


STEP = [("1. integrate positions", "x += v·dt, angle += ω·dt"),
        ("2. detect contacts", "points, normal, overlap;\nμ = product of the frictions"),
        ("3. integrate velocities", "v += g·dt, then damping"),
        ("4. solve constraints", "10 rounds, one after another:\npivots, contacts + Coulomb friction,\n"
                                 "motors (impulse ≤ force·dt)")]


def draw_step(path: Path) -> None:
    """A pymunk step, space.step(dt), as four boxes in order."""
    fig, ax = plt.subplots(figsize=(11, 2.4), layout="constrained")
    for i, (head, body) in enumerate(STEP):
        x = 0.02 + i * 0.25
        ax.add_patch(patches.FancyBboxPatch((x, 0.1), 0.21, 0.8, boxstyle="round,pad=0.01", facecolor="#e8f0fa",
                                            edgecolor="tab:blue"))
        ax.text(x + 0.105, 0.75, head, ha="center", va="center", fontsize=10, weight="bold")
        ax.text(x + 0.105, 0.4, body, ha="center", va="center", fontsize=8.5)
        if i < len(STEP) - 1:
            ax.annotate("", xy=(x + 0.25, 0.5), xytext=(x + 0.215, 0.5), arrowprops=dict(arrowstyle="->"))
    ax.set(xlim=(0, 1), ylim=(0, 1), title="one pymunk step, space.step(dt)")
    ax.axis("off")
    fig.savefig(path, metadata={"Date": None})
    plt.close(fig)


if __name__ == "__main__":
    draw_leg(HERE / "nb02-leg.svg")
    draw_step(HERE / "nb02-step.svg")
