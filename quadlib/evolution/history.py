"""A run's history: one plain-JSON row per generation, the same for every optimiser.

A row (``generation_record``) holds:

- ``generation``: 0-based;
- ``best_fitness``, ``mean_fitness``, ``worst_fitness``: over the finite fitness of
  the generation's population (for the GA the elites count; for CMA-ES and random
  search the batch), None when none is finite;
- ``evaluations``: simulations since the run started, cumulative (the GA does not
  re-simulate its elites: 30, 58, 86, ... with the paper's settings);
- ``nonfinite``: how many of the generation's fitness values were NaN or inf;
- ``best_genome``: the genome of ``best_fitness``, as evaluated;
- ``elapsed_s``: wall time spent on the run until the end of this generation, s,
  summed over sessions when a run was resumed (added by the driver; None where
  it is not known, as in runs saved before it was recorded).

Fitness values are the evaluator's, untouched (NaN and inf become null).

Files saved before rows had ``elapsed_s`` counted ``evaluations`` per generation:
``upgrade_history`` turns such rows into today's (cumulative; ``elapsed_s`` from the
result's ``wall_s`` where it covers the whole run, else None).
"""

from __future__ import annotations

import numpy as np

from quadlib.io import json_float

TIMING = ("elapsed_s",)  # the fields of a row that depend on the machine, not on the seed


def generation_record(generation: int, fitness, evaluations: int, best_genome) -> dict:
    """One history row (plain JSON); ``evaluations`` is the cumulative count after this generation."""
    fitness = np.asarray(fitness, dtype=float)
    finite = fitness[np.isfinite(fitness)]
    return {
        "generation": int(generation),
        "best_fitness": json_float(finite.max()) if finite.size else None,
        "mean_fitness": json_float(finite.mean()) if finite.size else None,
        "worst_fitness": json_float(finite.min()) if finite.size else None,
        "evaluations": int(evaluations),
        "nonfinite": int(fitness.size - finite.size),
        "best_genome": [float(g) for g in best_genome],
    }


def batch_record(generation: int, genomes, fitness, evaluations: int) -> dict:
    """``generation_record`` of a batch of genomes: its best genome is the first of the highest fitness."""
    fitness = np.asarray(fitness, dtype=float)
    best = int(np.argmax(np.where(np.isfinite(fitness), fitness, -np.inf)))
    return generation_record(generation, fitness, evaluations, np.asarray(genomes)[best])


def evaluations_done(history) -> int:
    """Cumulative evaluations after the last row (0 for an empty history)."""
    return int(history[-1]["evaluations"]) if history else 0


def elapsed_before(history) -> float:
    """Wall time the run had spent by its last row, s (0 when empty or not recorded)."""
    return float(history[-1].get("elapsed_s") or 0.0) if history else 0.0


def best_in_history(history) -> tuple[np.ndarray | None, float]:
    """The best (genome, fitness) over all rows; (None, nan) if no row has a finite best.

    Ties go to the earliest row (with elites, the same genome kept since).
    """
    best_row = None
    for row in history:
        if row["best_fitness"] is not None and (best_row is None or row["best_fitness"] > best_row["best_fitness"]):
            best_row = row
    if best_row is None:
        return None, float("nan")
    return np.array(best_row["best_genome"], dtype=float), float(best_row["best_fitness"])


def best_so_far(fitness) -> np.ndarray:
    """Running maximum of a fitness sequence; NaN and inf count as -inf (as the GA ranks them)."""
    fitness = np.asarray(fitness, dtype=float)
    return np.maximum.accumulate(np.where(np.isfinite(fitness), fitness, -np.inf))


def without_timing(history) -> list[dict]:
    """The rows without their wall times: what the settings and the seed fix, bit for bit."""
    return [{k: v for k, v in row.items() if k not in TIMING} for row in history]


def is_old_history(history) -> bool:
    """Rows saved before ``elapsed_s`` was recorded (their ``evaluations`` count one generation)."""
    return bool(history) and not any("elapsed_s" in row for row in history)


def upgrade_history(history, wall_s=None) -> list[dict]:
    """Rows of an older file as today's; today's rows come back unchanged (copied).

    ``wall_s``: the old result's seconds at the end of each generation of its last
    session; used as ``elapsed_s`` only when it covers every generation.
    """
    rows = [dict(row) for row in history]
    if not is_old_history(rows):
        return rows
    covers = wall_s is not None and len(wall_s) == len(rows)
    total = 0
    for i, row in enumerate(rows):
        total += int(row.get("evaluations", 0))
        row["evaluations"] = total
        row["elapsed_s"] = float(wall_s[i]) if covers else None
    return rows
