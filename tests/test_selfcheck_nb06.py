"""Notebook 06's self-check: the first generation that beats a threshold; mistakes are named."""

import pytest

from quadlib.course.experiments.evolved_gaits import first_generation_beating
from quadlib.course.selfcheck import nb06


def problems(capsys) -> list[str]:
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def right(history, threshold):
    for r in history:
        if r["best_fitness"] is not None and r["best_fitness"] > threshold:
            return r["generation"]
    return None


def test_a_right_answer_passes(capsys):
    assert nb06.check_first_generation(right) is True
    assert "checks passed" in capsys.readouterr().out


def test_the_library_function_passes():
    assert nb06.check_first_generation(first_generation_beating) is True


@pytest.mark.parametrize("wrong, start", [
    (lambda h, t: next((r["generation"] for r in h if r["best_fitness"] is not None and r["best_fitness"] >= t), None),
     "'beats' means strictly above"),
    (lambda h, t: next((r["generation"] + 1 for r in h if r["best_fitness"] is not None and r["best_fitness"] > t),
                       None), "you counted generations from 1"),
    (lambda h, t: next((i for i, r in enumerate(h) if r["best_fitness"] is not None and r["best_fitness"] > t), None),
     "you returned the position in the list"),
    (lambda h, t: next((r["generation"] for r in h if r["mean_fitness"] is not None and r["mean_fitness"] > t), None),
     "you read the mean fitness"),
    (lambda h, t: next((r["best_fitness"] for r in h if r["best_fitness"] is not None and r["best_fitness"] > t),
                       None), "you returned the fitness"),
    (lambda h, t: next((r["generation"] for r in reversed(h) if r["best_fitness"] is not None
                        and r["best_fitness"] > t), None), "you returned the last generation"),
    (lambda h, t: next((r["generation"] for r in h if r["best_fitness"] is not None and r["best_fitness"] > t), -1),
     "when no generation beats the threshold, return None"),
])
def test_usual_mistakes_are_named(capsys, wrong, start):
    assert nb06.check_first_generation(wrong) is False
    assert problems(capsys)[0].startswith(start)


def test_comparing_none_with_a_number_is_explained(capsys):
    nb06.check_first_generation(lambda h, t: next((r["generation"] for r in h if r["best_fitness"] > t), None))
    assert "compared None with a number" in problems(capsys)[0]


def test_next_without_a_default_is_explained(capsys):
    def no_default(h, t):
        return next(r["generation"] for r in h if r["best_fitness"] is not None and r["best_fitness"] > t)

    nb06.check_first_generation(no_default)
    assert "StopIteration" in problems(capsys)[0]


def test_changing_the_history_is_refused(capsys):
    def destructive(h, t):
        answer = right(h, t)
        h.clear()
        return answer

    assert nb06.check_first_generation(destructive) is False
    assert "changed the history" in problems(capsys)[0]


def test_an_unlisted_mistake_names_the_first_wrong_case(capsys):
    nb06.check_first_generation(lambda h, t: 0)
    assert problems(capsys)[0].startswith("for a climbing run, threshold 2.5: expected 5, got 0")


def test_the_stub_is_told_to_be_replaced(capsys):
    def stub(h, t):
        raise NotImplementedError

    nb06.check_first_generation(stub)
    assert "NotImplementedError" in problems(capsys)[0]


def test_the_cases_include_a_tie_a_miss_a_none_and_a_slice():
    answers = [first_generation_beating(h, t) for _, h, t in nb06.cases()]
    histories = [h for _, h, _ in nb06.cases()]
    assert None in answers
    assert any(r["best_fitness"] is None for h in histories for r in h)
    assert any(h[0]["generation"] > 0 for h in histories)
    assert any(any(r["best_fitness"] == t for r in h) for _, h, t in nb06.cases())
