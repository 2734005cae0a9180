"""Self-check for notebook 01's exercise: a joint's target angle.

The student writes ``joint_target(t, max_angle, offset, phase, frequency)``:
``t`` in simulation steps (a number or an array), the angles in degrees as the
paper's genes are, ``frequency`` in rad/step; it returns radians. The check
compares it with ``Gait.targets`` on every joint of the four paper gaits, and
when it differs, names the usual mistake (degrees left unconverted, a scalar-only
``math.sin``, ...) by trying each mistake and seeing which one the answer matches.
"""

from __future__ import annotations

import numpy as np

from quadlib.gait import JOINT_NAMES, PAPER_GAITS, load_gait
from quadlib.course.selfcheck import check_function

TITLE = "joint_target"
T = np.arange(0.0, 210.0, 7.0)  # steps since control started: 30 times over a few cycles of each gait
SIGNATURE = "joint_target(t, max_angle, offset, phase, frequency)"


def _mistakes():
    """(message, what a function with that mistake returns) for the usual mistakes."""
    rad = np.radians
    return [
        ("you returned degrees: convert with np.radians (max_angle and offset are in degrees, "
         "and the target is in radians).",
         lambda t, a, o, p, f: o + a * np.sin(f * t + rad(p))),
        ("the phase is in degrees too: use np.radians(phase) inside the sine.",
         lambda t, a, o, p, f: rad(o) + rad(a) * np.sin(f * t + p)),
        ("nothing is converted: max_angle, offset and phase are all in degrees; "
         "convert each with np.radians (the phase is in degrees too).",
         lambda t, a, o, p, f: o + a * np.sin(f * t + p)),
        ("max_angle is in degrees too: multiply the sine by np.radians(max_angle).",
         lambda t, a, o, p, f: rad(o) + a * np.sin(f * t + rad(p))),
        ("offset is in degrees too: add np.radians(offset).",
         lambda t, a, o, p, f: o + rad(a) * np.sin(f * t + rad(p))),
        ("frequency is already in radians per step: use it as it is, without np.radians.",
         lambda t, a, o, p, f: rad(o) + rad(a) * np.sin(rad(f) * t + rad(p))),
        ("frequency is in radians per step, not cycles per step: no 2 * pi factor.",
         lambda t, a, o, p, f: rad(o) + rad(a) * np.sin(2 * np.pi * f * t + rad(p))),
        ("use np.sin, not np.cos: the paper's target is offset + max_angle * sin(frequency * t + phase).",
         lambda t, a, o, p, f: rad(o) + rad(a) * np.cos(f * t + rad(p))),
        ("max_angle scales the sine and offset is added to it: check the argument order "
         f"{SIGNATURE}.",
         lambda t, a, o, p, f: rad(a) + rad(o) * np.sin(f * t + rad(p))),
        ("the phase is added to the angle frequency * t, not to t: sin(frequency * t + phase).",
         lambda t, a, o, p, f: rad(o) + rad(a) * np.sin(f * (t + rad(p)))),
        ("the phase is added, not subtracted: sin(frequency * t + phase).",
         lambda t, a, o, p, f: rad(o) + rad(a) * np.sin(f * t - rad(p))),
    ]


def _cases():
    """(gait name, joint name, (max_angle, offset, phase, frequency), expected radians over T)."""
    for name in PAPER_GAITS:
        gait = load_gait(name)
        expected = gait.targets(T)
        for j, joint in enumerate(JOINT_NAMES):
            max_angle, offset, phase = map(float, gait.triplets[j])
            yield name, joint, (max_angle, offset, phase, gait.frequency), expected[:, j]


def _close(a, b) -> bool:
    return np.shape(a) == np.shape(b) and bool(np.allclose(a, b, rtol=1e-7, atol=1e-9))


def _as_values(result, where: str):
    """The student's result as a float array, or a message saying why it is not one."""
    if result is None:
        return None, f"{where} returned None: did you forget the `return`?"
    try:
        values = np.asarray(result, dtype=float)
    except (TypeError, ValueError):
        return None, f"{where} returned {type(result).__name__}, not numbers."
    return values, None


def _check_scalar(report, fn, params) -> bool:
    values, problem = _as_values(fn(10.0, *params), "for one time t = 10, your function")
    if problem:
        return report.fail(problem)
    return report.expect(values.size == 1 and np.isfinite(values).all(),
                         "it takes one time t and returns one number.",
                         f"for one time t = 10 it should return one finite number, got {values!r}.")


def _one_time_at_a_time(fn, params) -> np.ndarray:
    return np.array([float(np.asarray(fn(float(t), *params), dtype=float)) for t in T])


def _evaluate(fn, params):
    """The student's targets over T, and a problem if it cannot take an array of t.

    A function that cannot is then called one t at a time, so that its values
    are still checked and the student hears of all the mistakes at once.
    """
    try:
        values, problem = _as_values(fn(T.copy(), *params), f"for an array of {T.size} times, your function")
    except Exception as exc:  # scalar-only code (math.sin, `if t > ...`) fails on arrays
        problem = (f"your function does not accept arrays of t ({type(exc).__name__}: {exc}). "
                   "Use numpy: np.sin works on a whole array at once, math.sin takes one number.")
        return _one_time_at_a_time(fn, params), problem
    if values is None or values.shape != T.shape:
        problem = problem or (f"your function does not accept arrays of t: for {T.size} times it returned shape "
                              f"{values.shape}; it should return one target per time, shape {T.shape}.")
        values = _one_time_at_a_time(fn, params)
    return values, problem


def _diagnose(results) -> str:
    """Name the mistake the student's values match on every case, or show the first mismatch."""
    for message, mistaken in _mistakes():
        if all(_close(got, mistaken(T, *params)) for _, _, params, _, got in results):
            return message
    for gait, joint, (a, o, p, f), expected, got in results:
        bad = np.flatnonzero(~np.isclose(got, expected, rtol=1e-7, atol=1e-9))
        if bad.size:
            i = int(bad[0])
            return (f"the {gait} gait's joint {joint} (max_angle={a:.4g}, offset={o:.4g}, phase={p:.4g} deg, "
                    f"frequency={f:.4g} rad/step) at t = {T[i]:g}: expected {expected[i]:.6f} rad, "
                    f"got {got[i]:.6f}. The target is offset + max_angle * sin(frequency * t + phase), "
                    "with the angles converted from degrees to radians.")
    return "the values differ from Gait.targets."


def _body(fn):
    def body(report):
        cases = list(_cases())
        if not _check_scalar(report, fn, cases[0][2]):
            return
        results, vector_problem = [], None
        for gait, joint, params, expected in cases:
            got, problem = _evaluate(fn, params)
            vector_problem = vector_problem or problem
            results.append((gait, joint, params, expected, got))
        report.expect(vector_problem is None, "it accepts an array of t and returns one target per time.",
                      vector_problem or "")
        if all(_close(got, expected) for *_, expected, got in results):
            report.expect(True, f"it matches Gait.targets on all {len(JOINT_NAMES)} joints of the "
                                f"{len(PAPER_GAITS)} paper gaits ({', '.join(PAPER_GAITS)}).", "")
        else:
            report.fail(_diagnose(results))
    return body


def check_joint_target(joint_target) -> bool:
    """Check the student's ``joint_target``; prints what passes or what to fix, returns True if all pass."""
    return check_function(TITLE, joint_target, SIGNATURE, _body)
