"""The named methods: any method in any search space, the best ever kept, restarts when the best stalls."""

import numpy as np
import pytest

from quadlib.bounds import GeneBounds
from quadlib.errors import ConfigError
from quadlib.evolution import (CMAES, GAConfig, GeneticAlgorithm, Limits, RandomSearch, SerialEvaluator, WorldSpec, drive,
                               evolve)
from quadlib.evolution.methods import EVOLVE_METHODS, OPTIMIZERS, method_optimizer, method_settings, optimizer_for
from quadlib.evolution.run import plan_run
from quadlib.evolution.spaces import SPACES, InSpace, get_space

SPHERE = WorldSpec("sphere")
PAPER = GeneBounds.paper(frequency=0.12)


def run(method, seed=1, generations=6, **options):
    return evolve(SPHERE, method=method, seed=seed, generations=generations, stream=None, method_options=options)


@pytest.mark.parametrize("method", list(EVOLVE_METHODS))
@pytest.mark.parametrize("space", list(SPACES))
def test_every_method_in_every_space_asks_for_26_genes_in_the_paper_bounds(method, space):
    optimizer = method_optimizer(method, method_settings(method, space=space), PAPER, seed=2)
    genomes = optimizer.ask()
    assert genomes.shape[1] == 26 and all(PAPER.contains(g) for g in genomes)


@pytest.mark.parametrize("method", list(EVOLVE_METHODS))
def test_a_run_in_a_short_space_saves_its_best_as_26_genes_that_score_as_reported(method):
    result = evolve(SPHERE, method=method, space="template", seed=3, generations=4, stream=None)
    assert result.config["space"] == "template" and result.config["method_settings"]["space"] == "template"
    assert len(result.best_genome) == 26 and PAPER.contains(result.best_genome)
    assert SerialEvaluator(SPHERE).evaluate([result.best_genome])[0] == result.best_fitness


def test_a_short_space_searches_its_unit_cube_and_reports_genes_in_the_history():
    optimizer = method_optimizer("gaussian-ga", method_settings("gaussian-ga", space="mirror"), PAPER, seed=4)
    assert isinstance(optimizer, InSpace) and optimizer.inner.config.bounds == get_space("mirror").bounds()
    points = optimizer.inner.ask()
    assert np.array_equal(optimizer.ask(), get_space("mirror").to_genes(points))
    optimizer.tell(np.arange(len(points), dtype=float))
    assert optimizer.history[-1]["best_genome"] == get_space("mirror").to_genes(points[-1]).tolist()


def test_the_full_space_runs_the_method_on_the_paper_genes_as_before():
    optimizer = method_optimizer("paper-ga", method_settings("paper-ga"), PAPER, seed=5)
    assert isinstance(optimizer, GeneticAlgorithm)
    assert np.array_equal(optimizer.ask(), GeneticAlgorithm(GAConfig.paper(0.12), seed=5).ask())


def test_an_unknown_space_is_refused_naming_the_known_ones():
    with pytest.raises(ConfigError, match="spaces are full, mirror, template"):
        evolve(SPHERE, method="live", space="diagonal", generations=1, stream=None)


def test_a_short_space_needs_the_paper_bounds():
    wide = GeneBounds(PAPER.low, PAPER.high * 2)
    with pytest.raises(ConfigError, match="paper's bounds"):
        method_optimizer("live", method_settings("live", space="mirror"), wide, seed=1)


# -- the best ever evaluated, whatever the method (issue 18: elites=0 reported the last population's) --
def _history_best(result):
    return max(r["best_fitness"] for r in result.history if r["best_fitness"] is not None)


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_the_papers_ga_without_elites_reports_the_best_it_ever_evaluated(seed):
    result = evolve(SPHERE, GAConfig.paper(0.12, elites=0), generations=12, seed=seed, stream=None)
    assert result.best_fitness == _history_best(result)
    row = max(result.history, key=lambda r: r["best_fitness"])
    assert result.best_genome == row["best_genome"]


def test_without_elites_the_last_generation_can_be_worse_than_the_best_found():  # what made the bug visible
    lost = [evolve(SPHERE, GAConfig.paper(0.12, elites=0), generations=12, seed=s, stream=None) for s in (1, 2, 3, 4)]
    assert any(r.history[-1]["best_fitness"] < _history_best(r) for r in lost)


@pytest.mark.parametrize("method", list(EVOLVE_METHODS))
def test_every_method_reports_the_best_it_ever_evaluated(method):
    options = {"elites": 0} if "elites" in EVOLVE_METHODS[method].settings else {}
    result = run(method, seed=2, generations=10, **options)
    assert result.best_fitness == _history_best(result)


# -- restarts --------------------------------------------------------------------------------------------
def _stalling_ga(restart_after, restart_keep=None):
    ga = GeneticAlgorithm(GAConfig.paper(0.12, population=8, elites=2, pairs=2), seed=1, restart_after=restart_after,
                          restart_keep=restart_keep)
    for _ in range(4):  # the same fitness every generation: the best never improves after the first
        ga.ask()
        ga.tell(np.zeros(len(ga.ask())))
    return ga


