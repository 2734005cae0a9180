"""The paper's gaits as its original simulator ran them (bit for bit), and the paper's claims about them."""

import json

import numpy as np
import pytest

from quadlib.fitness import abs_x_minus_abs_y
from quadlib.gait import PAPER_GAITS
from quadlib.io import shipped
from quadlib.worlds.world3d import World3D

REFERENCE = json.loads(shipped("", "reference_positions.json").read_text())


@pytest.fixture(scope="module")
def runs():
    with World3D() as world:
        return {name: world.rollout(name, sample_every=4) for name in PAPER_GAITS}


@pytest.mark.parametrize("name", PAPER_GAITS)
def test_final_position_is_the_originals_exactly(reference_build, runs, name):
    """Equal floats, not a tolerance: the gaits are chaotic, so anything less is another trajectory."""
    expected = REFERENCE["gaits"][name]["final_position"]
    assert [float(v) for v in runs[name].final_position] == expected


@pytest.mark.parametrize("name", PAPER_GAITS)
def test_fitness_is_the_originals_exactly(reference_build, runs, name):
    x, y, _ = runs[name].final_position
    assert abs_x_minus_abs_y(x, y) == REFERENCE["gaits"][name]["abs_x_minus_abs_y"]


def test_the_evaluation_fast_path_gives_the_same_bits_as_a_recorded_run(runs):
    with World3D() as world:
        assert world.final_position("pacing").tobytes() == runs["pacing"].final_position.tobytes()


def test_a_kept_world_gives_the_same_bits_whatever_ran_before():
    with World3D() as fresh:  # this machine's Trot (the original's floats on the reference build)
        expected = [float(v) for v in fresh.final_position("trot")]
    with World3D() as world:
        world.final_position("speed_boat", steps=900)
        assert [float(v) for v in world.final_position("trot")] == expected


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
    assert abs(x) > 9.0  # 9.27 m (the original's run)
    assert abs(y) < 0.05 * abs(x)


def test_speed_boat_goes_farthest_of_the_four(runs):
    distance = {name: np.hypot(*r.final_position[:2]) for name, r in runs.items()}
    assert max(distance, key=distance.get) == "speed_boat"


def test_no_paper_gait_falls_over(runs):
    assert not any(r.fell or r.nonfinite for r in runs.values())
