"""Self-checks for notebook 06's exercises: a pool evaluator, a threshold in a history, a fitness of one's own.

- ``check_evaluate_in_pool(fn)``: ``fn(spec, genomes, workers=2)`` maps genomes to their
  fitness (``quadlib.worlds.spec.fitness_of(spec, genome)``) on a pool of ``workers``
  processes kept for the whole batch, and returns the fitness as a float array in the
  genomes' order. The check runs it on a probe world whose "fitness" says which process
  ran which genome (no physics: a second or two), and names the usual mistakes: the
  completion order for the genomes' order, the work done in this process (no pool, or
  threads), a new pool per genome.
- ``check_first_generation(fn)``: ``fn(history, threshold)`` takes a run's history
  (a list of records as ``EvolutionResult.history`` has them: dicts with
  ``"generation"``, ``"best_fitness"``, ``"mean_fitness"``, ...) and a number, and
  returns the ``"generation"`` of the first record whose best fitness is strictly
  above the threshold, or None if no generation beats it. A generation whose
  fitness was not finite has ``best_fitness`` None and beats nothing. The check tries
  the usual mistakes (>= for >, counting from 1, the list position for the record's
  generation, the mean for the best, the fitness for the generation, the last for the
  first, -1 for None, crashing on None) and names the one the answer matches.
- ``check_straight_distance(fn)``: ``fn(trajectory)`` scores a torso path ((n, 2) or
  (n, 3) positions, m) by its net horizontal displacement times its straightness (net
  displacement / path length in the ground plane), i.e. displacement**2 / path length, m;
  0 for a body that never moved. Checked on paths with known answers.

``use_...(fn)``: the implementation the notebook goes on with (the student's once its check
passes, else the reference, saying so). ``SOLVED_BY``: the library's names that solve one of
these exercises; the notebook never mentions them.
"""

from __future__ import annotations

import contextlib
import copy
import io
import math
import os
import time

import numpy as np

from quadlib.course.selfcheck import check_function, yours_or_reference

SOLVED_BY = ("PoolEvaluator", "ExecutorEvaluator", "DaskEvaluator", "make_evaluator", "run_chunks",
             "first_generation_beating")

TITLE = "first_generation"  # the student's function, as the feedback names it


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
    """(description, history, threshold): each with a known answer, the library's."""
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


def _plain(value) -> str:
    """A number as plain digits (never ``np.int64(3)``), None as None, anything else as its repr."""
    if value is None or isinstance(value, bool):
        return repr(value)
    try:
        number = float(value)
    except (TypeError, ValueError):
        return repr(value)
    return f"{number:.4g}"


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
        expected = [_reference_first_generation(h, t) for _, h, t in cases()]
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
                return report.fail(f"for {description}: expected {_plain(e)}, got {_plain(a)}.")
        report.fail("return a whole number (the record's 'generation') or None.")
    return body


def check_first_generation(first_generation) -> bool:
    """Check the student's ``first_generation(history, threshold)``; prints what passes or what to fix."""
    return check_function(TITLE, first_generation, "first_generation(history, threshold)", _body)


def _reference_first_generation(history, threshold):
    from quadlib.course.experiments.evolved_gaits import first_generation_beating

    return first_generation_beating(history, threshold)


def use_first_generation(first_generation):
    """The student's ``first_generation`` once it passes its check, else the library's."""
    return yours_or_reference("first_generation", first_generation, _reference_first_generation,
                              check_first_generation)


# -- the pool evaluator ---------------------------------------------------------------------------
POOL_TITLE = "evaluate_in_pool"
PROBE_WORLD = f"{__name__}:ProbeWorld"
PROBE_CODES = (1, 2, 3, 4, 5, 6)  # one label per probe genome (its force gene x 100)
SLOW_FIRST_S, OTHERS_S = 0.4, 0.05  # s a probe "simulation" takes: the first genome finishes last
_CODE = 1000  # a probe's fitness is pid * 1000 + the genome's code


