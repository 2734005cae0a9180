"""Progress: one line per generation, and a callback a notebook can plot from."""

import io

import pytest

from quadlib.bounds import GeneBounds
from quadlib.evolution import CMAES, Limits, RandomSearch, SerialEvaluator, WorldSpec, drive, evolve
from quadlib.evolution.progress import format_line

SPHERE = WorldSpec("sphere")


def test_one_line_per_generation_with_best_mean_speed_and_eta():
    stream = io.StringIO()
    result = evolve(SPHERE, generations=3, seed=1, stream=stream)
    lines = stream.getvalue().splitlines()
    assert len(lines) == len(result.history) == 3
    for line, record in zip(lines, result.history):
        assert line.startswith(f"gen {record['generation']} ({record['generation'] + 1}/3)")
        assert f"best {record['best_fitness']:8.4g}" in line and "evals/s" in line and "ETA" in line


def test_the_callback_gets_every_generations_record():
    seen = []
    result = evolve(SPHERE, generations=4, seed=2, stream=None, callback=lambda record, ga: seen.append(record))
    assert [r["generation"] for r in seen] == [0, 1, 2, 3]
    assert [r["best_fitness"] for r in seen] == result.best_curve
    assert all({"evals_per_s", "eta_s", "elapsed_s", "run_best_fitness"} <= set(r) for r in seen)
    assert seen[-1]["eta_s"] == 0


def test_a_line_with_no_finite_fitness_says_so():
    record = {"generation": 0, "best_fitness": None, "mean_fitness": None, "evaluations": 30, "nonfinite": 30,
              "evals_per_s": 10.0, "eta_s": 5}
    line = format_line(record, 2)
    assert "n/a" in line and "30 non-finite" in line


def test_every_optimiser_prints_the_same_line():
    bounds = GeneBounds.paper()
    for optimizer in (RandomSearch(bounds, seed=1), CMAES(bounds, seed=1)):
        stream = io.StringIO()
        drive(optimizer, SerialEvaluator(SPHERE), Limits(generations=2), stream=stream)
        first = stream.getvalue().splitlines()[0]
        assert first.startswith("gen 0 (1/2)  best") and "evals/s" in first and "ETA" in first


def test_a_budgeted_line_shows_the_evaluations_out_of_the_budget():
    record = {"generation": 2, "best_fitness": 1.0, "mean_fitness": 0.5, "evaluations": 86, "evals_per_s": 3.0}
    assert "86/450 evals" in format_line(record, evaluations=450, label="ga seed 1")
    assert format_line(record, evaluations=450, label="ga seed 1").startswith("ga seed 1  gen 2  best")


def test_a_stream_of_none_is_silent(capsys):
    evolve(SPHERE, generations=1, seed=3, stream=None)
    assert capsys.readouterr().out == ""


def test_a_seed_that_cannot_be_saved_is_refused():
    with pytest.raises(ValueError, match="seed must be a whole number"):
        evolve(SPHERE, generations=1, seed=1.5, stream=None)


def test_an_evaluator_for_another_world_than_the_runs_is_refused():
    from quadlib.evolution import SerialEvaluator
    with pytest.raises(ValueError, match="give one spec"):
        evolve(SPHERE, generations=1, evaluator=SerialEvaluator(WorldSpec("3d")), stream=None)
