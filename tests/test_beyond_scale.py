"""The perturbation-scale slider of notebook 07: ranges scaled about the paper's world, the same draws at every scale."""

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from quadlib.course.experiments.beyond.robust import PERTURBATION_RANGES, draw_perturbations
from quadlib.course.experiments.beyond.scale import ScaleExplorer, scaled_ranges
from quadlib.errors import ConfigError
from quadlib.worlds.perturbation import NOMINAL


def test_scale_one_is_the_robust_experiments_ranges():
    assert scaled_ranges(1.0) == pytest.approx(PERTURBATION_RANGES)


def test_scale_zero_draws_only_the_papers_world():
    for p in ScaleExplorer(worlds=3).perturbations(0.0):
        assert p.ground_friction == NOMINAL.ground_friction
        assert all(p.factor(name) == 1.0 for name in ("torso_mass", "prox_mass", "dist_mass"))


def test_scale_two_doubles_each_range_about_the_papers_value_and_clips_friction_at_zero():
    ranges = scaled_ranges(2.0)
    assert ranges["torso_mass"] == pytest.approx((0.4, 1.6))
    assert ranges["ground_friction"] == pytest.approx((0.0, 1.0))


def test_every_scale_moves_the_same_draws():
    explorer = ScaleExplorer(worlds=2, seed=5)
    assert explorer.perturbations(1.0) == draw_perturbations(np.random.default_rng(5), 2)
    half = explorer.perturbations(0.5)
    assert half[0].ground_friction - 0.5 == pytest.approx((explorer.perturbations(1.0)[0].ground_friction - 0.5) / 2)


@pytest.mark.parametrize("scale", [-0.1, float("nan")])
def test_a_negative_or_nan_scale_is_refused(scale):
    with pytest.raises(ConfigError, match="perturbation scale"):
        scaled_ranges(scale)


def test_a_draw_is_a_figure_with_one_path_per_world_and_the_papers():
    fig = ScaleExplorer(worlds=2, steps=300)(0.5)
    assert len(fig.axes[0].get_lines()) == 2 + 2  # the paper's world, two worlds, the start marker
