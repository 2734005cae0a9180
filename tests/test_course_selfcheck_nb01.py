"""Notebook 01's new exercises: the bit-for-bit target, the unit conversions, a firing order, a named gait's phases, and their fallbacks."""

import math

import numpy as np
import pytest

from quadlib import Gait, load_gait
from quadlib.course.selfcheck import nb01


def problems(capsys) -> list[str]:
    """The teaching messages a check printed (its '  - ' lines)."""
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def papers_arithmetic(t, max_angle, offset, phase, frequency):
    t = np.asarray(t, dtype=float)
    return np.sin(t * frequency + phase * math.pi / 180.0) * (max_angle * math.pi / 180.0) + offset * math.pi / 180.0


def with_np_radians(t, max_angle, offset, phase, frequency):
    return np.radians(offset) + np.radians(max_angle) * np.sin(frequency * t + np.radians(phase))


def unfinished(*args):
    ...


# -- the joint target, bit for bit ------------------------------------------------------------------
def test_the_papers_arithmetic_passes_the_bit_for_bit_check():
    assert nb01.check_joint_target_exact(papers_arithmetic) is True


def test_np_radians_fails_the_public_check_which_names_it(capsys):
    assert nb01.check_joint_target(with_np_radians) is False
    (message,) = problems(capsys)
    assert message.startswith("you converted with np.radians") and "degrees * math.pi / 180.0" in message


def test_np_radians_fails_the_hidden_check_with_the_same_message(capsys):
    assert nb01.check_joint_target_exact(with_np_radians) is False
    (message,) = problems(capsys)
    assert message.startswith("you converted with np.radians")


def test_another_rounding_order_is_told_the_papers_order(capsys):
    def divided_first(t, a, o, p, f):
        return o / 180 * math.pi + a / 180 * math.pi * np.sin(f * t + p / 180 * math.pi)

    assert nb01.check_joint_target(divided_first) is False
    assert problems(capsys)[0].startswith("close, but not bit for bit")


def test_the_public_and_hidden_checks_agree_on_the_papers_arithmetic():
    assert nb01.check_joint_target(papers_arithmetic) is True
    assert nb01.check_joint_target_exact(papers_arithmetic) is True


def test_a_wrong_target_is_sent_back_to_the_public_check_first(capsys):
    assert nb01.check_joint_target_exact(lambda t, a, o, p, f: np.zeros_like(np.asarray(t, float))) is False
    assert problems(capsys)[0].startswith("the values are not yet right")


def test_the_target_fallback_picks_the_reference_for_an_unfinished_stub(capsys):
    chosen = nb01.use_joint_target(unfinished)
    assert chosen is nb01._reference_joint_target
    assert "reference implementation" in capsys.readouterr().out


def test_the_target_fallback_keeps_a_passing_function():
    assert nb01.use_joint_target(papers_arithmetic) is papers_arithmetic


# -- units -----------------------------------------------------------------------------------------
def right_hz(frequency, time_step=1 / 240):
    return frequency / (2 * np.pi) / time_step


def right_rad_per_step(frequency_hz, time_step=1 / 240):
    return 2 * np.pi * frequency_hz * time_step


def right_steps_per_cycle(frequency):
    return 2 * np.pi / frequency


def test_right_conversions_pass():
    assert nb01.check_hertz(right_hz) and nb01.check_per_step(right_rad_per_step)
    assert nb01.check_cycle_length(right_steps_per_cycle)


@pytest.mark.parametrize("wrong, start", [
    (lambda f, dt=1 / 240: f / dt, "one cycle is 2 pi rad: divide by 2 * pi"),
    (lambda f, dt=1 / 240: f * dt / (2 * math.pi), "a time step is seconds per step: divide by it"),
    (lambda f, dt=1 / 240: f * 240 / (2 * math.pi), "use the time_step argument"),
])
def test_the_usual_hz_mistakes_are_named(capsys, wrong, start):
    assert nb01.check_hertz(wrong) is False
    assert problems(capsys)[0].startswith(start)


