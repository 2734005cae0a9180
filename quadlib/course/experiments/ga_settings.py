"""Notebook 03's slider: what the mutation rate and the number of elites do to the paper's GA.

A run is quadlib's GA (``GeneticAlgorithm``, ask/tell) on the toy ``SphereWorld`` (fitness at most
25 m, at the target genome; instant), so one draw of the slider -- ``SEEDS`` runs of
``GENERATIONS`` generations -- takes well under 2 s. Everything else is the paper's: population 30,
9 pairs, frequency fixed at 0.12 rad/step; the immigrants fill what elites and children leave.
"""

from __future__ import annotations

from functools import lru_cache

import matplotlib.pyplot as plt
import numpy as np

from quadlib.evolution import GAConfig, GeneticAlgorithm
from quadlib.worlds.toy import SphereWorld

SEEDS = (1, 2, 3)
GENERATIONS = 25
PAPER = {"mutation_rate": 0.01, "elites": 2}


def sphere_runs(mutation_rate: float, elites: int, seeds=SEEDS, generations: int = GENERATIONS) -> dict:
    """Best and mean fitness (m) of the population per generation, one row per seed: arrays (seeds, generations).

    ``drops`` counts the generations whose best is below the one before (over all seeds): never with elites.
    """
    config = GAConfig.paper(frequency=0.12, mutation_rate=float(mutation_rate), elites=int(elites))
    world = SphereWorld()
    best, mean = [], []
    for seed in seeds:
        ga = GeneticAlgorithm(config, seed=seed)
        rows = [ga.tell([world.final_position(g)[0] for g in ga.ask()]) for _ in range(generations)]
        best.append([r["best_fitness"] for r in rows])
        mean.append([r["mean_fitness"] for r in rows])
    best, mean = np.array(best), np.array(mean)
    return {"best": best, "mean": mean, "drops": int(np.sum(np.diff(best, axis=1) < 0)), "config": config}


@lru_cache(maxsize=1)
def _paper_runs() -> dict:
    """The paper's settings' runs, drawn in every figure as the reference (computed once)."""
    return sphere_runs(**PAPER)


def draw_settings(mutation_rate: float = PAPER["mutation_rate"], elites: int = PAPER["elites"]):
    """The slider's figure: median best and mean per generation for these settings against the paper's."""
    runs = sphere_runs(mutation_rate, elites)
    paper = _paper_runs()
    fig, ax = plt.subplots(figsize=(8, 3.4), layout="constrained")
    generations = np.arange(runs["best"].shape[1])
    for label, r, color in (("the paper's settings", paper, "tab:gray"), ("these settings", runs, "tab:blue")):
        ax.plot(generations, np.median(r["best"], axis=0), color=color, label=f"{label}: best")
        ax.plot(generations, np.median(r["mean"], axis=0), color=color, linestyle="--", label=f"{label}: mean")
    config = runs["config"]
    ax.set(xlabel="generation", ylabel="fitness (m), median of 3 seeds", ylim=(20, 25))
    ax.set_title(f"sphere world: mutation rate {mutation_rate:g}, {config.n_elites} elites, {config.n_immigrants} "
                 f"immigrants; final best {np.median(runs['best'][:, -1]):.2f} m (paper's "
                 f"{np.median(paper['best'][:, -1]):.2f}); the best fell {runs['drops']} times", fontsize="small")
    ax.legend(fontsize="x-small", loc="lower right", ncol=2)
    return fig
