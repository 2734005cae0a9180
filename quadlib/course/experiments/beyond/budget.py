"""Run any ask/tell optimiser for a fixed number of evaluations.

An optimiser has ``ask() -> (k, n_genes)`` and ``tell(fitness)`` (the engine's
``GeneticAlgorithm``, ``compare.CMAES``, ``compare.RandomSearch``). Comparing
methods "at equal evaluations" means counting simulations, not generations: the
GA does not re-simulate its 2 elites (28 new genomes a generation after the
first 30), CMA-ES asks 13 at a time in 25 dimensions. When the last batch would
go over the budget only its first genomes are evaluated, and they are not told
(the optimiser's state stops at the last whole batch).
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field

import numpy as np

from quadlib.course.experiments.ga_baseline import EvaluationRecord
from quadlib.io import floats_from_json as fitness_from_json, json_float  # noqa: F401


@dataclass
class BudgetRun(EvaluationRecord):
    """What one budgeted run did: every evaluation's fitness in order, and the best genome."""

    label: str
    seed: int | None
    fitness: np.ndarray  # (evaluations,) in the order evaluated; NaN where the simulation blew up
    genomes: np.ndarray  # (evaluations, n_genes)
    batches: int  # batches told to the optimiser
    elapsed_s: float
    extras: dict = field(default_factory=dict)

    @property
    def curve(self) -> np.ndarray:
        """Best fitness so far after each evaluation."""
        return self.best_so_far

    def to_dict(self) -> dict:
        """Plain JSON (genomes other than the best are left out; NaN becomes null)."""
        return {"label": self.label, "seed": self.seed, "evaluations": self.evaluations, "batches": self.batches,
                "elapsed_s": round(self.elapsed_s, 3), "best_fitness": json_float(self.best_fitness),
                "best_genome": [float(g) for g in self.best_genome],
                "fitness": [json_float(f) for f in self.fitness], **self.extras}


def run_budget(optimizer, evaluator, budget: int, label: str = "", seed=None, stream=sys.stdout,
               report_every: int = 100) -> BudgetRun:
    """Ask, evaluate and tell until ``budget`` genomes are evaluated.

    ``evaluator.evaluate(genomes) -> fitness`` (any engine ``Evaluator``). A line
    goes to ``stream`` (None: silent) about every ``report_every`` evaluations.
    """
    if int(budget) != budget or budget < 1:
        raise ValueError(f"budget must be a whole number of evaluations >= 1, got {budget!r}")
    fitness, genomes, batches = [], [], 0
    started, next_report = time.perf_counter(), report_every
    while len(fitness) < budget:
        asked = np.asarray(optimizer.ask(), dtype=float)
        room = int(budget) - len(fitness)
        partial = len(asked) > room
        asked = asked[:room]
        values = np.asarray(evaluator.evaluate(asked), dtype=float).reshape(-1)
        if not partial:
            optimizer.tell(values)
            batches += 1
        fitness.extend(values.tolist())
        genomes.extend(asked.tolist())
        if stream is not None and (len(fitness) >= next_report or len(fitness) >= budget):
            best = np.nanmax(fitness) if np.isfinite(fitness).any() else float("nan")
            print(f"{label or 'run'} seed {seed}: {len(fitness)}/{budget} evals  best {best:.3f}  "
                  f"{time.perf_counter() - started:.0f} s", file=stream, flush=True)
            next_report = len(fitness) + report_every
    return BudgetRun(label, seed, np.array(fitness), np.array(genomes), batches, time.perf_counter() - started)
