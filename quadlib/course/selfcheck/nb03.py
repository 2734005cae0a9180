"""Self-checks for notebook 03's exercises: the paper's GA, one part at a time.

The four exercises, each with its check, its ``use_...`` fallback (the cells below an exercise
go on with the student's function once it passes, else with the reference) and its reference:

- ``check_roulette``: ``roulette_pair(rng, fitness) -> (i, j)``, fitness-proportional selection
  with the paper's weights (fitness minus the generation's minimum), checked statistically, then
  for drawing from the given generator only (one seed, one run), NaN/inf fitness (weight 0) and
  all-zero weights (section "roulette" below). ``draws_like_reference`` says whether it also
  draws quadlib's pairs bit for bit (then a GA made of the student's parts is quadlib's run).
- ``check_crossover``: the two-cut crossover, bit for bit (below).
- ``check_mutation``: the paper's point mutation, bit for bit plus its statistics, always a copy
  (section "mutation").
- ``check_next_generation``: elites, children, immigrants in the library's draw order
  (section "generation").

``SOLVED_BY`` names the library functions that solve one of these exercises: the notebook's cells
never mention them; it runs the library's GA only through ``library_ga_curve``.

``check_crossover(fn)``: ``fn(rng, p1, p2)`` takes a ``numpy.random.Generator`` and
two parent genomes (numpy arrays of 26 floats) and returns the two children of
the paper's listing (Figure 2)::

    cut1 = randint(0, len(p1) - 1)          # numpy: the high end is excluded
    cut2 = randint(cut1 + 1, len(p1))
    off1 = p1[0:cut1 + 1] + p2[cut1 + 1:cut2 + 1] + p1[cut2 + 1:]
    off2 = p2[0:cut1 + 1] + p1[cut1 + 1:cut2 + 1] + p2[cut2 + 1:]

With the same generator it must give the same children as
``quadlib.evolution.operators.two_cut_crossover``, bit for bit, so that it can
replace it in a ``GAConfig`` and the GA's run stays the same. The check tries
the usual mistakes (off-by-one cut ranges and slices, parents mixed the wrong
way, lists instead of arrays, numpy's ``+``, the global random state) and names
the one the answer matches.
"""

from __future__ import annotations

import numpy as np

from quadlib.bounds import GeneBounds
from quadlib.evolution.operators import point_mutation, select_parents, selection_weights, two_cut_crossover
from quadlib.course.selfcheck import check_function, yours_or_reference

SOLVED_BY = ("select_parents", "selection_weights", "selection_probabilities", "two_cut_crossover",
             "point_mutation", "GeneticAlgorithm", "evolve")

TITLE = "two_cut_crossover"
N = 26
SEEDS = range(40)  # with 25 possible first cuts, 40 seeds reach both ends of the ranges


def parent_pairs() -> list[tuple[np.ndarray, np.ndarray]]:
    """Parents whose genes tell where each child gene came from: 0..25 and 100..125, then real genomes."""
    marked = (np.arange(N, dtype=float), 100.0 + np.arange(N))
    real = GeneBounds.paper().sample(np.random.default_rng(7), 2)
    return [marked, (real[0], real[1])]


def _cat(*parts):
    return np.concatenate(parts)


def _mistakes():
    """(message, fn) for the usual mistakes; each fn draws from the rng the way the mistake would."""
    def slices_without_plus_one(rng, p1, p2):
        c1 = int(rng.integers(0, N - 1))
        c2 = int(rng.integers(c1 + 1, N))
        return _cat(p1[:c1], p2[c1:c2], p1[c2:]), _cat(p2[:c1], p1[c1:c2], p2[c2:])

    def inclusive_high(rng, p1, p2):
        c1 = int(rng.integers(0, N))
        c2 = int(rng.integers(c1 + 1, N + 1))
        return _paper_children(p1, p2, c1, c2)

    def cut2_may_equal_cut1(rng, p1, p2):
        c1 = int(rng.integers(0, N - 1))
        c2 = int(rng.integers(c1, N))
        return _paper_children(p1, p2, c1, c2)

    def children_swapped(rng, p1, p2):
        a, b = two_cut_crossover(rng, p1, p2)
        return b, a

    def second_child_not_mirrored(rng, p1, p2):
        a, _ = two_cut_crossover(rng, p1, p2)
        return a, np.array(p2, dtype=float)

    def both_children_the_same(rng, p1, p2):
        a, _ = two_cut_crossover(rng, p1, p2)
        return a, a.copy()

    def one_cut_only(rng, p1, p2):
        c1 = int(rng.integers(0, N - 1))
        int(rng.integers(c1 + 1, N))
        return _cat(p1[:c1 + 1], p2[c1 + 1:]), _cat(p2[:c1 + 1], p1[c1 + 1:])

    return [
        ("your children swap genes cut1 .. cut2 - 1: the cuts fall *after* gene cut1 and after gene cut2. "
         "The paper's slices are [0:cut1 + 1], [cut1 + 1:cut2 + 1] and [cut2 + 1:], so genes cut1 + 1 .. cut2 "
         "are swapped.", slices_without_plus_one),
        ("your cuts are drawn one too high: numpy's rng.integers(low, high), like the paper's np.random.randint, "
         "excludes high. Draw cut1 = rng.integers(0, len(p1) - 1) and cut2 = rng.integers(cut1 + 1, len(p1)), "
         "not with high + 1 (Python's random.randint includes its high end; numpy's does not).", inclusive_high),
        ("cut2 must come after cut1: draw it with rng.integers(cut1 + 1, len(p1)). With rng.integers(cut1, ...) "
         "the two cuts can coincide, and then the children are copies of their parents.", cut2_may_equal_cut1),
        ("your children come out in the other order: child 1 starts with parent 1's genes "
         "(off1 = p1[:cut1 + 1] + p2[cut1 + 1:cut2 + 1] + p1[cut2 + 1:]); return (off1, off2).", children_swapped),
        ("child 2 is parent 2 unchanged: it must be child 1's mirror, parent 2's genes outside the cuts and "
         "parent 1's between them (off2 = p2[:cut1 + 1] + p1[cut1 + 1:cut2 + 1] + p2[cut2 + 1:]).",
         second_child_not_mirrored),
        ("both children are the same genome: child 2 is the mirror of child 1, taking parent 2's genes outside "
         "the cuts and parent 1's between them.", both_children_the_same),
        ("after the second cut child 1 must go back to parent 1's genes (p1[cut2 + 1:]): the two-cut crossover "
         "swaps only the middle part, yours swaps everything after cut1.", one_cut_only),
    ]


