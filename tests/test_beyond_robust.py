"""Perturbed worlds: drawn from a seed, inside their ranges; robust fitness is a deterministic mean."""

import numpy as np
import pytest

from quadlib.course.experiments.beyond.robust import (NOMINAL, PERTURBATION_RANGES, Perturbation, RobustTask, draw_perturbations,
                                   final_positions)
from quadlib.gait import load_gait
from quadlib.worlds.world3d import World3D

STEPS = 400


def test_the_same_seed_draws_the_same_perturbations():
    assert draw_perturbations(np.random.default_rng(7), 5) == draw_perturbations(np.random.default_rng(7), 5)


def test_other_seeds_draw_other_perturbations():
    assert draw_perturbations(np.random.default_rng(7), 3) != draw_perturbations(np.random.default_rng(8), 3)


def test_every_perturbation_lies_in_its_range():
    perts = draw_perturbations(np.random.default_rng(0), 50)
    assert len(perts) == 50
    for pert in perts:
        for name, (low, high) in PERTURBATION_RANGES.items():
            value = pert.ground_friction if name == "ground_friction" else pert.factor(name)
            assert low <= value <= high


def test_a_range_can_be_narrowed_and_the_rest_stay_nominal():
    (pert,) = draw_perturbations(np.random.default_rng(0), 1, ranges={"ground_friction": (0.3, 0.3)})
    assert pert == Perturbation({"torso_mass": 1.0, "prox_mass": 1.0, "dist_mass": 1.0}, ground_friction=0.3)


def test_an_unknown_range_is_named():
    with pytest.raises(ValueError, match="gravity"):
        draw_perturbations(np.random.default_rng(0), 1, ranges={"gravity": (9, 11)})


def test_a_perturbation_scales_the_paper_masses():
    body = Perturbation({"torso_mass": 2.0, "dist_mass": 0.5}).morphology()
    assert (body.torso_mass, body.prox_mass, body.dist_mass) == (0.6, 0.2, 0.1)


def test_the_saved_robust_results_train_perturbations_still_load():
    from quadlib.course.experiments.beyond.results import load_result

    saved = load_result("robust")["settings"]["train_perturbations"]
    perts = [Perturbation.from_dict(d) for d in saved]
    assert saved and len(perts) == len(saved) and all(0.25 <= p.ground_friction <= 0.75 for p in perts)
    assert [Perturbation.from_dict(p.to_dict()) for p in perts] == perts


def test_an_old_style_perturbation_means_the_same_world():
    old = {"ground_friction": 0.4, "torso_mass_scale": 1.1, "prox_mass_scale": 0.9, "dist_mass_scale": 1.0}
    assert Perturbation.from_dict(old) == Perturbation({"torso_mass": 1.1, "prox_mass": 0.9, "dist_mass": 1.0}, 0.4)


def test_the_nominal_perturbation_is_the_paper_world():
    with World3D() as world:
        paper = world.final_position("trot", steps=STEPS)
    assert final_positions("trot", [NOMINAL], STEPS)[0].tolist() == paper.tolist()


def test_robust_fitness_is_the_mean_fitness_over_the_worlds():
    perts = draw_perturbations(np.random.default_rng(1), 2)
    fitness, _ = RobustTask(perts, steps=STEPS)(load_gait("trot").genes)
    pos = final_positions("trot", perts, STEPS)
    assert fitness == pytest.approx(np.mean(np.abs(pos[:, 0]) - np.abs(pos[:, 1])))


def test_robust_evaluation_is_deterministic_for_a_seed():
    genome = load_gait("pacing").genes
    a = RobustTask(draw_perturbations(np.random.default_rng(3), 2), steps=STEPS)(genome)[0]
    b = RobustTask(draw_perturbations(np.random.default_rng(3), 2), steps=STEPS)(genome)[0]
    assert a == b


def test_friction_changes_where_a_gait_ends():
    low, high = final_positions("trot", [Perturbation(ground_friction=0.25), Perturbation(ground_friction=0.75)],
                                STEPS)
    assert not np.allclose(low, high)


def test_the_held_out_report_scores_each_gait_in_every_world_and_in_the_paper_world():
    from quadlib.course.experiments.beyond.robust import held_out_report

    perts = draw_perturbations(np.random.default_rng(2), 2)
    report = held_out_report({"trot": load_gait("trot")}, perts, steps=STEPS)["trot"]
    with World3D() as world:
        x, y, _ = world.final_position("trot", steps=STEPS)
    assert report["nominal_fitness"] == abs(x) - abs(y)
    assert len(report["fitness"]) == 2 and report["fitness_summary"]["n"] == 2
