"""Self-checks for notebook 02's exercises: the servo law, one leg built in pymunk in three steps, the feet's slip,
and one change that makes the Trot walk farther in 2D.

``check_servo_velocity``: the student's ``servo_velocity(angle, velocity, target, force, inertia,
dt, gain)``, pybullet's position control as a velocity request clamped by the force, against the
reference law on chosen inputs; ``check_servo_matches_pymunk`` drives it step after step beside the
walker's own servo (``quadlib.worlds.walker2d.servo_response``).
One leg in three steps, each checked on its own: ``check_leg_segment`` (a body and its capsule:
mass, moment, origin, segment ends, radius, friction, group, on two segments), ``check_leg_pivots``
(the hip and knee pivots, on two legs) and ``check_leg_motors`` (the two GearJoints, parent first;
then a leg built with them is dropped on a ground and its hip driven). ``assemble_leg`` puts the
three steps together.
``check_foot_slip``: the student's ``foot_slip(x, angle, down, radius)`` on made-up feet whose
answer is known (rolling, sliding, lifted), and ``check_foot_slip_on_a_run`` on a real rollout.
``check_distance_and_speed``: the student's ``distance_and_speed(x, dt, window)`` (distance, mean
speed and the fastest ``window`` seconds of a torso's path) on made-up paths whose answer is known;
``check_distance_and_speed_on_a_run`` on a real rollout's torso path.

``make_farther``: the student writes ``make_farther(trot)``: it returns the Trot with exactly one
gene changed (``trot.with_gene(name, value)``), within the bounds a motor and the
paper's driver allow, so that the gait goes at least ``MARGIN`` m farther than
the Trot in the 2D world (distance = |final x|, the paper's |x| - |y| with no y).
The check runs both gaits in ``World2D`` and answers with what went wrong.
"""

from __future__ import annotations

import math

import numpy as np

from quadlib.bounds import PAPER_ANGLE_MAX, PAPER_FORCE_MAX, PAPER_PHASE_MAX
from quadlib.gait import GENE_NAMES, N_GENES, Gait, GaitError, load_gait
from quadlib.course.selfcheck import check_function, run_check, yours_or_reference

# library names that solve one of the notebook's exercises: the notebook's cells never mention them
SOLVED_BY = ("build_walker", "leg_layout")

TITLE = "make_farther"
MARGIN = 1.0  # m farther than the Trot: well clear of a lucky wobble
FREQUENCY_MAX = 1.0  # rad/step: the paper's driver's bound on the frequency


def _limits(index: int) -> tuple[float, float, str]:
    """(low, high, why) for one gene in this exercise."""
    name = GENE_NAMES[index]
    if name == "frequency":
        return 0.0, FREQUENCY_MAX, "the paper's driver bounds the frequency by 1 rad/step"
    if name == "force":
        return 0.0, PAPER_FORCE_MAX, "the paper's motors give at most 5 N*m"
    if name.endswith(".phase"):
        return -PAPER_PHASE_MAX, PAPER_PHASE_MAX, "a phase beyond 360 deg is the same phase again"
    return -PAPER_ANGLE_MAX, PAPER_ANGLE_MAX, "the paper keeps angles within 25 deg so the legs stay under the body"


def _distance(gait: Gait, world) -> tuple[float, bool]:
    rollout = world.rollout(gait, sample_every=50)
    return abs(float(rollout.final_position[0])), rollout.fell


def _as_gait(result, report):
    if result is None:
        report.fail("make_farther returned None: did you forget the `return`?")
        return None
    if isinstance(result, Gait):
        return result
    try:
        return Gait(result)
    except GaitError as exc:
        report.fail(f"make_farther should return a Gait (e.g. trot.with_gene('force', 4.0)); "
                    f"what it returned is not one: {exc}")
        return None


def check_farther(make_farther, world=None) -> bool:
    """Call ``make_farther(load_gait("trot"))`` and check its gait; prints what it finds."""

    def body(report):
        from quadlib.worlds.world2d import World2D

        w = World2D() if world is None else world
        trot = load_gait("trot")
        gait = _as_gait(make_farther(load_gait("trot")), report)
        if gait is None:
            return
        changed = [i for i in range(N_GENES) if not np.isclose(gait.genes[i], trot.genes[i], rtol=0, atol=1e-12)]
        if not report.expect(len(changed) == 1, f"one gene changed: {_names(changed)}",
                             _count_message(changed)):
            return
        i = changed[0]
        low, high, why = _limits(i)
        value = float(gait.genes[i])
        if GENE_NAMES[i] == "frequency" and value <= 0:
            report.fail(f"frequency = {value:.4g}: with no frequency the sinusoids stand still, and nothing walks. "
                        "Pick a frequency > 0 rad/step.")
            return
        if not report.expect(low <= value <= high,
                             f"{GENE_NAMES[i]} = {value:.4g} is within [{low:g}, {high:g}]",
                             f"{GENE_NAMES[i]} = {value:.4g} is outside [{low:g}, {high:g}]: {why}. "
                             "Find a value inside the range."):
            return
        base, _ = _distance(trot, w)
        far, fell = _distance(gait, w)
        if not report.expect(not fell, "it ends on its feet",
                             f"it went {far:.2f} m but ended upside down: a fall is no walk. Try a gentler value."):
            return
        report.expect(far >= base + MARGIN,
                      f"it went {far:.2f} m, the Trot {base:.2f} m ({far / max(base, 1e-9):.0f} x as far)",
                      _short_message(far, base, GENE_NAMES[i]))

    return run_check(TITLE, body)


