"""Pictures of the genetic algorithm: selection odds, the two-cut crossover, and fitness curves.

Every function draws into the ``ax`` it is given (or a new figure) and returns it.
Parent 1 and its genes are blue, parent 2 and its genes orange, in every figure.

- ``plot_selection``: fitness-proportional ("roulette") selection odds of a population.
- ``plot_crossover``: two parents and their two children as rows of coloured gene blocks.
- ``swap_probability`` / ``plot_swap_probability``: how often each gene changes parent.
- ``plot_curves``: a run's best and mean fitness against evaluations, with random search.
- ``plot_comparison``: the GA against random search over several seeds (saved results).
- ``plot_history``: a long run's best and mean per generation, with a reference line.
- ``plot_race``: a live run's best so far against wall seconds, the Trot's line, a saved run beside it.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Rectangle

from quadlib.io import floats_from_json
from quadlib.evolution.methods import TROT_FITNESS
from quadlib.evolution.operators import selection_weights
from quadlib.gait import JOINT_NAMES

PARENT_COLORS = ("tab:blue", "tab:orange")
GA_COLOR, RANDOM_COLOR = "tab:green", "tab:gray"


# -- selection -------------------------------------------------------------------------------
def selection_probabilities(fitness) -> np.ndarray:
    """Probability that each individual is drawn first: (fitness - min) / sum, as the paper's driver.

    Uniform when every weight is 0 (all fitnesses equal): the engine's fallback.
    """
    weights = selection_weights(fitness)
    total = weights.sum()
    return weights / total if total > 0 else np.full(weights.shape, 1.0 / weights.size)


def plot_selection(fitness, observed=None, ax=None, labels=None):
    """Bars of each individual's chance to be drawn as a parent; its fitness written above.

    ``observed``: optional measured frequencies (e.g. from many ``select_parents``
    draws) drawn as black dots beside the bars.
    """
    fitness = np.asarray(fitness, dtype=float)
    probabilities = selection_probabilities(fitness)
    if ax is None:
        _, ax = plt.subplots(figsize=(7, 3), layout="constrained")
    x = np.arange(fitness.size)
    labels = [f"{name}\nf = {f:.2f}" for name, f in zip(labels or [f"#{i}" for i in x], fitness)]
    ax.bar(x, probabilities, color="tab:blue", alpha=0.8, label="probability (fitness - min) / sum")
    for xi in np.flatnonzero(probabilities == 0):
        ax.annotate("never", (xi, 0), textcoords="offset points", xytext=(0, 3), ha="center", color="tab:red",
                    fontsize="small")
    if observed is not None:
        ax.plot(x, observed, "ko", markersize=4, label="measured share of parents")
    ax.set_xticks(x, labels)
    ax.set_ylabel("chance to be a parent")
    ax.set_ylim(0, 1.2 * max(probabilities.max(), np.max(observed) if observed is not None else 0) + 1e-9)
    ax.set_title("fitness-proportional selection: the worst is never picked", fontsize="medium")
    ax.legend(loc="upper left", fontsize="small")
    return ax


# -- crossover -------------------------------------------------------------------------------
def gene_origin(child, p1, p2) -> np.ndarray:
    """0 where a child's gene equals parent 1's, 1 where it equals parent 2's (parent 1 first when both do)."""
    child, p1, p2 = (np.asarray(a, dtype=float) for a in (child, p1, p2))
    return np.where(child == p1, 0, np.where(child == p2, 1, -1))


def _short(value: float) -> str:
    """A gene value in at most 4 characters: 0.12, 3.1, 24, 315."""
    return f"{value:.2g}" if abs(value) < 10 else f"{value:.0f}"


def _gene_row(ax, y: float, origin, label: str, values=None):
    for i, who in enumerate(origin):
        color = PARENT_COLORS[who] if who >= 0 else "white"
        ax.add_patch(Rectangle((i, y), 0.95, 0.8, facecolor=color, edgecolor="black", linewidth=0.5))
        if values is not None:
            ax.text(i + 0.475, y + 0.4, _short(values[i]), ha="center", va="center", fontsize=6, color="white")
    ax.text(-0.4, y + 0.4, label, ha="right", va="center", fontsize="small")


