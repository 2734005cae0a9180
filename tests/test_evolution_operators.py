"""The paper's genetic operators (docs/reference-model.md, "Genetic algorithm (the driver)")."""

import numpy as np
import pytest

from quadlib.bounds import GeneBounds
from quadlib.evolution.operators import (point_mutation, random_genomes, ranking_key, select_parents,
                                         selection_weights, two_cut_crossover)
from quadlib.gait import N_GENES

P1 = np.arange(N_GENES, dtype=float)
P2 = -np.arange(N_GENES, dtype=float) - 1


def listing_crossover(p1, p2, cut1, cut2):
    """The paper's Figure 2 on Python lists, with given cuts."""
    p1, p2 = list(p1), list(p2)
    off1 = p1[0:cut1 + 1] + p2[cut1 + 1:cut2 + 1] + p1[cut2 + 1:]
    off2 = p2[0:cut1 + 1] + p1[cut1 + 1:cut2 + 1] + p2[cut2 + 1:]
    return off1, off2


def cuts_of(child):
    """(cut1, cut2) recovered from a child of P1 x P2: the genes taken from P2."""
    from_p2 = np.flatnonzero(child < 0)
    return from_p2[0] - 1, from_p2[-1]


def test_random_genomes_lie_in_the_paper_bounds():
    bounds = GeneBounds.paper(0.12)
    genomes = random_genomes(np.random.default_rng(0), bounds, 500)
    assert genomes.shape == (500, N_GENES)
    assert (genomes >= bounds.low).all() and (genomes <= bounds.high).all()
    assert (genomes[:, 0] == 0.12).all()


def test_crossover_children_are_the_listing_with_the_same_cuts():
    rng = np.random.default_rng(3)
    for _ in range(200):
        c1, c2 = two_cut_crossover(rng, P1, P2)
        cut1, cut2 = cuts_of(c1)
        e1, e2 = listing_crossover(P1, P2, cut1, cut2)
        assert c1.tolist() == e1 and c2.tolist() == e2


def test_crossover_draws_the_listings_cut_ranges_with_numpys_exclusive_high():
    rng = np.random.default_rng(4)
    seen = set()
    for _ in range(20000):
        cut1, cut2 = cuts_of(two_cut_crossover(rng, P1, P2)[0])
        seen.add((cut1, cut2))
    expected = {(a, b) for a in range(0, N_GENES - 1) for b in range(a + 1, N_GENES)}
    assert seen == expected  # 0 <= cut1 <= 24, cut1 < cut2 <= 25: every pair, nothing else


def test_crossover_keeps_the_first_gene_of_each_parent():
    rng = np.random.default_rng(5)
    for _ in range(100):
        c1, c2 = two_cut_crossover(rng, P1, P2)
        assert c1[0] == P1[0] and c2[0] == P2[0]


def test_crossover_swaps_genes_between_the_children():
    c1, c2 = two_cut_crossover(np.random.default_rng(6), P1, P2)
    assert sorted(np.concatenate([c1, c2])) == sorted(np.concatenate([P1, P2]))


def test_mutation_happens_at_the_given_rate_and_changes_one_gene():
    bounds = GeneBounds.paper(0.12)
    rng = np.random.default_rng(7)
    genome = bounds.sample(np.random.default_rng(0))
    changed = [np.count_nonzero(point_mutation(rng, genome, bounds, 0.01) != genome) for _ in range(20000)]
    assert set(changed) <= {0, 1}
    assert 150 <= sum(changed) <= 250  # about 1% of 20000, less the frequency gene re-set to itself


def test_mutation_redraws_within_the_bound_and_resets_a_fixed_gene():
    bounds = GeneBounds.paper(0.12)
    rng = np.random.default_rng(8)
    genome = np.full(N_GENES, 1000.0)
    for _ in range(300):
        child = point_mutation(rng, genome, bounds, 1.0)
        i = int(np.flatnonzero(child != genome)[0])
        assert bounds.low[i] <= child[i] <= bounds.high[i]
    hits_frequency = [point_mutation(np.random.default_rng(s), genome, bounds, 1.0)[0] for s in range(200)]
    assert 0.12 in hits_frequency