def _names(indices) -> str:
    return ", ".join(GENE_NAMES[i] for i in indices)


def _count_message(changed) -> str:
    if not changed:
        return ("nothing changed: the gait you returned is the Trot itself. Use trot.with_gene(name, value), "
                "e.g. trot.with_gene('force', 4.0).")
    return (f"you changed {len(changed)} genes ({_names(changed)}): change just one, so that you know which "
            "change made the difference.")


def _short_message(far: float, base: float, name: str) -> str:
    if far <= base:
        return (f"it went {far:.2f} m, no farther than the Trot's {base:.2f} m. Look at the heat map: at the "
                f"Trot's force, which frequencies go far? (You changed {name}.)")
    return (f"it went {far:.2f} m against the Trot's {base:.2f} m: farther, but by less than {MARGIN:g} m. "
            "The heat map has cells several metres farther: try another value.")


def _reference_make_farther(trot):
    return trot.with_gene("frequency", 0.18)  # a bright row of the saved force x frequency map


def use_make_farther(make_farther):
    """The student's ``make_farther`` once it passes its check, else the reference (frequency 0.18 rad/step)."""
    return yours_or_reference("make_farther", make_farther, _reference_make_farther, check_farther)


# -- the servo law -----------------------------------------------------------------------------------
STEP = 1.0 / 240.0  # s
GAIN = 0.1  # pybullet's default positionGain
SERVO_SIGNATURE = "servo_velocity(angle, velocity, target, force, inertia, dt=1/240, gain=0.1)"
# (angle rad, velocity rad/s, target rad, force N*m, inertia kg m^2): torque to spare, clamped up, clamped down,
# on target but moving (the motor brakes), a heavier body
SERVO_CASES = [(0.0, 0.0, 0.3, 10.0, 0.006), (0.0, 0.0, 0.3, 0.05, 0.006), (0.2, 1.0, -0.3, 0.05, 0.006),
               (0.3, 2.0, 0.3, 10.0, 0.006), (0.1, -0.5, 0.4, 0.2, 0.05), (-0.2, 0.0, 0.1, 0.001, 0.0002)]


def _reference_servo_velocity(angle, velocity, target, force, inertia, dt=STEP, gain=GAIN):
    wanted = gain * (target - angle) / dt
    limit = force * dt
    impulse = np.clip(inertia * (wanted - velocity), -limit, limit)
    return velocity + impulse / inertia


def _servo_mistakes():
    ref = _reference_servo_velocity
    return [
        ("the force is a torque limit: clamp the motor's impulse inertia * (wanted - velocity) to +/- force * dt "
         "(you return the request itself, as if the motor had any torque).",
         lambda a, v, t, f, i, dt=STEP, g=GAIN: g * (t - a) / dt),
        ("the error is target - angle: a joint short of its target must speed up towards it.",
         lambda a, v, t, f, i, dt=STEP, g=GAIN: ref(t, v, a, f, i, dt, g)),
        ("the request closes gain (0.1) of the error in one step of dt: gain * (target - angle) / dt.",
         lambda a, v, t, f, i, dt=STEP, g=GAIN: ref(a, v, t, f, i, dt, 1.0)),
        ("a velocity is an angle per second: divide the error by dt (gain * (target - angle) / dt).",
         lambda a, v, t, f, i, dt=STEP, g=GAIN: ref(a, v, a + (t - a) * dt, f, i, dt, g)),
        ("a torque changes a velocity through the inertia: the change is impulse / inertia, with the impulse "
         "clamped to +/- force * dt.",
         lambda a, v, t, f, i, dt=STEP, g=GAIN: v + np.clip(g * (t - a) / dt - v, -f * dt, f * dt)),
        ("the force limits the torque, not the velocity: clamp the impulse inertia * (wanted - velocity) to "
         "+/- force * dt, then add impulse / inertia to the velocity.",
         lambda a, v, t, f, i, dt=STEP, g=GAIN: np.clip(g * (t - a) / dt, -f, f)),
    ]


def _servo_body(fn):
    def body(report):
        for args in SERVO_CASES:
            got = fn(*args)
            if got is None:
                return report.fail("servo_velocity returned None: did you forget the `return`?")
            got, expected = float(np.asarray(got, dtype=float)), float(_reference_servo_velocity(*args))
            if not math.isclose(got, expected, rel_tol=1e-9, abs_tol=1e-9):
                for message, mistaken in _servo_mistakes():
                    if math.isclose(got, float(mistaken(*args)), rel_tol=1e-9, abs_tol=1e-9):
                        return report.fail(message)
                a, v, t, f, i = args
                return report.fail(f"angle {a} rad, velocity {v} rad/s, target {t} rad, force {f} N*m, inertia "
                                   f"{i} kg m^2: expected {expected:.6g} rad/s, got {got:.6g}.")
        got = float(np.asarray(fn(0.0, 0.0, 0.3, 10.0, 0.006, dt=1 / 1000, gain=0.2), dtype=float))
        report.expect(math.isclose(got, float(_reference_servo_velocity(0.0, 0.0, 0.3, 10.0, 0.006, 1 / 1000, 0.2)),
                                   rel_tol=1e-9), "it uses its dt and gain arguments.",
                      "with dt = 1/1000 s and gain = 0.2 the answer is wrong: use the arguments dt and gain, "
                      "not fixed numbers.")
        report.expect(True, f"it gives the law's velocity in all {len(SERVO_CASES)} cases: torque to spare, "
                            "clamped either way, braking on target.", "")
    return body