def plot_crossover(p1, p2, cut1: int, cut2: int, ax=None, values: bool = True):
    """Two parents and the two children of the paper's two-cut crossover, as coloured gene blocks.

    The children swap genes ``cut1 + 1 .. cut2`` (the paper's listing); the two
    cuts are drawn as red lines after gene ``cut1`` and after gene ``cut2``.
    """
    p1, p2 = np.asarray(p1, dtype=float), np.asarray(p2, dtype=float)
    n = p1.size
    if not 0 <= cut1 < cut2 <= n - 1:
        raise ValueError(f"cuts must satisfy 0 <= cut1 < cut2 <= {n - 1}, got cut1={cut1}, cut2={cut2}")
    middle = slice(cut1 + 1, cut2 + 1)
    c1, c2 = p1.copy(), p2.copy()
    c1[middle], c2[middle] = p2[middle], p1[middle]
    if ax is None:
        _, ax = plt.subplots(figsize=(11, 2.8), layout="constrained")
    rows = [("parent 1", np.zeros(n, int), p1), ("parent 2", np.ones(n, int), p2),
            ("child 1", np.r_[np.zeros(cut1 + 1, int), np.ones(cut2 - cut1, int), np.zeros(n - cut2 - 1, int)], c1),
            ("child 2", np.r_[np.ones(cut1 + 1, int), np.zeros(cut2 - cut1, int), np.ones(n - cut2 - 1, int)], c2)]
    for k, (label, origin, genes) in enumerate(rows):
        y = 3.3 - k - (0.5 if k >= 2 else 0.0)
        _gene_row(ax, y, origin, label, genes if values else None)
    for cut in (cut1, cut2):
        ax.axvline(cut + 0.975, color="tab:red", linewidth=2)
    for j, name in enumerate(JOINT_NAMES[: (n - 2) // 3]):
        ax.text(2 + 3 * j + 1.45, 4.25, name, ha="center", fontsize=6.5)
    ax.text(0.475, 4.25, "freq", ha="center", fontsize=6.5)
    ax.text(1.475, 4.25, "force", ha="center", fontsize=6.5)
    ax.set_xlim(-3.2, n + 0.2)
    ax.set_ylim(-0.3, 4.6)
    ax.set_xticks(np.arange(n) + 0.475, [str(i) for i in range(n)], fontsize=6.5)
    ax.set_yticks([])
    for side in ("left", "right", "top"):
        ax.spines[side].set_visible(False)
    ax.set_xlabel("gene index")
    ax.set_title(f"two-cut crossover, cut1 = {cut1}, cut2 = {cut2}: the children swap genes {cut1 + 1} to {cut2}",
                 fontsize="medium")
    return ax


def swap_probability(n_genes: int = 26) -> np.ndarray:
    """Exact chance that gene i changes parent in the paper's crossover.

    cut1 is uniform on 0 .. n-2 and cut2 uniform on cut1+1 .. n-1; gene i is swapped
    when cut1 < i <= cut2, so P(i) = sum over c < i of 1/(n-1) * (n-i)/(n-1-c).
    Gene 0 (the frequency) is never swapped.
    """
    n = int(n_genes)
    if n < 2:
        raise ValueError(f"a two-cut crossover needs at least 2 genes, got {n}")
    return np.array([sum((n - i) / ((n - 1) * (n - 1 - c)) for c in range(i)) for i in range(n)])


def plot_swap_probability(measured=None, n_genes: int = 26, ax=None):
    """Bars of ``swap_probability``; ``measured`` (optional) the shares seen in many crossovers."""
    exact = swap_probability(n_genes)
    if ax is None:
        _, ax = plt.subplots(figsize=(9, 2.6), layout="constrained")
    ax.bar(np.arange(n_genes), exact, color=PARENT_COLORS[1], alpha=0.7, label="exact")
    if measured is not None:
        ax.plot(np.arange(n_genes), measured, "ko", markersize=3, label="measured")
    ax.set_xlabel("gene index")
    ax.set_ylabel("P(child 1 gets it\nfrom parent 2)")
    peak = int(np.argmax(exact))
    ax.set_title(f"which genes the crossover moves: gene 0 never, gene {peak} most ({exact[peak]:.2f}), "
                 f"the last gene {exact[-1]:.2f}", fontsize="medium")
    ax.legend(fontsize="small")
    return ax


# -- fitness curves ------------------------------------------------------------------------------
def _xy(curves: dict, key: str):
    x = np.asarray(curves["evaluations"], dtype=float)
    y = floats_from_json(curves[key])
    return x, y


def plot_curves(ga_curves: dict, random_best=None, random_mean=None, ax=None, ylabel: str = "fitness (m)"):
    """A GA run's best and mean fitness per generation against evaluations (``ga_baseline.history_curves``).

    ``random_best``: random search's best-so-far per evaluation (its first value is
    evaluation 1); ``random_mean``: (evaluations, mean) of its batches, optional.
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(7.5, 4), layout="constrained")
    x, best = _xy(ga_curves, "best")
    _, mean = _xy(ga_curves, "mean")
    ax.step(x, best, where="post", color=GA_COLOR, linewidth=2, label="GA: best of the population")
    ax.plot(x, mean, "--", color=GA_COLOR, label="GA: mean of the population")
    if random_best is not None:
        random_best = np.asarray(random_best, dtype=float)
        ax.plot(np.arange(1, random_best.size + 1), random_best, color=RANDOM_COLOR, linewidth=2,
                label="random search: best so far")
    if random_mean is not None:
        rx, ry = random_mean
        ax.plot(rx, ry, ":", color=RANDOM_COLOR, label="random search: mean of each batch")
    ax.set_xlabel("evaluations (simulations)")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize="small")
    return ax


def _matrix(runs, method: str, key: str) -> tuple[np.ndarray, np.ndarray]:
    x = np.asarray(runs[0][method]["evaluations"], dtype=float)
    y = np.array([floats_from_json(run[method][key]) for run in runs])
    return x, y


def plot_comparison(comparison: dict, ax=None, ylabel: str = "best fitness so far (m)"):
    """Median over seeds (line) and min-max band of the GA's and random search's best (``compare_with_random``)."""
    if ax is None:
        _, ax = plt.subplots(figsize=(7.5, 4), layout="constrained")
    runs = comparison["runs"]
    for method, color, label in (("ga", GA_COLOR, "GA"), ("random", RANDOM_COLOR, "random search")):
        x, y = _matrix(runs, method, "best")
        ax.plot(x, np.median(y, axis=0), color=color, linewidth=2, label=f"{label}: median of {len(runs)} seeds")
        ax.fill_between(x, y.min(axis=0), y.max(axis=0), color=color, alpha=0.2, linewidth=0,
                        label=f"{label}: min to max")
    ax.set_xlabel("evaluations (simulations)")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize="small")
    return ax


def plot_history(history, reference: float | None = None, reference_label: str = "reference", ax=None,
                 ylabel: str = "fitness (m)"):
    """Best and mean fitness per generation of a saved run; ``reference`` a horizontal line (e.g. a paper gait)."""
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 4), layout="constrained")
    g = np.array([r["generation"] for r in history])
    best = floats_from_json([r["best_fitness"] for r in history])
    mean = floats_from_json([r["mean_fitness"] for r in history])
    ax.plot(g, best, color=GA_COLOR, linewidth=2, label="best of the population")
    ax.plot(g, mean, "--", color=GA_COLOR, alpha=0.7, label="mean of the population")
    if reference is not None:
        ax.axhline(reference, color="black", linestyle=":", label=f"{reference_label}: {reference:.2f}")
    ax.set_xlabel("generation")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize="small")
    return ax


# -- the race against the Trot (notebook 06) ------------------------------------------------------
LIVE_COLOR, SAVED_COLOR = "tab:red", GA_COLOR


def race_curve(result, x: str = "elapsed_s") -> tuple[np.ndarray, np.ndarray]:
    """(x, best so far) per generation of a run (an ``EvolutionResult``): x is a row field,
    ``"elapsed_s"`` (wall s, the default), ``"evaluations"`` or ``"episodes"``; rows without it are left out."""
    rows = [r for r in result.history if r.get(x, r.get("evaluations") if x == "episodes" else None) is not None]
    xs = np.array([r.get(x, r["evaluations"]) for r in rows], dtype=float)
    best = np.fmax.accumulate(floats_from_json([r["best_fitness"] for r in rows])) if rows else np.empty(0)
    return xs, best


def plot_race(result, saved=None, trot=TROT_FITNESS, ax=None, x: str = "elapsed_s"):
    """Best-so-far against wall seconds (``x="elapsed_s"``; or ``"evaluations"``, ``"episodes"``) of a live run,
    the Trot's fitness as a line, and ``saved`` (an ``EvolutionResult``, e.g. the saved paper-GA run) beside it.

    The passing point, when the run passed ``trot``, is marked. Returns the axes.
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 4), layout="constrained")
    label_of = {"elapsed_s": "wall time (s)", "evaluations": "evaluations (simulations)",
                "episodes": "simulated episodes (2500 steps each)"}
    if x not in label_of:
        raise ValueError(f"x must be one of {', '.join(label_of)}, got {x!r}")
    xs, best = race_curve(result, x)
    method = result.config.get("method", "run")
    ax.step(xs, best, where="post", color=LIVE_COLOR, linewidth=2, label=f"{method}: best so far")
    if saved is not None:
        sx, sbest = race_curve(saved, x)
        ax.step(sx, sbest, where="post", color=SAVED_COLOR, linewidth=2, alpha=0.8,
                label=f"saved {saved.config.get('method', 'paper-ga')}: best so far")
    ax.axhline(trot, color="black", linestyle=":", label=f"the paper's Trot: {trot:.2f}")
    passed = np.flatnonzero(best > trot)
    if passed.size:
        i = passed[0]
        ax.plot(xs[i], best[i], "o", color=LIVE_COLOR)
        ax.annotate(f"passed the Trot after {xs[i]:.0f}", (xs[i], best[i]), textcoords="offset points",
                    xytext=(-10, 10), ha="right", fontsize="small")
    ax.set_xlabel(label_of[x])
    ax.set_ylabel("best |x| - |y| so far (m)")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize="small")
    return ax
