"""Scoring a final position with one of ``quadlib.fitness``'s measures (NaN if it blew up)."""

from __future__ import annotations

import math

from ..fitness import fitness_function


def score(final_position, fitness: str) -> float:
    """The fitness ``fitness`` (a key of ``quadlib.fitness.FITNESSES``) of a final (x, y, ...), m."""
    x, y = float(final_position[0]), float(final_position[1])
    if not (math.isfinite(x) and math.isfinite(y)):
        return math.nan
    return float(fitness_function(fitness)(x, y))
