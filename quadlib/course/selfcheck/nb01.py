"""Self-checks for notebook 01's exercises: a joint's target, the units, a firing order, a named gait's phases.

Exercise 1: the student writes ``joint_target(t, max_angle, offset, phase, frequency)``:
``t`` in simulation steps (a number or an array), the angles in degrees as the
paper's genes are, ``frequency`` in rad/step; it returns radians. The check
compares it with ``Gait.targets`` on every joint of the four paper gaits, and
when it differs, names the usual mistake (degrees left unconverted, a scalar-only
``math.sin``, ...) by trying each mistake and seeing which one the answer matches.
``check_joint_target_exact`` then asks for the paper's arithmetic, bit for bit.

Exercise 2 (``check_hertz``, ``check_per_step``, ``check_cycle_length``): the
conversions between rad/step, Hz at a world's time step, and steps per cycle.

Exercise 3 (``check_firing_order``, hidden ``check_firing_order_random``): the order in
which four leg phases fire the legs, with the step of each leg's first peak after t = 0.

Exercise 4 (``check_gait_phases``): the 8 joint phases of a named gait (pronk, pace,
trot, bound, walk), checked by the relations between the legs, not by one answer.

Exercise 5 (``check_mirror_gait``): the left-right mirror of a gait (each left leg's two
triplets swapped with the right leg's of the same end), on the four paper gaits.

Each ``use_...`` gives the cells below an exercise the student's function once it
passes its check, else the reference (``quadlib.course.selfcheck.yours_or_reference``).
"""

from __future__ import annotations

import math

import numpy as np

from quadlib.gait import JOINT_NAMES, LEGS, PAPER_GAITS, Gait, GaitError, load_gait
from quadlib.course.selfcheck import check_function, yours_or_reference

# library names that solve one of the notebook's exercises: the notebook's cells never mention them
SOLVED_BY = ("hz", "rad_per_step", "period_steps")

TITLE = "joint_target"
T = np.arange(0.0, 210.0, 7.0)  # steps since control started: 30 times over a few cycles of each gait
SIGNATURE = "joint_target(t, max_angle, offset, phase, frequency)"


def _radians(degrees):
    """The paper's conversion, in its order: degrees * math.pi / 180.0 (np.radians rounds differently)."""
    return degrees * math.pi / 180.0


CONVERT = "degrees * math.pi / 180.0"


