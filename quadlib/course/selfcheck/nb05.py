"""Self-checks for notebook 05's exercises: duty factors, a one-frequency phase estimate, naming a gait.

- ``check_duty_factor(fn)``: ``fn(contacts)`` takes a (samples, 4) boolean array (True
  while a foot touches the ground, legs LH, LF, RH, RF) and returns the four duty
  factors, fractions between 0 and 1.
- ``check_phase_estimate(fn)``: ``fn(x, t, frequency)`` takes one signal ``x`` sampled
  at steps ``t`` and the gait's frequency (rad/step) and returns ``(amplitude,
  phase_deg, explained)``: the sinusoid ``amplitude * sin(frequency * t + phase)`` read
  from the signal's Fourier coefficient at that one frequency, and the share of the
  signal's variance that this one sinusoid explains (0..1).
- ``check_name_gait(fn)``: ``fn(phases, tolerance)`` names the textbook pattern a table
  of four leg phases (deg) fits, all six pairs within ``tolerance`` deg: pronk, pace,
  trot, bound, walk, or "none".

Each check tries the usual mistakes and names the one the answer matches; ``use_...``
gives the cells below an exercise the student's function once it passes, else the
reference (and says which). ``compare_phase_estimates`` sets the student's estimate
beside the library's windowed one on real rollouts.
"""

from __future__ import annotations

import numpy as np

from quadlib.analysis.footfalls import duty_factors
from quadlib.analysis.phases import coupling, wrap_deg
from quadlib.analysis.sampling import TRANSIENT_STEPS
from quadlib.analysis.signals import leg_signals
from quadlib.analysis.synthetic import TEXTBOOK_PHASES, synthetic_rollout
from quadlib.course.selfcheck import check_function, yours_or_reference
from quadlib.gait import LEGS

# library functions that solve one of the notebook's exercises: the notebook never names them
SOLVED_BY = ("duty_factors", "rollout_duty_factors", "window_coefficients", "classify", "classify_rollout",
             "pattern_errors")
DUTY = "duty_factor"
PHASE = "phase_estimate"
NAME = "name_gait"
# (name, phase of each leg, deg): the textbook patterns of quadlib.analysis.phases and a walk in either
# sequence (each leg a quarter cycle after the one before, left and right half a cycle apart)
GAIT_PATTERNS = tuple((name, dict(zip(LEGS, phases))) for name, phases in TEXTBOOK_PHASES.items()) + (
    ("walk", {"LH": 0.0, "LF": 90.0, "RH": 180.0, "RF": 270.0}),
    ("walk", {"LH": 0.0, "LF": 270.0, "RH": 180.0, "RF": 90.0}),
)
LEG_PAIRS = tuple((a, b) for i, a in enumerate(LEGS) for b in LEGS[i + 1:])  # the six pairs


# -- duty factors ---------------------------------------------------------------------------------------
def contact_cases() -> list[np.ndarray]:
    """Contact arrays with known duty factors: hand-made, synthetic gaits and random."""
    hand = np.array([[1, 0, 1, 1], [1, 0, 0, 1], [0, 0, 1, 1], [1, 0, 0, 1]], dtype=bool)
    rng = np.random.default_rng(5)
    return [hand, synthetic_rollout("trot", duty=0.3).foot_contacts,
            synthetic_rollout("pace", duty=0.7, frequency=0.3).foot_contacts, rng.random((50, 4)) < 0.4]


def _duty_mistakes():
    return [
        ("you returned one number: give one duty factor per foot, averaging over time (axis=0) only.",
         lambda c: np.array(c.mean())),
        ("you averaged across the feet (one number per sample): average over time instead, axis=0.",
         lambda c: c.mean(axis=1)),
        ("you counted the samples in contact: divide by the number of samples, a duty factor is a fraction.",
         lambda c: c.sum(axis=0)),
        ("that is the fraction of time in the air: the duty factor is the fraction on the ground.",
         lambda c: 1 - c.mean(axis=0)),
        ("a duty factor is a fraction between 0 and 1, not a percentage.",
         lambda c: 100 * c.mean(axis=0)),
    ]