class ProbeWorld:
    """A world without physics for the pool check: its final x says which process ran which genome.

    ``final_position(gait)`` waits ``gait.max_angle[0] / 100`` s (so the genomes finish in
    an order of the check's choosing) and returns ``(pid * 1000 + code, 0, 0)``, where pid is
    the process that ran it and code ``round(gait.force * 100)``, the genome's label. Scored
    by |x| - |y|, the "fitness" carries both.
    """

    def __init__(self, morphology=None):
        self.morphology = morphology

    def final_position(self, gait, steps: int = 1) -> np.ndarray:
        time.sleep(float(gait.max_angle[0]) / 100)
        return np.array([os.getpid() * _CODE + round(gait.force * 100), 0.0, 0.0])


def probe_genome(code: int, seconds: float) -> np.ndarray:
    """A genome the probe world labels ``code`` and takes ``seconds`` over (within the paper's bounds)."""
    genome = np.full(26, 1.0)
    genome[0], genome[1], genome[2] = 0.12, code / 100, seconds * 100
    return genome


def probe_batch() -> tuple:
    """(spec, genomes): the probe world and one genome per code, the first one the slowest."""
    from quadlib.worlds.spec import WorldSpec

    genomes = np.array([probe_genome(code, SLOW_FIRST_S if i == 0 else OTHERS_S)
                        for i, code in enumerate(PROBE_CODES)])
    return WorldSpec(PROBE_WORLD, steps=1), genomes


