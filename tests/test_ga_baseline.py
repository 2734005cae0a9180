"""Random search as the GA's baseline, at equal numbers of evaluations."""

import numpy as np
import pytest

from quadlib.evolution import GAConfig, GeneticAlgorithm, SerialEvaluator, WorldSpec, evolve
from quadlib.course.experiments.ga_baseline import (compare_with_random, ga_evaluations, history_curves,
                                                    late_means, random_search, standing_at, winners)
from quadlib.errors import ConfigError
from quadlib.evolution.history import best_so_far

SPHERE = WorldSpec("sphere")


def test_best_so_far_is_a_running_maximum_that_skips_nan():
    assert best_so_far([1.0, np.nan, 0.5, 2.0]).tolist() == [1.0, 1.0, 1.0, 2.0]


def test_random_search_draws_the_gas_first_generation_with_the_same_seed():
    config = GAConfig.paper()
    with SerialEvaluator(SPHERE) as evaluator:
        rs = random_search(evaluator, config.bounds, 40, seed=3)
    assert np.array_equal(rs.genomes[:30], GeneticAlgorithm(config, seed=3).ask())


def test_random_search_keeps_the_best_genome_and_its_fitness():
    with SerialEvaluator(SPHERE) as evaluator:
        rs = random_search(evaluator, GAConfig.paper().bounds, 50, seed=1)
        assert rs.best_fitness == rs.fitness.max() == evaluator.evaluate([rs.best_genome])[0]


def test_random_search_refuses_a_non_whole_budget():
    with pytest.raises(ValueError, match="whole number"):
        random_search(SerialEvaluator(SPHERE), GAConfig.paper().bounds, 2.5, seed=1)


def test_the_ga_uses_its_population_then_all_but_the_elites_each_generation():
    assert ga_evaluations(GAConfig.paper(), 3) == 30 + 28 + 28


def test_history_curves_count_cumulative_evaluations():
    result = evolve(SPHERE, GAConfig.paper(), generations=3, seed=1, stream=None)
    assert history_curves(result.history)["evaluations"] == [30, 58, 86]


def test_random_search_evaluates_exactly_its_budget_even_past_a_whole_batch():
    with SerialEvaluator(SPHERE) as evaluator:
        rs = random_search(evaluator, GAConfig.paper().bounds, 45, seed=2)
    assert rs.evaluations == 45 and rs.genomes.shape == (45, 26)


def test_compare_with_random_runs_the_gas_own_generations():
    comparison = compare_with_random(SPHERE, GAConfig.paper(), generations=3, seeds=[4], stream=None)
    straight = evolve(SPHERE, GAConfig.paper(), generations=3, seed=4, stream=None)
    assert comparison["runs"][0]["ga"]["best"] == [r["best_fitness"] for r in straight.history]
    assert comparison["runs"][0]["ga"]["best_genome"] == straight.best_genome


def test_compare_with_random_gives_random_search_the_gas_evaluations():
    comparison = compare_with_random(SPHERE, GAConfig.paper(), generations=4, seeds=[1, 2], stream=None)
    for run in comparison["runs"]:
        assert run["random"]["evaluations"] == run["ga"]["evaluations"]
    assert [row["evaluations"] for row in winners(comparison)] == [ga_evaluations(GAConfig.paper(), 4)] * 2


def test_the_ga_beats_random_search_on_the_toy_sphere():
    comparison = compare_with_random(SPHERE, GAConfig.paper(), generations=30, seeds=[1], stream=None)
    assert winners(comparison)[0]["winner"] == "GA"


def two_seed_comparison():
    """A hand-made comparison of two seeds over three generations (30, 58, 86 evaluations)."""
    ends = [30, 58, 86]
    return {"runs": [
        {"seed": 1, "ga": {"evaluations": ends, "best": [1.0, 2.0, 5.0], "mean": [0.5, 1.0, 3.0]},
         "random": {"evaluations": ends, "best": [1.0, 3.0, 3.0], "mean": [0.5, None, 0.7]}},
        {"seed": 2, "ga": {"evaluations": ends, "best": [2.0, 2.0, 4.0], "mean": [1.0, 1.5, 2.0]},
         "random": {"evaluations": ends, "best": [2.0, 2.5, 6.0], "mean": [1.0, 0.9, 0.5]}}]}


def test_standing_at_counts_the_seeds_each_method_leads_at_that_many_evaluations():
    standing = standing_at(two_seed_comparison(), 58)
    assert (standing["ga_leads"], standing["random_leads"], standing["seeds"]) == (0, 2, 2)
    assert (standing["ga_median"], standing["random_median"]) == (2.0, 2.75)


def test_standing_at_counts_a_tie_for_neither_method():
    standing = standing_at(two_seed_comparison(), 30)
    assert standing["ga_leads"] == standing["random_leads"] == 0


def test_standing_at_refuses_a_count_that_is_not_a_generation_end():
    with pytest.raises(ConfigError, match="evaluations=40 is not a generation end"):
        standing_at(two_seed_comparison(), 40)


def test_late_means_average_the_last_generations_of_every_seed_and_skip_empty_batches():
    assert late_means(two_seed_comparison(), generations=2) == {"ga": (1.0 + 3.0 + 1.5 + 2.0) / 4,
                                                                  "random": (0.7 + 0.9 + 0.5) / 3}