def _duty_body(fn):
    def body(report):
        cases = contact_cases()
        answers = []
        for c in cases:
            result = fn(c.copy())
            if result is None:
                return report.fail("your function returned None: did you forget the `return`?")
            answers.append(np.asarray(result, dtype=float))
        right = [c.mean(axis=0) for c in cases]
        if all(a.shape == r.shape and np.allclose(a, r) for a, r in zip(answers, right)):
            report.expect(True, f"it gives the four duty factors of {len(cases)} contact patterns "
                                "(hand-made, a trot, a pace and a random one).", "")
            return
        for message, mistaken in _duty_mistakes():
            if all(a.shape == np.shape(m) and np.allclose(a, m) for a, m in
                   zip(answers, (mistaken(c) for c in cases))):
                return report.fail(message)
        for c, a, r in zip(cases, answers, right):
            if a.shape != r.shape:
                return report.fail(f"for {c.shape[0]} samples of 4 feet you returned shape {a.shape}; expected (4,).")
            if not np.allclose(a, r):
                return report.fail(f"for the pattern with duty factors {np.round(r, 3).tolist()} you returned "
                                   f"{np.round(a, 3).tolist()}.")
    return body


def check_duty_factor(duty_factor) -> bool:
    """Check the student's ``duty_factor(contacts)``; prints what passes or what to fix."""
    return check_function(DUTY, duty_factor, "duty_factor(contacts)", _duty_body)


def _reference_duty_factor(contacts):
    return duty_factors(contacts)


def use_duty_factor(fn):
    """The duty factor the notebook goes on with: the student's once it passes, else the library's."""
    return yours_or_reference(DUTY, fn, _reference_duty_factor, check_duty_factor)


# -- the one-frequency phase estimate -------------------------------------------------------------------
def reference_phase_estimate(x, t, frequency):
    """(amplitude, phase_deg, explained) of ``x`` at ``frequency`` rad/step, from one Fourier coefficient.

    ``c = 2 mean((x - mean x) exp(-i frequency t))``: for ``x = A sin(frequency t + phase)``
    over whole cycles ``c = -i A exp(i phase)``, so the amplitude is ``|c|`` and the
    phase the angle of ``i c`` (deg, [-180, 180)). A sinusoid of amplitude A has
    variance A^2 / 2: ``explained`` is that over the signal's variance, capped at 1.
    """
    x, t = np.asarray(x, dtype=float), np.asarray(t, dtype=float)
    x = x - x.mean()
    c = 2 * np.mean(x * np.exp(-1j * frequency * t))
    variance = float(np.mean(x ** 2))
    explained = min(abs(c) ** 2 / 2 / variance, 1.0) if variance > 0 else 0.0
    return float(abs(c)), float(wrap_deg(np.degrees(np.angle(1j * c)))), float(explained)


def _steps(start=240, stop=2300, every=1):
    return np.arange(start, stop + 1, every, dtype=float)


def phase_cases() -> list[tuple]:
    """(what the case shows, x, t, frequency, (amplitude, phase_deg, explained) expected)."""
    rng = np.random.default_rng(11)
    t, t2 = _steps(), _steps(every=2)
    noise = rng.normal(scale=np.sqrt(0.5), size=t.size)
    cases = [
        ("a pure sinusoid, 20 mm at phase 40 deg", 0.02 * np.sin(0.12 * t + np.radians(40)), t, 0.12),
        ("the same on an offset of 0.15 m (remove the mean first)",
         0.15 + 0.02 * np.sin(0.12 * t + np.radians(40)), t, 0.12),
        ("phase -150 deg at the Speed Boat's 0.755 rad/step", 1.5 * np.sin(0.755 * t + np.radians(-150)), t, 0.755),
        ("a cosine (phase 90 deg) sampled every 2 steps", 3.0 * np.cos(0.2 * t2), t2, 0.2),
        ("noise as strong as the sinusoid: it explains about half", np.sin(0.12 * t + 1.0) + noise, t, 0.12),
        ("a sinusoid at another frequency: nearly nothing at this one", np.sin(0.3 * t + 0.5), t, 0.12),
    ]
    return [(label, x, tt, f, reference_phase_estimate(x, tt, f)) for label, x, tt, f in cases]


