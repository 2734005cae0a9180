"""The ask/tell core: the paper's generation, its edge cases, and determinism."""

import numpy as np
import pytest

from quadlib.bounds import GeneBounds
from quadlib.evolution import ConfigError, GAConfig, GeneticAlgorithm, SerialEvaluator, WorldSpec
from quadlib.gait import N_GENES

SPHERE = SerialEvaluator(WorldSpec("sphere"))


def run(ga, generations):
    for _ in range(generations):
        ga.tell(SPHERE.evaluate(ga.ask()))
    return ga


def test_the_default_config_is_the_papers_ga():
    cfg = GAConfig()
    assert (cfg.population, cfg.elites, cfg.pairs, cfg.mutation_rate) == (30, 2, 9, 0.01)
    assert (cfg.n_elites, cfg.n_children, cfg.n_immigrants) == (2, 18, 10)
    assert cfg.frequency == 0.12 and cfg.bounds == GeneBounds.paper(0.12)


def test_the_first_generation_is_random_in_the_bounds():
    genomes = GeneticAlgorithm(GAConfig(), seed=0).ask()
    assert genomes.shape == (30, N_GENES)
    assert GAConfig().bounds.contains(genomes[0]) and (genomes[:, 0] == 0.12).all()


def test_tell_sorts_the_population_best_first():
    ga = run(GeneticAlgorithm(seed=1), 1)
    assert (np.diff(ga.fitness) <= 0).all()
    assert ga.best_fitness == ga.fitness[0] == ga.history[0]["best_fitness"]


def test_elites_pass_unchanged_and_are_not_asked_again():
    ga = run(GeneticAlgorithm(seed=2), 1)
    elites, elite_fitness = ga.population[:2].copy(), ga.fitness[:2].copy()
    asked = ga.ask()
    assert len(asked) == 28
    assert not any(np.array_equal(a, e) for a in asked for e in elites)
    ga.tell(SPHERE.evaluate(asked))
    for elite, fitness in zip(elites, elite_fitness):  # every elite, with the fitness it had
        kept = [k for k in range(30) if np.array_equal(ga.population[k], elite)]
        assert kept and ga.fitness[kept[0]] == fitness


def test_a_generation_is_elites_children_then_immigrants():
    ga = run(GeneticAlgorithm(seed=3), 1)
    parents = ga.population.copy()
    asked = ga.ask()
    children, immigrants = asked[:18], asked[18:]
    assert len(immigrants) == 10  # the paper's 30: 2 elites, 9 pairs of children, 10 immigrants
    for child in children:  # every gene comes from some parent (except a rare mutation)
        from_parents = [np.isin(child[i], parents[:, i]) for i in range(N_GENES)]
        assert sum(from_parents) >= N_GENES - 1
    for immigrant in immigrants:  # fresh random genes
        assert not np.isin(immigrant[1:], parents).any()


def test_best_fitness_never_decreases():
    ga = run(GeneticAlgorithm(seed=4), 8)
    best = [r["best_fitness"] for r in ga.history]
    assert best == sorted(best)


def test_history_records_one_entry_per_generation():
    ga = run(GeneticAlgorithm(seed=5), 3)
    assert [r["generation"] for r in ga.history] == [0, 1, 2]
    assert [r["evaluations"] for r in ga.history] == [30, 58, 86]  # cumulative: the elites are not simulated again
    assert ga.history[-1]["mean_fitness"] == pytest.approx(np.mean(ga.fitness))
    assert ga.history[-1]["best_genome"] == ga.population[0].tolist()


def test_best_is_the_best_genome_so_far_with_the_fitness_it_was_told():
    ga = run(GeneticAlgorithm(seed=4), 3)
    genome, fitness = ga.best
    assert fitness == ga.best_fitness == max(r["best_fitness"] for r in ga.history)
    assert np.array_equal(genome, ga.best_genome) and SPHERE.evaluate([genome])[0] == fitness


def test_best_without_elites_is_still_the_best_ever():
    ga = run(GeneticAlgorithm(GAConfig(elites=0), seed=4), 4)
    assert ga.best[1] == max(r["best_fitness"] for r in ga.history)


def test_the_same_seed_gives_the_same_history():
    assert run(GeneticAlgorithm(seed=6), 4).history == run(GeneticAlgorithm(seed=6), 4).history


def test_another_seed_gives_another_history():
    assert run(GeneticAlgorithm(seed=6), 2).history != run(GeneticAlgorithm(seed=7), 2).history