def check_servo_velocity(servo_velocity) -> bool:
    """The student's servo law against the reference on chosen inputs; prints what to fix."""
    return check_function("servo_velocity", servo_velocity, SERVO_SIGNATURE, _servo_body)


def servo_run(servo_velocity, inertia: float, force: float, target: float, steps: int, dt: float = STEP):
    """Angles (rad) of one body driven by ``servo_velocity``, in pymunk's order: move, then solve the motor.

    Each step the angle first moves by velocity * dt, then the motor sets the new velocity from the
    error at the new angle: what a pymunk step does. ``steps + 1`` angles, from 0 at rest.
    """
    angle, velocity, angles = 0.0, 0.0, [0.0]
    for _ in range(int(steps)):
        angle += velocity * dt
        velocity = float(np.asarray(servo_velocity(angle, velocity, target, force, inertia, dt), dtype=float))
        angles.append(angle)
    return np.array(angles)


def check_servo_matches_pymunk(servo_velocity) -> bool:
    """Driven step after step, the student's law gives pymunk's servo angles (to 1e-9 rad)."""
    from quadlib.worlds.walker2d import servo_response

    def make_body(fn):
        def body(report):
            for force in (4.0, 0.1, 0.01):
                mine = servo_run(fn, 0.006, force, 0.35, 120)
                theirs, _ = servo_response(0.006, force, 0.35, 120)
                worst = float(np.max(np.abs(mine - theirs)))
                if not worst < 1e-9:
                    return report.fail(f"at force {force} N*m your law's angle leaves pymunk's servo by up to "
                                       f"{worst:.3g} rad over 120 steps: pass check_servo_velocity first.")
            report.expect(True, "driven for 120 steps at 4, 0.1 and 0.01 N*m it gives pymunk's servo angles.", "")
        return body

    return check_function("servo_velocity beside pymunk", servo_velocity, SERVO_SIGNATURE, make_body)


def use_servo_velocity(servo_velocity):
    return yours_or_reference("servo_velocity", servo_velocity, _reference_servo_velocity, check_servo_velocity)


# -- one leg in pymunk, in three steps: bodies, pivots, motors --------------------------------------------
LEG = dict(thigh_length=0.1, shin_length=0.1, radius=0.02, thigh_mass=0.2, shin_mass=0.2, group=1)
SEGMENT_SIGNATURE = "leg_segment(mass, top, length, radius, group)"
PIVOTS_SIGNATURE = "leg_pivots(torso, thigh, shin, hip, knee)"
MOTORS_SIGNATURE = "leg_motors(torso, thigh, shin)"
# (mass kg, top (x, y) m, length m, radius m, group): off the origin, two sizes, two groups, so that world
# and body coordinates, a fixed group and a forgotten argument all show
SEGMENT_CASES = [(0.2, (0.0, 0.4), 0.1, 0.02, 1), (0.35, (0.3, 0.25), 0.17, 0.015, 7)]


def _reference_leg_segment(mass, top, length, radius, group):
    """One capsule segment hanging from the world point ``top``: (body, shape), the body's origin at ``top``."""
    import pymunk

    body = pymunk.Body(mass, pymunk.moment_for_segment(mass, (0, 0), (0, -length), radius))
    body.position = top
    shape = pymunk.Segment(body, (0, 0), (0, -length), radius)
    shape.friction = 1.0
    shape.filter = pymunk.ShapeFilter(group=group)
    return body, shape


def _reference_leg_pivots(torso, thigh, shin, hip, knee):
    """PivotJoint(torso, thigh, hip) and PivotJoint(thigh, shin, knee): world points."""
    import pymunk

    return pymunk.PivotJoint(torso, thigh, hip), pymunk.PivotJoint(thigh, shin, knee)


def _reference_leg_motors(torso, thigh, shin):
    """GearJoint(torso, thigh, 0, 1) and GearJoint(thigh, shin, 0, 1): parent first."""
    import pymunk

    return pymunk.GearJoint(torso, thigh, 0.0, 1.0), pymunk.GearJoint(thigh, shin, 0.0, 1.0)


