"""Progress: one line per generation, and a callback a notebook can plot from."""

import io

import pytest

from quadlib.evolution import WorldSpec, evolve
from quadlib.evolution.progress import format_line

SPHERE = WorldSpec("sphere")


def test_one_line_per_generation_with_best_mean_speed_and_eta():
    stream = io.StringIO()
    result = evolve(SPHERE, generations=3, seed=1, stream=stream)
    lines = stream.getvalue().splitlines()
    assert len(lines) == 3
    for line, record in zip(lines, result.history):
        assert line.startswith(f"gen {record['generation']} ({record['generation'] + 1}/3)")
        assert f"best {record['best_fitness']:8.4g}" in line and "evals/s" in line and "ETA" in line


def test_the_callback_gets_every_generations_record():
    seen = []
    result = evolve(SPHERE, generations=4, seed=2, stream=None, callback=lambda record, ga: seen.append(record))
    assert [r["generation"] for r in seen] == [0, 1, 2, 3]
    assert [r["best_fitness"] for r in seen] == result.best_curve
    assert all({"evals_per_s", "eta_s", "elapsed_s"} <= set(r) for r in seen)
    assert seen[-1]["eta_s"] == 0


def test_a_line_with_no_finite_fitness_says_so():
    record = {"generation": 0, "best_fitness": None, "mean_fitness": None, "evaluations": 30, "nonfinite": 30,
              "evals_per_s": 10.0, "eta_s": 5}
    line = format_line(record, 2)
    assert "n/a" in line and "30 non-finite" in line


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
