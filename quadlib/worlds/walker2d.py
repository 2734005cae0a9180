"""The side view of the quadruped in pymunk: bodies, shapes, joints and servos.

The plane
    x forward, y up (pymunk's y is the 3D world's z): the body seen from its
    right-hand side, looking along the 3D +y axis. The left and the right legs
    fall into the same plane, one behind the other.

Bodies (from a ``quadlib.body.morphology.Morphology``, so both hip modes work)
    - the torso: a 0.3 x 0.1 m box (length x height), its mass at its centre;
    - per leg (paper order LH, LF, RH, RF) a proximal and a distal segment, each
      a capsule (a pymunk ``Segment`` with a radius: the cylinder part's length
      between the end points, like Bullet's capsule ``length``).
    Each segment body's origin is its joint (hip or knee) and its centre of
    gravity sits where the morphology puts the mass: in ``"paper"`` mode at the
    joint frame (the proximal masses at the torso centre, the distal masses at
    the knees), in ``"conventional"`` mode at the segment's centre.

Moments of inertia
    As pybullet computes them for the URDF (its inertia values are placeholders):
    the box inertia of the collision shape's bounding box, times the URDF's
    ``inertia_scaling`` (3). Where the collision shape is offset from the mass
    (paper mode) Bullet wraps it in a compound whose bounding box includes a
    0.001 m collision margin on every side; we add it too. Checked against
    ``getDynamicsInfo`` in the tests.

Contacts
    All of the walker's shapes share one ``ShapeFilter`` group, so they never
    collide with each other (left and right legs overlap in the plane); every
    shape collides with the ground. Friction: pymunk multiplies the two shapes'
    values, as Bullet does, so segments carry the URDF's 1.0 and the ground
    pybullet's default plane friction 0.5 (0.5 at every contact).

Servos (the control law, and why)
    pybullet's ``POSITION_CONTROL`` with default gains is a velocity-level
    constraint solved with the contacts (``btMultiBodyJointMotor``): each step it
    asks for the joint velocity

        v* = kp * (target - angle) / dt + kd * (0 - velocity) + velocity
           = 0.1 * (target - angle) / dt          (kp = 0.1, kd = 1)

    with the impulse clamped to +/- force * dt. Chipmunk's ``GearJoint`` (ratio
    1, phase = target) solves exactly that row: it drives the relative angular
    velocity to ``(1 - error_bias ** dt) * (phase - angle) / dt``, two-sided,
    with the impulse clamped to +/- ``max_force * dt``. Setting
    ``error_bias = (1 - 0.1) ** (1 / dt)`` makes the factor 0.1. So a servo is a
    ``GearJoint`` whose ``phase`` is set to the target each step (one cheap call
    per joint, no Python maths per step). During the settle phase the joints are
    held like pybullet's default motors (velocity 0, no position term:
    ``error_bias = 1``) with an unlimited torque.
    One difference in timing, not in law: Chipmunk moves the bodies at the start
    of a step and Bullet at the end, so an angle read after step k is the one
    Bullet shows after step k - 1.

Sign
    A positive pybullet joint angle (about the 3D +y axis) swings a hanging foot
    backwards; pymunk's positive angle is counter-clockwise and swings it
    forwards. So the servo's phase is minus the gait's target, and every angle,
    velocity and torque this module reports is converted back to pybullet's sign.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pymunk

from quadlib.errors import ConfigError, PhysicsError
from quadlib.gait import JOINT_NAMES, LEGS
from quadlib.body.morphology import Morphology
from quadlib.worlds._pymunk import StateReader
from quadlib.worlds.episode import PLANE_FRICTION

GROUND_FRICTION = PLANE_FRICTION  # pybullet's default for the plane (the paper never set it)
GROUND_THICKNESS = 0.05  # m: the radius of the static capsule that is the ground (so it is 0.1 m thick), top at y = 0
GROUND_HALF_LENGTH = 1000.0  # m either side of the origin
SPAWN_HEIGHT = 0.5  # m, torso centre (the 3D world's spawn z)
POSITION_GAIN = 0.1  # pybullet's default positionGain for POSITION_CONTROL
BULLET_COMPOUND_MARGIN = 0.001  # m, added around an offset collision shape's bounding box
BODY_NAMES = ("torso",) + JOINT_NAMES  # torso, then segments in paper joint order
WALKER_GROUP = 1  # ShapeFilter group: the walker's shapes never collide with each other
PARENT_ROWS = (0, 1, 0, 3, 0, 5, 0, 7)  # per joint, its parent's row in BODY_NAMES (hip: torso, knee: thigh)


def servo_error_bias(position_gain: float, dt: float) -> float:
    """The ``error_bias`` that makes a Chipmunk joint correct ``position_gain`` of its error per step."""
    if not 0 < position_gain <= 1:
        raise PhysicsError(f"position_gain must be in (0, 1], got {position_gain!r}")
    return (1.0 - position_gain) ** (1.0 / dt) if position_gain < 1 else 0.0


@dataclass(frozen=True)
class SegmentGeometry:
    """One capsule in its body's frame: the cylinder part's end points (x, y) and the radius, m."""

    a: tuple[float, float]
    b: tuple[float, float]
    radius: float


def _xz(v) -> tuple[float, float]:
    """A torso-frame 3D point (x, y, z) as a point of the plane (x, y_up)."""
    return (float(v[0]), float(v[2]))


def _box_moment(mass: float, width: float, height: float, scaling: float) -> float:
    return scaling * mass * (width ** 2 + height ** 2) / 12.0


def leg_layout(morphology: Morphology, leg: str) -> dict:
    """A leg in the plane, torso frame (torso centre at the origin), standing pose.

    Returns hip and knee points, the centres of mass of both segments, and each
    capsule in its body's frame (whose origin is its joint) with its moment.
    """
    m = morphology
    hip, knee = _xz(m.hip_point(leg)), _xz(m.knee_point(leg))
    prox_c, dist_c = (_xz(c) for c in m.segment_centers(leg))
    prox_m, dist_m = (_xz(c) for c in m.mass_points(leg))
    out = {"hip": hip, "knee": knee}
    for seg, origin, centre, mass_at, length, radius, mass in (
        ("prox", hip, prox_c, prox_m, m.prox_length, m.prox_radius, m.prox_mass),
        ("dist", knee, dist_c, dist_m, m.dist_length, m.dist_radius, m.dist_mass),
    ):
        cx, cy = centre[0] - origin[0], centre[1] - origin[1]
        offset = not (math.isclose(mass_at[0], centre[0], abs_tol=1e-12)
                      and math.isclose(mass_at[1], centre[1], abs_tol=1e-12))
        margin = 2 * BULLET_COMPOUND_MARGIN if offset else 0.0
        out[seg] = {
            "geometry": SegmentGeometry((cx, cy + length / 2), (cx, cy - length / 2), radius),
            "center_of_gravity": (mass_at[0] - origin[0], mass_at[1] - origin[1]),
            "mass": mass,
            "moment": _box_moment(mass, 2 * radius + margin, length + 2 * radius + margin, m.inertia_scaling),
        }
    return out


def torso_moment(morphology: Morphology) -> float:
    """Torso moment about the lateral axis, kg m^2 (0.0075 for the paper's body, as pybullet)."""
    m = morphology
    return _box_moment(m.torso_mass, m.torso_length, m.torso_height, m.inertia_scaling)


def body_geometry(morphology: Morphology) -> dict:
    """Every body's outline in its own frame, for drawing: plain numbers only.

    ``{"torso": {"box": (length, height)}, "LH-prox": {"capsule": (a, b, radius)}, ...}``
    """
    shapes = {"torso": {"box": (morphology.torso_length, morphology.torso_height)}}
    for leg in LEGS:
        layout = leg_layout(morphology, leg)
        for seg in ("prox", "dist"):
            g = layout[seg]["geometry"]
            shapes[f"{leg}-{seg}"] = {"capsule": (g.a, g.b, g.radius)}
    return shapes


def walker_table(morphology: Morphology) -> str:
    """The walker's bodies as a text table: mass, moment, joint and centre of gravity, shape."""
    lines = [f"{'body':<8} {'mass kg':>7} {'moment kg m^2':>13}  {'joint (x, y) m':<16} "
             f"{'mass at (x, y) m':<17} shape",
             f"{'torso':<8} {morphology.torso_mass:>7.3g} {torso_moment(morphology):>13.3e}  {'-':<16} "
             f"{'(0, 0)':<17} box {morphology.torso_length:g} x {morphology.torso_height:g} m"]
    for leg in LEGS:
        layout = leg_layout(morphology, leg)
        for seg, joint in (("prox", layout["hip"]), ("dist", layout["knee"])):
            spec = layout[seg]
            cog = spec["center_of_gravity"]
            mass_at = (joint[0] + cog[0], joint[1] + cog[1])
            g = spec["geometry"]
            length = abs(g.a[1] - g.b[1])
            lines.append(f"{leg + '-' + seg:<8} {spec['mass']:>7.3g} {spec['moment']:>13.3e}  "
                         f"{_pair(joint):<16} {_pair(mass_at):<17} capsule {length:g} m, radius {g.radius:g} m")
    return "\n".join(lines) + "\n(torso frame: x forward, y up, origin at the torso's centre)"


def _pair(p) -> str:
    return f"({p[0]:+.3f}, {p[1]:+.3f})"


class Walker2D:
    """The walker in a fresh ``pymunk.Space`` (a ground and the body), joints at 0.

    Attributes: ``space``, ``torso``, ``segments`` (8 bodies, paper joint order),
    ``bodies`` (torso + segments, ``BODY_NAMES`` order), ``servos`` (8 ``GearJoint``),
    ``pivots``, ``feet`` (the 4 distal shapes, paper leg order), ``ground``.
    Build it with ``build_walker``; drive it with ``hold``, ``track`` and ``set_targets``.
    """

    def __init__(self, space, torso, segments, servos, pivots, feet, torso_shape, ground, dt):
        self.space, self.torso, self.segments = space, torso, tuple(segments)
        self.bodies = (torso,) + self.segments
        self.servos, self.pivots, self.feet = tuple(servos), tuple(pivots), tuple(feet)
        self.torso_shape, self.ground, self.dt = torso_shape, ground, dt
        self.parents = tuple(self.bodies[row] for row in PARENT_ROWS)
        self._read_state = StateReader(self.bodies)

    # -- control ---------------------------------------------------------------------
    def hold(self, torque: float = math.inf):
        """Hold every joint still (velocity 0, no position term), like pybullet's default motors."""
        for servo in self.servos:
            servo.error_bias = 1.0
            servo.max_force = torque

    def track(self, force: float, position_gain: float = POSITION_GAIN):
        """Switch the servos to position control with a torque limit (N*m), pybullet's law."""
        bias = servo_error_bias(position_gain, self.dt)
        for servo in self.servos:
            servo.error_bias = bias
            servo.max_force = force

    def set_targets(self, targets):
        """Servo targets, radians, pybullet sign, paper joint order (8 values)."""
        for servo, target in zip(self.servos, targets):
            servo.phase = -float(target)

    # -- reading (pybullet's sign, paper joint order) --------------------------------
    def state(self) -> np.ndarray:
        """(9, 4): x, y (up), angle, angular velocity of every body, ``BODY_NAMES`` order.

        Read through Chipmunk's getters directly (``quadlib.worlds._pymunk``): a third of the cost
        of pymunk's properties.
        """
        return self._read_state()

    def poses(self) -> np.ndarray:
        """(9, 3): x, y (up), angle of every body's origin, ``BODY_NAMES`` order."""
        return self.state()[:, :3]

    def joint_angles(self, state=None) -> np.ndarray:
        """The 8 joint angles, rad, pybullet's sign (parent angle minus child angle in pymunk)."""
        state = self.state() if state is None else state
        return state[PARENT_ROWS, 2] - state[1:, 2]

    def joint_velocities(self, state=None) -> np.ndarray:
        """The 8 joint velocities, rad/s, pybullet's sign."""
        state = self.state() if state is None else state
        return state[PARENT_ROWS, 3] - state[1:, 3]

    def touching(self) -> tuple[list[bool], bool]:
        """Which feet (paper leg order) and whether the torso touch the ground now."""
        return [_touches_ground(shape) for shape in self.feet], _touches_ground(self.torso_shape)


def _touches_ground(shape) -> bool:
    # the walker's shapes never collide with each other: any arbiter of this body is with the ground
    found = []
    shape.body.each_arbiter(found.append)
    return bool(found)


def build_walker(morphology: Morphology, physics) -> Walker2D:
    """A fresh space with the ground and the walker from ``morphology``, joints held.

    ``physics`` is a ``quadlib.worlds.world2d.Physics2D`` (gravity, friction, solver settings).
    """
    if not isinstance(morphology, Morphology):
        raise ConfigError(f"morphology must be a quadlib.body.morphology.Morphology, got {type(morphology).__name__}")
    space = pymunk.Space()
    space.gravity = (0.0, physics.gravity)
    space.iterations = physics.iterations
    space.collision_slop = physics.collision_slop
    space.collision_bias = physics.collision_bias
    space.damping = physics.damping

    r = GROUND_THICKNESS
    ground = pymunk.Segment(space.static_body, (-GROUND_HALF_LENGTH, -r), (GROUND_HALF_LENGTH, -r), r)
    ground.friction = physics.ground_friction
    space.add(ground)

    group = pymunk.ShapeFilter(group=WALKER_GROUP)
    base = (0.0, physics.spawn_height)
    torso = pymunk.Body(morphology.torso_mass, torso_moment(morphology))
    torso.position = base
    torso_shape = pymunk.Poly.create_box(torso, (morphology.torso_length, morphology.torso_height))
    _finish_shape(torso_shape, morphology, group)
    space.add(torso, torso_shape)

    segments, servos, pivots, feet = [], [], [], []
    for leg in LEGS:
        layout = leg_layout(morphology, leg)
        parent = torso
        for seg, joint in (("prox", layout["hip"]), ("dist", layout["knee"])):
            spec = layout[seg]
            body = pymunk.Body(spec["mass"], spec["moment"])
            body.position = (base[0] + joint[0], base[1] + joint[1])
            body.center_of_gravity = spec["center_of_gravity"]
            g = spec["geometry"]
            shape = pymunk.Segment(body, g.a, g.b, g.radius)
            _finish_shape(shape, morphology, group)
            pivot = pymunk.PivotJoint(parent, body, body.position)
            servo = pymunk.GearJoint(parent, body, 0.0, 1.0)
            space.add(body, shape, pivot, servo)
            segments.append(body)
            servos.append(servo)
            pivots.append(pivot)
            if seg == "dist":
                feet.append(shape)
            parent = body
    walker = Walker2D(space, torso, segments, servos, pivots, feet, torso_shape, ground, physics.time_step)
    walker.hold(physics.hold_torque)
    return walker


def _finish_shape(shape, morphology: Morphology, group):
    shape.friction = morphology.lateral_friction
    shape.elasticity = 0.0
    shape.filter = group


# -- servo torques ---------------------------------------------------------------------
class TorqueReader:
    """Reads the magnitudes of the 8 servo torques of a walker (N*m, paper joint order).

    pymunk's public ``Constraint.impulse`` is the magnitude of the last step's
    impulse, so a torque is ``impulse / dt`` and its sign is not known
    (``signed`` False). The torques' one consumer, the power in
    ``quadlib.analysis.motion``, takes ``abs(torque * velocity)``.
    """

    signed = False

    def __init__(self, walker: Walker2D):
        self._servos = walker.servos
        self._inv_dt = 1.0 / walker.dt

    def __call__(self) -> np.ndarray:
        return np.array([s.impulse for s in self._servos]) * self._inv_dt


# -- one servo on its own ----------------------------------------------------------------
def servo_response(inertia: float, force: float, target: float, steps: int, dt: float = 1.0 / 240.0,
                   position_gain: float = POSITION_GAIN, angle: float = 0.0, velocity: float = 0.0):
    """One body on one servo, alone: its angle (rad) and angular velocity (rad/s) after each step.

    The body (moment of inertia ``inertia``, kg m^2) turns about its centre of gravity, tied to
    the static world by the walker's servo: a ``GearJoint`` whose phase is ``target`` (rad),
    ``error_bias`` from ``servo_error_bias(position_gain, dt)`` and ``max_force`` = ``force`` (N*m).
    No gravity, no damping, no contact: the motor law on its own, as the walker's joints use it.
    Returns two arrays of ``steps + 1`` values, the first the starting state. Angles are pymunk's
    (counter-clockwise), with no sign flip: the target is the phase.
    """
    if not inertia > 0 or not force >= 0:
        raise PhysicsError(f"servo_response needs inertia > 0 and force >= 0, got {inertia!r}, {force!r}")
    space = pymunk.Space()
    body = pymunk.Body(1.0, float(inertia))
    body.angle, body.angular_velocity = float(angle), float(velocity)
    servo = pymunk.GearJoint(space.static_body, body, float(target), 1.0)
    servo.error_bias = servo_error_bias(position_gain, dt)
    servo.max_force = float(force)
    space.add(body, servo)
    angles, velocities = [body.angle], [body.angular_velocity]
    for _ in range(int(steps)):
        space.step(dt)
        angles.append(body.angle)
        velocities.append(body.angular_velocity)
    return np.array(angles), np.array(velocities)
