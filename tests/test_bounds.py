"""The paper's GA bounds: check, clip, sample."""

import numpy as np
import pytest

from quadlib.bounds import GeneBounds
from quadlib.gait import GaitError, load_gait


def test_paper_bounds_fix_the_frequency_and_cap_force_angles_and_phase():
    b = GeneBounds.paper(frequency=0.08)
    assert b.low[0] == b.high[0] == 0.08
    assert b.high[1] == 5 and b.high[2] == 25 and b.high[3] == 25 and b.high[4] == 360
    assert (b.low[1:] == 0).all()
    assert b.fixed.tolist() == [True] + [False] * 25


def test_check_names_the_gene_and_the_bound():
    with pytest.raises(GaitError, match=r"gene 3 \(LH-prox.offset\) = 125.64 is outside \[0, 25\]"):
        GeneBounds.paper(frequency=0.7553493568615226).check(load_gait("speed_boat"))


def test_clip_brings_every_gene_inside():
    b = GeneBounds.paper(frequency=0.12)
    clipped = b.clip(load_gait("speed_boat"))
    assert b.contains(clipped) and clipped.frequency == 0.12


def test_sample_is_seeded_and_within_bounds():
    b = GeneBounds.paper()
    first = b.sample(np.random.default_rng(3), 50)
    again = b.sample(np.random.default_rng(3), 50)
    assert np.array_equal(first, again)
    assert ((first >= b.low) & (first <= b.high)).all() and (first[:, 0] == 0.12).all()


def test_inverted_or_short_bounds_are_refused():
    low, high = np.zeros(26), np.ones(26)
    high[5] = -1
    with pytest.raises(GaitError, match=r"bounds of gene 5 \(LH-dist.max_angle\): low 0.0 is above high -1.0"):
        GeneBounds(low, high)
    with pytest.raises(GaitError, match="bounds.low needs 26 values"):
        GeneBounds(np.zeros(3), high)


def test_bounds_round_trip_through_a_dict():
    b = GeneBounds.paper(frequency=0.08)
    assert GeneBounds.from_dict(b.to_dict()) == b


def test_bounds_can_carry_extra_named_genes_for_co_evolution():
    base = GeneBounds.paper()
    b = GeneBounds(np.r_[base.low, 0.5], np.r_[base.high, 2.0], names=base.names + ("body.leg_scale",))
    assert len(b) == 27 and b.sample(np.random.default_rng(0)).shape == (27,)
    genome = np.r_[load_gait("trot").genes, 3.0]
    with pytest.raises(GaitError, match=r"gene 26 \(body.leg_scale\) = 3 is outside \[0.5, 2\]"):
        b.check(genome)
    assert GeneBounds.from_dict(b.to_dict()) == b
