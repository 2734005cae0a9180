"""Notebook 01's self-check: passes a right joint_target, names the usual mistakes, never raises."""

import math

import numpy as np
import pytest

from quadlib.course.selfcheck import nb01


def right(t, max_angle, offset, phase, frequency):
    return np.sin(frequency * t + phase * math.pi / 180.0) * (max_angle * math.pi / 180.0) + offset * math.pi / 180.0


def in_degrees(t, max_angle, offset, phase, frequency):
    return offset + max_angle * np.sin(frequency * t + np.radians(phase))


def scalar_only(t, max_angle, offset, phase, frequency):
    return math.sin(t * frequency + phase * math.pi / 180.0) * (max_angle * math.pi / 180.0) + offset * math.pi / 180.0


def phase_not_converted(t, max_angle, offset, phase, frequency):
    return np.radians(offset) + np.radians(max_angle) * np.sin(frequency * t + phase)


def problems(capsys) -> list[str]:
    """The teaching messages the check printed (its '  - ' lines)."""
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def test_a_right_function_passes(capsys):
    assert nb01.check_joint_target(right) is True
    assert "all 3 checks passed" in capsys.readouterr().out


def test_degrees_instead_of_radians_is_named(capsys):
    assert nb01.check_joint_target(in_degrees) is False
    assert problems(capsys) == [nb01._mistakes()[0][0]]
    assert nb01._mistakes()[0][0].startswith("you returned degrees: convert max_angle and offset with degrees * math.pi")


def test_a_scalar_only_function_is_told_to_use_numpy(capsys):
    assert nb01.check_joint_target(scalar_only) is False
    (message,) = problems(capsys)
    assert message.startswith("your function does not accept arrays of t")
    assert "np.sin" in message


def test_a_scalar_only_function_is_still_checked_for_its_values(capsys):
    def scalar_only_in_degrees(t, max_angle, offset, phase, frequency):
        return offset + max_angle * math.sin(frequency * t + math.radians(phase))

    nb01.check_joint_target(scalar_only_in_degrees)
    found = problems(capsys)
    assert len(found) == 2
    assert found[0].startswith("your function does not accept arrays of t")
    assert found[1].startswith("you returned degrees")


def test_a_function_returning_one_value_for_many_times_is_not_vectorised(capsys):
    def first_time_only(t, max_angle, offset, phase, frequency):
        return right(np.ravel(t)[0], max_angle, offset, phase, frequency)

    nb01.check_joint_target(first_time_only)
    assert problems(capsys)[0].startswith("your function does not accept arrays of t")


def test_an_unconverted_phase_is_named(capsys):
    assert nb01.check_joint_target(phase_not_converted) is False
    assert problems(capsys) == ["the phase is in degrees too: convert it (degrees * math.pi / 180.0) inside the sine."]


def test_no_hint_recommends_np_radians_which_the_bit_for_bit_rule_rejects():
    assert not [message for message, _ in nb01._mistakes() if "np.radians" in message]


@pytest.mark.parametrize("index", range(len(nb01._mistakes())))
def test_each_modelled_mistake_gets_its_own_message(capsys, index):
    message, mistaken = nb01._mistakes()[index]
    assert nb01.check_joint_target(mistaken) is False
    assert problems(capsys) == [message]


def test_an_unmodelled_error_shows_the_first_wrong_value(capsys):
    def slightly_off(t, max_angle, offset, phase, frequency):
        return 1.01 * right(t, max_angle, offset, phase, frequency)

    nb01.check_joint_target(slightly_off)
    (message,) = problems(capsys)
    assert "boogie gait's joint LH-prox" in message and "expected" in message


def test_the_untouched_stub_is_told_to_replace_it(capsys):
    def stub(t, max_angle, offset, phase, frequency):
        raise NotImplementedError

    assert nb01.check_joint_target(stub) is False
    assert "NotImplementedError" in problems(capsys)[0]


def test_a_missing_return_is_named(capsys):
    def no_return(t, max_angle, offset, phase, frequency):
        np.radians(offset) + np.radians(max_angle) * np.sin(frequency * t + np.radians(phase))

    nb01.check_joint_target(no_return)
    assert "forget the `return`" in problems(capsys)[0]


def test_a_crash_in_the_students_code_becomes_a_message(capsys):
    def crashes(t, max_angle, offset, phase, frequency):
        return 1 / 0

    assert nb01.check_joint_target(crashes) is False
    assert problems(capsys) == ["your code raised ZeroDivisionError: division by zero"]


def test_passing_something_not_callable_is_explained(capsys):
    assert nb01.check_joint_target(right(0.0, 20, 0, 0, 0.04)) is False
    assert problems(capsys)[0].startswith("pass the function itself")