def _paper_children(p1, p2, c1, c2):
    return (_cat(p1[:c1 + 1], p2[c1 + 1:c2 + 1], p1[c2 + 1:]), _cat(p2[:c1 + 1], p1[c1 + 1:c2 + 1], p2[c2 + 1:]))


def _state(rng) -> dict:
    return rng.bit_generator.state


def _children(result):
    """The two children as float arrays, or a message saying why the result is not two children."""
    if result is None:
        return None, "your function returned None: did you forget the `return`?"
    if not isinstance(result, (tuple, list)) or len(result) != 2:
        kind = type(result).__name__
        return None, (f"return the two children as a pair, (child1, child2); you returned a {kind}"
                      + (f" of length {len(result)}" if hasattr(result, "__len__") else "") + ".")
    kids = []
    for child in result:
        arr = np.asarray(child, dtype=float)
        if arr.shape != (N,):
            return None, (f"a child has shape {arr.shape}, expected ({N},): 26 genes. If you copied the paper's "
                          "listing as it is: `+` joins Python lists, but on numpy arrays it adds element by "
                          "element (and broadcasts a slice of length 1). Join the parts with np.concatenate([...]).")
        kids.append(arr)
    return kids, None


def _same(a, b) -> bool:
    return all(np.array_equal(x, y) for x, y in zip(a, b))


def _explain_exception(exc: Exception) -> str:
    text = str(exc)
    if isinstance(exc, ValueError) and "broadcast" in text:
        return ("numpy could not add your slices (" + text + "). The paper's listing joins Python lists with `+`; "
                "on numpy arrays `+` adds element by element. Join the three parts with np.concatenate([...]).")
    if isinstance(exc, ValueError) and ("high <= 0" in text or "low >= high" in text or "high - low" in text):
        return ("a draw had an empty range (" + text + "): cut1 can be at most len(p1) - 2, so that cut2 has room "
                "after it. Draw cut1 = rng.integers(0, len(p1) - 1), then cut2 = rng.integers(cut1 + 1, len(p1)).")
    return f"your code raised {type(exc).__name__}: {text}"


def _first_difference(fn, report) -> None:
    """No listed mistake matched: show the first seed where the children differ, with quadlib's cuts."""
    p1, p2 = parent_pairs()[0]
    for seed in SEEDS:
        rng = np.random.default_rng(seed)
        c1 = int(rng.integers(0, N - 1))
        c2 = int(rng.integers(c1 + 1, N))
        expected = _paper_children(p1, p2, c1, c2)
        kids, _ = _children(fn(np.random.default_rng(seed), p1.copy(), p2.copy()))
        if kids is not None and not _same(kids, expected):
            from_p2 = np.flatnonzero(kids[0] >= 100).tolist()
            report.fail(f"with rng = np.random.default_rng({seed}) and parents 0..25 and 100..125, quadlib draws "
                        f"cut1 = {c1}, cut2 = {c2}, so child 1 takes genes {c1 + 1} to {c2} from parent 2. Your "
                        f"child 1 takes genes {from_p2} from parent 2 (child 1: {kids[0].astype(int).tolist()}).")
            return
    report.fail("your children differ from quadlib's, but not on the marked parents: look at the real genomes "
                "(are you rounding, or changing the genes' values?)")


def _body(fn):
    def body(report):
        outputs, lists_returned, parents_changed, extra_draws, no_draws = [], False, False, False, False
        for p1, p2 in parent_pairs():
            for seed in SEEDS:
                a, b = p1.copy(), p2.copy()
                rng = np.random.default_rng(seed)
                before = _state(rng)
                try:
                    result = fn(rng, a, b)
                except NotImplementedError:
                    raise  # run_check says: replace the stub
                except Exception as exc:  # the student's code crashed: name the likely cause
                    return report.fail(_explain_exception(exc))
                kids, problem = _children(result)
                if problem:
                    return report.fail(problem)
                lists_returned |= any(isinstance(child, list) for child in result)
                parents_changed |= not (np.array_equal(a, p1) and np.array_equal(b, p2))
                reference_rng = np.random.default_rng(seed)
                expected = two_cut_crossover(reference_rng, p1, p2)
                no_draws |= _state(rng) == before
                extra_draws |= _same(kids, expected) and _state(rng) != _state(reference_rng)
                outputs.append((seed, p1, p2, kids, expected))
        right = all(_same(kids, expected) for *_, kids, expected in outputs)
        if no_draws and not right:
            return report.fail("your function did not draw anything from the rng it was given: draw the cuts "
                               "with rng.integers(...), not np.random or the random module. Then the same seed "
                               "gives the same children, and a GA run can be repeated.")
        if right:
            report.expect(True, f"it gives quadlib's children for {len(SEEDS)} seeds and 2 pairs of parents, "
                                "so the cut ranges and the slices are the paper's.", "")
            report.expect(not extra_draws, "it draws exactly the two cuts from the rng (a GA using it makes the "
                                           "same run as quadlib's).",
                          "the children are right, but your function draws more random numbers than the two cuts: "
                          "everything the GA draws after it (mutations, the next pairs) would change.")
            report.expect(not parents_changed, "it leaves the parents unchanged.",
                          "your function changes the parents it was given (in place): build new arrays for the "
                          "children, e.g. with np.concatenate, so the parents stay in the population as they were.")
            report.expect(not lists_returned, "it returns numpy arrays.",
                          "the genes are right, but the children are Python lists: quadlib's genomes are numpy "
                          "arrays (the GA stacks them into a population array). Return np.concatenate([...]).")
            return
        for message, mistaken in _mistakes():
            try:
                matches = all(_same(kids, mistaken(np.random.default_rng(seed), p1, p2))
                              for seed, p1, p2, kids, _ in outputs)
            except ValueError:  # the mistake cannot even run on these cuts: it is not this one
                matches = False
            if matches:
                return report.fail(message)
        _first_difference(fn, report)
    return body