def test_mutation_leaves_the_parent_array_unchanged():
    bounds = GeneBounds.paper(0.12)
    genome = bounds.sample(np.random.default_rng(0))
    before = genome.copy()
    point_mutation(np.random.default_rng(1), genome, bounds, 1.0)
    assert np.array_equal(genome, before)


def test_selection_weights_are_fitness_minus_the_minimum():
    assert selection_weights([3.0, 1.0, 2.0]).tolist() == [2.0, 0.0, 1.0]


def test_selection_weights_of_negative_fitness_are_non_negative():
    assert selection_weights([-3.0, -1.0, -2.0]).tolist() == [0.0, 2.0, 1.0]


def test_nan_and_inf_fitness_weigh_nothing_and_rank_worst():
    fitness = [1.0, np.nan, np.inf, -np.inf, 3.0]
    assert selection_weights(fitness).tolist() == [0.0, 0.0, 0.0, 0.0, 2.0]
    assert ranking_key(fitness).tolist() == [1.0, -np.inf, -np.inf, -np.inf, 3.0]


def test_parents_are_distinct_and_the_worst_is_never_picked():
    fitness = np.array([5.0, 4.0, 3.0, 2.0, 1.0, 0.5])
    pairs = select_parents(np.random.default_rng(9), fitness, 2000)
    assert (pairs[:, 0] != pairs[:, 1]).all()
    assert not (pairs == 5).any()


def test_first_parents_are_drawn_proportionally_to_the_weights():
    fitness = np.array([3.0, 2.0, 1.0, 0.0])  # weights 3 : 2 : 1 : 0
    pairs = select_parents(np.random.default_rng(10), fitness, 30000)
    share = np.bincount(pairs[:, 0], minlength=4) / len(pairs)
    assert np.allclose(share, [0.5, 1 / 3, 1 / 6, 0.0], atol=0.01)


def test_all_equal_fitness_selects_uniformly_over_distinct_pairs():
    pairs = select_parents(np.random.default_rng(11), np.full(5, 2.0), 20000)
    assert (pairs[:, 0] != pairs[:, 1]).all()
    share = np.bincount(pairs.ravel(), minlength=5) / pairs.size
    assert np.allclose(share, 0.2, atol=0.01)


def test_one_individual_above_the_rest_pairs_with_a_uniform_partner():
    pairs = select_parents(np.random.default_rng(12), np.array([1.0, 0.0, 0.0, 0.0]), 3000)
    assert (pairs[:, 0] == 0).all()
    assert set(pairs[:, 1]) == {1, 2, 3}


def test_all_nan_fitness_still_gives_distinct_pairs():
    pairs = select_parents(np.random.default_rng(13), np.full(4, np.nan), 100)
    assert (pairs[:, 0] != pairs[:, 1]).all()


def test_finite_individuals_are_preferred_when_weights_are_zero():
    pairs = select_parents(np.random.default_rng(14), np.array([1.0, 1.0, np.nan, np.nan]), 200)
    assert set(pairs.ravel()) == {0, 1}


def test_selection_needs_two_individuals():
    with pytest.raises(ValueError, match="at least 2 individuals"):
        select_parents(np.random.default_rng(0), [1.0], 1)


def test_gaussian_mutation_moves_genes_by_small_steps_within_the_bounds():
    from quadlib.evolution.operators import gaussian_mutation
    bounds = GeneBounds.paper(0.12)
    genome = bounds.low + 0.5 * bounds.width
    child = gaussian_mutation(np.random.default_rng(15), genome, bounds, rate=1.0)
    assert child[0] == 0.12 and bounds.contains(child)
    assert 0 < np.max(np.abs(child - genome)[1:] / bounds.width[1:]) < 0.5