def test_a_fixed_240_in_rad_per_step_is_named(capsys):
    assert nb01.check_per_step(lambda h, dt=1 / 240: 2 * math.pi * h / 240) is False
    assert problems(capsys)[0].startswith("use the time_step argument")


def test_a_cycle_length_in_seconds_is_named(capsys):
    assert nb01.check_cycle_length(lambda f: 2 * math.pi / f / 240) is False
    assert problems(capsys)[0].startswith("the answer counts steps, not seconds")


def test_a_conversion_that_only_takes_one_number_is_told_to_use_numpy(capsys):
    assert nb01.check_hertz(lambda f, dt=1 / 240: [math.fsum([f]) / (2 * math.pi) / dt]) is False
    assert "array" in problems(capsys)[0]


def test_the_unit_fallbacks_pick_the_reference_for_unfinished_stubs():
    assert nb01.use_hertz(unfinished) is nb01._reference_hz
    assert nb01.use_per_step(unfinished) is nb01._reference_rad_per_step
    assert nb01.use_cycle_length(unfinished) is nb01._reference_steps_per_cycle


def test_the_unit_fallbacks_keep_passing_functions():
    assert nb01.use_hertz(right_hz) is right_hz


# -- a named gait's phases ---------------------------------------------------------------------------
def test_the_reference_phases_pass(capsys):
    assert nb01.check_gait_phases(nb01._reference_gait_phases) is True
    assert "all 5 checks passed" in capsys.readouterr().out


def test_any_starting_phase_passes():
    assert nb01.check_gait_phases(lambda name: [(p + 45) % 360 for p in nb01._reference_gait_phases(name)])


def test_the_walk_listed_in_increasing_phase_is_told_that_a_larger_phase_fires_sooner(capsys):
    def backwards_walk(name):
        return [0, 0, 90, 90, 180, 180, 270, 270] if name == "walk" else nb01._reference_gait_phases(name)

    assert nb01.check_gait_phases(backwards_walk) is False
    (message,) = problems(capsys)
    assert "peaks SOONER" in message and "order LF, LH, RF, RH" in message


def test_a_pace_given_for_the_trot_is_named(capsys):
    def pace_for_trot(name):
        return nb01._reference_gait_phases("pace" if name == "trot" else name)

    assert nb01.check_gait_phases(pace_for_trot) is False
    assert problems(capsys)[0].startswith("trot is the diagonal pairs together")


def test_knees_out_of_step_with_their_hips_are_named(capsys):
    assert nb01.check_gait_phases(lambda name: [0, 90] * 4) is False
    assert "knee the same phase as its hip" in problems(capsys)[0]


def test_four_leg_phases_instead_of_eight_joint_phases_are_named(capsys):
    assert nb01.check_gait_phases(lambda name: [0, 0, 0, 0]) is False
    assert "should give 8 phases" in problems(capsys)[0]


def test_the_phases_fallback_picks_the_reference_for_an_unfinished_stub():
    assert nb01.use_gait_phases(unfinished) is nb01._reference_gait_phases



# -- the order in which the legs fire ------------------------------------------------------------------
def right_firing_order(leg_phases, frequency=0.04):
    peaks = [((90 - phase) % 360) * math.pi / 180 / frequency for phase in leg_phases]
    return sorted(zip(["LH", "LF", "RH", "RF"], peaks), key=lambda pair: pair[1])


def test_a_right_firing_order_passes_the_public_and_the_random_checks():
    assert nb01.check_firing_order(right_firing_order) is True
    assert nb01.check_firing_order_random(right_firing_order) is True


def test_the_notebooks_walk_fires_each_leg_before_the_one_listed_before_it():
    assert [leg for leg, _ in nb01._reference_firing_order([0, 90, 180, 270])] == ["LF", "LH", "RF", "RH"]


