"""Reading evolved gaits: progress thresholds, best genomes by generation, descriptions, both worlds."""

import pytest

from quadlib.evolution import EvolutionResult, WorldSpec
from quadlib.course.experiments.evolved_gaits import (across_worlds, best_at, describe, first_generation_beating, format_rows,
                                   format_worlds, paper_gait_fitness)
from quadlib.gait import load_gait
from quadlib.worlds.world2d import World2D
from quadlib.worlds.world3d import World3D


def records(bests):
    return [{"generation": g, "best_fitness": b, "best_genome": [0.12] + [float(g)] * 25} for g, b in enumerate(bests)]


def test_first_generation_beating_is_strict():
    assert first_generation_beating(records([1.0, 2.0, 3.0]), 2.0) == 2


def test_first_generation_beating_is_none_when_never_beaten():
    assert first_generation_beating(records([1.0, None, 1.5]), 2.0) is None


def test_best_at_takes_the_genome_of_that_generation():
    result = EvolutionResult(history=records([1.0, 2.0, 3.0]), best_genome=[], best_fitness=3.0, config={})
    assert best_at(result, 1).force == 1.0 and best_at(result).force == 2.0


def test_best_at_refuses_a_generation_the_run_does_not_have():
    result = EvolutionResult(history=records([1.0]), best_genome=[], best_fitness=1.0, config={})
    with pytest.raises(IndexError, match="0 .. 0"):
        best_at(result, 3)


def test_paper_gait_fitness_scores_with_the_specs_fitness():
    x = World2D().final_position(load_gait("trot"), steps=600)[0]
    assert x < 0  # the Trot walks backwards: its two fitnesses differ
    assert paper_gait_fitness(WorldSpec("2d", steps=600, fitness="x_minus_abs_y")) == x
    assert paper_gait_fitness(WorldSpec("2d", steps=600, fitness="abs_x_minus_abs_y")) == -x


@pytest.fixture(scope="module")
def trot_row():
    with World3D() as world:
        return describe(world.rollout(load_gait("trot"), steps=1000))


def test_describe_says_the_trot_walks_backwards(trot_row):
    assert trot_row["walks"] == "backwards" and trot_row["x"] < 0


def test_describe_gives_the_three_fitnesses_and_a_name(trot_row):
    assert {"abs_x_minus_abs_y", "x_minus_abs_y", "euclidean", "name", "straightness"} <= set(trot_row)
    assert 0 < trot_row["straightness"] <= 1


def test_format_rows_has_one_line_per_row_and_a_header(trot_row):
    assert len(format_rows([trot_row, trot_row]).splitlines()) == 4


def test_across_worlds_runs_each_gait_in_2d_and_3d():
    rows = across_worlds({"boogie": "boogie"}, steps=400)
    assert rows[0]["fitness_2d"] == abs(rows[0]["x_2d"]) and len(format_worlds(rows).splitlines()) == 3
