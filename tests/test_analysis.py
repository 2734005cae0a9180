"""Gait analysis: footfalls, duty factors, stride frequency, leg coupling, names, speed and cost of transport.

Most tests build synthetic rollouts whose right answer is known; the last ones
analyse real 3D runs of the paper's gaits.
"""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from quadlib.analysis import (MIN_COHERENCE, PHASE_TOLERANCE_DEG, SamplingError, SamplingWarning, analyse,
                              classify_rollout, contact_runs, contact_stride_frequency, coupling,
                              duty_factors, locomotion, mechanical_work, recommended_sample_every,
                              stride_frequency, synthetic_rollout, touchdowns)
from quadlib.analysis.footfalls import debounce
from quadlib.viz.analysis_plots import plot_coupling, plot_coupling_table, plot_footfalls
from quadlib.gait import GaitError, hz, load_gait
from quadlib.viz.gait_plots import phase_differences
from quadlib.worlds.world3d import World3D


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


SIX_PAIRS = ("LH-LF", "RH-RF", "LH-RF", "LF-RH", "LH-RH", "LF-RF")  # every pair of the four legs


# -- naming textbook patterns -------------------------------------------------------------
@pytest.mark.parametrize("pattern", ["pronk", "pace", "trot", "bound"])
def test_a_perfect_pattern_is_named_for_itself(pattern):
    assert classify_rollout(synthetic_rollout(pattern)).name == pattern


def test_legs_that_do_not_move_are_named_none_and_the_reason_says_so():
    verdict = classify_rollout(synthetic_rollout("trot", hip_amplitude_deg=0.0))
    assert verdict.name == "none"
    assert "LH barely moves" in verdict.reasons[0]


def test_legs_moving_at_random_are_named_none_for_incoherence():
    verdict = classify_rollout(synthetic_rollout("trot", hip_amplitude_deg=0.0, noise_deg=10.0, seed=1))
    assert verdict.name == "none"
    assert sorted(reason.split()[0] for reason in verdict.reasons) == sorted(SIX_PAIRS)
    assert all("incoherent" in reason for reason in verdict.reasons)


def test_a_walk_with_legs_a_quarter_cycle_apart_fits_no_pattern():
    verdict = classify_rollout(synthetic_rollout((0, 90, 180, 270)))
    assert verdict.name == "none"
    assert min(verdict.worst_error_deg.values()) == pytest.approx(90, abs=1)


def test_phase_errors_within_the_tolerance_keep_the_name():
    slightly_off = (0, 180 + 0.8 * PHASE_TOLERANCE_DEG, 180, 0)
    assert classify_rollout(synthetic_rollout(slightly_off)).name == "trot"


def test_phase_errors_beyond_the_tolerance_lose_the_name():
    too_far = (0, 180 + 1.3 * PHASE_TOLERANCE_DEG, 180, 0)
    verdict = classify_rollout(synthetic_rollout(too_far))
    assert verdict.name == "none" and verdict.nearest == "trot"


def test_the_foot_signal_reads_a_trot_done_with_the_knees_alone():
    knees_only = synthetic_rollout("trot", hip_amplitude_deg=0.0, knee_amplitude_deg=15.0)
    assert classify_rollout(knees_only).name == "trot"
    assert classify_rollout(knees_only, signal="hip").name == "none"


@pytest.mark.parametrize("signal", ["hip", "knee", "contact"])
def test_every_signal_reads_a_textbook_trot(signal):
    rollout = synthetic_rollout("trot", knee_amplitude_deg=10.0)
    assert classify_rollout(rollout, signal=signal).name == "trot"


def test_a_gait_without_oscillation_is_named_none():
    verdict = classify_rollout(synthetic_rollout("trot", frequency=0.0))
    assert verdict.name == "none" and "no oscillation" in verdict.reasons[0]


# -- the coupling numbers --------------------------------------------------------------------
def test_pair_phase_differences_follow_the_genes_convention():
    phases = (0, 90, 200, 330)
    cp = coupling(synthetic_rollout(phases), signal="hip")
    commanded = phase_differences(synthetic_rollout(phases).gait, "prox")
    assert sorted(pc.label for pc in cp.pairs) == sorted(SIX_PAIRS)
    for pc in cp.pairs:
        assert pc.phase_diff_deg == pytest.approx(commanded[pc.label], abs=0.5)


