"""Notebook 07's self-checks: rank correlation, robust fitness and the rank test between optimisers.

A right answer passes each check, the usual mistakes fail with their own message, and each ``use_...``
fallback hands the notebook the reference for an unfinished stub.
"""

import numpy as np
import pytest
from scipy import stats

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


def unfinished(*args):
    """A student-edition stub after otter strips the solution: the body is ``...``."""


def test_the_rank_correlation_fallback_takes_the_library_for_a_stub(capsys):
    chosen = nb07.use_rank_correlation(unfinished)
    assert chosen is not unfinished and np.isclose(chosen([1, 2, 3], [3, 1, 2]), -0.5)
    assert "reference implementation" in capsys.readouterr().out


def test_the_rank_correlation_fallback_keeps_a_right_answer():
    assert nb07.use_rank_correlation(right) is right


# -- the robust fitness ------------------------------------------------------------------------------------
def right_robust(gait, perturbations, walk):
    scores = [abs(x) - abs(y) for x, y, _ in (walk(gait, p) for p in perturbations)]
    return float(np.mean(scores)), float(min(scores))


def test_a_right_robust_fitness_passes(capsys):
    assert nb07.check_robust_fitness(right_robust) is True
    assert "all 3 checks passed" in capsys.readouterr().out


def test_the_recording_walk_names_a_swapped_argument_order(capsys):
    nb07.check_robust_fitness(lambda gait, perts, walk: right_robust(gait, perts, lambda g, p: walk(p, g)))
    assert "walk each of the perturbations you are given" in problems(capsys)[0]


def test_walking_a_world_twice_is_named(capsys):
    def twice(gait, perturbations, walk):
        for p in perturbations:
            walk(gait, p)
        return right_robust(gait, perturbations, walk)

    assert nb07.check_robust_fitness(twice) is False
    assert "walk each world exactly once" in problems(capsys)[0]


def worst_is_max(gait, perturbations, walk):
    scores = [abs(x) - abs(y) for x, y, _ in (walk(gait, p) for p in perturbations)]
    return float(np.mean(scores)), float(max(scores))


def signed_x(gait, perturbations, walk):
    scores = [x - abs(y) for x, y, _ in (walk(gait, p) for p in perturbations)]
    return float(np.mean(scores)), float(min(scores))


def first_world_only(gait, perturbations, walk):
    for p in perturbations:
        x, y, _ = walk(gait, p)
        return abs(x) - abs(y), abs(x) - abs(y)


@pytest.mark.parametrize("wrong, start", [
    (worst_is_max, "the worst world is the one with the *lowest* fitness"),
    (signed_x, "the paper's fitness is |x| - |y|: the absolute value of x"),
    (first_world_only, "your loop stops after the first world"),
])
def test_usual_robust_fitness_mistakes_are_named(capsys, wrong, start):
    assert nb07.check_robust_fitness(wrong) is False
    assert problems(capsys)[0].startswith(start)


def test_a_robust_fitness_returning_one_number_is_told_the_shape(capsys):
    nb07.check_robust_fitness(lambda gait, perturbations, walk: 1.0)
    assert "return two numbers" in problems(capsys)[0]


def test_the_robust_fallback_takes_the_reference_for_a_stub():
    assert nb07.use_robust_fitness(unfinished) is nb07.reference_robust_fitness


# -- the rank test -----------------------------------------------------------------------------------------
def right_compare(a, b, name_a, name_b, alpha=0.05):
    u = sum(1.0 if x > y else 0.5 if x == y else 0.0 for x in a for y in b)
    p = stats.mannwhitneyu(a, b, alternative="two-sided").pvalue
    if p >= alpha:
        return u, p, f"no significant difference between {name_a} and {name_b}, p = {p:.2g}"
    winner, loser = (name_a, name_b) if np.median(a) >= np.median(b) else (name_b, name_a)
    return u, p, f"{winner} beats {loser} with p = {p:.2g}"


def test_a_right_comparison_passes(capsys):
    assert nb07.check_compare_optimisers(right_compare) is True
    assert "all 5 checks passed" in capsys.readouterr().out


def with_p(p_of):
    def compare(a, b, name_a, name_b, alpha=0.05):
        u, _, _ = right_compare(a, b, name_a, name_b, alpha)
        p = p_of(a, b)
        return u, p, right_compare(a, b, name_a, name_b, alpha)[2]
    return compare


@pytest.mark.parametrize("wrong, start", [
    (with_p(lambda a, b: stats.mannwhitneyu(a, b, alternative="greater").pvalue), "your p-value is one-sided"),
    (with_p(lambda a, b: stats.wilcoxon(a, b).pvalue), "that p-value is Wilcoxon's signed-rank test"),
    (with_p(lambda a, b: stats.ttest_ind(a, b).pvalue), "that p-value is a t-test's"),
])
def test_usual_test_choices_are_named(capsys, wrong, start):
    assert nb07.check_compare_optimisers(wrong) is False
    assert problems(capsys)[0].startswith(start)


def test_the_other_samples_u_is_named(capsys):
    def u_of_b(a, b, name_a, name_b, alpha=0.05):
        u, p, sentence = right_compare(a, b, name_a, name_b, alpha)
        return len(a) * len(b) - u, p, sentence

    nb07.check_compare_optimisers(u_of_b)
    assert problems(capsys)[0].startswith("your U is the other sample's")


def test_a_conclusion_that_calls_the_lower_median_the_winner_is_caught(capsys):
    def backwards(a, b, name_a, name_b, alpha=0.05):
        u, p, sentence = right_compare(a, b, name_a, name_b, alpha)
        return u, p, sentence.replace(f"{name_a} beats {name_b}", f"{name_b} beats {name_a}")

    nb07.check_compare_optimisers(backwards)
    assert "the higher median wins" in problems(capsys)[0]


def test_a_conclusion_that_ignores_alpha_is_caught(capsys):
    nb07.check_compare_optimisers(lambda a, b, na, nb, alpha=0.05: right_compare(a, b, na, nb))
    assert "'no significant difference'" in problems(capsys)[0]


def test_a_conclusion_without_its_p_value_is_caught(capsys):
    nb07.check_compare_optimisers(lambda a, b, na, nb, alpha=0.05: (*right_compare(a, b, na, nb, alpha)[:2], "done"))
    assert "must state the p-value" in problems(capsys)[0]


def test_the_compare_fallback_takes_the_reference_for_a_stub():
    assert nb07.use_compare_optimisers(unfinished) is nb07.reference_compare_optimisers


def test_the_saved_per_seed_results_have_at_least_five_seeds_per_method():
    from quadlib.course.experiments.beyond import load_result
    from quadlib.io import shipped

    runs = load_result(shipped("results", "nb07_compare_seeds.json"))["runs"]
    seeds = {}
    for run in runs:
        seeds.setdefault(run["label"], set()).add(run["seed"])
    assert {"ga", "cma-es"} <= set(seeds) and all(len(s) >= 5 for s in seeds.values())


def test_solved_by_lists_the_library_functions_behind_the_exercises():
    assert {"spearman", "RobustTask", "final_positions"} <= set(nb07.SOLVED_BY)
