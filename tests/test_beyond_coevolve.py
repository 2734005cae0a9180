"""Co-evolution genomes: body genes decode to a Morphology; one cached world per body."""

import numpy as np
import pytest

from quadlib.evolution import make_evaluator
from quadlib.worlds import cache
from quadlib.course.experiments.beyond.coevolve import (BODY_GENE_NAMES, COEVOLUTION_GENE_NAMES, CoevolutionTask, coevolution_bounds,
                                     decode, decode_body, encode, encode_body)
from quadlib.evolution import GAConfig, GeneticAlgorithm
from quadlib.gait import GaitError, load_gait
from quadlib.body.morphology import CONVENTIONAL_BODY, PAPER_BODY
from quadlib.worlds.world3d import World3D

STEPS = 400


def test_a_genome_has_the_26_gait_genes_then_5_named_body_genes():
    assert len(COEVOLUTION_GENE_NAMES) == 31
    assert COEVOLUTION_GENE_NAMES[26:] == BODY_GENE_NAMES
    assert BODY_GENE_NAMES[0] == "body.prox_length"


def test_the_trot_on_the_paper_body_decodes_back_to_both():
    gait, body = decode(encode("trot", PAPER_BODY))
    assert gait == load_gait("trot")
    assert body == PAPER_BODY


def test_body_genes_set_lengths_and_masses_in_metres_and_kg():
    body = decode_body([0.08, 0.03, 0.25, 0.15, 0.0])
    assert (body.prox_length, body.dist_length, body.prox_mass, body.dist_mass) == (0.08, 0.03, 0.25, 0.15)
    assert body.torso_length == PAPER_BODY.torso_length


def test_hip_gene_below_half_is_the_paper_hip_and_from_half_conventional():
    assert decode_body([0.05, 0.02, 0.2, 0.2, 0.49]).hip_mode == "paper"
    assert decode_body([0.05, 0.02, 0.2, 0.2, 0.5]).hip_mode == "conventional"


def test_encode_body_inverts_decode_body():
    assert decode_body(encode_body(CONVENTIONAL_BODY)) == CONVENTIONAL_BODY


def test_a_genome_of_the_wrong_length_is_refused_with_the_layout():
    with pytest.raises(GaitError, match="26 gait genes and 5 body genes"):
        decode(np.zeros(30))


def test_a_zero_leg_length_is_refused_by_name():
    with pytest.raises(GaitError, match="prox_length"):
        decode_body([0.0, 0.02, 0.2, 0.2, 0.0])


def test_bounds_fix_the_frequency_and_contain_the_paper_body():
    bounds = coevolution_bounds(0.12)
    assert bounds.names == COEVOLUTION_GENE_NAMES
    assert bounds.fixed[0] and bounds.low[0] == 0.12
    assert bounds.contains(encode("trot", PAPER_BODY))


def test_task_scores_a_genome_as_its_gait_on_its_body():
    genome = encode("trot", CONVENTIONAL_BODY)
    fitness, _ = CoevolutionTask(steps=STEPS)(genome)
    with World3D(CONVENTIONAL_BODY) as world:
        x, y, _ = world.final_position("trot", steps=STEPS)
    assert fitness == abs(x) - abs(y)


def test_a_cached_world_gives_the_same_bits_as_a_fresh_one():
    cache.clear_worlds()
    task = CoevolutionTask(steps=STEPS)
    first, built_first = task(encode("pacing", CONVENTIONAL_BODY))
    task(encode("trot", CONVENTIONAL_BODY))
    again, built_again = task(encode("pacing", CONVENTIONAL_BODY))
    assert (built_first, built_again) == (1, 0)
    assert first == again


def test_the_cache_closes_the_least_recently_used_world_beyond_its_size():
    cache.clear_worlds()
    task = CoevolutionTask(steps=STEPS, max_worlds=1)
    built = [task(encode("boogie", body))[1] for body in (PAPER_BODY, CONVENTIONAL_BODY, PAPER_BODY)]
    assert built == [1, 1, 1]
    assert cache.cached_count() == 1


def test_the_engine_ga_evolves_31_gene_genomes_inside_their_bounds():
    bounds = coevolution_bounds()
    ga = GeneticAlgorithm(GAConfig(population=4, elites=1, pairs=1, bounds=bounds), seed=3)
    with make_evaluator(CoevolutionTask(steps=300)) as evaluator:
        for _ in range(2):
            genomes = ga.ask()
            assert genomes.shape[1] == 31 and all(bounds.contains(g) for g in genomes)
            ga.tell(evaluator.evaluate(genomes))
        assert evaluator.evaluations == 7 and 1 <= evaluator.worlds_built <= 7
