"""Self-check for notebook 06's exercise: when did a run first beat a threshold?

``check_first_generation(fn)``: ``fn(history, threshold)`` takes a run's history
(a list of records as ``EvolutionResult.history`` has them: dicts with
``"generation"``, ``"best_fitness"``, ``"mean_fitness"``, ...) and a number, and
returns the ``"generation"`` of the first record whose best fitness is strictly
above the threshold, or None if no generation beats it. A generation whose
fitness was not finite has ``best_fitness`` None and beats nothing.

The check tries the usual mistakes (>= for >, counting from 1, the list position
for the record's generation, the mean for the best, the fitness for the
generation, the last for the first, -1 for None, crashing on None) and names the
one the answer matches.
"""

from __future__ import annotations

import copy

from quadlib.course.experiments.evolved_gaits import first_generation_beating
from quadlib.course.selfcheck import check_function

TITLE = "first_generation_beating"


def record(generation: int, best, mean=None) -> dict:
    """A history record as the engine writes it (the fields the exercise reads, and a few more)."""
    return {"generation": generation, "best_fitness": best,
            "mean_fitness": (None if best is None else best / 2) if mean is None else mean,
            "worst_fitness": None if best is None else -1.0, "evaluations": 28, "nonfinite": 0,
            "best_genome": [0.12] + [1.0] * 25}


def history(bests, start: int = 0, means=None) -> list[dict]:
    means = means or [None] * len(bests)
    return [record(start + i, b, m) for i, (b, m) in enumerate(zip(bests, means))]


def cases() -> list[tuple[str, list, float]]:
    """(description, history, threshold): each with a known answer, ``first_generation_beating``'s."""
    climbing = [0.8, 1.1, 1.1, 2.3, 2.3, 2.9, 3.4, 3.4]
    return [
        ("a climbing run, threshold 2.5", history(climbing), 2.5),
        ("a run whose best reaches the threshold exactly (2.3) before it beats it", history(climbing), 2.3),
        ("a run that never beats the threshold", history(climbing), 5.0),
        ("a run beating the threshold at its first generation", history(climbing), 0.5),
        ("a run whose first generation had no finite fitness (best_fitness None)", history([None, 0.4, 1.5]), 1.0),
        ("a run whose mean beats the threshold before its best does (impossible, but a check of which you read)",
         history([1.0, 1.2, 3.0], means=[2.6, 2.7, 2.8]), 2.5),
        ("the last 4 generations of a longer run (history[10:]: generations 10 to 13)",
         history([3.0, 3.1, 4.2, 4.2], start=10), 4.0),
    ]


def _strict_index(hist, t):
    return next((i for i, r in enumerate(hist) if r["best_fitness"] is not None and r["best_fitness"] > t), None)


def _mistakes():
    def first(hist, t, key="best_fitness", strict=True):
        for r in hist:
            v = r[key]
            if v is not None and (v > t if strict else v >= t):
                return r
        return None

    def gen(r, shift=0):
        return None if r is None else r["generation"] + shift

    return [
        ("'beats' means strictly above: use best_fitness > threshold. A generation that only equals the "
         "threshold has not beaten it.", lambda h, t: gen(first(h, t, strict=False))),
        ("you counted generations from 1: the history's 'generation' counts from 0 (generation 0 is the "
         "first, random population). Return the record's 'generation' as it is.",
         lambda h, t: gen(first(h, t), 1)),
        ("you returned the position in the list, not the record's 'generation': they differ when a history "
         "does not start at generation 0 (e.g. history[10:], or a run resumed from a checkpoint).",
         _strict_index),
        ("you read the mean fitness: the run beats a threshold when its *best* individual does "
         "(record['best_fitness']).", lambda h, t: gen(first(h, t, key="mean_fitness"))),
        ("you returned the fitness that beat the threshold: return the generation at which it did "
         "(record['generation']).", lambda h, t: None if first(h, t) is None else first(h, t)["best_fitness"]),
        ("you returned the last generation above the threshold: return the first (stop at the first record "
         "that beats it).", lambda h, t: next((r["generation"] for r in reversed(h)
                                               if r["best_fitness"] is not None and r["best_fitness"] > t), None)),
        ("when no generation beats the threshold, return None (not -1: -1 reads like a generation number, "
         "and Python's lists take -1 as the last item).",
         lambda h, t: -1 if first(h, t) is None else gen(first(h, t))),
    ]


def _explain(exc: Exception) -> str:
    if isinstance(exc, TypeError) and "NoneType" in str(exc):
        return ("your function compared None with a number: a generation whose simulations all blew up has "
                "best_fitness None. Skip such records (`if r['best_fitness'] is not None and ...`).")
    if isinstance(exc, StopIteration):
        return ("next(...) raised StopIteration: no generation beat the threshold. Give next a default, "
                "next((...), None), so that the function returns None.")
    if isinstance(exc, KeyError):
        return f"your function looked for the key {exc} in a record: the keys are 'generation', 'best_fitness', ..."
    return f"your code raised {type(exc).__name__}: {exc}"


def _body(fn):
    def body(report):
        answers = []
        for description, hist, threshold in cases():
            given = copy.deepcopy(hist)
            try:
                answer = fn(given, threshold)
            except NotImplementedError:
                raise
            except Exception as exc:  # the student's code crashed: say why in plain words
                return report.fail(_explain(exc))
            if given != hist:
                return report.fail("your function changed the history it was given: read it, do not modify it "
                                   "(it is the saved run).")
            answers.append(answer)
        expected = [first_generation_beating(h, t) for _, h, t in cases()]
        if answers == expected and all(a is None or type(a) is int or hasattr(a, "__index__") for a in answers):
            report.expect(True, f"it gives the right generation for {len(expected)} histories, among them a tie "
                                "with the threshold (a tie does not beat it) and a slice of a longer run.", "")
            report.expect(True, "it returns None for a run that never beats the threshold.", "")
            report.expect(True, "it skips a generation with no finite fitness (best_fitness None).", "")
            return
        for message, mistaken in _mistakes():
            if all(a == mistaken(h, t) for a, (_, h, t) in zip(answers, cases())):
                return report.fail(message)
        for a, e, (description, _, threshold) in zip(answers, expected, cases()):
            if a != e:
                return report.fail(f"for {description}: expected {e!r}, got {a!r}.")
        report.fail("return a whole number (the record's 'generation') or None.")
    return body


def check_first_generation(first_generation) -> bool:
    """Check the student's ``first_generation(history, threshold)``; prints what passes or what to fix."""
    return check_function(TITLE, first_generation, "first_generation(history, threshold)", _body)
