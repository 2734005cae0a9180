"""data/gaits.json: the four paper gaits at full precision, with provenance."""

import json
from pathlib import Path

import pytest

from quadlib.bounds import GeneBounds
from quadlib.gait import PAPER_GAITS, gait_info, gait_names, load_gait

SHARED = Path(__file__).resolve().parents[2] / "shared" / "paper" / "gaits-full-precision.json"


def test_the_four_paper_gaits_ship():
    assert gait_names() == list(PAPER_GAITS)


@pytest.mark.parametrize("name", PAPER_GAITS)
def test_each_gait_records_frequency_fitness_and_notes(name):
    info = gait_info(name)
    assert info["frequency"] == load_gait(name).frequency
    assert "fitness" in info and info["notes"] and info["source"]


@pytest.mark.skipif(not SHARED.exists(), reason="a maintainers' check against the paper's source folder, which is not part of the course; in a student's checkout the bit-for-bit table of tests/test_paper_claims.py pins every gene instead")
@pytest.mark.parametrize("name", PAPER_GAITS)
def test_gaits_equal_the_full_precision_source_bit_for_bit(name):
    source = json.loads(SHARED.read_text())[name]
    assert load_gait(name).to_vector() == source


def test_boogie_note_records_the_paper_list_is_one_triplet_short():
    assert any("23 numbers" in note for note in gait_info("boogie")["notes"])


def test_speed_boat_is_outside_the_paper_bounds_but_loads():
    gait = load_gait("speed_boat")
    assert gait_info("speed_boat")["within_paper_bounds"] is False
    bounds = GeneBounds.paper(frequency=gait.frequency)
    assert {v.name for v in bounds.violations(gait)} >= {"LH-dist.max_angle", "LH-prox.offset"}


@pytest.mark.parametrize("name", ["pacing", "trot", "boogie"])
def test_evolved_and_hand_made_gaits_lie_within_the_paper_bounds(name):
    gait = load_gait(name)
    assert GeneBounds.paper(frequency=gait.frequency).contains(gait)
