"""The genetic algorithm against random search, at equal numbers of evaluations (notebook 03).

Random search is the baseline any optimiser must beat: draw genomes uniformly in
the GA's own bounds (``GeneBounds.sample``, the way the GA draws its first
generation and its immigrants), simulate each once, keep the best. With the same
seed it draws the same first 30 genomes as the GA's first generation, so both
start from the same population; after that the GA breeds and random search keeps
drawing.

"Equal evaluations" counts simulations, not generations: the GA does not
re-simulate its 2 elites, so its first generation costs 30 simulations and every
later one 28 (``GAConfig().population - elites``). Random search gets exactly as
many as the GA used.

Command line (writes the JSON that notebook 03 loads)::

    python -m quadlib.course.experiments.ga_baseline --world 2d --generations 100 --seeds 1 2 3 4 5 --workers 2 \\
        --out data/results/nb03_ga_vs_random_2d.json
"""

from __future__ import annotations

import json
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from quadlib.bounds import GeneBounds
from quadlib.errors import ConfigError
from quadlib.evolution import GAConfig, WorldSpec, evolve, make_evaluator
from quadlib.io import saved_json_text


class EvaluationRecord:
    """Every genome evaluated, in order, and its fitness; the best of them.

    A base for result records that hold ``genomes`` (evaluations, n_genes) and
    ``fitness`` (evaluations,), NaN where a simulation blew up (it ranks worst).
    """

    genomes: np.ndarray
    fitness: np.ndarray

    @property
    def evaluations(self) -> int:
        return int(self.fitness.size)

    @property
    def best_so_far(self) -> np.ndarray:
        """Best fitness after each evaluation (non-finite values count as -inf)."""
        return best_so_far(self.fitness)

    @property
    def best_index(self) -> int:
        return int(np.argmax(np.where(np.isfinite(self.fitness), self.fitness, -np.inf)))

    @property
    def best_fitness(self) -> float:
        return float(self.fitness[self.best_index])

    @property
    def best_genome(self) -> np.ndarray:
        return self.genomes[self.best_index].copy()


@dataclass
class RandomSearch(EvaluationRecord):
    """What a random search did: every genome drawn, in order, and its fitness."""

    genomes: np.ndarray  # (evaluations, 26)
    fitness: np.ndarray  # (evaluations,) NaN where a simulation blew up


def best_so_far(fitness) -> np.ndarray:
    """Running maximum of a fitness sequence; NaN and inf count as -inf (as the GA ranks them)."""
    fitness = np.asarray(fitness, dtype=float)
    return np.maximum.accumulate(np.where(np.isfinite(fitness), fitness, -np.inf))


def random_search(evaluator, bounds: GeneBounds, evaluations: int, seed) -> RandomSearch:
    """``evaluations`` genomes drawn uniformly in ``bounds`` from ``default_rng(seed)``, each evaluated once.

    ``evaluator`` is any engine evaluator (``evaluate(genomes) -> fitness``).
    """
    if isinstance(evaluations, bool) or int(evaluations) != evaluations or evaluations < 1:
        raise ValueError(f"evaluations must be a whole number >= 1, got {evaluations!r}")
    genomes = bounds.sample(np.random.default_rng(seed), int(evaluations))
    return RandomSearch(genomes, np.asarray(evaluator.evaluate(genomes), dtype=float))


def ga_evaluations(config: GAConfig, generations: int) -> int:
    """Simulations the GA uses in ``generations`` generations: the population, then all but the elites."""
    return config.population + (generations - 1) * (config.population - config.n_elites)


def history_curves(history) -> dict:
    """A GA history as curves against cumulative evaluations: evaluations, best, mean (lists)."""
    evaluations = np.cumsum([r["evaluations"] for r in history]).tolist()
    return {"evaluations": evaluations, "best": [r["best_fitness"] for r in history],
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
    runs, started = [], time.perf_counter()
    with make_evaluator(spec, workers=workers) as evaluator:
        for seed in seeds:
            ga = evolve(spec, config, generations=generations, seed=seed, evaluator=evaluator, stream=None)
            curves = history_curves(ga.history)
            rs = random_search(evaluator, config.bounds, curves["evaluations"][-1], seed)
            ends = curves["evaluations"]
            runs.append({"seed": seed, "ga": {**curves, "best_fitness": ga.best_fitness,
                                              "best_genome": ga.best_genome},
                         "random": {"evaluations": ends, "best": [float(rs.best_so_far[e - 1]) for e in ends],
                                    "mean": _batch_means(rs.fitness, ends), "best_fitness": rs.best_fitness,
                                    "best_genome": rs.best_genome.tolist()}})
            if stream is not None:
                print(f"seed {seed}: GA {ga.best_fitness:.3f}, random search {rs.best_fitness:.3f} "
                      f"after {ends[-1]} evaluations ({time.perf_counter() - started:.0f} s)", file=stream, flush=True)
    return {"settings": {"world": spec.to_dict(), "ga": config.to_dict(), "generations": generations,
                         "seeds": list(seeds), "workers": workers},
            "elapsed_s": round(time.perf_counter() - started, 1), "runs": runs}


def summary(comparison: dict) -> list[dict]:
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
    text = saved_json_text(name_or_path, "results")
    if text is None:
        path = Path(name_or_path)
        raise FileNotFoundError(f"no saved comparison {name_or_path!r} (looked for {path} and "
                                f"data/results/{path.stem}.json)")
    return json.loads(text)