def _phase_variants():
    """(message, function): the usual mistakes, each a whole wrong estimate."""
    def variant(amplitude=lambda c: abs(c), phase=lambda c: np.degrees(np.angle(1j * c)), demean=True,
                explained=lambda a, v: a ** 2 / 2 / v, sign=-1):
        def estimate(x, t, f):
            x, t = np.asarray(x, float), np.asarray(t, float)
            x = x - x.mean() if demean else x
            c = 2 * np.mean(x * np.exp(sign * 1j * f * t))
            v = float(np.mean((x - x.mean()) ** 2))
            return float(amplitude(c)), float(wrap_deg(phase(c))), float(explained(amplitude(c), v))
        return estimate

    return [
        ("your phase is 90 deg behind: the angle of the coefficient is the phase of a cosine. The gait's "
         "signal is A sin(w t + phase) = A cos(w t + phase - 90 deg): turn c by 90 deg (the angle of 1j * c).",
         variant(phase=lambda c: np.degrees(np.angle(c)))),
        ("your phases have the wrong sign: multiply by exp(-1j * frequency * t) (minus), the usual Fourier "
         "coefficient.", variant(sign=+1)),
        ("your amplitude is half the sinusoid's: the coefficient is 2 * mean(x exp(-i w t)) (a sinusoid's "
         "energy is split between +w and -w).", variant(amplitude=lambda c: abs(c) / 2)),
        ("remove the signal's mean before taking the coefficient: over a record that is not a whole number "
         "of cycles an offset leaks into it.", variant(demean=False)),
        ("a sinusoid of amplitude A has variance A^2 / 2: explained = (A^2 / 2) / variance, not A^2 / variance.",
         variant(explained=lambda a, v: a ** 2 / v)),
        ("explained is a share of the variance (A^2 / 2 over the variance), not of the standard deviation.",
         variant(explained=lambda a, v: a / np.sqrt(2 * v))),
    ]


def _close(got, expected) -> bool:
    (a, p, e), (ra, rp, re) = got, expected
    return (np.isclose(a, ra, rtol=0.02, atol=1e-9) and abs(float(wrap_deg(p - rp))) <= 2.0
            and abs(e - re) <= 0.03)


def _three_numbers(value):
    if value is None:
        return None, "your function returned None: did you forget the `return`?"
    try:
        numbers = [float(v) for v in value]
    except (TypeError, ValueError):
        return None, f"return three numbers (amplitude, phase_deg, explained), got {type(value).__name__}"
    if len(numbers) != 3:
        return None, f"return three numbers (amplitude, phase_deg, explained), got {len(numbers)}"
    return numbers, None


def _phase_body(fn):
    def body(report):
        cases, got = phase_cases(), []
        for label, x, t, f, _ in cases:
            numbers, problem = _three_numbers(fn(x.copy(), t.copy(), f))
            if problem:
                return report.fail(problem)
            got.append(numbers)
        if all(_close(g, case[-1]) for g, case in zip(got, cases)):
            for (label, *_, (a, p, e)) in cases:
                report.expect(True, f"{label}: amplitude {a:.3g}, phase {p:.0f} deg, explains {e:.2f}", "")
            return
        if all(abs(float(wrap_deg(np.degrees(g[1]) - case[-1][1]))) <= 2.0 for g, case in zip(got, cases)):
            return report.fail("your phase is in radians: give it in degrees (np.degrees).")
        for message, mistaken in _phase_variants():
            if all(_close(g, mistaken(x, t, f)) for g, (_, x, t, f, _) in zip(got, cases)):
                return report.fail(message)
        for g, (label, _, _, _, (a, p, e)) in zip(got, cases):
            if not _close(g, (a, p, e)):
                return report.fail(f"for {label}: expected amplitude {a:.4g}, phase {p:.1f} deg, explained "
                                   f"{e:.3f}; got {g[0]:.4g}, {g[1]:.1f} deg, {g[2]:.3f}.")
    return body


def check_phase_estimate(phase_estimate) -> bool:
    """Check the student's ``phase_estimate(x, t, frequency)``; prints what passes or what to fix."""
    return check_function(PHASE, phase_estimate, "phase_estimate(x, t, frequency)", _phase_body)


def use_phase_estimate(fn):
    """The phase estimate the notebook goes on with: the student's once it passes, else the reference."""
    return yours_or_reference(PHASE, fn, reference_phase_estimate, check_phase_estimate)


def analysed_foot_swing(run, transient_steps: int = TRANSIENT_STEPS):
    """(x (n, 4) m, t (n,) steps since control started): each foot's fore-aft swing after the transient."""
    since = run.step_index - run.settle_steps
    keep = (since >= transient_steps) & (since % run.sample_every == 0)
    return leg_signals(run, "foot")[keep], since[keep].astype(float)