def check_crossover(crossover) -> bool:
    """Check the student's ``crossover(rng, p1, p2) -> (child1, child2)``; prints what passes or what to fix."""
    return check_function(TITLE, crossover, "crossover(rng, p1, p2)", _body)


def use_crossover(crossover):
    """The crossover the cells below the exercise use: the student's once it passes, else quadlib's."""
    return yours_or_reference("crossover", crossover, two_cut_crossover, check_crossover)


# == roulette ==========================================================================================
# roulette_pair(rng, fitness) -> (i, j): two distinct indices, each drawn with weight fitness - min
# (the paper's driver, docs/reference-model.md "Genetic algorithm (the driver)"); the second from the
# others, its weights renormalised; uniform over the individuals left when their weights are all 0.
ROULETTE = "roulette_pair"
ROULETTE_DRAWS = 4000  # pairs per statistical test; a share's standard error is at most 0.008
ROULETTE_TOLERANCE = 0.035  # about 4.5 standard errors: a right answer passes, a wrong rule does not
ROULETTE_FITNESS = np.array([5.0, 2.0, 1.0, 3.0, 4.0, 2.5])  # one minimum (#2), shares all different
ROULETTE_NONFINITE = np.array([3.0, np.nan, 1.0, np.inf, 2.0, 5.0, -np.inf])  # NaN and +/-inf: weight 0
ROULETTE_SEEDS = (3, 4)  # two generators: the same seed twice must give the same pairs, the two seeds others


def _num(x) -> str:
    """A fitness as a plain number for a message (nan and inf included)."""
    return f"{float(x):.4g}"


def draws_like_reference(roulette_pair, pairs: int = 60) -> bool:
    """True when ``roulette_pair`` draws quadlib's pairs from the same seeds, bit for bit.

    The roulette check is statistical, so a right roulette may draw other numbers (``rng.random()``
    and a cumulative sum, say); then a GA using it makes a different run than quadlib's.
    """
    cases = (ROULETTE_FITNESS, np.array([0.0, 0.0, 5.0, 0.0]), np.full(4, 1.5))
    try:
        for seed, fitness in enumerate(cases):
            mine, ref = np.random.default_rng(seed), np.random.default_rng(seed)
            for _ in range(pairs):
                a = roulette_pair(mine, fitness.copy())
                if tuple(int(v) for v in a) != reference_roulette_pair(ref, fitness.copy()):
                    return False
    except Exception:
        return False
    return True


def reference_roulette_pair(rng: np.random.Generator, fitness) -> tuple[int, int]:
    """quadlib's selection for one pair: the same draws as one row of ``select_parents``."""
    i, j = select_parents(rng, fitness, 1)[0]
    return int(i), int(j)


def pair_shares(fitness) -> tuple[np.ndarray, np.ndarray]:
    """Exact chance that each individual is the first, and the second, of a pair (fitness - min weights).

    NaN and inf fitness have weight 0, as in quadlib's selection.
    """
    weights = selection_weights(fitness)
    first = weights / weights.sum()
    second = np.array([sum(first[k] * weights[i] / (weights.sum() - weights[k])
                           for k in range(weights.size) if k != i) for i in range(weights.size)])
    return first, second


def _pairs(fn, fitness, n: int, seed: int):
    """``n`` pairs from the student's function, or a message saying why they are not pairs of indices."""
    rng = np.random.default_rng(seed)
    pairs = []
    for _ in range(n):
        result = fn(rng, np.array(fitness, dtype=float))
        if result is None:
            return None, "your function returned None: did you forget the `return`?"
        try:
            i, j = (int(v) for v in result)
        except (TypeError, ValueError):
            return None, f"return the two parents' indices as a pair (i, j); you returned {result!r}."
        if not (0 <= i < len(fitness) and 0 <= j < len(fitness)):
            return None, f"the indices must be 0 .. {len(fitness) - 1} (positions in fitness); you returned {(i, j)}."
        pairs.append((i, j))
    return np.array(pairs), None


