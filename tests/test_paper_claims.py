"""The paper's claims about its gaits, measured on the full 2500-step runs."""

import numpy as np
import pytest

from quadlib.gait import PAPER_GAITS
from quadlib.worlds.world3d import World3D


@pytest.fixture(scope="module")
def runs():
    with World3D() as world:
        return {name: world.rollout(name, sample_every=4) for name in PAPER_GAITS}


def _pitch(r):
    x, y, z, w = r.base_orientation.T
    return np.degrees(np.arcsin(np.clip(2 * (w * y - z * x), -1, 1)))


def test_boogie_nets_less_than_a_tenth_of_a_metre(runs):
    assert np.hypot(*runs["boogie"].final_position[:2]) < 0.1


def test_boogie_visibly_rocks_while_it_stays(runs):
    assert np.ptp(_pitch(runs["boogie"])) > 10  # degrees of torso pitch swing
    assert np.ptp(runs["boogie"].base_position[:, 0]) > 0.03  # it sways back and forth


def test_trot_travels_far_and_nearly_straight(runs):
    x, y, _ = runs["trot"].final_position
    assert abs(x) > 3.0
    assert abs(y) < 0.2 * abs(x)


def test_speed_boat_goes_farthest_of_the_four(runs):
    distance = {name: np.hypot(*r.final_position[:2]) for name, r in runs.items()}
    assert max(distance, key=distance.get) == "speed_boat"


def test_no_paper_gait_falls_over(runs):
    assert not any(r.fell or r.nonfinite for r in runs.values())
