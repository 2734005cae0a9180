"""Small statistics for comparing runs: ranks, Spearman's correlation, spreads of curves, summaries.

(The best-so-far curve of a run is ``quadlib.evolution.history.best_so_far``.)

numpy only (no scipy in the course's environment). Non-finite values (a run that
blew up gives NaN) rank as the worst, tied, the way the evolution engine ranks them.
"""

from __future__ import annotations

import numpy as np


def _as_vector(values, name: str) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a flat sequence of numbers, got shape {arr.shape}")
    return arr


def rankdata(values) -> np.ndarray:
    """Ranks 1..n, smallest value first; ties share the average of their ranks.

    ``rankdata([10, 20, 20, 5]) -> [2, 3.5, 3.5, 1]``. NaN and +/-inf count as
    the smallest (tied among themselves).
    """
    arr = _as_vector(values, "values")
    key = np.where(np.isfinite(arr), arr, -np.inf)
    order = np.argsort(key, kind="stable")
    sorted_key = key[order]
    ranks = np.empty(arr.size)
    start = 0
    while start < arr.size:
        stop = start + 1
        while stop < arr.size and sorted_key[stop] == sorted_key[start]:
            stop += 1
        ranks[order[start:stop]] = (start + 1 + stop) / 2  # mean of ranks start+1 .. stop
        start = stop
    return ranks


def spearman(a, b) -> float:
    """Spearman's rank correlation: the Pearson correlation of the two rank vectors.

    +1: the same order, -1: the reverse order, about 0: unrelated orders. With ties
    the ranks are averaged (so the textbook ``1 - 6 sum d^2 / (n (n^2 - 1))``,
    exact only without ties, is not used). NaN when either input is constant.
    """
    a, b = _as_vector(a, "a"), _as_vector(b, "b")
    if a.size != b.size:
        raise ValueError(f"spearman needs two sequences of the same length, got {a.size} and {b.size}")
    if a.size < 2:
        raise ValueError(f"spearman needs at least 2 pairs, got {a.size}")
    ra, rb = rankdata(a) - (a.size + 1) / 2, rankdata(b) - (b.size + 1) / 2
    denominator = np.sqrt(np.sum(ra * ra) * np.sum(rb * rb))
    if denominator == 0:
        return float("nan")
    return float(np.sum(ra * rb) / denominator)


def spread(curves) -> dict:
    """Median, min and max over runs (rows) at each evaluation (columns): for a band plot."""
    curves = np.asarray(curves, dtype=float)
    if curves.ndim != 2:
        raise ValueError(f"spread takes one curve per row, got shape {curves.shape}")
    return {"median": np.median(curves, axis=0), "low": curves.min(axis=0), "high": curves.max(axis=0)}


def summary(values) -> dict:
    """Mean, standard deviation, min, median and max of the finite values, and how many were not finite."""
    arr = _as_vector(values, "values")
    finite = arr[np.isfinite(arr)]
    if not finite.size:
        return {"mean": None, "std": None, "min": None, "median": None, "max": None, "n": 0,
                "nonfinite": int(arr.size)}
    return {"mean": float(finite.mean()), "std": float(finite.std()), "min": float(finite.min()),
            "median": float(np.median(finite)), "max": float(finite.max()), "n": int(finite.size),
            "nonfinite": int(arr.size - finite.size)}
