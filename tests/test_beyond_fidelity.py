"""Fidelity settings: a time step keeps simulated time and Hz; agreement is measured against the default."""

import numpy as np
import pytest

from quadlib.course.experiments.beyond.fidelity import DEFAULT, Fidelity, agreement, default_settings, genome_sample, measure
from quadlib.bounds import GeneBounds
from quadlib.gait import hz, load_gait


def test_a_longer_time_step_takes_fewer_steps_for_the_same_simulated_time():
    coarse = Fidelity(time_step=1 / 60)
    assert coarse.steps(2500) == 625
    assert coarse.steps(2500) * coarse.time_step == pytest.approx(2500 / 240)


def test_a_longer_time_step_keeps_the_gait_frequency_in_hz():
    coarse = Fidelity(time_step=1 / 120)
    trot = load_gait("trot")
    assert hz(coarse.gait(trot).frequency, steps_per_second=120) == pytest.approx(hz(trot.frequency))
    assert np.array_equal(coarse.gait(trot).genes[1:], trot.genes[1:])


def test_the_default_setting_is_the_paper_physics():
    assert DEFAULT.physics.time_step == 1 / 240 and DEFAULT.steps(2500) == 2500


def test_the_default_settings_hold_the_reference_once():
    assert default_settings().count(DEFAULT) == 1


def test_the_sample_is_seeded_random_genomes_in_bounds_plus_the_paper_gaits():
    genomes, labels = genome_sample(seed=4, n_random=5)
    again, _ = genome_sample(seed=4, n_random=5)
    assert np.array_equal(genomes, again) and genomes.shape == (9, 26)
    assert all(GeneBounds.paper().contains(g) for g in genomes[:5])
    assert labels[5:] == ["boogie", "pacing", "trot", "speed_boat"]


def test_agreement_is_one_for_the_reference_and_measured_for_the_rest():
    genomes, _ = genome_sample(seed=0, n_random=4)
    rows = measure([DEFAULT, Fidelity(solver_iterations=5)], genomes, default_steps=400, stream=None)
    ref, cheap = agreement(rows)
    assert ref["spearman"] == 1.0 and ref["median_abs_change"] == 0.0
    assert -1.0 <= cheap["spearman"] <= 1.0 and cheap["speedup_cpu"] > 0