def assemble_leg(space, torso, hip, segment=_reference_leg_segment, pivots=_reference_leg_pivots,
                 motors=_reference_leg_motors, thigh_length=0.1, shin_length=0.1, radius=0.02, thigh_mass=0.2,
                 shin_mass=0.2, group=1):
    """Hang a thigh and a shin from the world point ``hip`` under ``torso``, built by the three step functions.

    Returns {"bodies": (thigh, shin), "shapes": (...), "pivots": (hip, knee), "motors": (hip, knee)}, all
    added to ``space``. Lengths and radius in m, masses in kg.
    """
    knee = (hip[0], hip[1] - thigh_length)
    thigh, thigh_shape = segment(thigh_mass, hip, thigh_length, radius, group)
    shin, shin_shape = segment(shin_mass, knee, shin_length, radius, group)
    joints = tuple(pivots(torso, thigh, shin, hip, knee))
    drives = tuple(motors(torso, thigh, shin))
    space.add(thigh, shin, thigh_shape, shin_shape, *joints, *drives)
    return {"bodies": (thigh, shin), "shapes": (thigh_shape, shin_shape), "pivots": joints, "motors": drives}


def leg_bench(gravity: float = -10.0, ground_friction: float = 0.5, group: int = 1):
    """A space with a ground and a torso that cannot turn (infinite moment), its hip 0.4 m up.

    Returns ``(space, torso, hip)``: the torso is a 0.3 x 0.1 m box of 0.3 kg centred at (0, 0.45) m, in
    collision group ``group``; ``hip`` its bottom centre (0, 0.4) m. With its moment infinite the torso
    cannot tip over, so one leg can carry it.
    """
    import pymunk

    space = pymunk.Space()
    space.gravity = (0.0, gravity)
    ground = pymunk.Segment(space.static_body, (-50.0, -0.05), (50.0, -0.05), 0.05)
    ground.friction = ground_friction
    torso = pymunk.Body(0.3, math.inf)
    torso.position = (0.0, 0.45)
    shape = pymunk.Poly.create_box(torso, (0.3, 0.1))
    shape.friction = 1.0
    shape.filter = pymunk.ShapeFilter(group=group)
    space.add(ground, torso, shape)
    return space, torso, (0.0, 0.4)


def drive_leg(space, leg, steps: int, hip_target=None, knee_target=None, force: float = 2.0, dt: float = STEP):
    """Step ``space``, the leg's two motors following ``hip_target(t)`` / ``knee_target(t)`` (rad; None: hold 0).

    The motors get pybullet's position-control law (``servo_error_bias``) with ``force`` N*m. Returns the
    (steps, 2) hip and knee angles after each step (rad, pymunk's sign: child's angle minus parent's).
    """
    from quadlib.worlds.walker2d import servo_error_bias

    hip_motor, knee_motor = leg["motors"]
    for motor in (hip_motor, knee_motor):
        motor.error_bias = servo_error_bias(GAIN, dt)
        motor.max_force = force
    angles = []
    for t in range(int(steps)):
        hip_motor.phase = 0.0 if hip_target is None else float(hip_target(t))
        knee_motor.phase = 0.0 if knee_target is None else float(knee_target(t))
        space.step(dt)
        thigh, shin = leg["bodies"]
        angles.append((thigh.angle - hip_motor.a.angle, shin.angle - thigh.angle))
    return np.array(angles)


def _num(x) -> str:
    return f"{float(x):.4g}"


def _point(p) -> str:
    return f"({_num(p[0])}, {_num(p[1])})"


def _segment_case(report, fn, mass, top, length, radius, group) -> bool:
    import pymunk

    where = f"leg_segment({mass}, {top}, {length}, {radius}, {group})"
    result = fn(mass, top, length, radius, group)
    if result is None:
        return report.fail(f"{where} returned None: did you forget the `return`?")
    try:
        body, shape = result
    except (TypeError, ValueError):
        return report.fail(f"{where} should return two things, (body, shape); got {type(result).__name__}.")
    if not isinstance(body, pymunk.Body) or not isinstance(shape, pymunk.Segment):
        return report.fail(f"{where} should return (pymunk.Body, pymunk.Segment); got ({type(body).__name__}, "
                           f"{type(shape).__name__}).")
    moment = pymunk.moment_for_segment(mass, (0, 0), (0, -length), radius)
    if not math.isclose(body.mass, mass):
        return report.fail(f"{where}: the body weighs {_num(body.mass)} kg; it should weigh mass = {mass} kg.")
    if not math.isclose(body.moment, moment, rel_tol=1e-9):
        thin = pymunk.moment_for_segment(mass, (0, 0), (0, -length), 0.0)
        hint = (" Pass the radius too: moment_for_segment(mass, (0, 0), (0, -length), radius)."
                if math.isclose(body.moment, thin, rel_tol=1e-9) else
                " Use pymunk.moment_for_segment(mass, (0, 0), (0, -length), radius): the segment in the body's own "
                "coordinates, which turn about the body's origin at the top.")
        return report.fail(f"{where}: the body's moment is {_num(body.moment)} kg m^2, expected {_num(moment)}.{hint}")
    if abs(body.position - top) > 1e-9:
        return report.fail(f"{where}: the body's origin is at {_point(body.position)} m; put it at the top, "
                           f"body.position = top = {_point(top)}.")
    if shape.body is not body:
        return report.fail(f"{where}: the shape belongs to another body: pymunk.Segment(body, a, b, radius).")
    a, b = shape.a, shape.b
    if abs(a - (0, 0)) > 1e-9 or abs(b - (0, -length)) > 1e-9:
        if abs(a - top) < 1e-9:
            return report.fail(f"{where}: the segment runs from {_point(a)} to {_point(b)}: those are world points. "
                               f"A shape's ends are in the body's coordinates: (0, 0) to (0, -length).")
        if abs(b - (0, length)) < 1e-9:
            return report.fail(f"{where}: the segment points up, to {_point(b)}; the leg hangs down: (0, -length).")
        return report.fail(f"{where}: the segment runs from {_point(a)} to {_point(b)}; it should run from (0, 0) "
                           f"to (0, {-length}) in the body's coordinates.")
    if not math.isclose(shape.radius, radius):
        return report.fail(f"{where}: the segment's radius is {_num(shape.radius)} m; use the radius argument, "
                           f"{radius} m.")
    if not math.isclose(shape.friction, 1.0):
        return report.fail(f"{where}: the shape's friction is {_num(shape.friction)}; the URDF's 1.0 (the ground's 0.5 "
                           "times it gives every contact 0.5).")
    if shape.filter.group != group:
        return report.fail(f"{where}: the shape's collision group is {shape.filter.group}; use "
                           f"pymunk.ShapeFilter(group=group), group = {group} here, or the leg collides with the torso.")
    return True


