"""The one driver loop and the one optimiser interface: ask/tell/best, limits, exact budgets."""

import time

import numpy as np
import pytest

from quadlib.bounds import GeneBounds
from quadlib.evolution import (CMAES, ConfigError, EvaluationError, GAConfig, GeneticAlgorithm, Limits, RandomSearch,
                               SerialEvaluator, WorldSpec, at_equal_evaluations, drive)

BOUNDS = GeneBounds.paper()
SPHERE = SerialEvaluator(WorldSpec("sphere"))
OPTIMIZERS = {"ga": lambda: GeneticAlgorithm(GAConfig(), seed=1), "cma-es": lambda: CMAES(BOUNDS, seed=1),
              "random": lambda: RandomSearch(BOUNDS, seed=1)}


@pytest.mark.parametrize("name", OPTIMIZERS)
def test_every_optimiser_asks_the_same_genomes_until_told(name):
    optimizer = OPTIMIZERS[name]()
    first = optimizer.ask()
    assert first.ndim == 2 and first.shape[1] == 26 and np.array_equal(first, optimizer.ask())


@pytest.mark.parametrize("name", OPTIMIZERS)
def test_every_optimiser_records_one_row_per_generation_and_its_best(name):
    optimizer = OPTIMIZERS[name]()
    run = drive(optimizer, SPHERE, Limits(generations=3), stream=None)
    assert optimizer.generation == 3 and [r["generation"] for r in optimizer.history] == [0, 1, 2]
    assert [r["evaluations"] for r in optimizer.history][-1] == run.evaluations
    genome, fitness = optimizer.best
    assert fitness == run.best_fitness and SPHERE.evaluate([genome])[0] == fitness  # the evaluator's own value


@pytest.mark.parametrize("name", OPTIMIZERS)
def test_every_optimiser_refuses_tell_before_ask(name):
    with pytest.raises(RuntimeError, match="ask"):
        OPTIMIZERS[name]().tell([1.0])


def test_the_first_limit_reached_stops_the_run():
    run = drive(RandomSearch(BOUNDS, seed=1), SPHERE, Limits(generations=5, evaluations=70), stream=None)
    assert (run.stopped_by, run.evaluations, run.batches) == ("evaluations", 70, 2)  # 30 + 30 told, 10 cut
    run = drive(RandomSearch(BOUNDS, seed=1), SPHERE, Limits(generations=2, evaluations=700), stream=None)
    assert (run.stopped_by, run.evaluations) == ("generations", 60)


def test_a_target_fitness_stops_the_run_once_reached():
    run = drive(GeneticAlgorithm(seed=2), SPHERE, Limits(generations=200, target_fitness=24.0), stream=None)
    assert run.stopped_by == "target_fitness" and run.best_fitness >= 24.0 and len(run.history) > 1
    assert max(r["best_fitness"] for r in run.history[:-1]) < 24.0


def test_a_time_limit_stops_the_run_between_generations():
    class Slow(SerialEvaluator):
        def evaluate(self, genomes):
            time.sleep(0.2)
            return super().evaluate(genomes)

    run = drive(RandomSearch(BOUNDS, seed=1), Slow(WorldSpec("sphere")), Limits(time_s=0.3), stream=None)
    assert run.stopped_by == "time_s" and run.batches == 2  # 0.2 s: go on; 0.4 s: stop


def test_every_row_records_the_time_since_the_run_started():
    run = drive(RandomSearch(BOUNDS, seed=1), SPHERE, Limits(generations=3), stream=None)
    elapsed = [r["elapsed_s"] for r in run.history]
    assert elapsed == sorted(elapsed) and elapsed[-1] <= run.elapsed_s + 1e-3


def test_the_run_keeps_every_fitness_exactly_as_the_evaluator_returned_it():
    class Odd(SerialEvaluator):
        def evaluate(self, genomes):
            values = super().evaluate(genomes)
            values[::7] = np.nan
            return values

    run = drive(CMAES(BOUNDS, seed=3), Odd(WorldSpec("sphere")), Limits(evaluations=40), stream=None)
    expected = SPHERE.evaluate(run.genomes)
    expected[np.arange(40) % 13 % 7 == 0] = np.nan  # batches of 13: NaN at 0 and 7 of each
    assert np.array_equal(run.fitness, expected, equal_nan=True)


def test_a_run_needs_a_limit():
    with pytest.raises(ConfigError, match="needs a limit"):
        Limits()


def test_a_limit_that_is_not_a_whole_number_is_refused_naming_it():
    with pytest.raises(ConfigError, match="evaluations must be a whole number"):
        Limits(evaluations=2.5)


def test_an_optimiser_that_asks_for_nothing_under_a_budget_is_refused():
    ga = GeneticAlgorithm(GAConfig(population=1), seed=1)  # all elite: asks 0 genomes after the first
    with pytest.raises(ConfigError, match="never end"):
        drive(ga, SPHERE, Limits(evaluations=5), stream=None)


def test_a_failed_evaluation_names_the_generation():
    class Failing(SerialEvaluator):
        def evaluate(self, genomes):
            raise EvaluationError("a worker failed: boom")

    with pytest.raises(EvaluationError, match="generation 0 failed: a worker failed: boom"):
        drive(RandomSearch(BOUNDS, seed=1), Failing(WorldSpec("sphere")), Limits(generations=1), stream=None)


def test_the_ga_and_random_search_start_from_the_same_genomes_at_equal_evaluations():
    ga, rs = at_equal_evaluations(GAConfig(), SPHERE, 86, seeds=[3], methods=("ga", "random"), stream=None)
    assert ga.evaluations == rs.evaluations == 86
    assert np.array_equal(ga.genomes[:30], rs.genomes[:30])
