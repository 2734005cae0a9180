"""Self-check for notebook 07's exercise: Spearman's rank correlation.

The student writes ``spearman(a, b)`` for two equally long lists of numbers
(fitness of the same genomes under two simulator settings) and returns one float
in [-1, 1]: the Pearson correlation of the two lists' *ranks*, tied values
sharing the average of their ranks. The check compares it with
``quadlib.analysis.stats.spearman`` on a few small cases chosen so that each usual
mistake gives a different answer, and names the mistake it recognises.
"""

from __future__ import annotations

import numpy as np

from quadlib.analysis.stats import rankdata, spearman
from quadlib.course.selfcheck import check_function

TITLE = "spearman"


def _pearson(a, b) -> float:
    return float(np.corrcoef(np.asarray(a, float), np.asarray(b, float))[0, 1])


def _ordinal(x, kind=None) -> np.ndarray:
    return np.argsort(np.argsort(np.asarray(x, float), kind=kind), kind=kind) + 1.0


def _d2_formula(ra, rb) -> float:
    n = len(ra)
    return float(1 - 6 * np.sum((np.asarray(ra) - np.asarray(rb)) ** 2) / (n * (n * n - 1)))


def _cases():
    """(what the case shows, a, b)."""
    rng = np.random.default_rng(7)
    x = np.linspace(-2.0, 2.0, 9)
    return [
        ("an increasing but curved relation (b = exp(3 a))", x.tolist(), np.exp(3 * x).tolist()),
        ("a reversed order", [1.0, 2.0, 3.0, 4.0, 5.0], [0.9, 0.7, 0.4, 0.3, -2.0]),
        ("tied values", [1.0, 2.0, 2.0, 3.0, 5.0, 5.0, 5.0], [2.0, 1.0, 4.0, 3.0, 7.0, 6.0, 6.0]),
        ("unordered values with no ties", [3.1, 0.2, 5.0, 1.4, 2.2, 4.4], [2.0, 0.1, 9.0, 1.5, 0.5, 0.4]),
        ("44 random fitness pairs with ties", np.round(rng.normal(size=44), 1).tolist(),
         np.round(rng.normal(size=44), 1).tolist()),
    ]


def _mistakes():
    """(message, functions with that mistake): variants differ only in how ties happen to be ordered."""
    kinds = (None, "stable")
    return [
        ("you correlated the values themselves (Pearson's r), not their ranks: replace each list by its ranks "
         "first (1 for the smallest value), then correlate the ranks.", [_pearson]),
        ("np.argsort gives the *positions* of the sorted values, not each value's rank: take the argsort of "
         "the argsort (or count how many values are smaller).",
         [lambda a, b, k=k: _pearson(np.argsort(a, kind=k), np.argsort(b, kind=k)) for k in kinds]),
        ("tied values must share the average of their ranks (2 and 3 -> 2.5 each); yours gave them different "
         "ranks.", [lambda a, b, k=k: _pearson(_ordinal(a, k), _ordinal(b, k)) for k in kinds]),
        ("the formula 1 - 6 sum(d^2) / (n (n^2 - 1)) is exact only without ties: with tied values take the "
         "Pearson correlation of the (average) ranks instead.",
         [lambda a, b: _d2_formula(rankdata(a), rankdata(b))]),
        ("ties share the average rank, and the 1 - 6 sum(d^2) / (n (n^2 - 1)) formula is exact only without "
         "ties: use average ranks and their Pearson correlation.",
         [lambda a, b, k=k: _d2_formula(_ordinal(a, k), _ordinal(b, k)) for k in kinds]),
    ]


def _matches(got, fn) -> bool:
    return all(np.isclose(g, fn(a, b), atol=1e-9) for g, (_, a, b) in zip(got, _cases()))


def _as_number(value):
    if value is None:
        return None, "your function returned None: did you forget the `return`?"
    try:
        number = float(np.asarray(value, dtype=float).reshape(-1)[0]) if np.size(value) == 1 else None
    except (TypeError, ValueError):
        number = None
    if number is None:
        return None, f"return one number (a float), got {type(value).__name__} {value!r:.60}"
    return number, None


def _body(fn):
    def body(report):
        got = []
        for label, a, b in _cases():
            value, problem = _as_number(fn(list(a), list(b)))
            if problem:
                return report.fail(problem)
            got.append(value)
        expected = [spearman(a, b) for _, a, b in _cases()]
        if all(np.isclose(g, e, atol=1e-9) for g, e in zip(got, expected)):
            for (label, _, _), e in zip(_cases(), expected):
                report.expect(True, f"{label}: {e:.4f}", "")
            return
        for message, variants in _mistakes():
            if any(_matches(got, fn) for fn in variants):
                return report.fail(message)
        for (label, a, b), g, e in zip(_cases(), got, expected):
            if not np.isclose(g, e, atol=1e-9):
                return report.fail(f"for {label}, a = {a[:6]}{'...' if len(a) > 6 else ''}, expected {e:.6f}, "
                                   f"got {g:.6f}. Rank each list (average ranks for ties), then take the Pearson "
                                   "correlation of the two rank lists.")
    return body


def check_spearman(fn) -> bool:
    """Check the student's ``spearman(a, b)``; prints what passes or what to fix, returns True if all pass."""
    return check_function(TITLE, fn, "spearman(a, b)", _body)
