"""Search spaces: each maps the unit cube to 26 genes inside the paper's bounds, as its docstring says."""

import numpy as np
import pytest

from quadlib.bounds import GeneBounds
from quadlib.errors import ConfigError
from quadlib.evolution import GAConfig, GeneticAlgorithm
from quadlib.evolution.cmaes import CMAES
from quadlib.evolution.spaces import SPACES, get_space
from quadlib.gait import gene_index

LEGS = ("LH", "LF", "RH", "RF")


def gene(genes, name):
    return genes[..., gene_index(name)]


def test_the_registry_holds_full_mirror_and_template_with_their_sizes():
    assert {name: space.dim for name, space in SPACES.items()} == {"full": 25, "mirror": 14, "template": 10}


def test_an_unknown_space_is_an_error_listing_the_known_ones():
    with pytest.raises(ConfigError, match="unknown search space 'mirrored'; spaces are full, mirror, template"):
        get_space("mirrored")


def test_get_space_returns_the_registered_space_by_its_name():
    assert all(get_space(name) is space and space.name == name for name, space in SPACES.items())


@pytest.mark.parametrize("name", list(SPACES))
@pytest.mark.parametrize("frequency", [0.12, 0.3])
def test_random_genes_lie_in_the_paper_bounds_with_the_frequency_given(name, frequency):
    genes = get_space(name).random_genes(np.random.default_rng(5), 200, frequency=frequency)
    bounds = GeneBounds.paper(frequency=frequency)
    assert genes.shape == (200, 26)
    assert all(bounds.contains(g) for g in genes)


@pytest.mark.parametrize("name", list(SPACES))
@pytest.mark.parametrize("corner", [0.0, 1.0])
def test_the_corners_of_the_cube_map_inside_the_bounds(name, corner):
    space = get_space(name)
    assert GeneBounds.paper(frequency=0.12).contains(space.to_genes(np.full(space.dim, corner)))


@pytest.mark.parametrize("name", list(SPACES))
def test_one_point_gives_26_genes_and_a_batch_gives_one_row_each(name):
    space = get_space(name)
    points = np.random.default_rng(1).random((4, space.dim))
    batch = space.to_genes(points)
    assert space.to_genes(points[2]).shape == (26,) and batch.shape == (4, 26)
    assert np.array_equal(batch[2], space.to_genes(points[2]))


@pytest.mark.parametrize("name", [n for n in SPACES if n != "full"])  # full draws as the paper's driver (below)
def test_random_genes_of_a_short_space_are_its_map_of_uniform_points(name):
    space = get_space(name)
    expected = space.to_genes(np.random.default_rng(9).random((6, space.dim)), 0.2)
    assert np.array_equal(space.random_genes(np.random.default_rng(9), 6, frequency=0.2), expected)


def test_full_maps_each_number_to_its_free_gene_as_cmaes_does():
    u = np.random.default_rng(2).random((5, 25))
    cma = CMAES(GeneBounds.paper(frequency=0.12), seed=1)
    assert np.array_equal(get_space("full").to_genes(u, 0.12), cma.to_genomes(u))


def test_full_random_genes_are_the_paper_ga_first_generation_bit_for_bit():
    first = GeneticAlgorithm(GAConfig.paper(0.12), seed=3).ask()
    assert np.array_equal(get_space("full").random_genes(np.random.default_rng(3), 30), first)


def test_full_random_genes_leave_the_generator_where_the_paper_sampling_does():
    a, b = np.random.default_rng(4), np.random.default_rng(4)
    get_space("full").random_genes(a, 7)
    GeneBounds.paper(frequency=0.12).sample(b, 7)
    assert a.random() == b.random()


def test_mirror_left_legs_are_scaled_numbers_and_force_is_five_times_the_first():
    u = np.random.default_rng(6).random(14)
    genes = get_space("mirror").to_genes(u)
    assert gene(genes, "force") == 5 * u[0]
    for k, joint in enumerate(("LH-prox", "LH-dist", "LF-prox", "LF-dist")):
        assert [gene(genes, f"{joint}.{f}") for f in ("max_angle", "offset", "phase")] == \
            [25 * u[1 + 3 * k], 25 * u[2 + 3 * k], 360 * u[3 + 3 * k]]


def test_mirror_right_legs_copy_their_twin_and_shift_its_phase_modulo_360():
    u = np.random.default_rng(7).random(14)
    u[13] = 0.9  # a shift of 324 deg: most sums wrap
    genes = get_space("mirror").to_genes(u)
    for left, right in (("LH", "RH"), ("LF", "RF")):
        for segment in ("prox", "dist"):
            a, b = f"{left}-{segment}", f"{right}-{segment}"
            assert gene(genes, f"{b}.max_angle") == gene(genes, f"{a}.max_angle")
            assert gene(genes, f"{b}.offset") == gene(genes, f"{a}.offset")
            assert gene(genes, f"{b}.phase") == (gene(genes, f"{a}.phase") + 324.0) % 360.0


def test_template_legs_share_one_proximal_and_one_distal_amplitude_and_offset():
    u = np.random.default_rng(8).random(10)
    genes = get_space("template").to_genes(u)
    assert gene(genes, "force") == 5 * u[0]
    for leg in LEGS:
        assert [gene(genes, f"{leg}-prox.max_angle"), gene(genes, f"{leg}-prox.offset"),
                gene(genes, f"{leg}-dist.max_angle"), gene(genes, f"{leg}-dist.offset")] == list(25 * u[1:5])


def test_template_phase_per_leg_and_the_distal_lags_its_proximal_by_one_shared_lag():
    u = np.random.default_rng(10).random(10)
    genes = get_space("template").to_genes(u)
    for k, leg in enumerate(LEGS):
        assert gene(genes, f"{leg}-prox.phase") == 360 * u[5 + k]
        assert gene(genes, f"{leg}-dist.phase") == (360 * u[5 + k] + 360 * u[9]) % 360.0


@pytest.mark.parametrize("bad", [1.5, -0.1, np.nan])
def test_a_number_outside_the_unit_cube_is_an_error_naming_it(bad):
    u = np.full((3, 14), 0.5)
    u[1, 4] = bad
    with pytest.raises(ConfigError, match="number 4 of point 1"):
        get_space("mirror").to_genes(u)


def test_a_point_of_the_wrong_size_is_an_error_naming_the_size():
    with pytest.raises(ConfigError, match="space 'template' maps vectors of 10 numbers"):
        get_space("template").to_genes(np.full(14, 0.5))


@pytest.mark.parametrize("name", list(SPACES))
def test_the_unit_bounds_have_one_named_number_per_dimension(name):
    space = get_space(name)
    bounds = space.bounds()
    assert len(bounds) == space.dim and bounds.names == space.names
    assert np.all(bounds.low == 0) and np.all(bounds.high == 1)