def test_a_steady_rhythm_is_fully_coherent_and_periodic():
    cp = coupling(synthetic_rollout("bound"))
    assert min(pc.coherence for pc in cp.pairs) > 0.99
    assert min(r.periodicity for r in cp.legs.values()) > 0.95


def test_noise_makes_pairs_incoherent():
    cp = coupling(synthetic_rollout("trot", hip_amplitude_deg=0.0, noise_deg=10.0, seed=2), signal="hip")
    assert max(pc.coherence for pc in cp.pairs) < MIN_COHERENCE


def test_the_hip_amplitude_is_measured_in_degrees():
    cp = coupling(synthetic_rollout("pace", hip_amplitude_deg=12.0), signal="hip")
    assert [round(r.amplitude, 1) for r in cp.legs.values()] == [12.0] * 4


def test_a_reversed_pair_flips_the_phase_difference():
    cp = coupling(synthetic_rollout((0, 60, 0, 0)), signal="hip")
    assert cp.pair("LF", "LH").phase_diff_deg == pytest.approx(-cp.pair("LH", "LF").phase_diff_deg)


def test_an_unknown_signal_is_named():
    with pytest.raises(GaitError, match="unknown signal 'tail'"):
        coupling(synthetic_rollout(), signal="tail")


# -- sampling ----------------------------------------------------------------------------------
def test_phase_analysis_refuses_fewer_than_four_samples_per_cycle_and_says_what_to_use():
    speed_boat_like = synthetic_rollout("trot", frequency=0.755, sample_every=4)
    with pytest.raises(SamplingError, match="sample_every <= 2"):
        coupling(speed_boat_like)


def test_a_fast_rhythm_sampled_every_step_is_analysed():
    assert classify_rollout(synthetic_rollout("pace", frequency=0.755, sample_every=1)).name == "pace"


def test_recommended_sampling_of_the_paper_gaits():
    assert recommended_sample_every(load_gait("speed_boat").frequency) == 2
    assert recommended_sample_every(load_gait("trot").frequency) == 13


def test_a_coarse_footfall_diagram_warns():
    with pytest.warns(SamplingWarning, match="footfall diagram"):
        plot_footfalls(synthetic_rollout(frequency=0.755, sample_every=4))


# -- footfalls and frequency ----------------------------------------------------------------
def test_duty_factor_of_a_known_contact_pattern():
    contacts = np.array([[1, 0, 1, 1], [1, 0, 0, 1], [0, 0, 1, 1], [1, 0, 0, 1]], dtype=bool)
    np.testing.assert_allclose(duty_factors(contacts), [0.75, 0.0, 0.5, 1.0])


def test_duty_factor_of_a_synthetic_rhythm_is_its_duty():
    np.testing.assert_allclose(duty_factors(synthetic_rollout(duty=0.3)), 0.3, atol=0.01)


def test_duty_factors_need_four_legs():
    with pytest.raises(GaitError, match="4 legs"):
        duty_factors(np.ones((10, 3), dtype=bool))


def test_contact_runs_and_touchdowns_of_a_column():
    column = [0, 1, 1, 0, 0, 1, 0, 1]
    assert contact_runs(column) == [(1, 3), (5, 6), (7, 8)]
    assert touchdowns(column).tolist() == [1, 5, 7]


def test_debouncing_merges_a_one_sample_flicker():
    column = np.array([0, 0, 1, 1, 1, 0, 1, 1, 1, 0, 0], dtype=bool)
    assert touchdowns(debounce(column, 2)).tolist() == [2]


def test_contacts_land_once_per_commanded_cycle():
    rollout = synthetic_rollout("trot", frequency=0.1)
    measured = contact_stride_frequency(rollout)
    assert sorted(measured) == ["LF", "LH", "RF", "RH"]
    for value in measured.values():
        assert value == pytest.approx(hz(0.1), rel=0.01)


def test_joints_oscillate_at_the_commanded_frequency():
    measured = stride_frequency(synthetic_rollout("pace", frequency=0.2))
    assert measured.joints_hz == pytest.approx(measured.commanded_hz, rel=0.005)