def _decode(fitness) -> tuple[list[int], list[int]]:
    values = [int(round(v)) for v in fitness]
    return [v // _CODE for v in values], [v % _CODE for v in values]


def _pool_body(fn, workers: int = 2):
    def body(report):
        spec, genomes = probe_batch()
        given = genomes.copy()
        result = fn(spec, genomes, workers=workers)
        if result is None:
            return report.fail("your function returned None: return the fitness, one number per genome "
                               "(e.g. np.array(fitness)).")
        if not isinstance(result, np.ndarray):
            return report.fail(f"return a numpy array of floats (np.array(fitness, dtype=float)), not "
                               f"{type(result).__name__}: the cells below compare arrays.")
        if not np.array_equal(genomes, given):
            return report.fail("your function changed the genomes it was given: read them, do not modify them.")
        if result.shape != (len(genomes),):
            return report.fail(f"for {len(genomes)} genomes return {len(genomes)} fitness values (shape "
                               f"({len(genomes)},)), got shape {result.shape}.")
        if not np.all(np.isfinite(result)):
            return report.fail("some fitness values are not finite: compute each with fitness_of(spec, genome).")
        pids, codes = _decode(result)
        if sorted(codes) != sorted(PROBE_CODES):
            return report.fail("the values are not the genomes' fitness: compute each with "
                               "fitness_of(spec, genome), with the spec you were given.")
        if codes != list(PROBE_CODES):
            return report.fail("the fitness values come back in the order the workers finished, not in the "
                               "genomes' order (the first genome here is the slowest): collect the futures in "
                               "the order you submitted them (pool.map keeps it; as_completed does not).")
        report.expect(True, "one fitness per genome, as a float array, in the genomes' order (the slowest "
                            "genome first).", "")
        if os.getpid() in pids:
            return report.fail("the genomes ran in this process, not in worker processes: threads (and a plain "
                               "loop) share this process's pid. Use concurrent.futures.ProcessPoolExecutor.")
        report.expect(True, "the genomes ran in worker processes, not in the notebook's.", "")
        if len(set(pids)) > workers:
            return report.fail(f"{len(set(pids))} different processes ran {len(genomes)} genomes with "
                               f"workers={workers}: make one pool of `workers` processes for the whole batch "
                               f"(a `with ProcessPoolExecutor(...)` around all the submits), not one per genome.")
        report.expect(True, f"at most {workers} processes ran the whole batch: one pool, kept for it.", "")
    return body


_pool_passed: dict = {}  # function -> its report: checking one starts processes, so a pass is kept


def check_evaluate_in_pool(evaluate_in_pool) -> bool:
    """Check the student's ``evaluate_in_pool(spec, genomes, workers=2)``; prints what passes or what to fix.

    A pass is kept for that function object (the check starts processes): the fallback's
    quiet re-check does not start them again. A redefined function is a new object, checked
    afresh, and so is one that failed.
    """
    try:
        if evaluate_in_pool in _pool_passed:
            print(_pool_passed[evaluate_in_pool], end="")
            return True
    except TypeError:  # not hashable: not a function either; check_function says so
        pass
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        passed = check_function(POOL_TITLE, evaluate_in_pool, "evaluate_in_pool(spec, genomes, workers=2)",
                                _pool_body)
    if passed:
        _pool_passed[evaluate_in_pool] = out.getvalue()
    print(out.getvalue(), end="")
    return passed


def _reference_evaluate_in_pool(spec, genomes, workers: int = 2) -> np.ndarray:
    from quadlib.evolution.evaluators import PoolEvaluator

    genomes = np.asarray(genomes, dtype=float)
    if len(genomes) == 0:
        return np.zeros(0)
    with PoolEvaluator(spec, workers=workers) as pool:
        return pool.evaluate(genomes)


def use_evaluate_in_pool(evaluate_in_pool):
    """The student's ``evaluate_in_pool`` once it passes its check, else the library's process pool."""
    return yours_or_reference("evaluate_in_pool", evaluate_in_pool, _reference_evaluate_in_pool,
                              check_evaluate_in_pool)


# -- a fitness of one's own: distance, penalised for wandering ------------------------------------------
FITNESS_TITLE = "straight_distance"
STILL = "a body that never moved has path length 0: return 0.0 for it (check the path length before dividing)."


def _reference_straight_distance(trajectory) -> float:
    xy = np.asarray(trajectory, dtype=float)[:, :2]
    path = float(np.hypot(*np.diff(xy, axis=0).T).sum())
    if path == 0:
        return 0.0
    net = math.hypot(*(xy[-1] - xy[0]))
    return net * net / path


def _line(n: int = 400, length: float = 4.0, bob: float = 0.02) -> np.ndarray:
    """A straight walk of ``length`` m along -x, the torso bobbing ``bob`` m up and down."""
    s = np.linspace(0.0, 1.0, n)
    return np.column_stack([-length * s, np.zeros(n), 0.25 + bob * np.sin(2 * np.pi * 20 * s)])


def _arc(n: int = 400, radius: float = 2.0) -> np.ndarray:
    """A quarter circle of ``radius`` m: net distance radius * sqrt(2), path length pi * radius / 2."""
    a = np.linspace(0.0, np.pi / 2, n)
    return np.column_stack([radius * np.sin(a), radius * (1 - np.cos(a)), np.full(n, 0.25)])


def fitness_cases() -> list[tuple[str, np.ndarray, float]]:
    """(description, trajectory, the answer): paths whose displacement**2 / path length is known."""
    there = np.linspace(0.0, 2.0, 101)
    back_and_forth = np.column_stack([np.concatenate([there, there[::-1][1:]]), np.zeros(201), np.full(201, 0.25)])
    still = np.tile([0.3, -0.1, 0.25], (50, 1))
    zigzag = np.column_stack([np.arange(5.0), [0.0, 0.75, 0.0, 0.75, 0.0], np.full(5, 0.25)])
    return [
        ("a straight 4 m walk along -x, the torso bobbing 2 cm up and down", _line(), 4.0),
        ("a quarter circle of radius 2 m (net 2.83 m, path 3.14 m)", _arc(), _reference_straight_distance(_arc())),
        ("2 m out and 2 m back to the start", back_and_forth, 0.0),
        ("a body that never moved (path length 0)", still, 0.0),
        ("a zig-zag of four 1.25 m legs, 4 m net along x (positions as (n, 2), x and y only)",
         zigzag[:, :2], 16 / 5),
    ]


def _fitness_mistakes():
    def xyz_path(t):
        t = np.asarray(t, float)
        path = float(np.linalg.norm(np.diff(t, axis=0), axis=1).sum())
        return 0.0 if path == 0 else float(np.linalg.norm(t[-1, :2] - t[0, :2])) ** 2 / path

    def parts(t):
        xy = np.asarray(t, float)[:, :2]
        return math.hypot(*(xy[-1] - xy[0])), float(np.hypot(*np.diff(xy, axis=0).T).sum())

    return [
        ("you returned the net displacement: multiply it by the straightness (displacement / path length), "
         "so that a wandering path scores less than a straight one.", lambda t: parts(t)[0]),
        ("you returned the straightness (displacement / path length) alone: multiply it by the displacement, "
         "so that the score is in metres and a long walk beats a short one.",
         lambda t: parts(t)[0] / parts(t)[1] if parts(t)[1] else 0.0),
        ("you returned the path length: the score is displacement**2 / path length.", lambda t: parts(t)[1]),
        ("measure the path in the ground plane, x and y only (columns 0 and 1): the torso's bobbing up and "
         "down is not travel.", xyz_path),
        ("you used only x for the net displacement: it is the distance from the first to the last position "
         "in the ground plane, sqrt(dx**2 + dy**2).",
         lambda t: 0.0 if not parts(t)[1] else (np.asarray(t, float)[-1, 0] - np.asarray(t, float)[0, 0]) ** 2
         / parts(t)[1]),
    ]


def _fitness_body(fn, cases):
    def body(report):
        answers = []
        for description, trajectory, _ in cases:
            given = trajectory.copy()
            try:
                with np.errstate(divide="ignore", invalid="ignore"):
                    answer = fn(given)
            except ZeroDivisionError:
                return report.fail(f"{STILL} Your function divided by it ({description}).")
            if not np.array_equal(given, trajectory):
                return report.fail("your function changed the trajectory it was given: read it, do not modify it.")
            if answer is None:
                return report.fail("your function returned None: return the score, a float in metres.")
            answers.append(float(answer))
        for (description, _, expected), answer in zip(cases, answers):
            if description.startswith("a body that never moved") and not math.isfinite(answer):
                return report.fail(f"{STILL} 0 / 0 is not a number.")
        if all(math.isclose(a, e, rel_tol=1e-6, abs_tol=1e-9) for a, (_, _, e) in zip(answers, cases)):
            report.expect(True, f"it scores {len(cases)} paths as expected: a straight walk its distance, a "
                                "curve less, out-and-back and standing still 0.", "")
            return
        for message, mistaken in _fitness_mistakes():
            with np.errstate(divide="ignore", invalid="ignore"):
                if all(math.isclose(a, float(mistaken(t)), rel_tol=1e-6, abs_tol=1e-9)
                       for a, (_, t, _) in zip(answers, cases)):
                    return report.fail(message)
        for answer, (description, _, expected) in zip(answers, cases):
            if not math.isclose(answer, expected, rel_tol=1e-6, abs_tol=1e-9):
                return report.fail(f"for {description}: expected {expected:.4f} m, got {answer:.4f}.")
    return body


def check_straight_distance(straight_distance) -> bool:
    """Check the student's ``straight_distance(trajectory)`` on paths with known answers."""
    return check_function(FITNESS_TITLE, straight_distance, "straight_distance(trajectory)",
                          lambda fn: _fitness_body(fn, fitness_cases()))


def random_walks(seed: int = 6, count: int = 5) -> list[tuple[str, np.ndarray, float]]:
    """Random torso paths (a drifting random walk, ``seed``), each with the reference's score."""
    rng = np.random.default_rng(seed)
    walks = []
    for k in range(count):
        steps = rng.normal([-0.02, 0.003 * k, 0.0], [0.01, 0.01, 0.004], size=(300, 3))
        path = np.cumsum(steps, axis=0) + [0.0, 0.0, 0.25]
        walks.append((f"random walk {k + 1} of {count} (seed {seed})", path, _reference_straight_distance(path)))
    return walks


def check_straight_distance_hidden(straight_distance) -> bool:
    """The hidden check: random paths, scored against the reference."""
    return check_function(FITNESS_TITLE, straight_distance, "straight_distance(trajectory)",
                          lambda fn: _fitness_body(fn, random_walks()))


def use_straight_distance(straight_distance):
    """The student's ``straight_distance`` once it passes its check, else the reference."""
    return yours_or_reference("straight_distance", straight_distance, _reference_straight_distance,
                              check_straight_distance)
