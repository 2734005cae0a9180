"""Notebook 05's self-checks: duty factors, the one-frequency phase estimate and naming a gait from its phases.

A right answer passes each check, the usual mistakes fail with their own message, and each ``use_...``
fallback hands the notebook the reference for an unfinished stub.
"""

import numpy as np
import pytest

from quadlib.course.selfcheck import nb05


def problems(capsys) -> list[str]:
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def test_a_right_duty_factor_passes(capsys):
    assert nb05.check_duty_factor(lambda contacts: contacts.mean(axis=0)) is True
    assert "checks passed" in capsys.readouterr().out


@pytest.mark.parametrize("wrong, start", [
    (lambda c: c.mean(), "you returned one number"),
    (lambda c: c.mean(axis=1), "you averaged across the feet"),
    (lambda c: c.sum(axis=0), "you counted the samples"),
    (lambda c: 1 - c.mean(axis=0), "that is the fraction of time in the air"),
    (lambda c: 100 * c.mean(axis=0), "a duty factor is a fraction"),
])
def test_usual_duty_factor_mistakes_are_named(capsys, wrong, start):
    assert nb05.check_duty_factor(wrong) is False
    assert problems(capsys)[0].startswith(start)


def test_a_duty_factor_returning_none_is_told_to_return(capsys):
    nb05.check_duty_factor(lambda c: None)
    assert "forget the `return`" in problems(capsys)[0]


def test_the_duty_cases_include_a_foot_that_never_lands():
    assert any((case.mean(axis=0) == 0).any() for case in nb05.contact_cases())
    assert np.all([case.dtype == bool for case in nb05.contact_cases()])


def unfinished(*args):
    """A student-edition stub after otter strips the solution: the body is ``...``."""


def test_the_duty_fallback_keeps_a_right_answer(capsys):
    right = lambda contacts: np.asarray(contacts).mean(axis=0)  # noqa: E731
    assert nb05.use_duty_factor(right) is right
    assert "your implementation passes" in capsys.readouterr().out


def test_the_duty_fallback_takes_the_reference_for_a_stub(capsys):
    chosen = nb05.use_duty_factor(unfinished)
    assert chosen is not unfinished
    assert np.allclose(chosen(nb05.contact_cases()[0]), [0.75, 0.0, 0.5, 1.0])
    assert "reference implementation" in capsys.readouterr().out


# -- the phase estimate --------------------------------------------------------------------------------
def right_phase(x, t, frequency):
    x = np.asarray(x, float) - np.mean(x)
    c = 2 * np.mean(x * np.exp(-1j * frequency * np.asarray(t, float)))
    return abs(c), np.degrees(np.angle(1j * c)), min(abs(c) ** 2 / 2 / np.mean(x ** 2), 1.0)


def test_a_right_phase_estimate_passes(capsys):
    assert nb05.check_phase_estimate(right_phase) is True
    assert "all 6 checks passed" in capsys.readouterr().out


def test_the_reference_reads_amplitude_and_phase_of_a_sine():
    t = np.arange(240.0, 2301.0)
    amplitude, phase, explained = nb05.reference_phase_estimate(3 + 0.5 * np.sin(0.2 * t - 1.0), t, 0.2)
    assert np.isclose(amplitude, 0.5, rtol=0.01) and abs(phase - np.degrees(-1.0)) < 1 and explained > 0.99


def cosine_phase(x, t, f):
    a, p, e = right_phase(x, t, f)
    return a, p - 90, e


def plus_sign_phase(x, t, f):  # exp(+i w t): the conjugate coefficient
    a, p, e = right_phase(x, t, f)
    return a, 180 - p, e


def half_amplitude(x, t, f):
    a, p, e = right_phase(x, t, f)
    return a / 2, p, e / 4


def radians_phase(x, t, f):
    a, p, e = right_phase(x, t, f)
    return a, np.radians(p), e


def no_half_in_variance(x, t, f):
    a, p, e = right_phase(x, t, f)
    return a, p, a ** 2 / np.var(x)


@pytest.mark.parametrize("wrong, start", [
    (cosine_phase, "your phase is 90 deg behind"),
    (plus_sign_phase, "your phases have the wrong sign"),
    (half_amplitude, "your amplitude is half"),
    (radians_phase, "your phase is in radians"),
    (no_half_in_variance, "a sinusoid of amplitude A has variance A^2 / 2"),
])
def test_usual_phase_mistakes_are_named(capsys, wrong, start):
    assert nb05.check_phase_estimate(wrong) is False
    assert problems(capsys)[0].startswith(start)


def test_forgetting_to_remove_the_mean_is_named(capsys):
    def no_demean(x, t, f):
        x = np.asarray(x, float)
        c = 2 * np.mean(x * np.exp(-1j * f * np.asarray(t, float)))
        return abs(c), np.degrees(np.angle(1j * c)), min(abs(c) ** 2 / 2 / np.var(x), 1.0)

    nb05.check_phase_estimate(no_demean)
    assert problems(capsys)[0].startswith("remove the signal's mean")


def test_a_phase_estimate_returning_one_number_is_told_the_shape(capsys):
    nb05.check_phase_estimate(lambda x, t, f: 1.0)
    assert "return three numbers" in problems(capsys)[0]


def test_the_phase_fallback_takes_the_reference_for_a_stub():
    assert nb05.use_phase_estimate(unfinished) is nb05.reference_phase_estimate


