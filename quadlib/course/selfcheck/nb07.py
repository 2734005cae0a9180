"""Self-checks for notebook 07's exercises: a robust fitness, a rank test between optimisers, Spearman's correlation.

- ``check_robust_fitness(fn)``: ``fn(gait, perturbations, walk)`` walks the gait once in
  each perturbed world (``walk(gait, perturbation) -> (x, y, z)`` final position, m) and
  returns ``(mean, worst)`` of the paper's fitness |x| - |y| over the worlds (m). The
  check hands it a recording ``walk`` with known end points (no simulation).
- ``check_compare_optimisers(fn)``: ``fn(a, b, name_a, name_b, alpha)`` takes two lists of
  per-seed best fitnesses and returns ``(u, p, sentence)``: the Mann-Whitney U of ``a``
  (pairs in which ``a`` beats ``b``, ties counting half), the two-sided p-value
  (``scipy.stats.mannwhitneyu``) and a one-line conclusion.
- ``check_rank_correlation(fn)`` (``check_spearman`` is the same check): Spearman's rank
  correlation, below.

``use_...`` gives the cells below an exercise the student's function once it passes,
else the reference (and says which).

Spearman: the student writes ``rank_correlation(a, b)`` for two equally long lists of numbers
(fitness of the same genomes under two simulator settings) and returns one float
in [-1, 1]: the Pearson correlation of the two lists' *ranks*, tied values
sharing the average of their ranks. The check compares it with
``quadlib.analysis.stats.spearman`` on a few small cases chosen so that each usual
mistake gives a different answer, and names the mistake it recognises.
"""

from __future__ import annotations

import numpy as np

from scipy import stats

from quadlib.analysis.stats import rankdata, spearman
from quadlib.course.selfcheck import check_function, yours_or_reference
from quadlib.fitness import score

# library functions that solve one of the notebook's exercises: the notebook never names them
SOLVED_BY = ("spearman", "rankdata", "RobustTask", "final_positions", "final_positions_many", "held_out_report")
TITLE = "rank_correlation"
ROBUST = "robust_fitness"
COMPARE = "compare_optimisers"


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


def check_rank_correlation(fn) -> bool:
    """Check the student's ``rank_correlation(a, b)``; prints what passes or what to fix, returns True if all pass."""
    return check_function(TITLE, fn, "rank_correlation(a, b)", _body)


check_spearman = check_rank_correlation


def use_rank_correlation(fn):
    """The rank correlation the notebook goes on with: the student's once it passes, else the library's."""
    return yours_or_reference(TITLE, fn, spearman, check_rank_correlation)



# -- the robust fitness ---------------------------------------------------------------------------------
def reference_robust_fitness(gait, perturbations, walk):
    """(mean, worst) of |x| - |y| (m) over one walk of ``gait`` in each of ``perturbations``."""
    scores = [score(walk(gait, pert), "abs_x_minus_abs_y") for pert in perturbations]
    return float(np.mean(scores)), float(np.min(scores))


class RecordingWalk:
    """A stand-in for one episode: returns a known final (x, y, z) per world and records every call."""

    def __init__(self, ends: dict):
        self.ends = ends
        self.calls = []

    def __call__(self, gait, perturbation):
        if perturbation not in self.ends:
            raise TypeError(f"walk(gait, perturbation) got {perturbation!r} as the perturbation: walk each of the "
                            "perturbations you are given, as walk(gait, perturbation)")
        self.calls.append((gait, perturbation))
        return np.array(self.ends[perturbation], dtype=float)


def robust_cases() -> list[tuple]:
    """(what the case shows, gait, final position per world)."""
    return [
        ("four worlds, one that turns the gait sideways", "trot",
         {"w0": (-9.2, 0.3, 0.2), "w1": (-7.5, -4.8, 0.2), "w2": (-8.9, 0.5, 0.2), "w3": (-6.0, 6.5, 0.2)}),
        ("a gait that walks forwards in two worlds and backwards in one", "gait B",
         {"a": (2.0, 0.5, 0.2), "b": (-3.0, 0.1, 0.2), "c": (1.0, -0.2, 0.2)}),
        ("one world only", "gait C", {"only": (0.4, -0.1, 0.2)}),
    ]


def _robust_variants():
    def aggregate(fitness=lambda x, y: abs(x) - abs(y), worst=min, first_only=False):
        def fn(gait, perturbations, walk):
            worlds = list(perturbations)[:1] if first_only else list(perturbations)
            values = [fitness(*walk(gait, p)[:2]) for p in worlds]
            return float(np.mean(values)), float(worst(values))
        return fn

    return [
        ("the worst world is the one with the *lowest* fitness: take the minimum, not the maximum.",
         aggregate(worst=max)),
        ("the paper's fitness is |x| - |y|: the absolute value of x as well (its gaits walk backwards, -x).",
         aggregate(fitness=lambda x, y: x - abs(y))),
        ("the fitness subtracts the sideways drift: |x| - |y|, not the distance from the start.",
         aggregate(fitness=lambda x, y: float(np.hypot(x, y)))),
        ("the fitness is |x| - |y|: you left out the sideways drift |y|.", aggregate(fitness=lambda x, y: abs(x))),
        ("your loop stops after the first world: score every world, then take the mean and the minimum.",
         aggregate(first_only=True)),
    ]


