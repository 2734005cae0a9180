"""The 2D world: a side view of the paper's quadruped in pymunk.

Description
    The same body as the 3D world, seen from its right-hand side (x forward, y
    up): the torso box and four two-segment legs built from the same
    ``Morphology`` (``quadlib.worlds.walker2d`` says how, quirks of the paper's hips
    included). Left and right legs share the plane and never collide with each
    other or the torso; every shape collides with the ground.

Gaits
    The same 26-number gait as in 3D, unchanged: a paper gait, an evolved 3D
    genome, or a gait evolved here can be replayed in the other world. The
    servos take minus the gait's targets (pymunk angle = -pybullet angle,
    docs/reference-model.md, "The 2D side view: sign convention"), so a gait walks the same way in both worlds.

Control
    One servo per joint with pybullet's ``POSITION_CONTROL`` law and default
    gains (velocity target 0.1 * error / dt, torque limit = the gait's force):
    see ``quadlib.worlds.walker2d``. Fixed step 1/240 s, gravity -10 m/s^2.

Starting state
    The torso's centre spawns 0.5 m above the ground, joints at 0, and drops for
    ``settle_steps`` (200) steps with the joints held and no command; from step
    200 on, joint j follows ``gait.targets(step - 200)``. 2500 steps in all.

Determinism
    Every run builds a fresh ``pymunk.Space`` and simulates the drop again, so
    the same gait gives the same bits, whatever ran before, in any process.
    A ``World2D`` holds only plain settings: it pickles, and workers can build
    it from plain arguments.

Speed
    The step loop is the cost of a run: targets are computed for all steps at
    once with numpy, and each step makes 8 ``cpGearJointSetPhase`` calls and one
    ``cpSpaceStep`` call straight through pymunk's cffi handle (pymunk's
    ``Space.step`` wrapper adds about 1 us of Python per step; pymunk's private
    API lives in ``quadlib.worlds._pymunk``, with a public fallback, same bits). The rollout and
    the fast path run the same loop, so they give the same bits
    (``benchmarks/bench_world2d.py`` measures it).

Recorded (``rollout``)
    A ``quadlib.rollout.Rollout`` like the 3D one: positions mapped to 3D axes
    (x forward, y = 0, z up), the torso's pitch as a quaternion about y, joint
    angles / velocities in pybullet's sign, torque magnitudes, feet on the ground, and in
    ``extras``: ``segment_poses`` (n, 9, 3) x, y (up), angle of each body
    (``BODY_NAMES`` order: torso, then the segments in paper joint order),
    ``geometry`` (each body's outline, for ``quadlib.viz.draw2d``), ``torso_contact``,
    ``torques_signed``, ``morphology`` and ``physics``. ``fell``: the torso ends
    upside down (its up axis below the horizontal); ``nonfinite``: a pose became
    NaN or inf (the fitnesses are then NaN). The fast path returns whatever the
    final position is, NaN included.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import asdict, dataclass, fields
from typing import Mapping

import numpy as np

from quadlib.errors import ConfigError, PhysicsError
from quadlib.gait import LEGS, Gait, as_gait
from quadlib.body.morphology import PAPER_BODY, Morphology
from quadlib.rollout import Rollout
from quadlib.worlds._pymunk import Loop
from quadlib.worlds.episode import EPISODE_STEPS, GRAVITY, SETTLE_STEPS, TIME_STEP
from quadlib.worlds.walker2d import (BODY_NAMES, GROUND_FRICTION, POSITION_GAIN, SPAWN_HEIGHT, TorqueReader, Walker2D,
                       body_geometry, build_walker, servo_error_bias)

PYMUNK_COLLISION_BIAS = (1.0 - 0.1) ** 60  # pymunk's default: 10% of an overlap fixed per 1/60 s


@dataclass(frozen=True)
class Physics2D:
    """Engine settings of the 2D world, in metres, kilograms and seconds.

    - ``time_step``, ``gravity``: as the 3D world (1/240 s, -10 m/s^2).
    - ``ground_friction``: pybullet's default plane friction (0.5); segments carry
      the URDF's 1.0 and pymunk multiplies the two, as Bullet does.
    - ``iterations``: pymunk's solver iterations (its default 10; pybullet uses
      50). More iterations shift the chaotic gaits' distances (Trot: 0.3 m at 10,
      1.5 m at 50; Boogie and Pacing barely move) but not the picture, and 10
      keep a step near 5 us.
    - ``collision_slop``: overlap allowed before contacts push, m. pymunk's
      default (0.1) is meant for pixels: 0.5 mm here.
    - ``collision_bias``: pymunk's default (10% of an overlap fixed per 1/60 s).
    - ``damping``: velocity fraction kept per second, exp(-0.04): pybullet's
      default multibody damping of 0.04 1/s (linear term).
    - ``spawn_height``: torso centre above the ground at the start, m (as 3D).
    - ``position_gain``: the servo's fraction of the error corrected per step
      (pybullet's default positionGain 0.1).
    - ``hold_torque``: the torque limit holding the joints during the settle
      phase (pybullet's default motors hold them; inf: rigidly).
    """

    time_step: float = TIME_STEP
    gravity: float = GRAVITY
    ground_friction: float = GROUND_FRICTION
    iterations: int = 10
    collision_slop: float = 0.0005
    collision_bias: float = PYMUNK_COLLISION_BIAS
    damping: float = math.exp(-0.04)
    spawn_height: float = SPAWN_HEIGHT
    position_gain: float = POSITION_GAIN
    hold_torque: float = math.inf

    def __post_init__(self):
        positive = ("time_step", "spawn_height", "hold_torque")
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, numbers.Real) or math.isnan(value):
                raise PhysicsError(f"physics2d.{f.name} must be a number, got {value!r}")
            if f.name in positive and not value > 0:
                raise PhysicsError(f"physics2d.{f.name} must be > 0, got {value!r}")
        if not math.isfinite(self.time_step):
            raise PhysicsError(f"physics2d.time_step must be finite, got {self.time_step!r}")
        if int(self.iterations) != self.iterations or self.iterations < 1:
            raise PhysicsError(f"physics2d.iterations must be a whole number >= 1, got {self.iterations!r}")
        for name in ("ground_friction", "collision_slop"):
            if not 0 <= getattr(self, name) < math.inf:
                raise PhysicsError(f"physics2d.{name} must be >= 0 and finite, got {getattr(self, name)!r}")
        for name in ("collision_bias", "damping"):
            if not 0 <= getattr(self, name) <= 1:
                raise PhysicsError(f"physics2d.{name} is a fraction in [0, 1], got {getattr(self, name)!r}")
        servo_error_bias(self.position_gain, self.time_step)  # checks the gain's range
        object.__setattr__(self, "iterations", int(self.iterations))

    def to_dict(self) -> dict:
        return asdict(self)


PAPER_PHYSICS2D = Physics2D()


def _as_physics(physics) -> Physics2D:
    if isinstance(physics, Physics2D):
        return physics
    if isinstance(physics, Mapping):
        unknown = sorted(set(physics) - {f.name for f in fields(Physics2D)})
        if unknown:
            raise PhysicsError(f"unknown physics2d field(s) {unknown}; fields are "
                            f"{[f.name for f in fields(Physics2D)]}")
        return Physics2D(**physics)
    raise PhysicsError(f"physics must be a Physics2D or a dict of its fields, got {type(physics).__name__}")


def _as_morphology(morphology) -> Morphology:
    if isinstance(morphology, Morphology):
        return morphology
    if isinstance(morphology, Mapping):
        try:
            return Morphology(**morphology)
        except TypeError as exc:
            raise ConfigError(f"bad morphology fields: {exc}") from None
    raise ConfigError(f"morphology must be a Morphology or a dict of its fields, got {type(morphology).__name__}")


class World2D:
    """The 2D world: build it once, run many gaits (each run in a fresh space).

    Arguments
        morphology: the body (``PAPER_BODY``; a ``Morphology`` or a dict of its fields).
        settle_steps: steps of drop and settling with the joints held (200).
        physics: a ``Physics2D`` or a dict of its fields (``PAPER_PHYSICS2D``).

    Methods mirror ``World3D``: ``rollout``, ``final_position``, ``close`` (nothing
    to free), and it is a context manager.
    """

    world = "2d"

    def __init__(self, morphology=PAPER_BODY, settle_steps: int = SETTLE_STEPS, physics=PAPER_PHYSICS2D):
        if isinstance(settle_steps, bool) or int(settle_steps) != settle_steps or settle_steps < 0:
            raise PhysicsError(f"settle_steps must be a whole number >= 0, got {settle_steps!r}")
        self.morphology = _as_morphology(morphology)
        self.settle_steps = int(settle_steps)
        self.physics = _as_physics(physics)

    def __repr__(self) -> str:
        return f"World2D(hip_mode={self.morphology.hip_mode!r}, settle_steps={self.settle_steps})"

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        """Nothing to free (a run's space lives only during the run); here to mirror ``World3D``."""

    # -- building -------------------------------------------------------------------
    def build(self) -> Walker2D:
        """A fresh walker in a fresh space, at the spawn pose, joints held (not yet settled)."""
        return build_walker(self.morphology, self.physics)

    def settled(self) -> Walker2D:
        """A fresh walker after the settle phase: what every run starts from."""
        walker = self.build()
        _loop(walker).idle(self.settle_steps)
        return walker

    def _phases(self, gait: Gait, steps) -> list:
        if isinstance(steps, bool) or int(steps) != steps or steps < self.settle_steps:
            raise PhysicsError(f"steps must be a whole number >= settle_steps ({self.settle_steps}), got {steps!r}")
        # servo phase = -target: pymunk's angles are counter-clockwise, pybullet's about +y
        return (-gait.targets(np.arange(int(steps) - self.settle_steps))).tolist()

    # -- running --------------------------------------------------------------------
    def final_position(self, gait, steps: int = EPISODE_STEPS) -> np.ndarray:
        """Run a gait; only the torso's final (x, 0, z), m: the evaluation fast path."""
        gait = as_gait(gait)
        phases = self._phases(gait, steps)
        walker = self.settled()
        walker.track(gait.force, self.physics.position_gain)
        _loop(walker).drive(phases)
        x, y = walker.torso.position
        return np.array([x, 0.0, y])

    def rollout(self, gait, steps: int = EPISODE_STEPS, sample_every: int = 4) -> Rollout:
        """Run a gait and record it.

        Samples are taken at the settled state (step ``settle_steps``), then every
        ``sample_every`` steps; the last step is always sampled (as in 3D).
        """
        gait = as_gait(gait)
        if isinstance(sample_every, bool) or int(sample_every) != sample_every or sample_every < 1:
            raise PhysicsError(f"sample_every must be a whole number >= 1, got {sample_every!r}")
        sample_every = int(sample_every)
        phases = self._phases(gait, steps)
        walker = self.settled()
        walker.track(gait.force, self.physics.position_gain)
        loop, recorder = _loop(walker), _Recorder(walker)
        recorder.sample(self.settle_steps)
        for start in range(0, len(phases), sample_every):
            chunk = phases[start:start + sample_every]
            loop.drive(chunk)
            recorder.sample(self.settle_steps + start + len(chunk))
        return recorder.finish(self, gait, int(steps), sample_every)


def _loop(walker: Walker2D) -> Loop:
    """The hot loop of a walker: 8 phase setters and one space step per simulation step."""
    return Loop(walker.space, walker.servos, walker.dt)


class _Recorder:
    """Collects the samples of one rollout (kept out of the fast path)."""

    def __init__(self, walker: Walker2D):
        self.walker = walker
        self.torques = TorqueReader(walker)
        self.steps, self.poses, self.q, self.qd, self.tau, self.feet, self.torso = [], [], [], [], [], [], []

    def sample(self, step: int):
        w = self.walker
        feet, torso = w.touching()
        state = w.state()
        self.steps.append(step)
        self.poses.append(state[:, :3])
        self.q.append(w.joint_angles(state))
        self.qd.append(w.joint_velocities(state))
        self.tau.append(self.torques())
        self.feet.append(feet)
        self.torso.append(torso)

    def finish(self, world: World2D, gait: Gait, steps: int, sample_every: int) -> Rollout:
        poses = np.array(self.poses, dtype=float)
        x, y, angle = poses[:, 0, 0], poses[:, 0, 1], poses[:, 0, 2]
        position = np.stack([x, np.zeros_like(x), y], axis=1)
        orientation = pitch_quaternion(angle)
        nonfinite = not np.isfinite(poses).all()
        fell = bool(np.cos(angle[-1]) < 0) if not nonfinite else False
        return Rollout(
            world="2d", gait=gait, steps=steps, settle_steps=world.settle_steps, dt=world.physics.time_step,
            sample_every=sample_every, step_index=np.array(self.steps), base_position=position,
            base_orientation=orientation, joint_angles=np.array(self.q), joint_velocities=np.array(self.qd),
            joint_torques=np.array(self.tau), foot_contacts=np.array(self.feet, dtype=bool),
            final_position=position[-1].copy(), final_orientation=orientation[-1].copy(), fell=fell,
            nonfinite=nonfinite,
            extras={"segment_poses": poses, "body_names": BODY_NAMES,
                    "geometry": body_geometry(world.morphology),
                    "torso_contact": np.array(self.torso, dtype=bool),
                    "torques_signed": self.torques.signed,
                    "morphology": world.morphology.to_dict(), "physics": world.physics.to_dict()},
        )


def pitch_quaternion(angle) -> np.ndarray:
    """(n, 4) quaternions x, y, z, w of the 3D rotation matching a pymunk torso angle.

    A counter-clockwise pymunk angle tips the nose up: a rotation of -angle about
    the 3D +y axis.
    """
    half = -0.5 * np.asarray(angle, dtype=float)
    zero = np.zeros_like(half)
    return np.stack([zero, np.sin(half), zero, np.cos(half)], axis=-1)


def simulate2d(gait, steps: int = EPISODE_STEPS, morphology=PAPER_BODY, settle_steps: int = SETTLE_STEPS,
               physics=PAPER_PHYSICS2D, **rollout_options) -> Rollout:
    """Run one gait in a 2D world and record it. See ``World2D.rollout``."""
    world = World2D(morphology, settle_steps=settle_steps, physics=physics)
    return world.rollout(gait, steps=steps, **rollout_options)


__all__ = ["EPISODE_STEPS", "PAPER_PHYSICS2D", "Physics2D", "SETTLE_STEPS", "TIME_STEP", "World2D",
           "foot_track", "pitch_quaternion", "simulate2d"]


def foot_track(rollout: Rollout):
    """Where each foot's end cap is over a 2D rollout: ``(x, y, angle, radius)``.

    ``x``, ``y``: (n, 4) the centre of each lower segment's far end cap (m; y up; paper leg
    order LH, LF, RH, RF); ``angle``: (n, 4) those segments' pymunk angles (rad,
    counter-clockwise); ``radius``: the cap's radius (m). The lowest point of the foot is
    ``radius`` below ``y``; a foot rolling without slipping moves ``x`` by ``-radius * d(angle)``.
    """
    try:
        poses, geometry, names = (rollout.extras[key] for key in ("segment_poses", "geometry", "body_names"))
    except KeyError:
        raise PhysicsError("foot_track reads a 2D rollout (World2D.rollout): this one has no segment poses") from None
    xs, ys, angles, radii = [], [], [], []
    for leg in LEGS:
        row = list(names).index(f"{leg}-dist")
        _, (bx, by), radius = geometry[f"{leg}-dist"]["capsule"]
        x, y, angle = poses[:, row, 0], poses[:, row, 1], poses[:, row, 2]
        c, s = np.cos(angle), np.sin(angle)
        xs.append(x + c * bx - s * by)
        ys.append(y + s * bx + c * by)
        angles.append(angle)
        radii.append(radius)
    return np.stack(xs, axis=1), np.stack(ys, axis=1), np.stack(angles, axis=1), float(radii[0])