def _roulette_body(fn):
    def body(report):
        fitness = ROULETTE_FITNESS
        pairs, problem = _pairs(fn, fitness, ROULETTE_DRAWS, seed=0)
        if problem:
            return report.fail(problem)
        same = int(np.sum(pairs[:, 0] == pairs[:, 1]))
        if not report.expect(same == 0, "the two parents of a pair are always different individuals.",
                             f"{same} of {ROULETTE_DRAWS} pairs have the same individual twice: a pair needs two "
                             "distinct parents. After drawing the first, set its weight to 0 and draw the second "
                             "from the others."):
            return
        worst = int(np.argmin(fitness))
        picked = int(np.sum(pairs == worst))
        if not report.expect(picked == 0, f"the worst individual (#{worst}) is never picked: its weight "
                                          "fitness - min is 0.",
                             f"the worst individual (#{worst}, fitness {_num(fitness[worst])}) was picked {picked} times "
                             f"in {ROULETTE_DRAWS} pairs. The paper's weight is fitness minus the generation's "
                             "minimum, so the worst has weight 0 and never breeds."):
            return
        first, second = pair_shares(fitness)
        got_first = np.bincount(pairs[:, 0], minlength=fitness.size) / ROULETTE_DRAWS
        got_second = np.bincount(pairs[:, 1], minlength=fitness.size) / ROULETTE_DRAWS
        off = np.abs(got_first - first)
        k = int(np.argmax(off))
        if not report.expect(off[k] <= ROULETTE_TOLERANCE,
                             f"the first parent's shares over {ROULETTE_DRAWS} pairs match (fitness - min) / sum "
                             f"within {ROULETTE_TOLERANCE}.",
                             f"individual #{k} (fitness {_num(fitness[k])}) came first in {got_first[k]:.1%} of the pairs; "
                             f"with weights fitness - min it should be {first[k]:.1%}. Weights "
                             f"{(fitness - fitness.min()).tolist()}, probabilities weight / sum of weights."):
            return
        off = np.abs(got_second - second)
        k = int(np.argmax(off))
        if not report.expect(off[k] <= ROULETTE_TOLERANCE,
                             "the second parent's shares match: drawn from the others, with their weights.",
                             f"individual #{k} came second in {got_second[k]:.1%} of the pairs; expected "
                             f"{second[k]:.1%}. Draw the second parent with the same weights, the first parent's "
                             "set to 0 (and the rest divided by their new sum)."):
            return
        if _roulette_generator(fn, report) and _roulette_edges(fn, report):
            _roulette_nonfinite(fn, report)
    return body


def _roulette_generator(fn, report) -> bool:
    """roulette_pair draws from the rng it is given, only: the same seed gives the same pairs."""
    runs = []
    for seed in (ROULETTE_SEEDS[0], ROULETTE_SEEDS[0], ROULETTE_SEEDS[1]):
        pairs, problem = _pairs(fn, ROULETTE_FITNESS, 200, seed=seed)
        if problem:
            return report.fail(problem)
        runs.append(pairs)
    rng = np.random.default_rng(ROULETTE_SEEDS[0])
    before = rng.bit_generator.state
    fn(rng, ROULETTE_FITNESS.copy())
    drew = rng.bit_generator.state != before
    if not report.expect(drew and np.array_equal(runs[0], runs[1]),
                         "it draws from the rng it is given, only: the same seed gives the same 200 pairs.",
                         "roulette_pair gave other pairs from the same seed (np.random.default_rng"
                         f"({ROULETTE_SEEDS[0]}), twice)" + ("" if drew else ", and it drew nothing from that rng")
                         + ": draw with the rng you are given (rng.choice, rng.integers), never np.random or "
                         "Python's random module. Otherwise a GA using it cannot be repeated by its seed."):
        return False
    return report.expect(not np.array_equal(runs[0], runs[2]),
                         "another seed gives other pairs.",
                         f"roulette_pair gave the same 200 pairs with seeds {ROULETTE_SEEDS[0]} and "
                         f"{ROULETTE_SEEDS[1]}: it must draw from the rng it is given, not from a generator of "
                         "its own.")


def _roulette_nonfinite(fn, report) -> bool:
    """NaN and inf fitness (a simulation that blew up) count as the worst: weight 0, never picked."""
    fitness = ROULETTE_NONFINITE
    shown = "[" + ", ".join(_num(f) for f in fitness) + "]"
    try:
        with np.errstate(invalid="ignore"):
            pairs, problem = _pairs(fn, fitness, ROULETTE_DRAWS, seed=5)
    except Exception as exc:  # typically numpy's "probabilities contain NaN"
        return report.fail(f"with fitness {shown} roulette_pair raised {type(exc).__name__}: {exc}. NaN and inf "
                           "count as the worst, weight 0: take the minimum over the finite fitnesses "
                           "(np.isfinite) and give the others weight 0.")
    if problem:
        return report.fail(f"with fitness {shown}: " + problem)
    bad = sorted({int(k) for k in pairs.ravel() if not np.isfinite(fitness[k])})
    if not report.expect(not bad, "NaN and inf fitnesses are never picked.",
                         f"with fitness {shown} roulette_pair picked #{bad}, whose fitness is not a number or "
                         "infinite: they count as the worst, weight 0 (np.isfinite), and the minimum is the "
                         "minimum of the finite fitnesses."):
        return False
    first, _ = pair_shares(fitness)
    got = np.bincount(pairs[:, 0], minlength=fitness.size) / ROULETTE_DRAWS
    k = int(np.argmax(np.abs(got - first)))
    if not report.expect(abs(got[k] - first[k]) <= ROULETTE_TOLERANCE,
                         "with NaN and inf among them, the finite fitnesses keep their shares (weights minus "
                         "the finite minimum).",
                         f"with fitness {shown} individual #{k} came first in {got[k]:.1%} of the pairs; with "
                         f"weights fitness minus the finite minimum ({_num(np.nanmin(fitness[np.isfinite(fitness)]))}) "
                         f"it should be {first[k]:.1%}."):
        return False
    pairs, problem = _pairs(fn, np.array([0.0, np.nan, 5.0, 0.0]), 600, seed=6)
    if problem:
        return report.fail("with fitness [0, nan, 5, 0]: " + problem)
    second = np.bincount(pairs[:, 1], minlength=4) / len(pairs)
    return report.expect(second[1] == 0 and np.all(np.abs(second[[0, 3]] - 0.5) <= 0.07),
                         "the uniform draw skips NaN and inf fitnesses too.",
                         "with fitness [0, nan, 5, 0] the second parent must be drawn uniformly from #0 and #3, "
                         "the finite ones not chosen yet; your second parents' shares: "
                         f"{[round(float(s), 3) for s in second]}.")


