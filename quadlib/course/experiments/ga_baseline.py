"""The genetic algorithm against random search, at equal numbers of evaluations (notebook 03).

Random search is the baseline any optimiser must beat: draw genomes uniformly in
the GA's own bounds (``quadlib.evolution.RandomSearch``, the way the GA draws its
first generation and its immigrants), simulate each once, keep the best. With the
same seed it draws the same first 30 genomes as the GA's first generation, so
both start from the same population; after that the GA breeds and random search
keeps drawing.

"Equal evaluations" counts simulations, not generations: the GA does not
re-simulate its 2 elites, so its first generation costs 30 simulations and every
later one 28 (``GAConfig().population - elites``). Random search gets exactly as
many as the GA used. Both run through the engine's ``at_equal_evaluations``, as
the GA, CMA-ES and random search of ``beyond.compare`` do.

Command line (writes the JSON that notebook 03 loads)::

    quadlib ga-baseline --world 2d --generations 100 --seeds 1 2 3 4 5 --workers 2 \\
        --out data/results/nb03_ga_vs_random_2d.json
"""

from __future__ import annotations

import sys
import time

import numpy as np

from quadlib.bounds import GeneBounds
from quadlib.errors import ConfigError
from quadlib.evolution import GAConfig, Limits, RandomSearch, Run, WorldSpec, drive, make_evaluator
from quadlib.evolution.methods import at_equal_evaluations
from quadlib.io import json_float, read_json, saved_file


def random_search(evaluator, bounds: GeneBounds, evaluations: int, seed) -> Run:
    """``evaluations`` genomes drawn uniformly in ``bounds`` from ``default_rng(seed)``, each evaluated once.

    ``evaluator`` is any engine evaluator (``evaluate(genomes) -> fitness``). The
    ``Run`` has every genome and fitness in order, ``best_so_far``, ``best_fitness``, ``best_genome``.
    """
    return drive(RandomSearch(bounds, seed=seed), evaluator, Limits(evaluations=evaluations), label="random",
                 seed=seed, stream=None)


def ga_evaluations(config: GAConfig, generations: int) -> int:
    """Simulations the GA uses in ``generations`` generations: the population, then all but the elites."""
    return config.population + (generations - 1) * (config.population - config.n_elites)


def history_curves(history) -> dict:
    """A GA history as curves against cumulative evaluations: evaluations, best, mean (lists)."""
    return {"evaluations": [r["evaluations"] for r in history], "best": [r["best_fitness"] for r in history],
            "mean": [r["mean_fitness"] for r in history]}


def _batch_means(fitness: np.ndarray, ends) -> list:
    """Mean finite fitness of each batch of evaluations ending at ``ends`` (the GA's generation ends)."""
    out, start = [], 0
    for end in ends:
        batch = fitness[start:end]
        batch = batch[np.isfinite(batch)]
        out.append(float(batch.mean()) if batch.size else None)
        start = end
    return out


def compare_with_random(spec: WorldSpec, config: GAConfig, generations: int, seeds, workers: int = 1,
                        stream=sys.stdout) -> dict:
    """The GA and random search with each seed, random search at the GA's number of evaluations.

    Returns plain JSON: the settings and, per seed, the GA's best and mean per
    generation and random search's best-so-far and batch mean at the same
    evaluation counts, with both best genomes.
    """
    started = time.perf_counter()
    with make_evaluator(spec, workers=workers) as evaluator:
        runs = at_equal_evaluations(config, evaluator, ga_evaluations(config, generations), seeds,
                                    ("ga", "random"), stream)
    rows = []
    for ga, rs in zip(runs[::2], runs[1::2]):
        curves = history_curves(ga.history)
        ends = curves["evaluations"]
        rows.append({"seed": ga.seed, "ga": {**curves, "best_fitness": json_float(ga.best_fitness),
                                             "best_genome": ga.best_genome.tolist()},
                     "random": {"evaluations": ends, "best": [float(rs.best_so_far[e - 1]) for e in ends],
                                "mean": _batch_means(rs.fitness, ends), "best_fitness": json_float(rs.best_fitness),
                                "best_genome": rs.best_genome.tolist()}})
    return {"settings": {"world": spec.to_dict(), "ga": config.to_dict(), "generations": generations,
                         "seeds": list(seeds), "workers": workers},
            "elapsed_s": round(time.perf_counter() - started, 1), "runs": rows}


def winners(comparison: dict) -> list[dict]:
    """One row per seed: the final best of the GA and of random search, and which won."""
    rows = []
    for run in comparison["runs"]:
        ga, rs = run["ga"]["best"][-1], run["random"]["best"][-1]
        rows.append({"seed": run["seed"], "evaluations": run["ga"]["evaluations"][-1], "ga": ga, "random": rs,
                     "winner": "GA" if ga > rs else ("random" if rs > ga else "tie")})
    return rows


def standing_at(comparison: dict, evaluations: int) -> dict:
    """Where the seeds stand after ``evaluations`` simulations: each method's best so far, over the seeds.

    ``evaluations`` must be a generation end of the GA (30, 58, 86, ...: see ``ga_evaluations``), where
    both methods' curves are recorded. Returns it, the number of seeds, each method's median best (m)
    and how many seeds each method leads (a tie counts for neither).
    """
    ga, rs = [], []
    for run in comparison["runs"]:
        ends = list(run["ga"]["evaluations"])
        if evaluations not in ends:
            raise ConfigError(f"evaluations={evaluations} is not a generation end of seed {run['seed']}'s run "
                              f"(recorded: {ends[0]}, {ends[1]}, ... {ends[-1]})")
        i = ends.index(evaluations)
        ga.append(run["ga"]["best"][i])
        rs.append(run["random"]["best"][i])
    ga, rs = np.asarray(ga, dtype=float), np.asarray(rs, dtype=float)
    return {"evaluations": evaluations, "seeds": int(ga.size), "ga_median": float(np.median(ga)),
            "random_median": float(np.median(rs)), "ga_leads": int(np.sum(ga > rs)),
            "random_leads": int(np.sum(rs > ga))}


def late_means(comparison: dict, generations: int = 10) -> dict:
    """Mean fitness (m) over the last ``generations`` generations of every seed, per method.

    For the GA the mean of its populations; for random search the mean of its draws in the
    same batches of evaluations (batches with no finite fitness are skipped).
    """
    def mean(method: str) -> float:
        values = [v for run in comparison["runs"] for v in run[method]["mean"][-generations:] if v is not None]
        return float(np.mean(values))

    return {"ga": mean("ga"), "random": mean("random")}


def load_comparison(name_or_path) -> dict:
    """A saved comparison: a JSON file, or the name of one shipped in ``data/results``.

    E.g. ``load_comparison("nb03_ga_vs_random_2d")``, notebook 03's.
    """
    return read_json(saved_file(name_or_path, "results", "saved comparison"), "saved comparison")
