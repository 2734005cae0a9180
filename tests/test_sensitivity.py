"""quadlib.course.experiments.sensitivity: seeded perturbations of body and ground, and the reproducible sweep."""

import numpy as np
import pytest

from quadlib.gait import GaitError
from quadlib.body.morphology import PAPER_BODY
from quadlib.course.experiments.sensitivity import (PERTURBATIONS, draw_factors, draw_perturbation, load_results,
                                                   run_gait, run_perturbed, summarise, sweep)
from quadlib.worlds.episode import PLANE_FRICTION
from quadlib.worlds.perturbation import Perturbation
from quadlib.worlds.world3d import World3D


def test_a_perturbation_changes_only_its_own_fields_and_within_its_scale():
    perturbation = draw_perturbation("mass", 0.01, np.random.default_rng(0))
    body, physics = perturbation.apply()
    for name in ("torso_mass", "prox_mass", "dist_mass"):
        assert getattr(body, name) / getattr(PAPER_BODY, name) == pytest.approx(1, abs=0.01)
        assert getattr(body, name) != getattr(PAPER_BODY, name)
    assert body.prox_length == PAPER_BODY.prox_length and physics.ground_friction == PLANE_FRICTION


def test_a_friction_perturbation_scales_pybullets_default_ground_friction():
    _, physics = Perturbation.from_factors({"ground_friction": 1.1}).apply()
    assert physics.ground_friction == 1.1 * PLANE_FRICTION


def test_the_default_friction_set_explicitly_gives_the_same_bits_as_leaving_it_unset():
    body, physics = Perturbation.from_factors({"ground_friction": 1.0}).apply()
    with World3D() as world:
        unset = world.final_position("trot", steps=800)
    with World3D(body, physics=physics) as world:
        explicit = world.final_position("trot", steps=800)
    assert unset.tobytes() == explicit.tobytes()


def test_the_same_seed_draws_the_same_perturbation():
    a = draw_perturbation("geometry", 0.05, np.random.default_rng(7))
    b = draw_perturbation("geometry", 0.05, np.random.default_rng(7))
    assert a == b and set(dict(a.factors)) == set(PERTURBATIONS["geometry"])


def test_a_perturbed_run_records_its_kind_scale_and_factors():
    factors = draw_factors("friction", 0.01, np.random.default_rng(1))
    record = run_perturbed("boogie", "friction", 0.01, factors, classify=False)
    assert (record["kind"], record["scale"], record["factors"]) == ("friction", 0.01, factors)


def test_an_unknown_kind_and_a_bad_scale_are_named():
    with pytest.raises(GaitError, match="unknown perturbation kind 'colour'"):
        draw_perturbation("colour", 0.01, np.random.default_rng(0))
    with pytest.raises(GaitError, match="scale"):
        draw_perturbation("mass", 1.5, np.random.default_rng(0))


def test_a_run_reports_distance_fitness_and_name():
    record = run_gait("boogie")
    assert record["distance"] == pytest.approx(np.hypot(record["x"], record["y"]))
    assert record["abs_x_minus_abs_y"] == pytest.approx(abs(record["x"]) - abs(record["y"]))
    assert record["name"] == "pronk"


@pytest.fixture(scope="module")
def tiny_sweep():
    return sweep(["boogie"], n=2, kinds=["mass"], scales=[0.01], seed=3)


def test_a_sweep_records_every_run_and_both_references(tiny_sweep):
    assert len(tiny_sweep["runs"]) == 2
    assert set(tiny_sweep["reference"]["boogie"]) == {"quadlib"}


def test_a_sweep_is_the_same_in_parallel(tiny_sweep):
    parallel = sweep(["boogie"], n=2, kinds=["mass"], scales=[0.01], seed=3, workers=2)
    assert parallel["runs"] == tiny_sweep["runs"]


def test_the_summary_has_one_row_per_gait_kind_and_scale(tiny_sweep):
    (row,) = summarise(tiny_sweep)
    assert (row["gait"], row["kind"], row["scale"], row["n"]) == ("boogie", "mass", 0.01, 2)
    assert row["same_name"] == 1.0


def test_the_committed_sweep_says_which_command_made_it():
    results = load_results()
    assert results["command"].startswith("quadlib sensitivity ")
    assert len(results["runs"]) == (len(results["settings"]["gaits"]) * len(results["settings"]["kinds"])
                                    * len(results["settings"]["scales"]) * results["settings"]["n"])