def leg_rhythms(run, estimate) -> dict:
    """leg -> (amplitude m, phase_deg, explained) of the foot swing at the gait's frequency, by ``estimate``."""
    x, t = analysed_foot_swing(run)
    return {leg: tuple(estimate(x[:, k], t, run.gait.frequency)) for k, leg in enumerate(LEGS)}


def compare_phase_estimates(estimate, runs) -> list[dict]:
    """Print, gait by gait, each leg's phase relative to LH by ``estimate`` and by the library's windowed one.

    The library (``quadlib.analysis.phases``) averages Hann-windowed coefficients over
    windows of 2 cycles; the exercise takes one coefficient over the whole record. Returns
    the rows printed: gait, leg, yours, the library's (deg), and the explained shares.
    """
    rows = []
    for name, run in runs.items():
        yours = leg_rhythms(run, estimate)
        library = coupling(run).legs
        for leg in LEGS:
            rows.append({"gait": name, "leg": leg,
                         "yours_deg": float(wrap_deg(yours[leg][1] - yours["LH"][1])),
                         "library_deg": float(wrap_deg(library[leg].phase_deg - library["LH"].phase_deg)),
                         "yours_explained": float(yours[leg][2]), "library_explained": library[leg].periodicity})
    print(f"{'gait':>10} {'leg':>3}  {'phase - LH (deg): yours':>24} {'library':>8}   explained: yours  library")
    for r in rows:
        print(f"{r['gait']:>10} {r['leg']:>3}  {r['yours_deg']:24.0f} {r['library_deg']:8.0f}   "
              f"{r['yours_explained']:16.2f} {r['library_explained']:8.2f}")
    worst = max(abs(float(wrap_deg(r["yours_deg"] - r["library_deg"]))) for r in rows)
    print(f"largest difference between the two phase estimates: {worst:.1f} deg")
    return rows


# -- naming a gait from its phase table -----------------------------------------------------------------
def reference_name_gait(phases, tolerance=45.0):
    """The first of ``GAIT_PATTERNS`` whose six pair differences are all within ``tolerance`` deg, else "none"."""
    for name, pattern in GAIT_PATTERNS:
        worst = max(abs(float(wrap_deg((phases[b] - phases[a]) - (pattern[b] - pattern[a]))))
                    for a, b in LEG_PAIRS)
        if worst <= tolerance:
            return name
    return "none"


def _table(lh, lf, rh, rf):
    return {"LH": lh, "LF": lf, "RH": rh, "RF": rf}


def name_cases() -> list[tuple]:
    """(what the case shows, phases, tolerance, expected name)."""
    return [
        ("a trot shifted by 30 deg (only differences count)", _table(30, 210, 210, 30), 45, "trot"),
        ("a pace, each leg up to 25 deg off", _table(10, -15, 190, 165), 45, "pace"),
        ("a bound across the +/-180 seam", _table(170, -15, 175, -5), 45, "bound"),
        ("a pronk, legs within 20 deg", _table(5, -10, 10, -5), 45, "pronk"),
        ("a walk, diagonal sequence (a hind foot, then the other side's front foot)",
         _table(0, 90, 180, 270), 45, "walk"),
        ("a walk, lateral sequence (a hind foot, then its own side's front foot)",
         _table(10, -80, 185, 95), 45, "walk"),
        ("phases written 0..360 (350 is -10)", _table(350, 170, 175, 355), 45, "trot"),
        ("a trot whose LF and RH are 40 deg off in opposite ways (LF-RH is 80 off)",
         _table(0, 220, 140, 0), 45, "none"),
        ("a trot 30 deg off, at a tolerance of 20 deg", _table(0, 150, 180, 0), 20, "none"),
        ("the same at 45 deg", _table(0, 150, 180, 0), 45, "trot"),
        ("one side paces, the other does not (the paper's Pacing)", _table(0, 10, 120, 175), 45, "none"),
        ("a trot whose LF-RF pair alone is 80 deg off", _table(0, 220, 180, -40), 45, "none"),
        ("a trot 45 deg off in its LF pairs (exactly at the tolerance fits)", _table(0, 225, 180, 0), 45, "trot"),
        ("a walk at a tolerance of 90 deg, where a pace fits too (the first pattern that fits wins)",
         _table(0, 90, 180, 270), 90, "pace"),
    ] + [(f"a trot whose {a}-{b} pair alone is 60 deg off", _one_pair_off(a, b), 45, "none") for a, b in LEG_PAIRS]


