"""The figures of the experiments of notebook 07, from saved results (plain dicts loaded from JSON).

Each function draws into the ``ax`` it is given (or a new figure) and returns it.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from quadlib.analysis.stats import spread
from quadlib.evolution.history import best_so_far
from quadlib.io import floats_from_json


def curves_by_label(runs: list[dict]) -> dict[str, np.ndarray]:
    """Best-so-far curves of saved runs grouped by label: {label: (seeds, evaluations)}."""
    out: dict[str, list] = {}
    for run in runs:
        out.setdefault(run["label"], []).append(best_so_far(floats_from_json(run["fitness"])))
    return {label: np.array(curves) for label, curves in out.items()}


def plot_best_so_far(runs: list[dict], ax=None, colors=None, ylabel: str = "best fitness so far, |x| - |y| (m)"):
    """Median best-so-far fitness over seeds against evaluations, with the min-max band over seeds."""
    ax = ax or plt.subplots(figsize=(7, 4), layout="constrained")[1]
    for i, (label, curves) in enumerate(curves_by_label(runs).items()):
        s = spread(curves)
        x = np.arange(1, curves.shape[1] + 1)
        color = (colors or {}).get(label, f"C{i}")
        ax.plot(x, s["median"], color=color, label=f"{label} (median of {len(curves)})")
        ax.fill_between(x, s["low"], s["high"], color=color, alpha=0.2, linewidth=0)
    ax.set_xlabel("evaluations")
    ax.set_ylabel(ylabel)
    ax.legend(loc="lower right")
    ax.grid(alpha=0.3)
    return ax


def _nominal(entry: dict, key: str) -> float:
    x, y = entry["nominal_final_position"][:2]
    return float(np.hypot(x, y)) if key == "distance" else float(entry["nominal_fitness"])


def plot_held_out(held_out: dict, key: str = "fitness", ax=None):
    """Per gait, its ``key`` ("fitness" or "distance") on each held-out world (dots, box), and in the
    paper's own world (black star)."""
    ax = ax or plt.subplots(figsize=(6, 4), layout="constrained")[1]
    names = list(held_out)
    values = [np.array(held_out[n][key], dtype=float) for n in names]
    ax.boxplot(values, positions=range(len(names)), widths=0.5, showfliers=False)
    rng = np.random.default_rng(0)  # horizontal jitter of the dots only
    for i, (name, v) in enumerate(zip(names, values)):
        ax.plot(i + rng.uniform(-0.15, 0.15, v.size), v, "o", color=f"C{i}", alpha=0.6, markersize=4)
        ax.plot([i], [_nominal(held_out[name], key)], "k*", markersize=12,
                label="in the paper's world" if i == 0 else None)
    ax.set_xticks(range(len(names)), names)
    ax.set_ylabel({"fitness": "|x| - |y| (m)", "distance": "distance from the start (m)"}.get(key, key))
    ax.legend(loc="upper right")
    ax.grid(alpha=0.3, axis="y")
    return ax


FIDELITY_MARKERS = {"solver iterations (1/240 s)": ("s", "C0"), "time step (50 iterations)": ("^", "C1")}


def plot_fidelity(agreement: list[dict], ax=None, key: str = "spearman", speed: str = "speedup_cpu"):
    """Each setting as a point: speed-up over the default (x, log) against rank agreement with it (y)."""
    ax = ax or plt.subplots(figsize=(7, 4.5), layout="constrained")[1]
    for row in agreement:
        marker, color = FIDELITY_MARKERS["solver iterations (1/240 s)" if "1/240" in row["label"]
                                         else "time step (50 iterations)"]
        ax.plot(row[speed], row[key], marker, markersize=8, color=color)
        ax.annotate(row["label"], (row[speed], row[key]), textcoords="offset points", xytext=(6, -3), fontsize=8)
    for label, (marker, color) in FIDELITY_MARKERS.items():
        ax.plot([], [], marker, color=color, label=label)
    ax.set_xscale("log")
    ticks = [0.5, 0.75, 1, 1.5, 2, 3, 4]
    ax.set_xticks(ticks, [f"{t:g}x" for t in ticks])
    ax.minorticks_off()
    ax.set_xlabel(f"speed-up over the default ({'CPU' if speed.endswith('cpu') else 'wall'} time per evaluation)")
    ax.set_ylabel("Spearman correlation with the default")
    ax.axhline(1.0, color="0.6", lw=0.8)
    ax.axhline(0.0, color="0.6", lw=0.8, ls=":")
    ax.legend(loc="center right")
    ax.grid(alpha=0.3)
    return ax


def plot_rank_matrix(matrix, labels, ax=None):
    """Spearman correlation between every pair of settings, as a heat map."""
    ax = ax or plt.subplots(figsize=(6, 5), layout="constrained")[1]
    image = ax.imshow(matrix, vmin=-1, vmax=1, cmap="RdBu")
    ax.set_xticks(range(len(labels)), labels, rotation=60, ha="right", fontsize=8)
    ax.set_yticks(range(len(labels)), labels, fontsize=8)
    for i in range(len(labels)):
        for j in range(len(labels)):
            ax.text(j, i, f"{matrix[i][j]:.2f}", ha="center", va="center", fontsize=7)
    plt.colorbar(image, ax=ax, shrink=0.8)
    return ax