def _mistakes():
    """(message, what a function with that mistake returns) for the usual mistakes."""
    rad = _radians
    return [
        ("you returned degrees: convert max_angle and offset with degrees * math.pi / 180.0 "
         "(the target is in radians).",
         lambda t, a, o, p, f: o + a * np.sin(f * t + rad(p))),
        (f"the phase is in degrees too: convert it ({CONVERT}) inside the sine.",
         lambda t, a, o, p, f: rad(o) + rad(a) * np.sin(f * t + p)),
        ("nothing is converted: max_angle, offset and phase are all in degrees; "
         f"convert each with {CONVERT}.",
         lambda t, a, o, p, f: o + a * np.sin(f * t + p)),
        ("max_angle is in degrees too: multiply the sine by max_angle * math.pi / 180.0.",
         lambda t, a, o, p, f: rad(o) + a * np.sin(f * t + rad(p))),
        ("offset is in degrees too: add offset * math.pi / 180.0.",
         lambda t, a, o, p, f: o + rad(a) * np.sin(f * t + rad(p))),
        ("frequency is already in radians per step: use it as it is, without converting it.",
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


NP_RADIANS = ("you converted with np.radians (or math.radians, np.deg2rad): it multiplies by a rounded pi / 180, "
              "so its last bits differ from the paper's degrees * math.pi / 180.0 on {count} of {total} joints "
              "(first: {first}). Write each conversion as degrees * math.pi / 180.0.")
LAST_BITS = ("close, but not bit for bit ({count} of {total} joints differ in their last bits, the first: {first}). "
             "Use the paper's arithmetic in its order: degrees * math.pi / 180.0, then "
             "np.sin(t * frequency + phase) * max_angle + offset. The walking body is chaotic: a last-bit "
             "difference in one target moves the Trot's 3D run by tenths of a metre.")


def _with_np_radians(t, a, o, p, f):
    return np.sin(np.asarray(t, dtype=float) * f + np.radians(p)) * np.radians(a) + np.radians(o)


def _last_bits(results) -> str:
    """For values close to the targets on every case: '' if bit for bit, else what differs and why."""
    differ = [f"{gait} {joint}" for gait, joint, _, expected, got in results if not np.array_equal(got, expected)]
    if not differ:
        return ""
    radians_like = all(np.array_equal(got, _with_np_radians(T, *params)) for _, _, params, _, got in results)
    return (NP_RADIANS if radians_like else LAST_BITS).format(count=len(differ), total=len(results), first=differ[0])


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


def _plain(values) -> str:
    """Numbers as plain text (no np.float64(...) or array(...)): one number, or a short list."""
    flat = np.ravel(values)
    shown = ", ".join(f"{float(v):.4g}" for v in flat[:5]) + (", ..." if flat.size > 5 else "")
    return shown if flat.size == 1 else f"[{shown}] (shape {np.shape(values)})"


def _described(result) -> str:
    """What the student returned, in words: plain numbers if it is numbers, else its type."""
    try:
        return _plain(np.asarray(result, dtype=float))
    except (TypeError, ValueError):
        return f"a {type(result).__name__}"


def _check_scalar(report, fn, params) -> bool:
    values, problem = _as_values(fn(10.0, *params), "for one time t = 10, your function")
    if problem:
        return report.fail(problem)
    return report.expect(values.size == 1 and np.isfinite(values).all(),
                         "it takes one time t and returns one number.",
                         f"for one time t = 10 it should return one finite number, got {_plain(values)}.")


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
        if not all(_close(got, expected) for *_, expected, got in results):
            report.fail(_diagnose(results))
            return
        bits = _last_bits(results)
        report.expect(not bits, f"it equals Gait.targets bit for bit on all {len(JOINT_NAMES)} joints of the "
                                f"{len(PAPER_GAITS)} paper gaits ({', '.join(PAPER_GAITS)}).", bits)
    return body


def check_joint_target(joint_target) -> bool:
    """Check the student's ``joint_target``; prints what passes or what to fix, returns True if all pass."""
    return check_function(TITLE, joint_target, SIGNATURE, _body)


# -- exercise 1, hidden part: the same rule on random joints ---------------------------------------
def _reference_joint_target(t, max_angle, offset, phase, frequency):
    """The original's arithmetic: degrees * math.pi / 180.0, then sin(t * f + phase) * amp + offset."""
    t = np.asarray(t, dtype=float)
    return np.sin(t * frequency + _radians(phase)) * _radians(max_angle) + _radians(offset)


def _random_cases(count: int, seed: int):
    """(label, joint, params, Gait.targets of that joint) for ``count`` random gaits' first joints (seeded)."""
    rng = np.random.default_rng(seed)
    for k in range(count):
        genes = np.concatenate([rng.uniform(0.02, 1.0, 1), [2.0], rng.uniform([0, -25, 0], [25, 25, 360], (8, 3)).ravel()])
        gait = Gait(genes)
        expected = gait.targets(T)
        for j in (0, 5):
            max_angle, offset, phase = map(float, gait.triplets[j])
            yield f"random gait {k + 1}", JOINT_NAMES[j], (max_angle, offset, phase, gait.frequency), expected[:, j]


def check_joint_target_exact(joint_target, count: int = 10, seed: int = 3) -> bool:
    """The same rule as ``check_joint_target`` (Gait.targets bit for bit) on random joints, seeded."""

    def make_body(fn):
        def body(report):
            results = []
            for gait, joint, params, expected in _random_cases(count, seed):
                got = np.asarray(fn(T.copy(), *params), dtype=float)
                if not _close(got, expected):
                    report.fail("the values are not yet right: pass the check above (check_joint_target) first.")
                    return
                results.append((gait, joint, params, expected, got))
            bits = _last_bits(results)
            report.expect(not bits, f"it equals the paper's arithmetic bit for bit on {len(results)} random joints.",
                          bits)
        return body

    return check_function("joint_target, random joints", joint_target, SIGNATURE, make_body)


def use_joint_target(joint_target):
    """The student's ``joint_target`` once it passes its check, else the reference."""
    return yours_or_reference("joint_target", joint_target, _reference_joint_target, check_joint_target)


# -- exercise 2: units ------------------------------------------------------------------------------
STEP = 1.0 / 240.0  # s: pybullet's default time step, the paper's
OTHER_STEP = 1.0 / 1000.0  # s: another world's time step, to see that it is used
FREQUENCIES = np.array([0.04, 0.12, 0.7616, 1.0])  # rad/step: Boogie, Trot, Speed Boat (rounded), the driver's bound


def _reference_hz(frequency, time_step=STEP):
    return np.asarray(frequency, dtype=float) / (2 * math.pi) / time_step


def _reference_rad_per_step(frequency_in_hertz, time_step=STEP):
    return 2 * math.pi * np.asarray(frequency_in_hertz, dtype=float) * time_step


def _reference_steps_per_cycle(frequency):
    return 2 * math.pi / np.asarray(frequency, dtype=float)


def _check_conversion(report, fn, reference, inputs, mistakes, what, cases="at 1/240 s and at 1/1000 s"):
    """Compare ``fn`` with ``reference`` on ``inputs`` (tuples of arguments); name a modelled mistake."""
    for args in inputs:
        got, problem = _as_values(fn(*args), f"{what}{args}")
        if problem:
            return report.fail(problem)
        expected = reference(*args)
        if got.shape != np.shape(expected):
            return report.fail(f"{what} for an array of {np.size(args[0])} values returned shape {got.shape}: "
                               "use numpy arithmetic so that an array in gives an array out.")
        if not np.allclose(got, expected, rtol=1e-9, atol=0):
            for message, mistaken in mistakes:
                if np.allclose(got, mistaken(*args), rtol=1e-9, atol=0):
                    return report.fail(message)
            shown = ", ".join(f"{a:.6g}" if np.ndim(a) == 0 else "array" for a in args)
            return report.fail(f"{what}({shown}): expected {np.ravel(expected)[0]:.6g}, got {np.ravel(got)[0]:.6g}.")
    return report.expect(True, f"{what} is right, for one value and an array, {cases}.", "")


def check_hertz(fn) -> bool:
    """``fn(frequency, time_step=1/240)``: rad/step -> Hz (cycles per second) at that time step."""
    inputs = [(0.12,), (FREQUENCIES,), (0.12, OTHER_STEP), (FREQUENCIES, OTHER_STEP)]
    mistakes = [
        ("one cycle is 2 pi rad: divide by 2 * pi as well (you gave rad per second).", lambda f, dt=STEP: f / dt),
        ("a time step is seconds per step: divide by it (frequency / (2 pi) cycles per step, / time_step "
         "steps... per second), do not multiply.", lambda f, dt=STEP: f * dt / (2 * math.pi)),
        ("use the time_step argument, not a fixed 240 steps per second: another world may step at 1/1000 s.",
         lambda f, dt=STEP: f * 240 / (2 * math.pi)),
    ]
    return check_function("hertz_of", fn, "hertz_of(frequency, time_step=1/240)",
                          lambda fn: lambda report: _check_conversion(
                              report, fn, _reference_hz, inputs, mistakes, "hertz_of"))


def check_per_step(fn) -> bool:
    """``fn(frequency_in_hertz, time_step=1/240)``: Hz -> rad/step at that time step."""
    hz = _reference_hz(FREQUENCIES)
    inputs = [(2.0,), (hz,), (2.0, OTHER_STEP), (hz, OTHER_STEP)]
    mistakes = [
        ("one cycle is 2 pi rad: multiply by 2 * pi as well (you gave cycles per step).", lambda h, dt=STEP: h * dt),
        ("a step lasts time_step seconds: multiply by it (rad per second * seconds per step), do not divide.",
         lambda h, dt=STEP: 2 * math.pi * h / dt),
        ("use the time_step argument, not a fixed 240 steps per second: another world may step at 1/1000 s.",
         lambda h, dt=STEP: 2 * math.pi * h / 240),
    ]
    return check_function("per_step_of", fn, "per_step_of(frequency_in_hertz, time_step=1/240)",
                          lambda fn: lambda report: _check_conversion(
                              report, fn, _reference_rad_per_step, inputs, mistakes, "per_step_of"))


def check_cycle_length(fn) -> bool:
    """``fn(frequency)``: rad/step -> simulation steps in one cycle."""
    inputs = [(0.12,), (FREQUENCIES,)]
    mistakes = [
        ("that is cycles per step: a cycle takes 2 pi / frequency steps (invert it).", lambda f: f / (2 * math.pi)),
        ("one cycle is 2 pi rad, not 1 rad: 2 * pi / frequency.", lambda f: 1 / f),
        ("the answer counts steps, not seconds: do not divide by 240.", lambda f: 2 * math.pi / f / 240),
    ]
    return check_function("cycle_length", fn, "cycle_length(frequency)",
                          lambda fn: lambda report: _check_conversion(
                              report, fn, _reference_steps_per_cycle, inputs, mistakes, "cycle_length",
                              "from the Boogie's 0.04 to the driver's bound of 1 rad/step"))


def use_hertz(fn):
    return yours_or_reference("hertz_of", fn, _reference_hz, check_hertz)


def use_per_step(fn):
    return yours_or_reference("per_step_of", fn, _reference_rad_per_step, check_per_step)


def use_cycle_length(fn):
    return yours_or_reference("cycle_length", fn, _reference_steps_per_cycle, check_cycle_length)


# -- exercise 3: a named gait's phases ---------------------------------------------------------------
# Per gait, the pairs of legs (paper order LH, LF, RH, RF) and the phase of the second minus the first, deg.
GAIT_RELATIONS = {
    "pronk": [("LH", "LF", 0), ("LH", "RH", 0), ("LH", "RF", 0)],
    "pace": [("LH", "LF", 0), ("RH", "RF", 0), ("LH", "RH", 180)],
    "trot": [("LH", "RF", 0), ("LF", "RH", 0), ("LH", "LF", 180)],
    "bound": [("LH", "RH", 0), ("LF", "RF", 0), ("LH", "LF", 180)],
    # the lateral-sequence walk: LH, then LF, RH, RF, each a quarter cycle later; firing later = a smaller phase
    "walk": [("LH", "LF", -90), ("LH", "RH", -180), ("LH", "RF", -270)],
}
GAIT_WORDS = {"pronk": "all four legs together", "pace": "the two legs of a side together, the sides opposite",
              "trot": "the diagonal pairs together (LH with RF, LF with RH), the pairs opposite",
              "bound": "the front pair together, the hind pair together, front and hind opposite",
              "walk": "one leg at a time in the order LH, LF, RH, RF, each a quarter cycle after the one before"}


def _reference_gait_phases(name):
    legs = {"pronk": (0, 0, 0, 0), "pace": (0, 0, 180, 180), "trot": (0, 180, 180, 0),
            "bound": (0, 180, 0, 180), "walk": (0, 270, 180, 90)}[name]
    return [float(phase % 360) for phase in legs for _ in ("prox", "dist")]


def _wrap(degrees: float) -> float:
    """An angle difference wrapped to [-180, 180)."""
    return (degrees + 180.0) % 360.0 - 180.0


def _order(leg_phases) -> list[str]:
    """The legs (paper order) in the order their sinusoids peak after t = 0: a larger phase peaks sooner."""
    return [leg for leg, _ in _reference_firing_order(leg_phases)]


def _check_one_gait(report, fn, name) -> bool:
    values, problem = _as_values(fn(name), f"gait_phases({name!r})")
    if problem:
        return report.fail(problem)
    if values.shape != (len(JOINT_NAMES),):
        return report.fail(f"gait_phases({name!r}) should give {len(JOINT_NAMES)} phases (deg), one per joint in "
                           f"the gene order {', '.join(JOINT_NAMES)}; got shape {values.shape}.")
    hips, knees = values[0::2], values[1::2]
    apart = [leg for leg, h, k in zip(LEGS, hips, knees) if abs(_wrap(k - h)) > 1e-6]
    if apart:
        return report.fail(f"{name}: give each leg's knee the same phase as its hip (the template bends both "
                           f"together); {', '.join(apart)} differ.")
    phase = dict(zip(LEGS, hips))
    for a, b, want in GAIT_RELATIONS[name]:
        got = _wrap(phase[b] - phase[a])
        if abs(got - _wrap(want)) > 1e-6:
            hint = ""
            if name == "walk":
                hint = (f" Yours fire in the order {', '.join(_order(hips))}: a joint with a larger phase is "
                        "further along its cycle, so it peaks SOONER; a leg that fires a quarter cycle later "
                        "needs 90 deg LESS phase.")
            return report.fail(f"{name} is {GAIT_WORDS[name]}: {b}'s phase minus {a}'s should be {_wrap(want):.0f} "
                               f"deg (mod 360), yours is {got:.0f} deg.{hint}")
    return report.expect(True, f"{name}: {GAIT_WORDS[name]}.", "")


def check_gait_phases(gait_phases) -> bool:
    """``gait_phases(name)`` gives 8 joint phases (deg) for "pronk", "pace", "trot", "bound" and "walk"."""

    def make_body(fn):
        def body(report):
            for name in GAIT_RELATIONS:
                if not _check_one_gait(report, fn, name):
                    return
        return body

    return check_function("gait_phases", gait_phases, "gait_phases(name)", make_body)


def use_gait_phases(gait_phases):
    return yours_or_reference("gait_phases", gait_phases, _reference_gait_phases, check_gait_phases)


# -- exercise 4: the order in which the legs fire ------------------------------------------------------
FIRING_SIGNATURE = "firing_order(leg_phases, frequency=0.04)"
FIRING_CASES = [  # (leg phases LH, LF, RH, RF in deg, frequency in rad/step)
    ((0, 90, 180, 270), 0.04),  # the diagonal-sequence walk of the notebook
    ((0, 270, 180, 90), 0.04),  # the lateral-sequence walk
    ((0, 180, 180, 0), 0.06),  # the trot: two pairs fire together
    ((45, 300, 120, 10), 0.12),  # phases on both sides of 90 deg: some peak only in the next cycle
    ((-90, 400, 720, 90), 0.1),  # negative phases and phases beyond 360 deg are the same phases mod 360
]


def _reference_firing_order(leg_phases, frequency=0.04):
    """(leg, step) for the 4 legs, by the step of each leg's first peak at t >= 0 (a tie keeps LH, LF, RH, RF).

    A leg peaks where frequency * t + phase = 90 deg (mod 360): at t = ((90 - phase) mod 360) deg / frequency.
    """
    peaks = {leg: ((90.0 - phase) % 360.0) * math.pi / 180.0 / frequency for leg, phase in zip(LEGS, leg_phases)}
    return sorted(peaks.items(), key=lambda item: item[1])


def _firing_mistakes():
    """(message, what a function with that mistake returns) for the usual mistakes."""
    def peaks_sorted(peak_of, reverse=False):
        return lambda phases, f: sorted(((leg, peak_of(p, f)) for leg, p in zip(LEGS, phases)),
                                        key=lambda item: item[1], reverse=reverse)
    rad = math.pi / 180.0
    return [
        ("you sorted by increasing phase: a larger phase is further along its cycle, so it peaks SOONER. "
         "A leg peaks where frequency * t + phase = 90 deg: at t = (90 - phase) / frequency.",
         peaks_sorted(lambda p, f: (p - 90.0) % 360.0 * rad / f)),
        ("a leg whose phase is past 90 deg has already peaked before t = 0: its first peak at t >= 0 is one "
         "cycle later. Wrap the angle still to go, (90 - phase) % 360, before dividing by the frequency.",
         peaks_sorted(lambda p, f: (90.0 - p) * rad / f)),
        ("the order is right but the steps are not: (90 - phase) is in degrees and the frequency in rad/step; "
         "convert the degrees to radians (* math.pi / 180) before dividing.",
         peaks_sorted(lambda p, f: (90.0 - p) % 360.0 / f)),
        ("a sine peaks at 90 deg, not at 0: the first peak is where frequency * t + phase = 90 deg (mod 360).",
         peaks_sorted(lambda p, f: (-p) % 360.0 * rad / f)),
    ]


def _as_pairs(result, where: str):
    """The student's result as [(leg, step), ...], or a message saying why it is not."""
    if result is None:
        return None, f"{where} returned None: did you forget the `return`?"
    try:
        pairs = [(str(leg), float(step)) for leg, step in result]
    except (TypeError, ValueError):
        return None, (f"{where} should return a list of 4 (leg, step) pairs, e.g. [('LF', 0.0), ('LH', 39.3), ...]; "
                      f"got {_described(result)}.")
    if sorted(leg for leg, _ in pairs) != sorted(LEGS):
        return None, f"{where} should give each of the legs {', '.join(LEGS)} once; got {[leg for leg, _ in pairs]}."
    return pairs, None


def _same_pairs(got, expected) -> bool:
    return ([leg for leg, _ in got] == [leg for leg, _ in expected]
            and np.allclose([s for _, s in got], [s for _, s in expected], rtol=1e-9, atol=1e-9))


def _check_firing_cases(report, fn, cases, what) -> bool:
    for phases, frequency in cases:
        where = f"firing_order({list(phases)}, frequency={frequency})"
        got, problem = _as_pairs(fn(list(phases), frequency), where)
        if problem:
            return report.fail(problem)
        expected = _reference_firing_order(phases, frequency)
        if _same_pairs(got, expected):
            continue
        for message, mistaken in _firing_mistakes():
            if _same_pairs(got, mistaken(phases, frequency)):
                return report.fail(f"{where}: {message}")
        if sorted(got, key=lambda item: item[1]) != got:
            return report.fail(f"{where}: list the legs by the step of their first peak, earliest first.")
        if np.allclose([dict(got)[leg] for leg in LEGS], [dict(expected)[leg] for leg in LEGS]):
            return report.fail(f"{where}: the steps are right but legs that peak at the same step should keep the "
                               f"order {', '.join(LEGS)} (sorted() keeps it).")
        shown = ", ".join(f"{leg} at {step:.1f}" for leg, step in expected)
        return report.fail(f"{where}: expected the first peaks {shown}; got "
                           + ", ".join(f"{leg} at {step:.1f}" for leg, step in got) + ".")
    return report.expect(True, what, "")


def check_firing_order(firing_order) -> bool:
    """``firing_order(leg_phases, frequency)``: (leg, step of its first peak) for the 4 legs, earliest first."""
    what = (f"it gives the legs' first peaks in order on {len(FIRING_CASES)} patterns (the two walks, the trot, "
            "phases past 90 deg, negative phases and phases beyond 360 deg).")
    return check_function("firing_order", firing_order, FIRING_SIGNATURE,
                          lambda fn: lambda report: _check_firing_cases(report, fn, FIRING_CASES, what))


def check_firing_order_random(firing_order, count: int = 40, seed: int = 1) -> bool:
    """The same on ``count`` random phase patterns and frequencies (seeded: the same draws every time)."""
    rng = np.random.default_rng(seed)
    cases = [(tuple(float(p) for p in rng.uniform(-360, 720, 4)), float(rng.uniform(0.02, 1.0)))
             for _ in range(count)]
    return check_function("firing_order, random patterns", firing_order, FIRING_SIGNATURE,
                          lambda fn: lambda report: _check_firing_cases(
                              report, fn, cases, f"it is right on {count} random phase patterns and frequencies."))


def use_firing_order(firing_order):
    return yours_or_reference("firing_order", firing_order, _reference_firing_order, check_firing_order)


# -- exercise 5: the left-right mirror of a gait -----------------------------------------------------------
MIRROR_SIGNATURE = "mirror_gait(gait)"
LEFT_RIGHT = [JOINT_NAMES.index(name.replace("L", "R", 1) if name[0] == "L" else name.replace("R", "L", 1))
              for name in JOINT_NAMES]  # per joint, the index of its mirror joint: LH-prox <-> RH-prox, ...


def _reference_mirror_gait(gait):
    """The gait with each left leg's triplets swapped with the right leg's of the same end (LH <-> RH, LF <-> RF)."""
    triplets = gait.triplets[LEFT_RIGHT]
    return Gait(np.concatenate([gait.genes[:2], triplets.ravel()]), name=f"{gait.name} mirrored")


def _swapped(gait, order):
    return np.concatenate([gait.genes[:2], gait.triplets[order].ravel()])


def _mirror_mistakes():
    """(message, the genes a function with that mistake returns) for the usual mistakes."""
    front_hind = [JOINT_NAMES.index(n[0] + {"H": "F", "F": "H"}[n[1]] + n[2:]) for n in JOINT_NAMES]
    hips_only = [LEFT_RIGHT[j] if JOINT_NAMES[j].endswith("prox") else j for j in range(len(JOINT_NAMES))]
    return [
        ("you swapped the front and hind legs (LH <-> LF): the mirror swaps LEFT and RIGHT, LH <-> RH and LF <-> RF.",
         lambda g: _swapped(g, front_hind)),
        ("you swapped only the hips: each leg's knee (dist) goes with its hip (prox).", lambda g: _swapped(g, hips_only)),
        ("you reversed the 8 joints: that swaps LH with RF and makes knees of hips; swap LH with RH and LF with RF, "
         "hip with hip and knee with knee.", lambda g: _swapped(g, list(range(len(JOINT_NAMES)))[::-1])),
        ("you returned the gait unchanged.", lambda g: np.asarray(g.genes, dtype=float)),
    ]


def _mirror_body(fn, gaits, what):
    def body(report):
        for name, gait in gaits:
            result = fn(gait)
            if result is None:
                return report.fail("mirror_gait returned None: did you forget the `return`?")
            try:
                genes = np.asarray(result if isinstance(result, Gait) else Gait(result), dtype=float)
            except (GaitError, TypeError, ValueError) as exc:
                return report.fail(f"mirror_gait should return a Gait (e.g. Gait(genes, name=...)); got "
                                   f"{type(result).__name__}: {exc}")
            expected = np.asarray(_reference_mirror_gait(gait), dtype=float)
            if np.array_equal(genes, expected):
                continue
            if not np.array_equal(genes[:2], expected[:2]):
                return report.fail(f"{name}: keep the frequency and the force (the first two genes): a mirror moves "
                                   "only the legs.")
            for message, mistaken in _mirror_mistakes():
                if np.array_equal(genes, mistaken(gait)):
                    return report.fail(f"{name}: {message}")
            wrong = [JOINT_NAMES[j] for j in range(len(JOINT_NAMES))
                     if not np.array_equal(genes[2 + 3 * j:5 + 3 * j], expected[2 + 3 * j:5 + 3 * j])]
            return report.fail(f"{name}: the joints {', '.join(wrong)} should have the triplets of their mirror joints "
                               f"({', '.join(JOINT_NAMES[LEFT_RIGHT[JOINT_NAMES.index(w)]] for w in wrong)}).")
        report.expect(True, what, "")
    return body


def check_mirror_gait(mirror_gait) -> bool:
    """``mirror_gait(gait)``: the gait with the left and right legs' triplets swapped, on the paper's gaits."""
    gaits = [(name, load_gait(name)) for name in PAPER_GAITS]
    what = f"it mirrors the {len(PAPER_GAITS)} paper gaits, LH <-> RH and LF <-> RF, hips and knees."
    return check_function("mirror_gait", mirror_gait, MIRROR_SIGNATURE, lambda fn: _mirror_body(fn, gaits, what))


def check_mirror_gait_random(mirror_gait, count: int = 20, seed: int = 2) -> bool:
    """The same on ``count`` random gaits (seeded), where every joint differs from every other."""
    rng = np.random.default_rng(seed)
    gaits = [(f"random gait {k + 1}", Gait(np.concatenate([rng.uniform(0.02, 1.0, 1), rng.uniform(0.5, 5.0, 1),
                                                           rng.uniform([0, -25, 0], [25, 25, 360], (8, 3)).ravel()])))
             for k in range(count)]
    what = f"it mirrors {count} random gaits."
    return check_function("mirror_gait, random gaits", mirror_gait, MIRROR_SIGNATURE,
                          lambda fn: _mirror_body(fn, gaits, what))


def use_mirror_gait(mirror_gait):
    return yours_or_reference("mirror_gait", mirror_gait, _reference_mirror_gait, check_mirror_gait)