def _check_cases(title, fn, signature, cases, check_case, success) -> bool:
    """Run ``check_case(report, fn, *case)`` on each case, stopping at the first failure; ``success`` if all pass."""

    def make_body(fn):
        def body(report):
            if all(check_case(report, fn, *case) for case in cases):
                report.expect(True, success, "")
        return body

    return check_function(title, fn, signature, make_body)


def check_leg_segment(leg_segment) -> bool:
    """``leg_segment``: mass, moment, origin, segment ends, radius, friction and group, on two segments."""
    return _check_cases("leg_segment", leg_segment, SEGMENT_SIGNATURE, SEGMENT_CASES, _segment_case,
                        f"on {len(SEGMENT_CASES)} segments: mass, moment_for_segment, origin at the top, the capsule "
                        "in body coordinates, radius, friction 1.0 and the collision group.")


def _bench_bodies(hip, thigh_length):
    """A torso and a reference thigh and shin hanging from ``hip``: (torso, thigh, shin, knee)."""
    import pymunk

    torso = pymunk.Body(0.3, math.inf)
    torso.position = (hip[0], hip[1] + 0.05)
    knee = (hip[0], hip[1] - thigh_length)
    thigh, _ = _reference_leg_segment(0.2, hip, thigh_length, 0.02, 1)
    shin, _ = _reference_leg_segment(0.2, knee, 0.1, 0.02, 1)
    return torso, thigh, shin, knee


PIVOT_CASES = [((0.0, 0.4), 0.1), ((0.25, 0.6), 0.13)]  # (hip m, thigh length m): the bench's, and one off-centre


def _hip_and_knee(report, where: str, result, kind: str, joint_class):
    """``result`` as a (hip, knee) pair of ``joint_class`` constraints, or None after reporting what it is instead."""
    try:
        pair = tuple(result)
    except TypeError:
        report.fail(f"{where} should return (hip_{kind}, knee_{kind}); got {type(result).__name__}.")
        return None
    if len(pair) != 2 or not all(isinstance(j, joint_class) for j in pair):
        report.fail(f"{where} should return two pymunk.{joint_class.__name__} (hip first); got "
                    f"{[type(j).__name__ for j in pair]}.")
        return None
    return pair


def _pivots_case(report, fn, hip, thigh_length) -> bool:
    import pymunk

    torso, thigh, shin, knee = _bench_bodies(hip, thigh_length)
    where = f"leg_pivots(torso, thigh, shin, hip={hip}, knee={_point(knee)})"
    pivots = _hip_and_knee(report, where, fn(torso, thigh, shin, hip, knee), "pivot", pymunk.PivotJoint)
    if pivots is None:
        return False
    names = {id(torso): "torso", id(thigh): "thigh", id(shin): "shin"}
    for name, pivot, pair, at in (("hip", pivots[0], (torso, thigh), hip), ("knee", pivots[1], (thigh, shin), knee)):
        if {id(pivot.a), id(pivot.b)} != {id(b) for b in pair}:
            joined = " and ".join(names.get(id(b), "another body") for b in (pivot.a, pivot.b))
            return report.fail(f"{where}: the {name} pivot joins the {joined}; it should join the {names[id(pair[0])]} "
                               f"and the {names[id(pair[1])]}.")
        ends = (pivot.a.local_to_world(pivot.anchor_a), pivot.b.local_to_world(pivot.anchor_b))
        if any(abs(end - at) > 1e-6 for end in ends):
            return report.fail(f"{where}: the {name} pivot pins its bodies at {_point(ends[0])} and {_point(ends[1])} "
                               f"m; it should pin both at the {name}, {_point(at)} m. PivotJoint(a, b, point) takes "
                               "a world point.")
    return True


def check_leg_pivots(leg_pivots) -> bool:
    """``leg_pivots``: the hip pivot joins torso and thigh at the hip, the knee pivot thigh and shin at the knee."""
    return _check_cases("leg_pivots", leg_pivots, PIVOTS_SIGNATURE, PIVOT_CASES, _pivots_case,
                        f"on {len(PIVOT_CASES)} legs: the hip pivot joins torso and thigh at the hip, the knee pivot "
                        "thigh and shin at the knee.")