def test_asking_twice_returns_the_same_genomes():
    ga = GeneticAlgorithm(seed=8)
    assert np.array_equal(ga.ask(), ga.ask())


def test_tell_with_the_wrong_number_of_fitnesses_names_both():
    ga = GeneticAlgorithm(seed=9)
    ga.ask()
    with pytest.raises(ValueError, match="needs 30 fitness values .* got 29"):
        ga.tell(np.zeros(29))


def test_tell_before_ask_is_refused():
    with pytest.raises(RuntimeError, match="ask"):
        GeneticAlgorithm(seed=0).tell([])


# -- edge cases ---------------------------------------------------------------------------------
def tell_constant(ga, value, generations=3):
    for _ in range(generations):
        ga.tell(np.full(len(ga.ask()), value))
    return ga


def test_all_equal_fitness_breeds_without_dividing_by_zero():
    with np.errstate(all="raise"):
        ga = tell_constant(GeneticAlgorithm(seed=10), 1.5)
    assert ga.history[-1]["best_fitness"] == 1.5 and len(ga.population) == 30


def test_all_negative_fitness_evolves():
    ga = GeneticAlgorithm(seed=11)
    for _ in range(3):
        genomes = ga.ask()
        ga.tell(-100.0 - genomes[:, 1])  # all negative
    assert ga.history[-1]["best_fitness"] < 0 and len(ga.population) == 30


def test_nan_and_inf_fitness_rank_worst_and_are_counted():
    ga = GeneticAlgorithm(seed=12)
    fitness = np.arange(30, dtype=float)
    fitness[[3, 7, 9]] = [np.nan, np.inf, -np.inf]
    ga.ask()
    record = ga.tell(fitness)
    assert record["nonfinite"] == 3
    assert record["best_fitness"] == 29.0 and ga.fitness[0] == 29.0
    assert not np.isfinite(ga.fitness[-3:]).any()
    assert record["mean_fitness"] == pytest.approx(np.mean(np.delete(np.arange(30.0), [3, 7, 9])))


def test_all_nan_fitness_keeps_running():
    ga = tell_constant(GeneticAlgorithm(seed=13), np.nan)
    assert ga.history[-1]["best_fitness"] is None and ga.history[-1]["nonfinite"] == 30
    assert len(ga.ask()) == 28


def test_a_population_smaller_than_elites_plus_children_is_cut_to_size():
    cfg = GAConfig(population=5)  # 2 elites + 18 children do not fit
    assert (cfg.n_elites, cfg.n_children, cfg.n_immigrants) == (2, 3, 0)
    ga = run(GeneticAlgorithm(cfg, seed=14), 3)
    assert len(ga.population) == 5 and [r["evaluations"] for r in ga.history] == [5, 8, 11]


def test_a_population_of_one_is_all_elite():
    ga = run(GeneticAlgorithm(GAConfig(population=1), seed=15), 3)
    assert [r["evaluations"] for r in ga.history] == [1, 1, 1]


def test_a_population_of_two_with_no_elites_breeds_one_pair():
    ga = run(GeneticAlgorithm(GAConfig(population=2, elites=0), seed=16), 3)
    assert len(ga.population) == 2 and [r["evaluations"] for r in ga.history] == [2, 4, 6]


def test_zero_width_bounds_fix_every_gene():
    point = np.linspace(0.1, 2.0, N_GENES)
    cfg = GAConfig(bounds=GeneBounds(point, point), mutation_rate=1.0)
    ga = run(GeneticAlgorithm(cfg, seed=17), 3)
    assert (ga.population == point).all()


def test_bad_settings_name_the_field():
    with pytest.raises(ConfigError, match="population"):
        GAConfig(population=0)
    with pytest.raises(ConfigError, match="mutation_rate"):
        GAConfig(mutation_rate=1.5)
    with pytest.raises(ConfigError, match="unknown crossover 'one_cut'"):
        GAConfig(crossover="one_cut")


def test_a_notebook_can_swap_an_operator_for_its_own_function():
    def uniform_crossover(rng, p1, p2):
        mask = rng.random(p1.size) < 0.5
        return np.where(mask, p1, p2), np.where(mask, p2, p1)

    cfg = GAConfig(crossover=uniform_crossover)
    ga = run(GeneticAlgorithm(cfg, seed=18), 2)
    assert cfg.to_dict()["crossover"].endswith("uniform_crossover") and ga.generation == 2


def test_config_survives_json():
    cfg = GAConfig.paper(0.08, population=12, mutation_rate=0.05)
    assert GAConfig.from_dict(cfg.to_dict()) == cfg
