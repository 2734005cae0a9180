"""The three fitness measures of the paper and its code, from a final (x, y).

- ``abs_x_minus_abs_y``: |x| - |y|, live in the paper's code. Walking backwards scores too.
- ``x_minus_abs_y``: x - |y|, the paper's text ("x distance - y distance"): forward only.
- ``euclidean``: sqrt(x^2 + y^2), in the paper's code but commented out.

All are measured from the spawn point (0, 0), in metres.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

from quadlib.errors import ConfigError


def abs_x_minus_abs_y(x: float, y: float) -> float:
    return abs(x) - abs(y)


def x_minus_abs_y(x: float, y: float) -> float:
    return x - abs(y)


def euclidean(x: float, y: float) -> float:
    return math.hypot(x, y)


FITNESSES: dict[str, Callable[[float, float], float]] = {
    "abs_x_minus_abs_y": abs_x_minus_abs_y,
    "x_minus_abs_y": x_minus_abs_y,
    "euclidean": euclidean,
}
DEFAULT_FITNESS = "abs_x_minus_abs_y"  # the paper's code


def fitness_function(name: str) -> Callable[[float, float], float]:
    try:
        return FITNESSES[name]
    except KeyError:
        raise ConfigError(f"unknown fitness {name!r}; choose one of {', '.join(FITNESSES)}") from None


def all_fitnesses(final_position) -> dict[str, float]:
    """The three measures of a final position; NaN for all if it is not finite."""
    x, y = float(final_position[0]), float(final_position[1])
    if not (np.isfinite(x) and np.isfinite(y)):
        return {name: float("nan") for name in FITNESSES}
    return {name: fn(x, y) for name, fn in FITNESSES.items()}


def score(final_position, name: str) -> float:
    """One measure (a key of ``FITNESSES``) of a final (x, y, ...), m; NaN if it is not finite."""
    x, y = float(final_position[0]), float(final_position[1])
    if not (math.isfinite(x) and math.isfinite(y)):
        return math.nan
    return float(fitness_function(name)(x, y))