def _roulette_edges(fn, report):
    """All fitnesses equal, and only one above the minimum: the weights left sum to 0, draw uniformly."""
    equal = np.full(4, 1.5)
    zero_sum = ("every weight is 0, and weight / sum is 0 / 0: when the weights left sum to 0, draw uniformly among "
                "the individuals not chosen yet (rng.integers)")
    try:
        pairs, problem = _pairs(fn, equal, 1200, seed=1)
    except Exception as exc:  # typically numpy's "probabilities contain NaN"
        return report.fail(f"with all fitnesses equal your code raised {type(exc).__name__}: {exc}. There "
                           + zero_sum + ".")
    if problem:
        return report.fail("when every fitness is equal: " + problem)
    share = np.bincount(pairs.ravel(), minlength=4) / pairs.size
    distinct = bool(np.all(pairs[:, 0] != pairs[:, 1]))
    if not report.expect(distinct and np.all(np.abs(share - 0.25) <= ROULETTE_TOLERANCE),
                         "when all fitnesses are equal (every weight 0) it draws two distinct parents uniformly.",
                         "when all fitnesses are equal every weight is 0 and weight / sum is 0 / 0: then draw "
                         f"uniformly among the individuals left (shares {np.round(share, 3).tolist()}, "
                         f"distinct: {distinct})."):
        return
    lone = np.array([0.0, 0.0, 5.0, 0.0])
    try:
        pairs, problem = _pairs(fn, lone, 600, seed=2)
    except Exception as exc:
        return report.fail(f"with fitness {lone.tolist()} your code raised {type(exc).__name__}: {exc}. After the "
                           "first parent (#2) the weights left are all 0: " + zero_sum + ".")
    if problem:
        return report.fail("when only one fitness is above the minimum: " + problem)
    second = np.bincount(pairs[:, 1], minlength=4) / len(pairs)
    return report.expect(np.all(pairs[:, 0] == 2) and second[2] == 0 and np.all(np.abs(second[[0, 1, 3]] - 1 / 3) <= 0.07),
                  "when only one individual is above the minimum it comes first, and the second is drawn "
                  "uniformly from the others (their weights are all 0).",
                  f"with fitness {lone.tolist()} the first parent must be #2 (the only weight above 0) and the "
                  "second drawn uniformly from #0, #1, #3, whose weights are all 0; your second parents' shares: "
                  f"{np.round(second, 3).tolist()}.")


def check_roulette(roulette_pair) -> bool:
    """Check the student's ``roulette_pair(rng, fitness) -> (i, j)``; prints what passes or what to fix."""
    return check_function(ROULETTE, roulette_pair, "roulette_pair(rng, fitness)", _roulette_body)


def use_roulette(roulette_pair):
    """The selection the cells below use: the student's once it passes, else ``reference_roulette_pair``."""
    return yours_or_reference(ROULETTE, roulette_pair, reference_roulette_pair, check_roulette)


# == mutation ==========================================================================================
# mutate(rng, genome, bounds, rate) -> genome: the paper's point mutation (docs/reference-model.md): draw
# rng.random(); below rate, one gene chosen uniformly among all 26 (rng.integers(len)) gets
# low + rng.random() * width. Fixed order of draws, so the check compares child by child with quadlib's.
MUTATION = "mutate"
MUTATION_CHILDREN = 3000  # a share's standard error is at most 0.009


def _mutation_mistakes():
    def free_genes_only(rng, genome, bounds, rate):
        genome = np.array(genome, dtype=float)
        if rng.random() < rate:
            free = np.flatnonzero(~bounds.fixed)
            i = int(free[rng.integers(free.size)])
            genome[i] = bounds.low[i] + rng.random() * bounds.width[i]
        return genome

    def value_before_gene(rng, genome, bounds, rate):
        genome = np.array(genome, dtype=float)
        if rng.random() < rate:
            u = rng.random()
            i = int(rng.integers(genome.size))
            genome[i] = bounds.low[i] + u * bounds.width[i]
        return genome

    def always_draws_three(rng, genome, bounds, rate):
        genome = np.array(genome, dtype=float)
        mutate, i, u = rng.random() < rate, int(rng.integers(genome.size)), rng.random()
        if mutate:
            genome[i] = bounds.low[i] + u * bounds.width[i]
        return genome

    return [
        ("you choose the gene among the free genes only: the paper chooses it among all 26 "
         "(i = rng.integers(len(genome))); a hit on the fixed frequency re-sets it to its value and changes "
         "nothing.", free_genes_only),
        ("you draw the new value before the gene: draw the gene first, i = rng.integers(len(genome)), "
         "then its value, low + rng.random() * width.", value_before_gene),
        ("you draw the gene and its value for every child: draw them only when the child mutates "
         "(after rng.random() < rate), so a child that does not mutate costs one draw.", always_draws_three),
    ]


def _mutants(fn, genome, bounds, rate, n: int, seed: int = 0):
    """``n`` children of ``genome`` from the student's function, one generator for all, or a message."""
    rng, out = np.random.default_rng(seed), []
    for _ in range(n):
        before = genome.copy()
        result = fn(rng, before, bounds, rate)
        if result is None:
            return None, "your function returned None: did you forget the `return`?"
        if not np.array_equal(before, genome):
            return None, ("your function changes the genome it was given (in place): copy it first "
                          "(np.array(genome, dtype=float)) and change the copy.")
        if result is before or (isinstance(result, np.ndarray) and np.shares_memory(result, before)):
            return None, ("when the child does not mutate, mutate returns the genome it was given, not a copy: "
                          "start with child = np.array(genome, dtype=float) and return the child, so a change "
                          "to it can never reach the parent.")
        child = np.asarray(result, dtype=float)
        if child.shape != genome.shape:
            return None, f"return the mutated genome (shape {genome.shape}); you returned shape {child.shape}."
        out.append(child)
    return np.array(out), None