def _one_pair_off(a: str, b: str) -> dict:
    """A textbook trot with leg a turned +30 deg and leg b -30 deg: only the pair a-b is off by more than 45."""
    phases = dict(zip(LEGS, (0.0, 180.0, 180.0, 0.0)))
    phases[a] += 30.0
    phases[b] -= 30.0
    return phases


def _name_variants():
    def from_lh(phases, tolerance=45.0):
        for name, pattern in GAIT_PATTERNS:
            if all(abs(float(wrap_deg((phases[b] - phases["LH"]) - (pattern[b] - pattern["LH"])))) <= tolerance
                   for b in LEGS[1:]):
                return name
        return "none"

    def unwrapped(phases, tolerance=45.0):
        for name, pattern in GAIT_PATTERNS:
            if all(abs((phases[b] - phases[a]) - (pattern[b] - pattern[a])) <= tolerance for a, b in LEG_PAIRS):
                return name
        return "none"

    def absolute(phases, tolerance=45.0):
        for name, pattern in GAIT_PATTERNS:
            if all(abs(float(wrap_deg(phases[leg] - pattern[leg]))) <= tolerance for leg in LEGS):
                return name
        return "none"

    def skipping(pair):
        def namer(phases, tolerance=45.0):
            for name, pattern in GAIT_PATTERNS:
                if all(abs(float(wrap_deg((phases[b] - phases[a]) - (pattern[b] - pattern[a])))) <= tolerance
                       for a, b in LEG_PAIRS if (a, b) != pair):
                    return name
            return "none"
        return namer

    def strictly_within(phases, tolerance=45.0):
        return reference_name_gait(phases, tolerance - 1e-9)

    def best_fit(phases, tolerance=45.0):
        errors = {name: max(abs(float(wrap_deg((phases[b] - phases[a]) - (pattern[b] - pattern[a]))))
                            for a, b in LEG_PAIRS) for name, pattern in GAIT_PATTERNS}
        name = min(errors, key=errors.get)
        return name if errors[name] <= tolerance else "none"

    return [
        ("compare all six pairs, not only each leg with LH: two legs can each be within the tolerance of LH "
         "and still be twice the tolerance apart from each other.", from_lh),
    ] + [(f"your name_gait skips the pair {a}-{b}: compare all six pairs of legs.", skipping((a, b)))
         for a, b in LEG_PAIRS] + [
        ("a difference exactly at the tolerance fits: use <=, not <.", strictly_within),
        ("return the *first* pattern in GAIT_PATTERNS that fits, not the one that fits best.", best_fit),
        ("wrap each angle difference into [-180, 180) before comparing it with the tolerance: 350 deg and "
         "-10 deg are the same phase.", unwrapped),
        ("compare phase *differences*, not the phases themselves: a gait shifted in time (every phase plus "
         "30 deg) is the same gait.", absolute),
        ("use the tolerance you are given: the check calls your function with other tolerances than 45 deg.",
         lambda phases, tolerance=45.0: reference_name_gait(phases)),
    ]


def _name_body(fn):
    def body(report):
        got = []
        for label, phases, tolerance, expected in name_cases():
            value = fn(dict(phases), tolerance)
            if value is None:
                return report.fail("your function returned None: did you forget the `return`?")
            got.append(value)
        right = [case[-1] for case in name_cases()]
        if got == right:
            for label, _, tolerance, expected in name_cases():
                report.expect(True, f"{label} (tolerance {tolerance} deg): {expected}", "")
            return
        for message, mistaken in _name_variants():
            if got == [mistaken(dict(p), tol) for _, p, tol, _ in name_cases()]:
                return report.fail(message)
        for g, (label, phases, tolerance, expected) in zip(got, name_cases()):
            if g != expected:
                return report.fail(f"for {label}, phases {phases} at tolerance {tolerance} deg: expected "
                                   f"{expected!r}, got {g!r}.")
    return body


def check_name_gait(name_gait) -> bool:
    """Check the student's ``name_gait(phases, tolerance)``; prints what passes or what to fix."""
    return check_function(NAME, name_gait, "name_gait(phases, tolerance)", _name_body)


def use_name_gait(fn):
    """The gait namer the notebook goes on with: the student's once it passes, else the reference."""
    return yours_or_reference(NAME, fn, reference_name_gait, check_name_gait)