def _motors_parts(report, fn) -> bool:
    import pymunk

    torso, thigh, shin, _ = _bench_bodies((0.0, 0.4), 0.1)
    motors = _hip_and_knee(report, "leg_motors", fn(torso, thigh, shin), "motor", pymunk.GearJoint)
    if motors is None:
        return False
    names = {id(torso): "torso", id(thigh): "thigh", id(shin): "shin"}
    for name, motor, (parent, child) in (("hip", motors[0], (torso, thigh)), ("knee", motors[1], (thigh, shin))):
        got = (names.get(id(motor.a), "another body"), names.get(id(motor.b), "another body"))
        want = (names[id(parent)], names[id(child)])
        if got != want:
            swapped = " (swapped: the parent comes first)" if got == want[::-1] else ""
            return report.fail(f"leg_motors: the {name} motor is GearJoint({got[0]}, {got[1]}, ...); it should be "
                               f"GearJoint({want[0]}, {want[1]}, 0, 1){swapped}.")
        if not math.isclose(motor.ratio, 1.0) or not math.isclose(motor.phase, 0.0, abs_tol=1e-12):
            return report.fail(f"leg_motors: the {name} motor has phase {_num(motor.phase)} and ratio "
                               f"{_num(motor.ratio)}; use GearJoint(parent, child, 0.0, 1.0) (the notebook sets the "
                               "phase, the target, every step).")
    return report.expect(True, "GearJoint(torso, thigh, 0, 1) and GearJoint(thigh, shin, 0, 1), parent first.", "")


def _leg_drive(report, leg, space, torso) -> bool:
    held = drive_leg(space, leg, 200)
    feet = []
    leg["shapes"][1].body.each_arbiter(feet.append)
    if not report.expect(bool(feet) and torso.position.y > 0.15, "dropped, it lands on its foot and carries the "
                         f"torso ({torso.position.y:.3f} m up)",
                         f"dropped for 200 steps, the torso is at {torso.position.y:.3f} m and the foot "
                         f"{'touches' if feet else 'does not touch'} the ground: the leg should carry it."):
        return False
    swing = drive_leg(space, leg, 240, hip_target=lambda t: 0.3 * math.sin(0.06 * t))
    commanded = 0.3 * np.sin(0.06 * np.arange(240))
    lag = 10  # steps: the 10%-per-step servo trails a 0.06 rad/step sinusoid by about this much
    error = float(np.sqrt(np.mean((swing[lag:, 0] - commanded[:-lag]) ** 2)))
    report.expect(error < 0.1 and np.isfinite(held).all(), "driven, its hip follows a 0.3 rad sinusoid "
                  f"(rms {np.degrees(error):.1f} deg, allowing the servo's lag)",
                  f"driven with a 0.3 rad hip sinusoid, the hip angle misses it by {np.degrees(error):.1f} deg rms: "
                  "check the motors' parent and child (GearJoint(torso, thigh, ...)).")
    return True


def check_leg_motors(leg_motors) -> bool:
    """``leg_motors``: the two GearJoints, parent first; then a leg with them is dropped and its hip driven."""

    def make_body(fn):
        def body(report):
            if not _motors_parts(report, fn):
                return
            space, torso, hip = leg_bench()
            _leg_drive(report, assemble_leg(space, torso, hip, motors=fn, **LEG), space, torso)
        return body

    return check_function("leg_motors", leg_motors, MOTORS_SIGNATURE, make_body)


def use_leg(leg_segment, leg_pivots, leg_motors):
    """A leg builder ``build(space, torso, hip)`` from the student's three steps that pass, the reference's else."""
    steps = (yours_or_reference("leg_segment", leg_segment, _reference_leg_segment, check_leg_segment),
             yours_or_reference("leg_pivots", leg_pivots, _reference_leg_pivots, check_leg_pivots),
             yours_or_reference("leg_motors", leg_motors, _reference_leg_motors, check_leg_motors))
    return lambda space, torso, hip: assemble_leg(space, torso, hip, *steps, **LEG)


# -- the feet's slip ---------------------------------------------------------------------------------------
SLIP_SIGNATURE = "foot_slip(x, angle, down, radius)"
RADIUS = 0.02  # m


def _reference_foot_slip(x, angle, down, radius):
    x, angle, down = (np.asarray(a) for a in (x, angle, down))
    both = down[1:] & down[:-1]
    moved = np.diff(x, axis=0) + radius * np.diff(angle, axis=0)
    return np.where(both, np.abs(moved), 0.0).sum(axis=0)


def _slip_cases():
    """(what, x, angle, down) made-up feet (n, 4) whose slip is known."""
    n = 41
    k = np.arange(n)[:, None] * np.ones((1, 4))
    down = np.ones((n, 4), dtype=bool)
    lifted = down.copy()
    lifted[10:20, 1] = False
    lifted[::7, 2] = False
    wobble = 0.002 * np.sin(k * 0.9) * np.array([1, 2, 3, 4])
    return [
        ("feet sliding 1 mm a sample, all down", 0.001 * k, np.zeros((n, 4)), down),
        ("feet rolling without slipping (x = -radius * angle)", -RADIUS * 0.05 * k, 0.05 * k, down),
        ("feet sliding back and forth", wobble, np.zeros((n, 4)), down),
        ("feet that lift off now and then", 0.001 * k + wobble, 0.03 * k, lifted),
    ]


