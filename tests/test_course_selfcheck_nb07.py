"""Notebook 07's self-check: passes a right spearman, names the usual mistakes, never raises."""

import numpy as np

from quadlib.course.selfcheck import nb07


def average_ranks(x):
    x = np.asarray(x, float)
    return np.array([np.sum(x < v) + (np.sum(x == v) + 1) / 2 for v in x])


def right(a, b):
    return float(np.corrcoef(average_ranks(a), average_ranks(b))[0, 1])


def problems(capsys) -> list[str]:
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def message_of(index: int) -> str:
    return nb07._mistakes()[index][0]


def test_a_right_function_passes(capsys):
    assert nb07.check_spearman(right) is True
    assert "all 5 checks passed" in capsys.readouterr().out


def test_pearson_on_the_values_is_named(capsys):
    assert nb07.check_spearman(lambda a, b: np.corrcoef(a, b)[0, 1]) is False
    assert problems(capsys) == [message_of(0)]


def test_argsort_taken_for_ranks_is_named(capsys):
    nb07.check_spearman(lambda a, b: np.corrcoef(np.argsort(a), np.argsort(b))[0, 1])
    assert problems(capsys) == [message_of(1)]


def test_ranks_without_averaged_ties_are_named(capsys):
    ordinal = lambda x: np.argsort(np.argsort(x, kind="stable"), kind="stable")  # noqa: E731
    nb07.check_spearman(lambda a, b: np.corrcoef(ordinal(a), ordinal(b))[0, 1])
    assert problems(capsys) == [message_of(2)]


def test_the_no_ties_formula_with_average_ranks_is_named(capsys):
    def d2(a, b):
        n = len(a)
        return 1 - 6 * np.sum((average_ranks(a) - average_ranks(b)) ** 2) / (n * (n * n - 1))

    nb07.check_spearman(d2)
    assert problems(capsys) == [message_of(3)]


def test_a_missing_return_is_named(capsys):
    nb07.check_spearman(lambda a, b: None)
    assert "forget the `return`" in problems(capsys)[0]


def test_a_crash_becomes_a_message_not_an_exception(capsys):
    def stub(a, b):
        raise NotImplementedError

    assert nb07.check_spearman(stub) is False
    assert "NotImplementedError" in problems(capsys)[0]


def test_an_unknown_mistake_shows_the_first_case_that_differs(capsys):
    nb07.check_spearman(lambda a, b: 0.5)
    assert problems(capsys)[0].startswith("for an increasing but curved relation")
