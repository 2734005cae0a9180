"""Notebook 03's slider callback: the mutation rate and the elites of the paper's GA on the sphere world."""

from matplotlib.figure import Figure

from quadlib.course.experiments.ga_settings import GENERATIONS, SEEDS, draw_settings, sphere_runs
from quadlib.evolution import GAConfig, evolve, WorldSpec


def test_with_elites_the_best_never_falls_and_without_them_it_does():
    assert sphere_runs(0.01, 2)["drops"] == 0
    assert sphere_runs(0.01, 0)["drops"] > 0


def test_a_run_is_the_engines_run_with_those_settings():
    runs = sphere_runs(0.3, 3, seeds=(5,), generations=4)
    engine = evolve(WorldSpec("sphere"), GAConfig.paper(frequency=0.12, mutation_rate=0.3, elites=3), generations=4,
                    seed=5, stream=None)
    assert runs["best"][0].tolist() == [r["best_fitness"] for r in engine.history]


def test_the_runs_have_one_row_per_seed_and_one_column_per_generation():
    runs = sphere_runs(0.01, 2)
    assert runs["best"].shape == runs["mean"].shape == (len(SEEDS), GENERATIONS)


def test_the_figure_shows_these_settings_beside_the_papers_and_names_the_immigrants():
    fig = draw_settings(mutation_rate=0.2, elites=4)
    ax = fig.axes[0]
    assert isinstance(fig, Figure) and len(ax.lines) == 4
    assert "mutation rate 0.2, 4 elites, 8 immigrants" in ax.get_title()
