"""Ranks, Spearman's correlation and best-so-far curves (quadlib.analysis.stats)."""

import math

import numpy as np
import pytest

from quadlib.analysis.stats import rankdata, spearman, spread, summary
from quadlib.evolution.history import best_so_far


def test_ranks_start_at_one_for_the_smallest():
    assert rankdata([30.0, 10.0, 20.0]).tolist() == [3.0, 1.0, 2.0]


def test_tied_values_share_the_average_of_their_ranks():
    assert rankdata([10, 20, 20, 5]).tolist() == [2.0, 3.5, 3.5, 1.0]


def test_nonfinite_values_rank_as_the_worst_tied():
    assert rankdata([1.0, math.nan, 2.0, -math.inf]).tolist() == [3.0, 1.5, 4.0, 1.5]


def test_spearman_of_a_known_input_without_ties():
    # ranks (1,2,3,4,5) and (2,1,4,3,5): sum d^2 = 4, so rho = 1 - 6*4 / (5*24) = 0.8
    assert spearman([1, 2, 3, 4, 5], [2, 1, 4, 3, 5]) == pytest.approx(0.8)


def test_spearman_with_ties_is_the_pearson_correlation_of_average_ranks():
    # ranks a = (1, 2.5, 2.5, 4), b = (1, 3, 2, 4): centred (-1.5, 0, 0, 1.5) and (-1.5, .5, -.5, 1.5)
    # -> 4.5 / sqrt(4.5 * 5) = 0.9486832980505138 (the no-ties formula would give 0.95)
    assert spearman([1, 2, 2, 3], [1, 3, 2, 4]) == pytest.approx(4.5 / math.sqrt(4.5 * 5))


def test_spearman_is_one_for_any_increasing_transform():
    x = np.linspace(-3, 3, 20)
    assert spearman(x, np.exp(x)) == pytest.approx(1.0)


def test_spearman_is_minus_one_for_a_reversed_order():
    assert spearman([1, 2, 3, 4], [9, 7, 4, 0]) == pytest.approx(-1.0)


def test_spearman_of_a_constant_input_is_nan():
    assert math.isnan(spearman([1, 1, 1], [1, 2, 3]))


def test_spearman_rejects_sequences_of_different_lengths():
    with pytest.raises(ValueError, match="same length"):
        spearman([1, 2, 3], [1, 2])


def test_best_so_far_keeps_the_running_maximum_and_skips_nan():
    assert best_so_far([1.0, 0.5, math.nan, 3.0, 2.0]).tolist() == [1.0, 1.0, 1.0, 3.0, 3.0]


def test_spread_gives_median_and_range_per_column():
    s = spread([[1, 5], [2, 6], [9, 7]])
    assert s["median"].tolist() == [2, 6] and s["low"].tolist() == [1, 5] and s["high"].tolist() == [9, 7]


def test_summary_counts_nonfinite_values_apart():
    s = summary([1.0, 3.0, math.nan])
    assert (s["mean"], s["n"], s["nonfinite"]) == (2.0, 2, 1)
