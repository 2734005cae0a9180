"""Self-check for notebook 03's exercise: the paper's two-cut crossover.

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
from quadlib.evolution.operators import two_cut_crossover
from quadlib.course.selfcheck import check_function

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
