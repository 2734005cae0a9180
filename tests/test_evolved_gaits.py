"""Reading evolved gaits: progress thresholds, best genomes by generation, descriptions, both worlds."""

import math

import pytest

from quadlib.analysis import PATTERNS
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


def test_describe_gives_the_three_fitnesses_of_its_final_position(trot_row):
    x, y = trot_row["x"], trot_row["y"]
    assert trot_row["abs_x_minus_abs_y"] == pytest.approx(abs(x) - abs(y))
    assert trot_row["x_minus_abs_y"] == pytest.approx(x - abs(y))
    assert trot_row["euclidean"] == pytest.approx(math.hypot(x, y))


def test_describe_names_the_gait_and_measures_how_straight_it_went(trot_row):
    assert trot_row["name"] in set(PATTERNS) | {"none"}
    assert 0 < trot_row["straightness"] <= 1


def test_format_rows_has_a_header_and_one_line_per_row_with_its_numbers(trot_row):
    header, rule, *rows = format_rows([trot_row, trot_row]).splitlines()
    assert header.startswith("gait") and "|x|-|y|" in header and set(rule) == {"-"}
    assert len(rows) == 2
    assert rows[0].split()[:4] == [trot_row["gait"], f"{trot_row['x']:.2f}", f"{trot_row['y']:.2f}",
                                   f"{trot_row['abs_x_minus_abs_y']:.2f}"]
    assert rows[0].endswith(trot_row["name"] if trot_row["name"] != "none" else f"(nearest {trot_row['nearest']})")


def test_across_worlds_runs_each_gait_in_2d_and_3d():
    (row,) = across_worlds({"boogie": "boogie"}, steps=400)
    assert row["x_2d"] == World2D().final_position(load_gait("boogie"), steps=400)[0]
    with World3D() as world:
        x3, y3, _ = world.final_position(load_gait("boogie"), steps=400)
    assert (row["x_3d"], row["y_3d"]) == (x3, y3)
    assert row["fitness_2d"] == abs(row["x_2d"]) and row["fitness_3d"] == abs(x3) - abs(y3)


def test_format_worlds_has_a_header_and_one_line_per_gait_with_its_numbers():
    row = {"gait": "boogie", "x_2d": 1.234, "x_3d": -0.5, "y_3d": 0.25, "fitness_2d": 1.234, "fitness_3d": 0.25}
    header, rule, line = format_worlds([row]).splitlines()
    assert header.split()[:3] == ["gait", "2D", "x"] and set(rule) == {"-"}
    assert line.split() == ["boogie", "1.23", "-0.50", "0.25", "1.23", "0.25"]