def _robust_body(fn):
    def body(report):
        got = []
        for label, gait, ends in robust_cases():
            walk = RecordingWalk(ends)
            value = fn(gait, tuple(ends), walk)
            if value is None:
                return report.fail("your function returned None: did you forget the `return`?")
            try:
                mean, worst = (float(v) for v in value)
            except (TypeError, ValueError):
                return report.fail(f"return two numbers, (mean, worst), got {value!r:.60}")
            got.append((mean, worst, walk.calls))
        expected = [reference_robust_fitness(gait, tuple(ends), RecordingWalk(ends)) for _, gait, ends in robust_cases()]
        right = all(np.isclose(m, e[0]) and np.isclose(w, e[1]) for (m, w, _), e in zip(got, expected))
        if right:
            for (label, gait, ends), (mean, worst) in zip(robust_cases(), expected):
                report.expect(True, f"{label}: mean {mean:.3f} m, worst {worst:.3f} m", "")
        for (label, gait, ends), (_, _, calls) in zip(robust_cases(), got):
            walked = sorted(p for _, p in calls)
            if right and walked != sorted(ends):
                return report.fail(f"for {label}: walk each world exactly once (you walked {walked}).")
            if right and any(g != gait for g, _ in calls):
                return report.fail(f"for {label}: walk the gait you are given ({gait!r}).")
        if right:
            return
        for message, mistaken in _robust_variants():
            if all(np.allclose((m, w), mistaken(gait, tuple(ends), RecordingWalk(ends)))
                   for (m, w, _), (_, gait, ends) in zip(got, robust_cases())):
                return report.fail(message)
        for (m, w, _), (label, gait, ends), (em, ew) in zip(got, robust_cases(), expected):
            if not (np.isclose(m, em) and np.isclose(w, ew)):
                return report.fail(f"for {label} (final positions {list(ends.values())}): expected mean {em:.3f} "
                                   f"and worst {ew:.3f} m, got {m:.3f} and {w:.3f}.")
    return body


def check_robust_fitness(robust_fitness) -> bool:
    """Check the student's ``robust_fitness(gait, perturbations, walk)``; prints what passes or what to fix."""
    return check_function(ROBUST, robust_fitness, "robust_fitness(gait, perturbations, walk)", _robust_body)


def use_robust_fitness(fn):
    """The robust fitness the notebook goes on with: the student's once it passes, else the reference."""
    return yours_or_reference(ROBUST, fn, reference_robust_fitness, check_robust_fitness)


# -- a rank test between two optimisers -----------------------------------------------------------------
def verdict(a, b, name_a: str, name_b: str, p: float, alpha: float) -> str:
    """The conclusion's wording: "<winner> beats <loser>" (higher median) when p < alpha, else no difference."""
    first = float(np.median(a)) >= float(np.median(b))
    winner, loser = (name_a, name_b) if first else (name_b, name_a)
    if p < alpha:
        return f"{winner} beats {loser} (p = {p:.2g} < {alpha})"
    return f"no significant difference between {name_a} and {name_b} (p = {p:.2g} >= {alpha})"