def _slip_mistakes():
    def roll_ignored(x, a, d, r):
        return _reference_foot_slip(x, np.zeros_like(a), d, r)

    def net(x, a, d, r):
        both = d[1:] & d[:-1]
        return np.abs(np.where(both, np.diff(x, axis=0) + r * np.diff(a, axis=0), 0.0).sum(axis=0))

    def any_down(x, a, d, r):
        either = d[1:] | d[:-1]
        return np.where(either, np.abs(np.diff(x, axis=0) + r * np.diff(a, axis=0)), 0.0).sum(axis=0)

    def later_down(x, a, d, r):
        return np.where(d[1:], np.abs(np.diff(x, axis=0) + r * np.diff(a, axis=0)), 0.0).sum(axis=0)

    def roll_sign(x, a, d, r):
        return _reference_foot_slip(x, -a, d, r)

    return [
        ("a rolling foot moves its cap's centre without slipping: add radius * (change of angle) to the change of x "
         "(the point touching the ground moves by dx + radius * d(angle)).", roll_ignored),
        ("rolling counter-clockwise (angle growing) moves a wheel to the LEFT: the contact point moves by dx + radius "
         "* d(angle), a plus sign.", roll_sign),
        ("sum the size of every slide (abs), not the net displacement: a foot sliding back and forth slips twice.",
         net),
        ("count a pair of samples only when the foot is down in BOTH (a foot in the air does not slip).", any_down),
        ("count a pair of samples only when the foot is down in both, not just in the later one.", later_down),
    ]


def _slip_body(fn):
    def body(report):
        for what, x, angle, down in _slip_cases():
            got = fn(x.copy(), angle.copy(), down.copy(), RADIUS)
            if got is None:
                return report.fail("foot_slip returned None: did you forget the `return`?")
            got = np.asarray(got, dtype=float)
            expected = _reference_foot_slip(x, angle, down, RADIUS)
            if got.shape != (4,):
                return report.fail(f"foot_slip should give one distance per foot, shape (4,); got shape {got.shape}"
                                   " (sum over the samples, axis=0, not over the feet).")
            if not np.allclose(got, expected, rtol=1e-9, atol=1e-12):
                for message, mistaken in _slip_mistakes():
                    if np.allclose(got, mistaken(x, angle, down, RADIUS), rtol=1e-9, atol=1e-12):
                        return report.fail(f"{what}: {message}")
                return report.fail(f"{what}: expected {np.round(expected, 5).tolist()} m, got "
                                   f"{np.round(got, 5).tolist()} m.")
        report.expect(True, "it measures sliding, not rolling, per foot, only while a foot stays down.", "")
    return body


def check_foot_slip(foot_slip) -> bool:
    """The student's slip measure on made-up feet whose slip is known."""
    return check_function("foot_slip", foot_slip, SLIP_SIGNATURE, _slip_body)


def check_foot_slip_on_a_run(foot_slip) -> bool:
    """The student's slip measure on a real 2D rollout (the Pacing gait), against the reference."""
    from quadlib.worlds.world2d import World2D, foot_track

    def make_body(fn):
        def body(report):
            run = World2D().rollout("pacing", steps=680, sample_every=2)
            x, _, angle, radius = foot_track(run)
            got = np.asarray(fn(x, angle, run.foot_contacts, radius), dtype=float)
            expected = _reference_foot_slip(x, angle, run.foot_contacts, radius)
            report.expect(got.shape == (4,) and np.allclose(got, expected, rtol=1e-9),
                          "on two seconds of Pacing it gives the reference's slip for every foot.",
                          f"on two seconds of Pacing: expected {np.round(expected, 4).tolist()} m, got "
                          f"{np.round(got, 4).tolist() if got.shape == (4,) else got.shape}.")
        return body

    return check_function("foot_slip on a run", foot_slip, SLIP_SIGNATURE, make_body)


def use_foot_slip(foot_slip):
    return yours_or_reference("foot_slip", foot_slip, _reference_foot_slip, check_foot_slip)


# -- distance and speed from the torso's path ------------------------------------------------------------
PATH_SIGNATURE = "distance_and_speed(x, dt, window=1.0)"


def _reference_distance_and_speed(x, dt, window=1.0):
    """(distance m, mean speed m/s, top speed m/s over any `window` s) of a torso path x sampled every dt s."""
    x = np.asarray(x, dtype=float)
    distance = abs(x[-1] - x[0])
    w = int(round(window / dt))  # samples in one window
    top = np.max(np.abs(x[w:] - x[:-w])) / (w * dt)
    return float(distance), float(distance / ((x.size - 1) * dt)), float(top)


