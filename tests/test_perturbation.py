"""One Perturbation: body fields times factors and the plane's friction, for both experiments."""

import pytest

from quadlib.body.morphology import PAPER_BODY
from quadlib.errors import ConfigError
from quadlib.worlds.episode import PLANE_FRICTION
from quadlib.worlds.perturbation import NOMINAL, Perturbation


def test_the_nominal_perturbation_is_the_paper_body_on_the_default_plane():
    body, physics = NOMINAL.apply()
    assert body == PAPER_BODY and physics.ground_friction == PLANE_FRICTION


def test_factors_multiply_body_fields_and_friction_is_absolute():
    body, physics = Perturbation({"prox_length": 1.5}, ground_friction=0.3).apply()
    assert body.prox_length == PAPER_BODY.prox_length * 1.5 and physics.ground_friction == 0.3


def test_a_friction_factor_scales_the_planes_default():
    assert Perturbation.from_factors({"ground_friction": 0.9, "torso_mass": 1.1}) == Perturbation(
        {"torso_mass": 1.1}, PLANE_FRICTION * 0.9)


def test_an_unknown_body_field_is_named():
    with pytest.raises(ConfigError, match="gravity"):
        Perturbation({"gravity": 2.0})


def test_a_negative_friction_is_refused():
    with pytest.raises(ConfigError, match="ground_friction"):
        Perturbation(ground_friction=-0.1)


def test_a_perturbation_round_trips_through_its_dict():
    pert = Perturbation({"dist_mass": 0.8, "torso_mass": 1.2}, 0.6)
    assert Perturbation.from_dict(pert.to_dict()) == pert
    assert hash(Perturbation.from_dict(pert.to_dict())) == hash(pert)