def reference_compare_optimisers(a, b, name_a="a", name_b="b", alpha=0.05):
    """(U of ``a``, two-sided Mann-Whitney p-value, conclusion) for two lists of per-seed best fitnesses."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    u = float(sum((x > y) + 0.5 * (x == y) for x in a for y in b))
    p = float(stats.mannwhitneyu(a, b, alternative="two-sided").pvalue)
    return u, p, verdict(a, b, name_a, name_b, p, alpha)


def compare_cases() -> list[tuple]:
    """(what the case shows, a, b, name_a, name_b, alpha)."""
    return [
        ("8 seeds each, the first clearly better", [4.1, 3.9, 4.6, 5.0, 4.4, 3.8, 4.9, 4.2],
         [3.1, 3.4, 2.9, 3.6, 3.3, 2.7, 3.0, 3.5], "cma-es", "ga", 0.05),
        ("the second clearly better", [0.9, 1.1, 0.8, 1.2, 1.0], [1.6, 1.5, 1.9, 1.4, 1.8], "ga", "cma-es", 0.05),
        ("overlapping results", [3.1, 4.4, 3.3, 2.7, 3.9, 3.6], [3.5, 2.9, 4.0, 3.2, 3.0, 4.2], "ga", "random", 0.05),
        ("ties between the two", [1.0, 2.0, 2.0, 3.0, 4.0, 4.0], [2.0, 2.0, 1.0, 0.5, 0.5, 1.5], "x", "y", 0.05),
        ("p about 0.03, at alpha = 0.01", [3.0, 3.5, 4.0, 4.5, 5.0, 2.0], [1.0, 2.5, 3.2, 1.5, 2.2, 0.8], "a", "b", 0.01),
    ]


def _compare_variants():
    def variant(u=lambda a, b: reference_compare_optimisers(a, b)[0], p=lambda a, b: reference_compare_optimisers(a, b)[1]):
        return lambda a, b: (u(a, b), p(a, b))

    def u_of_b(a, b):
        return len(a) * len(b) - reference_compare_optimisers(a, b)[0]

    return [
        ("your U is the other sample's: count the pairs in which a beats b (ties count half); the two U's add up "
         "to len(a) * len(b).", variant(u=u_of_b)),
        ("your p-value is one-sided: ask for alternative=\"two-sided\" (we did not know beforehand which method "
         "would win).", variant(p=lambda a, b: stats.mannwhitneyu(a, b, alternative="greater").pvalue)),
        ("your p-value is one-sided: ask for alternative=\"two-sided\" (we did not know beforehand which method "
         "would win).", variant(p=lambda a, b: stats.mannwhitneyu(a, b, alternative="less").pvalue)),
        ("that p-value is Wilcoxon's signed-rank test, for paired samples: the runs of two optimisers with the same "
         "seed are not pairs, so use the Mann-Whitney U test (scipy.stats.mannwhitneyu).",
         variant(p=lambda a, b: stats.wilcoxon(a, b).pvalue)),
        ("that p-value is a t-test's, which assumes normal spreads: use the rank test, scipy.stats.mannwhitneyu.",
         variant(p=lambda a, b: stats.ttest_ind(a, b).pvalue)),
    ]


def _sentence_problem(sentence, a, b, name_a, name_b, p, alpha):
    if not isinstance(sentence, str):
        return f"the third value is the conclusion, a str; got {type(sentence).__name__}"
    if f"p = {p:.2g}" not in sentence:
        return (f"the conclusion must state the p-value as 'p = {p:.2g}' (two significant digits, as "
                f"f'p = {{p:.2g}}' writes it); yours: {sentence!r}")
    first = float(np.median(a)) >= float(np.median(b))
    winner, loser = (name_a, name_b) if first else (name_b, name_a)
    if p < alpha and f"{winner} beats {loser}" not in sentence:
        return (f"p = {p:.2g} < {alpha}: the conclusion must say '{winner} beats {loser}' (the higher median "
                f"wins); yours: {sentence!r}")
    if p >= alpha and "no significant difference" not in sentence:
        return (f"p = {p:.2g} >= {alpha}: the conclusion must say 'no significant difference' (a p-value above "
                f"alpha is no evidence either way); yours: {sentence!r}")
    return None


def _compare_body(fn):
    def body(report):
        got = []
        for label, a, b, na, nb, alpha in compare_cases():
            value = fn(list(a), list(b), na, nb, alpha)
            if value is None:
                return report.fail("your function returned None: did you forget the `return`?")
            if not isinstance(value, tuple) or len(value) != 3:
                return report.fail(f"return three values, (u, p, sentence), got {value!r:.80}")
            got.append(value)
        for (u, p, _), (label, a, b, *_) in zip(got, compare_cases()):
            eu, ep, _ = reference_compare_optimisers(a, b)
            if not (np.isclose(float(u), eu) and np.isclose(float(p), ep)):
                for message, mistaken in _compare_variants():
                    if all(np.allclose((float(g[0]), float(g[1])), mistaken(c[1], c[2]))
                           for g, c in zip(got, compare_cases())):
                        return report.fail(message)
                return report.fail(f"for {label}, a = {a}, b = {b}: expected U = {eu:g} and p = {ep:.4f}, got "
                                   f"U = {float(u):g} and p = {float(p):.4f}.")
        for (u, p, sentence), (label, a, b, na, nb, alpha) in zip(got, compare_cases()):
            problem = _sentence_problem(sentence, a, b, na, nb, float(p), alpha)
            if problem:
                return report.fail(f"for {label}: {problem}")
        for (u, p, sentence), (label, *_) in zip(got, compare_cases()):
            report.expect(True, f"{label}: U = {float(u):g}, {sentence}", "")
    return body


def check_compare_optimisers(compare_optimisers) -> bool:
    """Check the student's ``compare_optimisers(a, b, name_a, name_b, alpha)``; prints what passes or what to fix."""
    return check_function(COMPARE, compare_optimisers, "compare_optimisers(a, b, name_a, name_b, alpha)",
                          _compare_body)


def use_compare_optimisers(fn):
    """The comparison the notebook goes on with: the student's once it passes, else the reference."""
    return yours_or_reference(COMPARE, fn, reference_compare_optimisers, check_compare_optimisers)