@pytest.mark.parametrize("peak_of, start", [
    (lambda p, f: (p - 90) % 360 * math.pi / 180 / f, "you sorted by increasing phase"),
    (lambda p, f: (90 - p) * math.pi / 180 / f, "a leg whose phase is past 90 deg"),
    (lambda p, f: (90 - p) % 360 / f, "the order is right but the steps are not"),
    (lambda p, f: (-p) % 360 * math.pi / 180 / f, "a sine peaks at 90 deg"),
])
def test_the_usual_firing_order_mistakes_are_named(capsys, peak_of, start):
    def wrong(leg_phases, frequency=0.04):
        return sorted(zip(["LH", "LF", "RH", "RF"], (peak_of(p, frequency) for p in leg_phases)), key=lambda x: x[1])

    assert nb01.check_firing_order(wrong) is False
    assert start in problems(capsys)[0]


def test_ties_in_another_order_are_told_to_keep_the_leg_order(capsys):
    def ties_reversed(leg_phases, frequency=0.04):
        return sorted(right_firing_order(leg_phases, frequency), key=lambda pair: (pair[1], -"LH LF RH RF".index(pair[0])))

    assert nb01.check_firing_order(ties_reversed) is False
    assert "keep the order LH, LF, RH, RF" in problems(capsys)[0]


def test_legs_without_their_steps_are_asked_for_pairs(capsys):
    assert nb01.check_firing_order(lambda phases, frequency=0.04: ["LF", "LH", "RF", "RH"]) is False
    assert "(leg, step) pairs" in problems(capsys)[0]


def test_the_firing_order_fallback_picks_the_reference_for_an_unfinished_stub():
    assert nb01.use_firing_order(unfinished) is nb01._reference_firing_order
    assert nb01.use_firing_order(right_firing_order) is right_firing_order


# -- the left-right mirror of a gait ---------------------------------------------------------------------
def right_mirror(gait):
    legs = gait.triplets.reshape(4, 2, 3)  # LH, LF, RH, RF; hip and knee
    return Gait(np.concatenate([gait.genes[:2], legs[[2, 3, 0, 1]].ravel()]), name="mirrored")


def test_a_right_mirror_passes_the_public_and_the_random_checks():
    assert nb01.check_mirror_gait(right_mirror) is True
    assert nb01.check_mirror_gait_random(right_mirror) is True


def test_a_mirror_of_the_hips_alone_is_told_the_knees_go_with_them(capsys):
    def hips_only(gait):
        triplets = gait.triplets.copy()
        triplets[[0, 2, 4, 6]] = gait.triplets[[4, 6, 0, 2]]
        return Gait(np.concatenate([gait.genes[:2], triplets.ravel()]))

    assert nb01.check_mirror_gait_random(hips_only) is False
    assert "you swapped only the hips" in problems(capsys)[0]


def test_the_mirror_of_the_mirror_is_the_gait():
    trot = load_gait("trot")
    assert np.array_equal(nb01._reference_mirror_gait(nb01._reference_mirror_gait(trot)).genes, trot.genes)


@pytest.mark.parametrize("legs, start", [([1, 0, 3, 2], "you swapped the front and hind legs"),
                                         ([0, 1, 2, 3], "you returned the gait unchanged")])
def test_the_usual_mirror_mistakes_are_named(capsys, legs, start):
    def wrong(gait):
        return Gait(np.concatenate([gait.genes[:2], gait.triplets.reshape(4, 2, 3)[legs].ravel()]))

    assert nb01.check_mirror_gait(wrong) is False
    assert start in problems(capsys)[0]


def test_a_mirror_that_drops_the_force_is_told_to_keep_it(capsys):
    assert nb01.check_mirror_gait(lambda gait: right_mirror(gait).with_gene("force", 1.0)) is False
    assert "keep the frequency and the force" in problems(capsys)[0]


def test_the_mirror_fallback_picks_the_reference_for_an_unfinished_stub():
    assert nb01.use_mirror_gait(unfinished) is nb01._reference_mirror_gait