# -- motion and cost -------------------------------------------------------------------------------
def test_cost_of_transport_of_a_known_torque_and_velocity():
    # 8 joints at 2 N*m and 3 rad/s: 48 W; sliding 0.5 m/s; 1.9 kg at g = 10
    rollout = synthetic_rollout(velocity=(0.5, 0.0), joint_torques=2.0, joint_velocities=3.0)
    motion = locomotion(rollout)
    assert motion.mechanical_work == pytest.approx(48.0 * motion.duration_s)
    assert motion.cost_of_transport == pytest.approx(48.0 / (1.9 * 10 * 0.5))


def test_braking_work_counts_as_work():
    pushing = synthetic_rollout(joint_torques=2.0, joint_velocities=3.0)
    braking = synthetic_rollout(joint_torques=-2.0, joint_velocities=3.0)
    assert mechanical_work(braking) == pytest.approx(mechanical_work(pushing))


def test_a_body_that_stays_put_has_an_infinite_cost_of_transport():
    assert math.isinf(locomotion(synthetic_rollout(joint_torques=1.0)).cost_of_transport)


def test_a_slide_towards_minus_x_is_backwards():
    motion = locomotion(synthetic_rollout(velocity=(-1.0, 0.0)))
    assert motion.speed == pytest.approx(1.0)
    assert abs(motion.travel_direction_deg) == pytest.approx(180.0)
    assert motion.backwards


# -- plots --------------------------------------------------------------------------------------
def test_the_footfall_diagram_draws_one_bar_per_stance():
    rollout = synthetic_rollout("trot", frequency=0.12)
    ax = plot_footfalls(rollout, cycles=3)
    bars_per_leg = [len(collection.get_paths()) for collection in ax.collections]
    assert len(bars_per_leg) == 4
    assert all(3 <= n <= 4 for n in bars_per_leg)


def test_the_coupling_table_marks_the_pattern_that_fits():
    cp = coupling(synthetic_rollout("pace"))
    table = plot_coupling_table(cp).tables[0]
    pace_column = 5  # pair, kind, diff, coherence, pronk, pace, ...
    assert all(table[row, pace_column].get_facecolor()[:3] != (1, 1, 1) for row in range(1, 7))
    assert "'pace'" in plot_coupling(cp).texts[0].get_text()


# -- real rollouts -------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def real():
    with World3D() as world:
        return {name: world.rollout(name, sample_every=every)
                for name, every in (("boogie", 4), ("trot", 1), ("speed_boat", 4))}


def test_the_real_boogie_moves_all_legs_in_phase(real):
    assert classify_rollout(real["boogie"]).name == "pronk"


def test_the_real_trot_moves_its_joints_at_the_commanded_frequency(real):
    measured = analyse(real["trot"]).frequency
    assert measured.joints_hz == pytest.approx(measured.commanded_hz, rel=0.01)


def test_the_real_trot_walks_backwards(real):
    assert locomotion(real["trot"]).backwards


def test_the_real_speed_boat_sampled_every_4_steps_is_refused(real):
    with pytest.raises(SamplingError, match="Speed Boat|speed_boat"):
        analyse(real["speed_boat"])


def test_torso_angles_of_a_pitched_torso():
    from quadlib.analysis import torso_angles_deg
    rollout = synthetic_rollout()
    half = np.radians(10.0) / 2  # 10 deg about +y
    rollout.base_orientation[:] = [0.0, np.sin(half), 0.0, np.cos(half)]
    np.testing.assert_allclose(torso_angles_deg(rollout)[0], [0.0, 10.0, 0.0], atol=1e-9)


def test_a_boogie_that_does_not_rock_fails_the_papers_claim():
    from quadlib.analysis import paper_claims
    still = synthetic_rollout("pronk", frequency=0.04, name="boogie")
    (claim,) = paper_claims({"boogie": analyse(still)}, {"boogie": still})
    assert claim["claim"] == "Boogie rocks in place" and claim["holds"] is False
    assert "pitches through 0 deg" in claim["evidence"]


def test_a_trot_with_lateral_pairs_in_opposition_holds_the_papers_trot_claim():
    from quadlib.analysis import paper_claims
    trot = synthetic_rollout("trot", name="trot")
    (claim,) = paper_claims({"trot": analyse(trot)}, {"trot": trot})
    assert claim["holds"] is True