def _reference_mutants(mutate, genome, bounds, rate, n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.array([mutate(rng, genome, bounds, rate) for _ in range(n)])


def _mutation_statistics(report, kids, genome, bounds, rate) -> bool:
    changed = kids != genome
    many = int(np.max(changed.sum(axis=1)))
    if not report.expect(many <= 1, "a child gets at most one changed gene.",
                         f"a child came out with {many} changed genes: the paper's point mutation re-draws ONE gene "
                         "(chosen at random) of a mutating child, not each gene with probability rate."):
        return False
    outside = np.flatnonzero(np.any((kids < bounds.low) | (kids > bounds.high), axis=0))
    if outside.size:
        g = int(outside[0])
        return report.fail(f"gene {g} ({bounds.describe(g)}) came out of its bound [{bounds.low[g]:g}, "
                           f"{bounds.high[g]:g}]: draw the new value as low + rng.random() * (high - low), uniform "
                           "in the gene's own range.")
    report.expect(True, "every mutated gene stays inside its bound.", "")
    share = float(np.mean(changed.any(axis=1)))
    expected = rate * (1 - np.mean(bounds.fixed))  # a hit on a fixed gene changes nothing
    return report.expect(abs(share - expected) <= 0.04,
                         f"at rate {rate} about {expected:.0%} of children change ({share:.1%} of {len(kids)}).",
                         f"at rate {rate} {share:.0%} of your {len(kids)} children changed; expected about "
                         f"{expected:.0%} (a child mutates when rng.random() < rate, once per child; 1 in 26 hits "
                         "the fixed frequency and changes nothing).")


def _mutation_body(fn):
    def body(report):
        bounds = GeneBounds.paper(frequency=0.12)
        genome = bounds.sample(np.random.default_rng(11))
        for rate in (1.0, 0.3):
            kids, problem = _mutants(fn, genome, bounds, rate, MUTATION_CHILDREN)
            if problem:
                return report.fail(problem)
            if not _mutation_statistics(report, kids, genome, bounds, rate):
                return
        kids, _ = _mutants(fn, genome, bounds, 0.0, 20)
        if not report.expect(np.array_equal(kids, np.tile(genome, (20, 1))), "at rate 0 nothing changes.",
                             "at rate 0 a child changed: mutate only when rng.random() < rate."):
            return
        for rate in (1.0, 0.3):
            ref = _reference_mutants(point_mutation, genome, bounds, rate, MUTATION_CHILDREN)
            kids, _ = _mutants(fn, genome, bounds, rate, MUTATION_CHILDREN)
            if np.array_equal(kids, ref):
                continue
            for message, mistaken in _mutation_mistakes():
                if np.array_equal(kids, _reference_mutants(mistaken, genome, bounds, rate, MUTATION_CHILDREN)):
                    return report.fail(message)
            k = int(np.flatnonzero(np.any(kids != ref, axis=1))[0])
            g = int(np.flatnonzero(kids[k] != ref[k])[0])
            return report.fail(f"with rng = np.random.default_rng(0) and rate {rate}, your child {k} (counting from 0, "
                               f"one generator for all) differs from the reference's at gene {g} "
                               f"({bounds.describe(g)}): yours {float(kids[k, g])!r}, the reference's {float(ref[k, g])!r}. The "
                               "reference draws u = rng.random(); if u < rate: i = rng.integers(len(genome)), then "
                               "genome[i] = low[i] + rng.random() * width[i].")
        report.expect(True, f"with the same seed it gives quadlib's children, bit for bit ({MUTATION_CHILDREN} "
                            "children at rates 1 and 0.3): the paper's draws, in the paper's order.", "")
    return body


def check_mutation(mutate) -> bool:
    """Check the student's ``mutate(rng, genome, bounds, rate) -> genome``; prints what passes or what to fix."""
    return check_function(MUTATION, mutate, "mutate(rng, genome, bounds, rate)", _mutation_body)


def use_mutation(mutate):
    """The mutation the cells below use: the student's once it passes, else quadlib's."""
    return yours_or_reference(MUTATION, mutate, point_mutation, check_mutation)


# == generation ========================================================================================
# next_generation(rng, population, fitness, config, select_pair, crossover, mutate) -> new population:
# population sorted best first; the elites first, then the children, then the immigrants, drawing in the
# library's order: all pairs first, then per pair the crossover and each child's mutation, then the
# immigrants (config.bounds.sample). The check passes the reference operators, so only the loop is judged.
GENERATION = "next_generation"
ROLE_SEEDS = range(6)


def reference_next_generation(rng, population, fitness, config, select_pair, crossover, mutate) -> np.ndarray:
    """One generation of the paper's GA from a population sorted best first (quadlib's draw order)."""
    pairs = [select_pair(rng, fitness) for _ in range((config.n_children + 1) // 2)]
    children = []
    for i, j in pairs:
        for child in crossover(rng, population[i], population[j]):
            if len(children) < config.n_children:
                children.append(mutate(rng, child, config.bounds, config.mutation_rate))
    immigrants = config.bounds.sample(rng, config.n_immigrants)
    return np.concatenate([population[:config.n_elites], np.reshape(children, (-1, population.shape[1])),
                           immigrants])


def _generation_mistakes():
    def interleaved(rng, population, fitness, config, select_pair, crossover, mutate):
        children = []
        for _ in range((config.n_children + 1) // 2):
            i, j = select_pair(rng, fitness)
            for c in crossover(rng, population[i], population[j]):
                if len(children) < config.n_children:
                    children.append(mutate(rng, c, config.bounds, config.mutation_rate))
        return np.concatenate([population[:config.n_elites], np.reshape(children, (-1, population.shape[1])),
                               config.bounds.sample(rng, config.n_immigrants)])

    def immigrants_first(rng, population, fitness, config, select_pair, crossover, mutate):
        immigrants = config.bounds.sample(rng, config.n_immigrants)
        rest = reference_next_generation(rng, population, fitness, config, select_pair, crossover,
                                         mutate)[:config.n_elites + config.n_children]
        return np.concatenate([rest, immigrants])

    def unmutated(rng, population, fitness, config, select_pair, crossover, mutate):
        return reference_next_generation(rng, population, fitness, config, select_pair, crossover,
                                         lambda rng, genome, bounds, rate: np.array(genome, dtype=float))

    return [
        ("you draw each pair just before its crossover: draw all the pairs first (one select_pair call per "
         "pair, 9 for the paper), then cross and mutate pair by pair. Same GA, but another order of draws.",
         interleaved),
        ("you draw the immigrants before the children: the library draws them last.", immigrants_first),
        ("your children are not mutated: pass each child through mutate(rng, child, config.bounds, "
         "config.mutation_rate) as soon as the crossover makes it.", unmutated),
    ]


def _role(row: int, config) -> str:
    if row < config.n_elites:
        return f"elite {row}"
    if row < config.n_elites + config.n_children:
        return f"child {row - config.n_elites} (of pair {(row - config.n_elites) // 2})"
    return f"immigrant {row - config.n_elites - config.n_children}"


def _generation_cases():
    from quadlib.evolution.config import GAConfig

    paper = GAConfig.paper(frequency=0.12, mutation_rate=0.5)  # mutations show up in 6 seeds
    other = GAConfig.paper(frequency=0.12, population=12, elites=3, pairs=3, mutation_rate=0.5)
    odd = GAConfig.paper(frequency=0.12, population=11, elites=2, pairs=5, mutation_rate=0.5)  # 9 children
    cases = []
    for config in (paper, other, odd):
        population = config.bounds.sample(np.random.default_rng(21), config.population)
        fitness = np.sort(np.random.default_rng(22).random(config.population) * 6)[::-1]
        cases.append((config, population, fitness))
    return cases


def _generation_body(fn):
    def body(report):
        outputs = []
        for config, population, fitness in _generation_cases():
            for seed in ROLE_SEEDS:
                given = population.copy()
                result = fn(np.random.default_rng(seed), given, fitness.copy(), config, reference_roulette_pair,
                            two_cut_crossover, point_mutation)
                if result is None:
                    return report.fail("your function returned None: did you forget the `return`?")
                new = np.asarray(result, dtype=float)
                if new.shape != population.shape:
                    return report.fail(f"with population {config.population}, {config.n_elites} elites and "
                                       f"{config.pairs} pairs the new population must have shape {population.shape} "
                                       f"({config.n_elites} elites + {config.n_children} children + "
                                       f"{config.n_immigrants} immigrants); yours has {new.shape}."
                                       + (f" An odd number of children ({config.n_children}) needs "
                                          "(n_children + 1) // 2 pairs, and only the first n_children of their "
                                          "children are kept." if config.n_children % 2 else ""))
                if not np.array_equal(given, population):
                    return report.fail("your function changes the population it was given: build a new array.")
                ref = reference_next_generation(np.random.default_rng(seed), population, fitness, config,
                                                reference_roulette_pair, two_cut_crossover, point_mutation)
                outputs.append((config, population, fitness, seed, new, ref))
        bad = next(((c, p, f, s, n, r) for c, p, f, s, n, r in outputs if not np.array_equal(n, r)), None)
        if bad is None:
            return report.expect(True, "with the same seed and the reference operators it makes the library's "
                                       "next generation, row by row and bit for bit (elites, children, immigrants; "
                                       "3 settings, one with an odd number of children, x 6 seeds).", "")
        config, population, fitness, seed, new, ref = bad
        elites_ok = np.array_equal(new[:config.n_elites], population[:config.n_elites])
        if not report.expect(elites_ok, "", f"the first {config.n_elites} rows must be the elites: the best "
                                            f"{config.n_elites} of the population (it comes sorted best first), "
                                            "copied unchanged."):
            return
        for message, mistaken in _generation_mistakes():
            if all(np.array_equal(n, mistaken(np.random.default_rng(s), p, f, c, reference_roulette_pair,
                                              two_cut_crossover, point_mutation)) for c, p, f, s, n, _ in outputs):
                return report.fail(message)
        row = int(np.flatnonzero(np.any(new != ref, axis=1))[0])
        gene = int(np.flatnonzero(new[row] != ref[row])[0])
        report.fail(f"with rng = np.random.default_rng({seed}), population {config.population}, {config.n_elites} "
                    f"elites and {config.pairs} pairs, your new population first differs from the reference at row "
                    f"{row}, {_role(row, config)}, gene {gene}: yours {float(new[row, gene])!r}, the reference's "
                    f"{float(ref[row, gene])!r}. The order: elites; all pairs drawn; per pair the crossover, then each "
                    "child's mutation; then config.bounds.sample(rng, config.n_immigrants).")
    return body


def check_next_generation(next_generation) -> bool:
    """Check the student's ``next_generation``; prints what passes or what to fix."""
    return check_function(GENERATION, next_generation,
                          "next_generation(rng, population, fitness, config, select_pair, crossover, mutate)",
                          _generation_body)


def use_next_generation(next_generation):
    """The generation step the cells below use: the student's once it passes, else the reference."""
    return yours_or_reference(GENERATION, next_generation, reference_next_generation, check_next_generation)


# == the library's GA, run beside the student's ==========================================================
def library_ga_curve(spec, config, generations: int, seed: int, evaluator=None) -> dict:
    """quadlib's GA run: its curves (``ga_baseline.history_curves``) and best genome and fitness."""
    from quadlib.course.experiments.ga_baseline import history_curves
    from quadlib.evolution import evolve

    result = evolve(spec, config, generations=generations, seed=seed, evaluator=evaluator, stream=None)
    return {**history_curves(result.history), "best_genome": result.best_genome, "best_fitness": result.best_fitness}


# == the GA loop ===========================================================================================
# run_ga(evaluate, config, generations, seed, breed) -> curves: the first population drawn from
# default_rng(seed) and simulated; then per generation: sort best first (stable), record best and mean,
# breed the next population and simulate only its rows after the elites. With quadlib's parts it is
# quadlib's run (``library_ga_curve``), generation for generation.
LOOP = "run_ga"
LOOP_CASES = ((dict(), 6, 1), (dict(population=12, elites=3, pairs=3, mutation_rate=0.3), 5, 2))


def reference_run_ga(evaluate, config, generations: int, seed, breed) -> dict:
    """The paper's GA as a loop: best and mean fitness per generation, the best genome and its fitness.

    evaluate(genomes (k, 26)) -> k fitnesses; breed(rng, population, fitness) -> the next population,
    elites first. The elites keep their fitness: only the rows after them are simulated.
    """
    rng = np.random.default_rng(seed)
    population = config.bounds.sample(rng, config.population)
    fitness = np.asarray(evaluate(population), dtype=float)
    curves = {"evaluations": [], "best": [], "mean": []}
    evaluations = len(population)
    for generation in range(generations):
        order = np.argsort(-fitness, kind="stable")  # best first
        population, fitness = population[order], fitness[order]
        curves["evaluations"].append(evaluations)
        curves["best"].append(float(fitness[0]))
        curves["mean"].append(float(fitness.mean()))
        if generation + 1 < generations:
            population = breed(rng, population, fitness)
            new = population[config.n_elites:]
            fitness = np.concatenate([fitness[:config.n_elites], np.asarray(evaluate(new), dtype=float)])
            evaluations += len(new)
    return {**curves, "best_genome": population[0], "best_fitness": float(fitness[0])}


def _loop_case(changes: dict):
    """A config, a sphere-world evaluate that records how many genomes each call simulates, and breed."""
    from quadlib.evolution.config import GAConfig
    from quadlib.worlds.toy import SphereWorld

    config, world, calls = GAConfig.paper(frequency=0.12, **changes), SphereWorld(), []

    def evaluate(genomes):
        genomes = np.asarray(genomes, dtype=float)
        calls.append(len(genomes))
        return np.array([world.final_position(g)[0] for g in genomes])

    def breed(rng, population, fitness):
        return reference_next_generation(rng, population, fitness, config, reference_roulette_pair,
                                         two_cut_crossover, point_mutation)
    return config, evaluate, breed, calls


def _loop_body(fn):
    def body(report):
        from quadlib.evolution import WorldSpec

        for changes, generations, seed in LOOP_CASES:
            config, evaluate, breed, calls = _loop_case(changes)
            result = fn(evaluate, config, generations, seed, breed)
            if not isinstance(result, dict) or not {"evaluations", "best", "mean"} <= set(result):
                return report.fail("run_ga must return the dict of curves ({'evaluations': [...], 'best': [...], "
                                   f"'mean': [...], ...}}); it returned {type(result).__name__}.")
            expected = [config.population] + [config.population - config.n_elites] * (generations - 1)
            if not report.expect(calls == expected, "",
                                 f"with population {config.population} and {config.n_elites} elites, run_ga "
                                 f"simulated {calls} genomes per generation; expected {expected}: the whole first "
                                 "population, then only the rows after the elites (the elites keep their "
                                 "fitness)."):
                return
            ref = library_ga_curve(WorldSpec("sphere"), config, generations, seed)
            best = [float(b) for b in result["best"]]
            if best != ref["best"]:
                g = next((k for k, (a, b) in enumerate(zip(best, ref["best"])) if a != b), min(len(best),
                                                                                                len(ref["best"])))
                hint = ("sort best first, with np.argsort(-fitness, kind='stable'), and reorder population and fitness "
                        "alike" if g == 0 else "sort best first each generation, before recording and breeding")
                return report.fail(f"with seed {seed}, run_ga's best fitness first differs from quadlib's at "
                                   f"generation {g}" + (f": yours {best[g]:.6g}, quadlib's {ref['best'][g]:.6g}"
                                                        if g < min(len(best), len(ref["best"])) else
                                                        f": yours has {len(best)} generations, quadlib's "
                                                        f"{len(ref['best'])}") + f". {hint}.")
            if not report.expect([int(e) for e in result["evaluations"]] == ref["evaluations"]
                                 and np.allclose(result["mean"], ref["mean"]), "",
                                 f"the best fitness is right, but run_ga's evaluations {list(result['evaluations'])} "
                                 f"or means differ from quadlib's ({ref['evaluations']}): record the simulations "
                                 "so far and the sorted population's mean, each generation."):
                return
        report.expect(True, f"with quadlib's parts it makes quadlib's run, generation for generation "
                            f"({len(LOOP_CASES)} settings), simulating only the new genomes.", "")
    return body


def check_ga_loop(run_ga) -> bool:
    """Check the student's ``run_ga(evaluate, config, generations, seed, breed)``; prints what passes or what to fix."""
    return check_function(LOOP, run_ga, "run_ga(evaluate, config, generations, seed, breed)", _loop_body)


def use_ga_loop(run_ga):
    """The GA loop the cells below use: the student's once it passes, else the reference."""
    return yours_or_reference(LOOP, run_ga, reference_run_ga, check_ga_loop)