def test_a_ga_that_stalls_restarts_with_its_elites_and_fresh_immigrants():
    ga = _stalling_ga(restart_after=2)
    assert [bool(r.get("restart")) for r in ga.history] == [False, False, False, True]


def test_after_a_restart_the_stall_is_counted_again():
    ga = _stalling_ga(restart_after=1)
    assert [bool(r.get("restart")) for r in ga.history] == [False, False, True, False]


def test_a_restart_generation_keeps_the_elites_and_draws_everyone_else_at_random():
    ga = _stalling_ga(restart_after=3)
    elites = ga.population[:2].copy()
    state = ga.rng.bit_generator.state
    asked = ga.ask()
    ga.rng.bit_generator.state = state
    assert np.array_equal(asked, PAPER.sample(ga.rng, 6))  # 8 - 2 elites, all random, no children
    assert ga.population[:2].tolist() == elites.tolist()


def test_a_fresh_restart_draws_the_whole_population_at_random_as_the_first_generation():
    ga = _stalling_ga(restart_after=3, restart_keep=0)
    state = ga.rng.bit_generator.state
    asked = ga.ask()
    ga.rng.bit_generator.state = state
    assert ga.restarting and np.array_equal(asked, PAPER.sample(ga.rng, 8))


def test_after_a_fresh_restart_the_stall_is_judged_by_the_new_populations_own_best():
    ga = GeneticAlgorithm(GAConfig.paper(0.12, population=8, elites=2, pairs=2), seed=1, restart_after=2,
                          restart_keep=0)
    for fitness in (5.0, 5.0, 5.0, 1.0, 2.0):  # generation 3 is the restart; generation 4 beats it, not 5.0
        ga.ask()
        ga.tell(np.full(len(ga.ask()), fitness))
    assert [bool(r.get("restart")) for r in ga.history] == [False, False, False, True, False]
    assert ga.stalled_for() == 0 and ga.best[1] == 5.0


def test_a_restarts_batch_reaches_the_evaluator_unscreened():
    class Recording(SerialEvaluator):
        restarts = 0

        def restart(self):
            self.restarts += 1

    evaluator = Recording(SPHERE)
    ga = GeneticAlgorithm(GAConfig.paper(0.12, population=8, elites=2, pairs=2), seed=1, restart_after=1,
                          restart_keep=0)
    drive(ga, evaluator, Limits(generations=6), stream=None)
    assert evaluator.restarts == sum(bool(r.get("restart")) for r in ga.history) > 0


def test_restart_keep_must_leave_room_for_new_genomes():
    with pytest.raises(ValueError, match="restart_keep must be a whole number from 0 to 29"):
        GeneticAlgorithm(GAConfig(), restart_after=5, restart_keep=30)


def test_without_restarts_the_ga_never_restarts():
    assert not any(r.get("restart") for r in _stalling_ga(restart_after=None).history)


def test_restart_after_must_be_a_whole_number_of_generations():
    with pytest.raises(ValueError, match="restart_after"):
        GeneticAlgorithm(GAConfig(), restart_after=0)


def test_a_method_with_restarts_runs_and_records_them():
    result = run("live", seed=1, generations=12, restart_after=1, population=8, pairs=2)
    assert result.config["method_settings"]["restart_after"] == 1
    assert any(r.get("restart") for r in result.history)


# -- one registry ------------------------------------------------------------------------------------------
def test_every_method_names_a_builder_and_a_space():
    assert all(m.settings["optimizer"] in OPTIMIZERS and m.settings["space"] in SPACES for m in EVOLVE_METHODS.values())


@pytest.mark.parametrize("short, expected", [
    ("ga", lambda cfg: GeneticAlgorithm(cfg, seed=3)),
    ("cma-es", lambda cfg: CMAES(cfg.bounds, seed=3)),
    ("random", lambda cfg: RandomSearch(cfg.bounds, seed=3, batch=cfg.population)),
])
def test_the_short_names_build_what_they_built_before_the_registry(short, expected):
    config = GAConfig.paper(0.12, population=12)
    assert np.array_equal(optimizer_for(short, config, 3).ask(), expected(config).ask())


def test_planning_a_run_checks_its_arguments_before_anything_is_simulated():
    with pytest.raises(ConfigError, match="keeps no checkpoints"):
        plan_run(SPHERE, None, 2, 1, checkpoint="x.json", method="live")
    planned = plan_run(SPHERE, None, None, 1, method="live", space="mirror", episodes=50)
    assert planned.generations is None and planned.limits.episodes == 50
    assert planned.method.settings["space"] == "mirror" and planned.method.screened


def test_live_is_live_v2_with_fresh_restarts_and_live_v2_is_live_v1_in_the_mirror_space():
    live, v2, v1 = (EVOLVE_METHODS[m].settings for m in ("live", "live-v2", "live-v1"))
    assert (live["restart_after"], live["restart_keep"]) == (10, 0) and v2["restart_after"] is None
    assert {k: v for k, v in live.items() if not k.startswith("restart")} == \
        {k: v for k, v in v2.items() if not k.startswith("restart")}
    assert v2["space"] == "mirror" and v1["space"] == "full"
    assert {k: v for k, v in v2.items() if k != "space"} == {k: v for k, v in v1.items() if k != "space"}