def _path_cases():
    """(what, x, dt) made-up torso paths whose distance and speeds are known."""
    t = np.arange(0.0, 4.0 + 1e-9, 1 / 60)
    rocking = 0.05 * np.sin(2 * np.pi * 1.5 * t)
    burst = np.where(t < 1.5, 0.0, np.where(t < 2.5, -0.8 * (t - 1.5), -0.8))  # still, 1 s at 0.8 m/s, still
    return [
        ("a torso walking backwards at 0.5 m/s, sampled at 60 Hz", -0.5 * t, 1 / 60),
        ("a torso rocking in place while creeping forwards", rocking + 0.02 * t, 1 / 60),
        ("a torso standing, then 1 s at 0.8 m/s backwards, then standing", burst, 1 / 60),
        ("the same burst sampled at 120 Hz", np.interp(np.arange(0.0, 4.0 + 1e-9, 1 / 120), t, burst), 1 / 120),
    ]


def _path_mistakes():
    def signed(x, dt, window=1.0):
        d, v, top = _reference_distance_and_speed(x, dt, window)
        return (x[-1] - x[0], (x[-1] - x[0]) / ((x.size - 1) * dt), top)

    def n_intervals(x, dt, window=1.0):
        d, v, top = _reference_distance_and_speed(x, dt, window)
        return d, d / (x.size * dt), top

    def one_sample(x, dt, window=1.0):
        d, v, _ = _reference_distance_and_speed(x, dt, window)
        return d, v, float(np.max(np.abs(np.diff(x))) / dt)

    def window_in_samples(x, dt, window=1.0):
        d, v, _ = _reference_distance_and_speed(x, dt, window)
        w = max(int(round(window)), 1)  # the window's number taken as samples
        return d, v, float(np.max(np.abs(x[w:] - x[:-w])) / window)

    def signed_top(x, dt, window=1.0):
        d, v, _ = _reference_distance_and_speed(x, dt, window)
        w = int(round(window / dt))
        return d, v, float(np.max(x[w:] - x[:-w]) / (w * dt))

    return [
        ("the distance is how far the torso got, |x_last - x_first|: the paper's gaits walk backwards (-x), "
         "and a distance is never negative.", signed),
        ("n samples span n - 1 intervals of dt: the run lasts (len(x) - 1) * dt seconds.", n_intervals),
        ("the top speed is over a window of `window` SECONDS, i.e. round(window / dt) samples apart, not between "
         "two neighbouring samples (those catch the rocking of the torso, not its progress).", one_sample),
        ("`window` is in seconds: compare samples round(window / dt) apart, and divide by the window's seconds.",
         window_in_samples),
        ("take the size of each window's displacement (abs): a gait that walks backwards has negative ones.",
         signed_top),
    ]


def _as_three(result):
    if result is None:
        return None, "distance_and_speed returned None: did you forget the `return`?"
    try:
        values = np.asarray(result, dtype=float)
    except (TypeError, ValueError):
        values = None
    if values is None or values.shape != (3,):
        shown = (", ".join(f"{float(v):.4g}" for v in np.ravel(values)) if values is not None
                 else f"a {type(result).__name__}")
        return None, f"distance_and_speed should return three numbers (distance, speed, top speed); got {shown}."
    return values, None


def _path_body(fn):
    def body(report):
        for what, x, dt in _path_cases():
            got, problem = _as_three(fn(x.copy(), dt))
            if problem:
                return report.fail(problem)
            expected = np.array(_reference_distance_and_speed(x, dt))
            if np.allclose(got, expected, rtol=1e-9, atol=1e-12):
                continue
            for message, mistaken in _path_mistakes():
                if np.allclose(got, np.array(mistaken(x, dt), dtype=float), rtol=1e-9, atol=1e-12):
                    return report.fail(f"{what}: {message}")
            return report.fail(f"{what}: expected (distance, speed, top speed) = {np.round(expected, 4).tolist()}, "
                               f"got {np.round(got, 4).tolist()}.")
        report.expect(True, "it gives the distance, the mean speed and the fastest second of made-up paths "
                            "(backwards, rocking, a burst; at 60 and 120 Hz).", "")
    return body


def check_distance_and_speed(distance_and_speed) -> bool:
    """The student's distance and speeds on made-up torso paths whose answer is known."""
    return check_function("distance_and_speed", distance_and_speed, PATH_SIGNATURE, _path_body)


def check_distance_and_speed_on_a_run(distance_and_speed) -> bool:
    """The student's distance and speeds of a real 2D rollout's torso (3 s of the Trot), and another window."""
    from quadlib.worlds.world2d import World2D

    def make_body(fn):
        def body(report):
            run = World2D().rollout("trot", steps=920, sample_every=2)
            x, dt = run.base_position[:, 0], run.sample_every * run.dt
            for window in (1.0, 0.5):
                got, problem = _as_three(fn(x.copy(), dt, window))
                expected = np.array(_reference_distance_and_speed(x, dt, window))
                if problem or not np.allclose(got, expected, rtol=1e-9):
                    return report.fail(problem or f"on 3 s of the Trot with window={window} s: expected "
                                       f"{np.round(expected, 4).tolist()}, got {np.round(got, 4).tolist()}.")
            report.expect(True, "on 3 s of the Trot it gives the reference's numbers, for 1 s and 0.5 s windows.", "")
        return body

    return check_function("distance_and_speed on a run", distance_and_speed, PATH_SIGNATURE, make_body)


def use_distance_and_speed(distance_and_speed):
    return yours_or_reference("distance_and_speed", distance_and_speed, _reference_distance_and_speed,
                              check_distance_and_speed)
