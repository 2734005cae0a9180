"""Notebook 02's self-check: passes one change that makes the Trot walk farther, names the usual mistakes, never raises."""

import pytest

from quadlib.course.selfcheck import nb02


def problems(capsys) -> list[str]:
    """The teaching messages the check printed (its '  - ' lines)."""
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def test_a_faster_trot_passes(capsys):
    assert nb02.check_farther(lambda trot: trot.with_gene("frequency", 0.18)) is True
    assert "all 4 checks passed" in capsys.readouterr().out


def test_returning_the_trot_unchanged_is_named(capsys):
    assert nb02.check_farther(lambda trot: trot) is False
    assert problems(capsys)[0].startswith("nothing changed")


def test_changing_two_genes_is_named(capsys):
    assert nb02.check_farther(lambda trot: trot.with_gene("force", 4).with_gene("frequency", 0.2)) is False
    assert problems(capsys) == ["you changed 2 genes (frequency, force): change just one, so that you know "
                                "which change made the difference."]


def test_a_force_beyond_the_papers_motors_is_named(capsys):
    assert nb02.check_farther(lambda trot: trot.with_gene("force", 50)) is False
    assert "the paper's motors give at most 5 N*m" in problems(capsys)[0]


def test_a_zero_frequency_is_named(capsys):
    assert nb02.check_farther(lambda trot: trot.with_gene("frequency", 0)) is False
    assert "nothing walks" in problems(capsys)[0]


def test_a_change_that_barely_helps_asks_for_more(capsys):
    assert nb02.check_farther(lambda trot: trot.with_gene("frequency", 0.13)) is False
    assert "farther, but by less than 1 m" in problems(capsys)[0]


def test_a_change_that_makes_it_worse_points_at_the_heat_map(capsys):
    assert nb02.check_farther(lambda trot: trot.with_gene("frequency", 0.02)) is False
    message = problems(capsys)[0]
    assert "no farther than the Trot" in message and "heat map" in message


@pytest.mark.parametrize("answer, message", [
    (lambda trot: None, "make_farther returned None: did you forget the `return`?"),
    (lambda trot: [1, 2], "make_farther should return a Gait"),
])
def test_a_wrong_return_value_is_named(capsys, answer, message):
    assert nb02.check_farther(answer) is False
    assert problems(capsys)[0].startswith(message)


def test_the_stub_is_named_and_nothing_raises(capsys):
    def stub(trot):
        raise NotImplementedError

    assert nb02.check_farther(stub) is False
    assert problems(capsys) == ["the function still raises NotImplementedError: replace the stub with your code."]
