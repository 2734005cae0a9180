"""Notebook 05's self-checks: duty factors and the forward-only fitness; right answers pass, mistakes are named."""

import numpy as np
import pytest

from quadlib.course.selfcheck import nb05


def problems(capsys) -> list[str]:
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def test_a_right_duty_factor_passes(capsys):
    assert nb05.check_duty_factor(lambda contacts: contacts.mean(axis=0)) is True
    assert "checks passed" in capsys.readouterr().out


@pytest.mark.parametrize("wrong, start", [
    (lambda c: c.mean(), "you returned one number"),
    (lambda c: c.mean(axis=1), "you averaged across the feet"),
    (lambda c: c.sum(axis=0), "you counted the samples"),
    (lambda c: 1 - c.mean(axis=0), "that is the fraction of time in the air"),
    (lambda c: 100 * c.mean(axis=0), "a duty factor is a fraction"),
])
def test_usual_duty_factor_mistakes_are_named(capsys, wrong, start):
    assert nb05.check_duty_factor(wrong) is False
    assert problems(capsys)[0].startswith(start)


def test_a_duty_factor_returning_none_is_told_to_return(capsys):
    nb05.check_duty_factor(lambda c: None)
    assert "forget the `return`" in problems(capsys)[0]


def test_a_right_forward_fitness_passes():
    assert nb05.check_forward_fitness(lambda x, y: x - abs(y)) is True


def test_the_codes_absolute_fitness_is_named_as_rewarding_backwards_walks(capsys):
    assert nb05.check_forward_fitness(lambda x, y: abs(x) - abs(y)) is False
    assert "rewards walking backwards" in problems(capsys)[0]


def test_forgetting_the_absolute_value_of_y_is_named(capsys):
    nb05.check_forward_fitness(lambda x, y: x - y)
    assert problems(capsys)[0].startswith("a drift to either side should cost")


def test_an_unlisted_mistake_shows_the_first_wrong_case(capsys):
    nb05.check_forward_fitness(lambda x, y: 2 * x - abs(y))
    assert problems(capsys)[0].startswith("for boogie ending at x = -0.019")


def test_the_duty_cases_include_a_foot_that_never_lands():
    assert any((case.mean(axis=0) == 0).any() for case in nb05.contact_cases())
    assert np.all([case.dtype == bool for case in nb05.contact_cases()])
