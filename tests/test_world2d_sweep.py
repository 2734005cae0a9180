"""quadlib.course.experiments.sweep2d: a gait's distance over a force x frequency grid in the 2D world, saved and shipped for notebook 02."""

import numpy as np
import pytest

from quadlib.errors import ConfigError

from quadlib import load_gait
from quadlib.course.experiments.sweep2d import Sweep, load_sweep, plot_sweep, sweep_force_frequency
from quadlib.worlds.world2d import World2D

STEPS = 400


@pytest.fixture(scope="module")
def small():
    return sweep_force_frequency("trot", [1.0, 3.0], [0.06, 0.12, 0.18], steps=STEPS)


def test_each_cell_is_one_run_with_force_and_frequency_replaced(small):
    gait = load_gait("trot").with_gene("force", 3.0).with_gene("frequency", 0.18)
    assert small.x.shape == (3, 2)
    assert small.x[2, 1] == World2D().final_position(gait, steps=STEPS)[0]


def test_the_best_cell_is_the_farthest(small):
    best = small.best()
    assert best["distance"] == np.abs(small.x).max()
    assert abs(World2D().final_position(load_gait("trot").with_gene("force", best["force"])
                                        .with_gene("frequency", best["frequency"]), steps=STEPS)[0]) == best["distance"]


def test_two_workers_give_the_same_map(small):
    assert np.array_equal(sweep_force_frequency("trot", [1.0, 3.0], [0.06, 0.12, 0.18], steps=STEPS, workers=2).x,
                          small.x)


def test_the_median_over_forces_gives_one_distance_per_frequency_from_the_strong_forces_only():
    sweep = Sweep(gait=load_gait("trot"), forces=np.array([1.0, 2.0, 3.0, 4.0]), frequencies=np.array([0.1, 0.2]),
                  x=np.array([[-9.0, -1.0, -2.0, -6.0], [5.0, 0.0, 1.0, 2.0]]))
    assert sweep.median_over_forces(min_force=2.0).tolist() == [2.0, 1.0]


def test_the_median_over_forces_names_a_min_force_above_the_grid(small):
    with pytest.raises(ConfigError, match="min_force=99 N\\*m is above every force"):
        small.median_over_forces(min_force=99)


def test_a_sweep_survives_a_round_trip_through_json(small, tmp_path):
    again = load_sweep(small.save(tmp_path / "s.json"))
    assert np.array_equal(again.x, small.x) and again.gait == small.gait and again.steps == STEPS


def test_the_shipped_sweep_says_how_it_was_made():
    shipped = load_sweep("nb02_sweep_trot")
    assert shipped.command.startswith("quadlib sweep2d ")
    assert shipped.x.shape == (len(shipped.frequencies), len(shipped.forces))
    assert shipped.gait == load_gait("trot")


def test_the_shipped_sweep_matches_a_fresh_run():
    shipped = load_sweep("nb02_sweep_trot")
    i, j = 5, 7
    gait = shipped.gait.with_gene("force", shipped.forces[j]).with_gene("frequency", shipped.frequencies[i])
    assert World2D().final_position(gait, steps=shipped.steps)[0] == shipped.x[i, j]


def test_the_heat_map_marks_the_published_gait(small):
    from matplotlib.figure import Figure
    ax = plot_sweep(small, ax=Figure().add_subplot())
    assert ax.get_legend().get_texts()[0].get_text() == "trot as published"


@pytest.mark.parametrize("kwargs, message", [
    (dict(forces=[], frequencies=[0.1]), "forces must be a non-empty list"),
    (dict(forces=[-1.0], frequencies=[0.1]), "forces must be >= 0"),
    (dict(forces=[1.0], frequencies=[float("nan")]), "frequencies must be a non-empty list of finite numbers"),
])
def test_bad_grids_are_named(kwargs, message):
    with pytest.raises(ConfigError, match=message):
        sweep_force_frequency("trot", steps=STEPS, **kwargs)

