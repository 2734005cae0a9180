"""Baselines and budgets: CMA-ES and random search stay in bounds, budgets are exact, seeds fix runs."""

import io

import numpy as np
import pytest

from quadlib.course.experiments.beyond.budget import run_budget
from quadlib.course.experiments.beyond.compare import CMAES, RandomSearch, compare_experiment, make_optimizer
from quadlib.bounds import GeneBounds
from quadlib.evolution import SerialEvaluator, WorldSpec

BOUNDS = GeneBounds.paper(frequency=0.12)
SPHERE = SerialEvaluator(WorldSpec("sphere"))  # a toy world: instant and deterministic


def toy_fitness(genomes):
    """Best at the upper bound of every gene: CMA-ES pushes its samples against the bounds."""
    return -np.sum((np.asarray(genomes)[:, 1:] / BOUNDS.high[1:] - 1.0) ** 2, axis=1)


def test_cmaes_candidates_stay_inside_the_bounds_while_it_climbs_to_the_edge():
    es = CMAES(BOUNDS, seed=2)
    for _ in range(8):
        genomes = es.ask()
        assert all(BOUNDS.contains(g) for g in genomes)
        es.tell(toy_fitness(genomes))


def test_cmaes_keeps_the_fixed_frequency_on_every_genome():
    assert np.all(CMAES(BOUNDS, seed=1).ask()[:, 0] == 0.12)


def test_cmaes_with_the_same_seed_asks_the_same_genomes_whatever_np_random_did():
    first = CMAES(BOUNDS, seed=5)
    np.random.seed(123)
    np.random.rand(7)
    second = CMAES(BOUNDS, seed=5)
    for _ in range(3):
        a, b = first.ask(), second.ask()
        np.random.rand(3)
        assert np.array_equal(a, b)
        first.tell(toy_fitness(a))
        second.tell(toy_fitness(b))


def test_cmaes_leaves_the_global_numpy_generator_alone():
    np.random.seed(42)
    expected = np.random.rand()
    np.random.seed(42)
    es = CMAES(BOUNDS, seed=3)
    es.tell(toy_fitness(es.ask()))
    assert np.random.rand() == expected


def test_cmaes_refuses_seed_zero_which_cma_takes_as_fresh_entropy():
    with pytest.raises(ValueError, match="seed >= 1"):
        CMAES(BOUNDS, seed=0)


def test_cmaes_is_told_the_worst_loss_for_a_nan_fitness():
    es = CMAES(BOUNDS, seed=1)
    genomes = es.ask()
    es.tell(np.full(len(genomes), np.nan))  # must not raise
    assert es.ask().shape == genomes.shape


def test_random_search_draws_in_bounds_and_is_fixed_by_its_seed():
    a, b = RandomSearch(BOUNDS, seed=9).ask(), RandomSearch(BOUNDS, seed=9).ask()
    assert a.shape == (30, 26) and np.array_equal(a, b)
    assert all(BOUNDS.contains(g) for g in a)


def test_cmaes_reports_the_fitness_it_was_told_not_its_loss():
    es = CMAES(BOUNDS, seed=4)
    genomes = es.ask()
    fitness = toy_fitness(genomes)
    fitness[0] = np.nan
    record = es.tell(fitness)
    best = int(np.nanargmax(fitness))
    assert record["best_fitness"] == fitness[best] and record["best_genome"] == genomes[best].tolist()
    assert record["nonfinite"] == 1 and es.best[1] == fitness[best]


@pytest.mark.parametrize("method", ["ga", "cma-es", "random"])
def test_a_run_evaluates_exactly_its_budget(method):
    run = run_budget(make_optimizer(method, seed=1), SPHERE, budget=47, stream=None)
    assert run.evaluations == 47 and run.genomes.shape == (47, 26)


def test_a_partial_last_batch_is_evaluated_but_not_told():
    run = run_budget(RandomSearch(BOUNDS, seed=1), SPHERE, budget=45, stream=None)
    assert run.batches == 1  # 30 told, then 15 of the next 30 evaluated


def test_the_ga_counts_only_genomes_it_simulates():
    run = run_budget(make_optimizer("ga", seed=1), SPHERE, budget=30 + 28, stream=None)
    assert run.batches == 2  # 30, then 28: the 2 elites keep their fitness


def test_the_best_so_far_curve_ends_at_the_best_fitness():
    run = run_budget(make_optimizer("cma-es", seed=1), SPHERE, budget=40, stream=None)
    assert run.best_so_far[-1] == run.best_fitness == run.fitness.max()
    assert np.all(np.diff(run.best_so_far) >= 0)


def test_run_budget_keeps_its_saved_json_fields():
    run = run_budget(make_optimizer("random", seed=1), SPHERE, budget=31, label="random", seed=1, stream=None)
    assert set(run.to_dict()) == {"label", "seed", "evaluations", "batches", "elapsed_s", "best_fitness",
                                  "best_genome", "fitness"}


def test_run_budget_prints_the_engines_progress_line_every_so_many_evaluations():
    stream = io.StringIO()
    run_budget(make_optimizer("ga", seed=1), SPHERE, budget=30 + 28 * 4, label="ga", seed=1, stream=stream,
               report_every=50)
    lines = stream.getvalue().splitlines()
    assert [line.split("  ")[0] for line in lines] == ["ga seed 1"] * 3  # after 58, 114 and 142 (the last)
    assert all("/142 evals" in line and "evals/s" in line for line in lines)


def test_compare_runs_every_method_with_every_seed_at_the_same_budget():
    result = compare_experiment(seeds=(1, 2), budget=35, workers=1, spec=WorldSpec("sphere"), stream=None)
    runs = result["runs"]
    assert [(r["label"], r["seed"]) for r in runs] == [(m, s) for s in (1, 2) for m in ("ga", "cma-es", "random")]
    assert {r["evaluations"] for r in runs} == {35}