def test_the_library_and_the_reference_agree_on_a_synthetic_trot(capsys):
    from quadlib.analysis.synthetic import synthetic_rollout
    rows = nb05.compare_phase_estimates(nb05.reference_phase_estimate, {"trot": synthetic_rollout("trot")})
    assert max(abs(r["yours_deg"] - r["library_deg"]) for r in rows) < 1.0
    assert "largest difference" in capsys.readouterr().out


# -- naming a gait -------------------------------------------------------------------------------------
PAIRS = [(a, b) for i, a in enumerate("LH LF RH RF".split()) for b in "LH LF RH RF".split()[i + 1:]]


def right_name(phases, tolerance=45):
    for name, pattern in nb05.GAIT_PATTERNS:
        if all(abs(((phases[b] - phases[a]) - (pattern[b] - pattern[a]) + 180) % 360 - 180) <= tolerance
               for a, b in PAIRS):
            return name
    return "none"


def test_a_right_namer_passes(capsys):
    assert nb05.check_name_gait(right_name) is True
    assert f"all {len(nb05.name_cases())} checks passed" in capsys.readouterr().out


def test_the_reference_names_every_pattern_it_lists():
    for name, pattern in nb05.GAIT_PATTERNS:
        assert nb05.reference_name_gait(pattern) == name


def only_against_lh(phases, tolerance=45):
    for name, pattern in nb05.GAIT_PATTERNS:
        if all(abs(((phases[b] - phases["LH"]) - (pattern[b] - pattern["LH"]) + 180) % 360 - 180) <= tolerance
               for b in ("LF", "RH", "RF")):
            return name
    return "none"


def without_wrapping(phases, tolerance=45):
    for name, pattern in nb05.GAIT_PATTERNS:
        if all(abs((phases[b] - phases[a]) - (pattern[b] - pattern[a])) <= tolerance for a, b in PAIRS):
            return name
    return "none"


def absolute_phases(phases, tolerance=45):
    for name, pattern in nb05.GAIT_PATTERNS:
        if all(abs((phases[leg] - pattern[leg] + 180) % 360 - 180) <= tolerance for leg in pattern):
            return name
    return "none"


@pytest.mark.parametrize("wrong, start", [
    (only_against_lh, "compare all six pairs"),
    (without_wrapping, "wrap each angle difference"),
    (lambda phases, tolerance=45: right_name(phases), "use the tolerance you are given"),
    (absolute_phases, "compare phase *differences*"),
])
def test_usual_naming_mistakes_are_named(capsys, wrong, start):
    assert nb05.check_name_gait(wrong) is False
    assert problems(capsys)[0].startswith(start)


def test_a_namer_that_knows_no_walk_is_shown_the_first_wrong_case(capsys):
    nb05.check_name_gait(lambda phases, tolerance=45: "none" if right_name(phases, tolerance) == "walk"
                         else right_name(phases, tolerance))
    assert problems(capsys)[0].startswith("for a walk, diagonal sequence")


def test_the_walk_0_90_180_270_is_labelled_diagonal_sequence_as_notebook_01_teaches():
    # a larger phase fires sooner (notebook 01): RF 270, RH 180, LF 90, LH 0, so after LH comes RF (other side)
    labels = {tuple(phases.values()): label for label, phases, _, expected in nb05.name_cases() if expected == "walk"}
    assert labels[(0, 90, 180, 270)].startswith("a walk, diagonal sequence")
    assert labels[(10, -80, 185, 95)].startswith("a walk, lateral sequence")


def skipping(pair):
    def namer(phases, tolerance=45):
        for name, pattern in nb05.GAIT_PATTERNS:
            if all(abs(((phases[b] - phases[a]) - (pattern[b] - pattern[a]) + 180) % 360 - 180) <= tolerance
                   for a, b in PAIRS if (a, b) != pair):
                return name
        return "none"
    return namer


@pytest.mark.parametrize("pair", PAIRS)
def test_a_namer_that_skips_one_pair_fails(capsys, pair):
    assert nb05.check_name_gait(skipping(pair)) is False
    assert problems(capsys)[0] == f"your name_gait skips the pair {pair[0]}-{pair[1]}: compare all six pairs of legs."


def test_the_issue_s_trot_lookalike_is_named_none():
    phases = {"LH": 0, "LF": 220, "RH": 180, "RF": -40}
    assert skipping(("LF", "RF"))(phases) == "trot" and nb05.reference_name_gait(phases) == "none"
    assert any(case[1] == phases and case[-1] == "none" for case in nb05.name_cases())


def test_a_namer_using_strict_less_than_fails(capsys):
    assert nb05.check_name_gait(lambda phases, tolerance=45: right_name(phases, tolerance - 1e-9)) is False
    assert problems(capsys)[0].startswith("a difference exactly at the tolerance fits")


def test_a_namer_returning_the_last_fitting_pattern_not_the_first_fails(capsys):
    def last(phases, tolerance=45):
        hits = [name for name, pattern in nb05.GAIT_PATTERNS if all(
            abs(((phases[b] - phases[a]) - (pattern[b] - pattern[a]) + 180) % 360 - 180) <= tolerance
            for a, b in PAIRS)]
        return hits[-1] if hits else "none"
    assert nb05.check_name_gait(last) is False
    assert "expected 'pace', got 'walk'" in problems(capsys)[0]
