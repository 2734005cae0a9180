"""Self-checks for notebook 05's exercises: a duty factor, and the forward-only fitness.

- ``check_duty_factor(fn)``: ``fn(contacts)`` takes a (samples, 4) boolean array (True
  while a foot touches the ground, legs LH, LF, RH, RF) and returns the four duty
  factors, fractions between 0 and 1.
- ``check_forward_fitness(fn)``: ``fn(x, y)`` is the paper's text's "x distance - y
  distance", x - |y| (m), which, unlike its code's |x| - |y|, does not reward walking
  backwards.

Each check tries the usual mistakes and names the one the answer matches.
"""

from __future__ import annotations

import numpy as np

from quadlib.analysis.synthetic import synthetic_rollout
from quadlib.course.selfcheck import check_function
from quadlib.worlds.world3d import original_final_positions

DUTY = "duty_factor"
FITNESS = "forward_fitness"
# final (x, y) of the four paper gaits, m: the original simulator's own, which quadlib's 3D world gives
PAPER_FINAL_XY = {name: (round(xyz[0], 3), round(xyz[1], 3)) for name, xyz in original_final_positions().items()}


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


def _fitness_mistakes():
    return [
        ("that is the paper's code, |x| - |y|: it rewards walking backwards as much as forwards. The text's "
         "'x distance - y distance' keeps the sign of x: x - |y|.",
         lambda x, y: abs(x) - abs(y)),
        ("a drift to either side should cost: subtract |y|, not y (a gait drifting to -y would gain).",
         lambda x, y: x - y),
        ("a drift to the side is subtracted, not added: x - |y|.", lambda x, y: x + abs(y)),
        ("that is the distance from the start, sqrt(x^2 + y^2): it does not care which way the body went.",
         lambda x, y: float(np.hypot(x, y))),
    ]


def _fitness_cases():
    return list(PAPER_FINAL_XY.items()) + [("forward", (2.0, 0.5)), ("forward, drifting right", (1.0, -0.25))]


def _fitness_body(fn):
    def body(report):
        got = {}
        for name, (x, y) in _fitness_cases():
            value = fn(x, y)
            if value is None:
                return report.fail("your function returned None: did you forget the `return`?")
            got[name] = float(value)
        if all(np.isclose(got[name], x - abs(y)) for name, (x, y) in _fitness_cases()):
            report.expect(True, "it is x - |y| on the four paper gaits' final positions and two forward walks.", "")
            report.expect(True, "every paper gait scores below zero with it: they all walk backwards (-x).", "")
            return
        for message, mistaken in _fitness_mistakes():
            if all(np.isclose(got[name], mistaken(x, y)) for name, (x, y) in _fitness_cases()):
                return report.fail(message)
        name, (x, y) = next((n, xy) for n, xy in _fitness_cases() if not np.isclose(got[n], xy[0] - abs(xy[1])))
        report.fail(f"for {name} ending at x = {x}, y = {y} m: expected {x - abs(y):.3f}, got {got[name]:.3f}.")
    return body


def check_forward_fitness(forward_fitness) -> bool:
    """Check the student's ``forward_fitness(x, y)``; prints what passes or what to fix."""
    return check_function(FITNESS, forward_fitness, "forward_fitness(x, y)", _fitness_body)
