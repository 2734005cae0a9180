"""The GA's pictures: selection odds, the crossover diagram, swap probabilities, fitness curves."""

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pytest

from quadlib.evolution.operators import two_cut_crossover
from quadlib.viz.evolution_plots import (PARENT_COLORS, gene_origin, plot_comparison, plot_crossover, plot_curves,
                                     plot_history, plot_selection, plot_swap_probability, selection_probabilities,
                                     swap_probability)


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def test_selection_probabilities_are_fitness_minus_the_minimum_normalised():
    assert np.allclose(selection_probabilities([1.0, 3.0, 2.0]), [0.0, 2 / 3, 1 / 3])


def test_the_worst_has_no_chance_even_with_negative_fitness():
    p = selection_probabilities([-2.0, -1.0, 0.5])
    assert p[0] == 0 and np.isclose(p.sum(), 1.0)


def test_equal_fitnesses_give_uniform_odds():
    assert np.allclose(selection_probabilities([2.0, 2.0, 2.0, 2.0]), 0.25)


def test_plot_selection_marks_the_worst_as_never_picked():
    ax = plot_selection([0.5, 2.0, 1.0])
    assert any(t.get_text() == "never" for t in ax.texts)


def test_the_crossover_diagram_colours_the_swapped_middle_from_the_other_parent():
    p1, p2 = np.arange(26.0), 100 + np.arange(26.0)
    ax = plot_crossover(p1, p2, cut1=4, cut2=9)
    colours = [patch.get_facecolor() for patch in ax.patches]
    child1 = colours[52:78]
    blue, orange = (matplotlib.colors.to_rgba(c) for c in PARENT_COLORS)
    assert child1[:5] == [blue] * 5 and child1[5:10] == [orange] * 5 and child1[10:] == [blue] * 16


def test_the_crossover_diagram_refuses_cuts_outside_the_paper_ranges():
    with pytest.raises(ValueError, match="cut1 < cut2"):
        plot_crossover(np.zeros(26), np.ones(26), cut1=5, cut2=5)


def test_gene_origin_tells_which_parent_each_gene_came_from():
    p1, p2 = np.arange(26.0), 100 + np.arange(26.0)
    child = np.concatenate([p1[:5], p2[5:10], [-1.0], p1[11:]])  # genes 5-9 swapped, gene 10 from neither
    assert gene_origin(child, p1, p2).tolist() == [0] * 5 + [1] * 5 + [-1] + [0] * 15


def test_gene_origin_of_a_crossover_child_is_parent_1_then_one_block_of_parent_2():
    p1, p2 = np.arange(26.0), 100 + np.arange(26.0)
    child, _ = two_cut_crossover(np.random.default_rng(0), p1, p2)
    origin = gene_origin(child, p1, p2)
    swapped = np.flatnonzero(origin == 1)
    assert set(origin) == {0, 1} and origin[0] == 0
    assert swapped.tolist() == list(range(swapped[0], swapped[-1] + 1))


def test_swap_probability_matches_the_operator_and_never_moves_gene_0():
    rng = np.random.default_rng(1)
    zeros, ones = np.zeros(26), np.ones(26)
    measured = np.mean([two_cut_crossover(rng, zeros, ones)[0] for _ in range(4000)], axis=0)
    exact = swap_probability(26)
    assert exact[0] == 0 and np.abs(measured - exact).max() < 0.03


def test_swap_probability_of_the_last_gene_is_the_harmonic_sum():
    n = 26
    assert np.isclose(swap_probability(n)[-1], sum(1 / k for k in range(1, n)) / (n - 1))


def test_plot_swap_probability_draws_one_bar_per_gene_at_its_exact_probability():
    heights = [bar.get_height() for bar in plot_swap_probability(n_genes=10).patches]
    np.testing.assert_allclose(heights, swap_probability(10))


def test_plot_swap_probability_marks_the_measured_shares():
    measured = np.linspace(0.0, 0.4, 10)
    (line,) = plot_swap_probability(measured, n_genes=10).lines
    assert line.get_xdata().tolist() == list(range(10)) and line.get_ydata().tolist() == measured.tolist()


def test_plot_curves_draws_ga_and_random_search():
    curves = {"evaluations": [30, 58, 86], "best": [1.0, 1.5, 2.0], "mean": [0.2, None, 0.9]}
    random_best = np.linspace(0.5, 1.2, 86)
    ax = plot_curves(curves, random_best=random_best, random_mean=([30, 58, 86], [0.3, 0.3, 0.2]))
    best, mean, random, random_mean = ([np.asarray(v, dtype=float).tolist() for v in line.get_data()]
                                       for line in ax.lines)
    assert best == [[30, 58, 86], [1.0, 1.5, 2.0]]
    assert mean[0] == [30, 58, 86] and mean[1][0] == 0.2 and np.isnan(mean[1][1]) and mean[1][2] == 0.9
    assert random == [list(range(1, 87)), random_best.tolist()]  # evaluation 1 is random search's first
    assert random_mean == [[30, 58, 86], [0.3, 0.3, 0.2]]


def test_plot_comparison_draws_a_median_line_per_method():
    run = {"ga": {"evaluations": [30, 58], "best": [1.0, 2.0]}, "random": {"evaluations": [30, 58], "best": [1.0, 1.1]}}
    ax = plot_comparison({"runs": [run, run]})
    assert [line.get_ydata().tolist() for line in ax.lines] == [[1.0, 2.0], [1.0, 1.1]]


def test_plot_history_draws_the_reference_line():
    history = [{"generation": g, "best_fitness": g + 1.0, "mean_fitness": g / 2} for g in range(3)]
    ax = plot_history(history, reference=2.5, reference_label="Trot")
    assert any("Trot: 2.50" in t.get_text() for t in ax.get_legend().get_texts())
