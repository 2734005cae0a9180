"""Notebook 03's self-check: a right two-cut crossover passes, the usual mistakes are named."""

import random

import numpy as np
import pytest

from quadlib.evolution.operators import two_cut_crossover
from quadlib.course.selfcheck import nb03

C = np.concatenate


def problems(capsys) -> list[str]:
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def paper(p1, p2, c1, c2):
    return C([p1[:c1 + 1], p2[c1 + 1:c2 + 1], p1[c2 + 1:]]), C([p2[:c1 + 1], p1[c1 + 1:c2 + 1], p2[c2 + 1:]])


def right(rng, p1, p2):
    c1 = rng.integers(0, len(p1) - 1)
    c2 = rng.integers(c1 + 1, len(p1))
    return paper(p1, p2, c1, c2)


def test_a_right_crossover_passes(capsys):
    assert nb03.check_crossover(right) is True
    assert "checks passed" in capsys.readouterr().out


def test_quadlibs_own_operator_passes():
    assert nb03.check_crossover(two_cut_crossover) is True


def test_the_paper_listing_copied_onto_numpy_arrays_is_told_about_plus(capsys):
    def verbatim(rng, p1, p2):
        c1 = rng.integers(0, len(p1) - 1)
        c2 = rng.integers(c1 + 1, len(p1))
        return p1[0:c1 + 1] + p2[c1 + 1:c2 + 1] + p1[c2 + 1:], p2[0:c1 + 1] + p1[c1 + 1:c2 + 1] + p2[c2 + 1:]

    assert nb03.check_crossover(verbatim) is False
    assert "np.concatenate" in problems(capsys)[0]


def test_children_returned_as_lists_are_asked_for_as_arrays(capsys):
    def lists(rng, p1, p2):
        return tuple(list(child) for child in right(rng, p1, p2))

    assert nb03.check_crossover(lists) is False
    assert "Python lists" in problems(capsys)[0]


@pytest.mark.parametrize("draw, start", [
    (lambda rng, n: (rng.integers(0, n - 1, endpoint=True), None), "your cuts are drawn one too high"),
    (lambda rng, n: (rng.integers(0, n - 1), "equal"), "cut2 must come after cut1"),
])
def test_off_by_one_cut_ranges_are_named(capsys, draw, start):
    def crossover(rng, p1, p2):
        n = len(p1)
        c1, how = draw(rng, n)
        c2 = rng.integers(c1, n) if how == "equal" else rng.integers(c1 + 1, n, endpoint=True)
        return paper(p1, p2, c1, c2)

    assert nb03.check_crossover(crossover) is False
    assert problems(capsys)[0].startswith(start)


def test_a_first_cut_that_can_reach_the_last_gene_is_told_its_range(capsys):
    def crossover(rng, p1, p2):
        c1 = rng.integers(0, len(p1))
        return paper(p1, p2, c1, rng.integers(c1 + 1, len(p1)))

    assert nb03.check_crossover(crossover) is False
    assert "cut1 can be at most len(p1) - 2" in problems(capsys)[0]


def test_slices_without_the_plus_one_are_named(capsys):
    def crossover(rng, p1, p2):
        c1 = rng.integers(0, len(p1) - 1)
        c2 = rng.integers(c1 + 1, len(p1))
        return C([p1[:c1], p2[c1:c2], p1[c2:]]), C([p2[:c1], p1[c1:c2], p2[c2:]])

    assert nb03.check_crossover(crossover) is False
    assert problems(capsys)[0].startswith("your children swap genes cut1 .. cut2 - 1")


@pytest.mark.parametrize("mix, start", [
    (lambda a, b, p2: (b, a), "your children come out in the other order"),
    (lambda a, b, p2: (a, p2.copy()), "child 2 is parent 2 unchanged"),
    (lambda a, b, p2: (a, a.copy()), "both children are the same genome"),
])
def test_parents_mixed_the_wrong_way_are_named(capsys, mix, start):
    def crossover(rng, p1, p2):
        a, b = right(rng, p1, p2)
        return mix(a, b, p2)

    assert nb03.check_crossover(crossover) is False
    assert problems(capsys)[0].startswith(start)


def test_a_crossover_ignoring_the_rng_is_told_to_draw_from_it(capsys):
    def crossover(rng, p1, p2):
        c1 = random.randint(0, len(p1) - 2)
        return paper(p1, p2, c1, random.randint(c1 + 1, len(p1) - 1))

    assert nb03.check_crossover(crossover) is False
    assert "did not draw anything from the rng" in problems(capsys)[0]


def test_changing_the_parents_in_place_is_named(capsys):
    def crossover(rng, p1, p2):
        a, b = right(rng, p1, p2)
        p1[:] = a
        p2[:] = b
        return p1, p2

    assert nb03.check_crossover(crossover) is False
    assert "changes the parents" in problems(capsys)[0]


def test_drawing_more_than_the_two_cuts_is_named(capsys):
    def crossover(rng, p1, p2):
        children = right(rng, p1, p2)
        rng.random()
        return children

    assert nb03.check_crossover(crossover) is False
    assert "draws more random numbers" in problems(capsys)[0]


def test_an_unlisted_mistake_shows_quadlibs_cuts_for_the_first_differing_seed(capsys):
    def crossover(rng, p1, p2):
        c1, c2 = sorted(rng.choice(len(p1), 2, replace=False))
        return paper(p1, p2, c1, c2)

    assert nb03.check_crossover(crossover) is False
    assert problems(capsys)[0].startswith("with rng = np.random.default_rng(0)")


def test_the_stub_is_told_to_be_replaced(capsys):
    def stub(rng, p1, p2):
        raise NotImplementedError

    assert nb03.check_crossover(stub) is False
    assert "NotImplementedError" in problems(capsys)[0]


def test_returning_one_child_asks_for_a_pair(capsys):
    assert nb03.check_crossover(lambda rng, p1, p2: right(rng, p1, p2)[0]) is False
    assert problems(capsys)[0].startswith("return the two children as a pair")


def test_the_marked_parents_tell_each_gene_s_origin():
    p1, p2 = nb03.parent_pairs()[0]
    assert set(p1).isdisjoint(set(p2)) and p1.size == p2.size == 26
