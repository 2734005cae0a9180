"""Evaluators: serial, process pool, any Executor and Dask give the same fitness, bit for bit."""

import json
from concurrent.futures import ThreadPoolExecutor

import dask
import numpy as np
import pytest
from distributed import Client, LocalCluster

from quadlib.bounds import GeneBounds
from quadlib.evolution import (DaskEvaluator, ExecutorEvaluator, GAConfig, GeneticAlgorithm, PoolEvaluator,
                               SerialEvaluator, WorkerDiedError, WorldSpec, evolve, without_timing)
from quadlib.worlds.world3d import simulate

STEPS = 400  # short runs: the behaviour, not the gait, is under test
SPEC = WorldSpec("3d", steps=STEPS)
SMALL = GAConfig(population=6, elites=2, pairs=2)


def genomes(n, seed=0):
    return GeneBounds.paper(0.12).sample(np.random.default_rng(seed), n)


def fresh_fitness(genome):
    """The fitness from a world built for this genome alone."""
    return simulate(genome, steps=STEPS).fitness["abs_x_minus_abs_y"]


def history(evaluator=None, **kwargs):
    return without_timing(evolve(SPEC, SMALL, generations=3, seed=11, evaluator=evaluator, stream=None, **kwargs).history)


@pytest.fixture(scope="module")
def serial_history():
    return history()


@pytest.fixture(scope="module")
def dask_client():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster, \
            Client(cluster) as client:
        yield client


def test_a_pool_worker_gives_the_fitness_of_a_freshly_built_world():
    batch = genomes(4)
    with PoolEvaluator(SPEC, workers=2) as pool:
        pool.evaluate(genomes(4, seed=1))  # the workers' worlds have run other gaits first
        got = pool.evaluate(batch)
    assert got.tolist() == [fresh_fitness(g) for g in batch]


def test_the_fitness_of_a_genome_does_not_depend_on_what_ran_before():
    a, b = genomes(2, seed=2)
    world = SPEC.build()
    world.final_position(a, steps=STEPS)
    after_a = world.final_position(b, steps=STEPS)
    assert after_a.tolist() == SPEC.build().final_position(b, steps=STEPS).tolist()


def test_an_elites_carried_fitness_equals_its_re_simulation():
    ga = GeneticAlgorithm(SMALL, seed=3)
    evaluator = SerialEvaluator(SPEC)
    for _ in range(2):
        ga.tell(evaluator.evaluate(ga.ask()))
    assert ga.fitness[:2].tolist() == [fresh_fitness(g) for g in ga.population[:2]]


def test_two_pool_workers_give_the_serial_history(serial_history):
    with PoolEvaluator(SPEC, workers=2) as pool:
        assert history(pool) == serial_history


def test_a_dask_cluster_gives_the_serial_history(serial_history, dask_client):
    assert history(client=dask_client) == serial_history


def test_a_dask_worker_gives_the_fitness_of_a_freshly_built_world(dask_client):
    batch = genomes(3, seed=4)
    assert DaskEvaluator(SPEC, dask_client).evaluate(batch).tolist() == [fresh_fitness(g) for g in batch]


def test_any_executor_fits_between_ask_and_tell(serial_history):
    with ThreadPoolExecutor(2) as threads:  # one world per thread: no gait runs in another's world
        assert history(ExecutorEvaluator(SPEC, threads)) == serial_history


def test_a_dying_pool_worker_fails_the_run_and_keeps_the_last_checkpoint(tmp_path):
    spec = WorldSpec("crash", options={"after": 7})  # the worker dies in generation 1 (6 + 4 evaluations)
    path = tmp_path / "run.ckpt.json"
    with PoolEvaluator(spec, workers=1) as pool, pytest.raises(WorkerDiedError) as failure:
        evolve(spec, SMALL, generations=3, seed=5, evaluator=pool, checkpoint=path, stream=None)
    message = str(failure.value)
    assert "generation 1 failed: a worker process died" in message and str(path) in message
    assert json.loads(path.read_text())["state"]["generation"] == 1


def test_a_dying_dask_worker_fails_the_run_with_a_clear_message():
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}), \
            LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster, \
            Client(cluster) as client:
        with pytest.raises(WorkerDiedError, match="generation 0 failed: a Dask worker died"):
            evolve(WorldSpec("crash"), SMALL, generations=1, seed=6, client=client, stream=None)


def test_the_2d_walker_plugs_into_the_same_engine():
    from quadlib.worlds.world2d import World2D
    spec = WorldSpec("2d", steps=STEPS)
    serial = evolve(spec, SMALL, generations=2, seed=7, stream=None)
    with PoolEvaluator(spec, workers=2) as pool:
        pooled = evolve(spec, SMALL, generations=2, seed=7, evaluator=pool, stream=None)
        assert without_timing(pooled.history) == without_timing(serial.history)
    assert spec.score(World2D().final_position(serial.best_genome, steps=STEPS)) == serial.best_fitness
