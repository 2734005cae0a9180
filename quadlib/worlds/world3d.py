"""The 3D world: the paper's quadruped on a plane in PyBullet.

Description
    One headless (``DIRECT``) PyBullet client holds a ground plane and the body
    built from a ``Morphology`` (the paper's, quirks and all, by default). Gravity
    is (0, 0, -10) m/s^2 and the time step pybullet's default 1/240 s, as in the
    paper's code.

Starting state
    Every run starts from an empty world, as the original's did: the client is
    reset (``resetSimulation``), the plane and the body are built again, and the
    torso, spawned at (0, 0, 0.5) m with identity orientation, drops for
    ``settle_steps`` (200) steps with no command sent: the joints are held by
    pybullet's default joint motors. ``resetSimulation`` on a kept client gives
    exactly the bits of a fresh ``connect``, whatever ran before; a snapshot
    restored with ``restoreState`` does not (the Trot ends 0.3 m elsewhere), so
    there is no snapshot. The URDF text is written to a file once per world.

Control
    From step 200 on, every step, each joint gets
    ``POSITION_CONTROL`` towards ``gait.targets(step - 200)`` with the gait's force
    as its torque limit and pybullet's default gains (one
    ``setJointMotorControlArray`` call; bit-identical to eight
    ``setJointMotorControl2`` calls, checked in the tests). 2500 steps in all.

Joint mapping
    The URDF's joints are FR-prox, FR-dist, FL-prox, FL-dist, HR-prox, HR-dist,
    HL-prox, HL-dist (indices 0..7); the gait is ordered LH, LF, RH, RF, so joint
    j takes the gait's joint ``PAPER_INDEX_OF_URDF_JOINT[j]`` = (6, 7, 2, 3, 4, 5, 0, 1).

Exactness
    With the original's URDF number strings (``morphology._f``), its target
    arithmetic (``Gait.targets``) and an empty world per run, the paper's four
    gaits end at the original simulator's own final positions, equal floats
    (``data/reference_positions.json``; docs/reference-model.md, "Bit for bit";
    tested in tests/test_paper_claims.py).
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass

import numpy as np

from quadlib.worlds._pybullet import p
from quadlib.worlds._silence import silenced
from quadlib.worlds.episode import EPISODE_STEPS, GRAVITY, SETTLE_STEPS, TIME_STEP
from quadlib.errors import PhysicsError
from quadlib.gait import Gait, N_JOINTS, as_gait
from quadlib.body.morphology import PAPER_BODY, PAPER_INDEX_OF_URDF_JOINT, Morphology, URDF_LEG_ORDER
from quadlib.io import shipped
from quadlib.rollout import Rollout

SPAWN_POSITION = (0.0, 0.0, 0.5)  # m

_URDF_JOINTS = list(range(N_JOINTS))
_URDF_COLUMNS = list(PAPER_INDEX_OF_URDF_JOINT)  # targets_urdf = targets_paper[:, _URDF_COLUMNS]
_PAPER_COLUMNS = [PAPER_INDEX_OF_URDF_JOINT.index(k) for k in range(N_JOINTS)]  # urdf -> paper order
_FEET_URDF_LINKS = {leg: 2 * URDF_LEG_ORDER.index(leg) + 1 for leg in ("LH", "LF", "RH", "RF")}
_FOOT_LINK_LIST = list(_FEET_URDF_LINKS.values())  # paper leg order


@dataclass(frozen=True)
class Physics:
    """Engine settings. Defaults are the paper's (pybullet's own defaults).

    ``ground_friction`` None keeps pybullet's default for the plane (the paper's
    code never set it); ``solver_iterations`` None keeps pybullet's 50.
    """

    time_step: float = TIME_STEP
    solver_iterations: int | None = None
    ground_friction: float | None = None
    gravity: float = GRAVITY

    def __post_init__(self):
        if not (np.isfinite(self.time_step) and self.time_step > 0):
            raise PhysicsError(f"physics.time_step must be a positive number of seconds, got {self.time_step!r}")
        if self.solver_iterations is not None and int(self.solver_iterations) < 1:
            raise PhysicsError(f"physics.solver_iterations must be >= 1, got {self.solver_iterations!r}")
        if self.ground_friction is not None and not self.ground_friction >= 0:
            raise PhysicsError(f"physics.ground_friction must be >= 0, got {self.ground_friction!r}")


PAPER_PHYSICS = Physics()


class World3D:
    """A reusable PyBullet world: one client, an empty world rebuilt for every run.

    Arguments
        morphology: the body (``PAPER_BODY`` by default).
        settle_steps: steps of free fall and settling before control (200).
        physics: engine settings (``Physics()``: the paper's).

    Use it as a context manager, or call ``close()``.
    """

    def __init__(self, morphology: Morphology = PAPER_BODY, settle_steps: int = SETTLE_STEPS,
                 physics: Physics = PAPER_PHYSICS):
        if isinstance(settle_steps, bool) or int(settle_steps) != settle_steps or settle_steps < 0:
            raise PhysicsError(f"settle_steps must be a whole number >= 0, got {settle_steps!r}")
        self.morphology = morphology
        self.settle_steps = int(settle_steps)
        self.physics = physics
        self._urdf = morphology.to_urdf()
        self._client = None
        self._urdf_path = None
        self.plane = self.body = None
        fd, self._urdf_path = tempfile.mkstemp(suffix=".urdf", prefix="quadlib-")
        with os.fdopen(fd, "w") as handle:  # loadURDF reads a file: write ours once, privately
            handle.write(self._urdf)
        with silenced():
            self._client = p.connect(p.DIRECT)
        self._reset()  # built and settled now, so that ``body`` and ``plane`` can be inspected

    # -- building --------------------------------------------------------------------
    def _reset(self, visuals: bool = True):
        """An empty world, then plane, body and the settle steps: the start of every run.

        ``visuals=False`` (the evaluation fast path) skips the URDF's visual shapes: only the
        camera sees them, and the physics is the same to the bit (tested).
        """
        client = self._client
        if client is None:
            raise RuntimeError("this World3D is closed")
        p.resetSimulation(physicsClientId=client)
        if self.physics.time_step != TIME_STEP:
            p.setTimeStep(self.physics.time_step, physicsClientId=client)
        if self.physics.solver_iterations is not None:
            p.setPhysicsEngineParameter(numSolverIterations=int(self.physics.solver_iterations),
                                        physicsClientId=client)
        p.setGravity(0, 0, self.physics.gravity, physicsClientId=client)
        plane_shape = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client)
        self.plane = p.createMultiBody(0, plane_shape, physicsClientId=client)
        if self.physics.ground_friction is not None:
            p.changeDynamics(self.plane, -1, lateralFriction=self.physics.ground_friction, physicsClientId=client)
        with silenced():
            flags = 0 if visuals else p.URDF_IGNORE_VISUAL_SHAPES
            self.body = p.loadURDF(self._urdf_path, SPAWN_POSITION, flags=flags, physicsClientId=client)
        step = p.stepSimulation
        for _ in range(self.settle_steps):
            step(physicsClientId=client)

    def close(self):
        if self._client is not None:
            try:
                p.disconnect(self._client)
            except p.error:
                pass
            self._client = None
        if self._urdf_path is not None:
            try:
                os.unlink(self._urdf_path)
            except OSError:
                pass
            self._urdf_path = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    @property
    def client(self) -> int:
        return self._client

    # -- running -----------------------------------------------------------------------
    def _control_rows(self, gait: Gait, steps: int) -> list:
        if int(steps) != steps or steps < self.settle_steps:
            raise PhysicsError(f"steps must be a whole number >= settle_steps ({self.settle_steps}), got {steps!r}")
        targets = gait.targets(np.arange(int(steps) - self.settle_steps))
        return targets[:, _URDF_COLUMNS].tolist()

    def final_position(self, gait, steps: int = EPISODE_STEPS) -> np.ndarray:
        """Run a gait and return only the torso's final (x, y, z), m: the evaluation fast path."""
        gait = as_gait(gait)
        rows = self._control_rows(gait, steps)
        self._reset(visuals=False)
        self._drive(rows, gait.force)
        return self._torso()

    def final_position_screened(self, gait, steps: int, check_step, keep) -> tuple[np.ndarray, int]:
        """``final_position`` with looks on the way: at each of ``check_step`` (one step count or an
        increasing sequence of them; steps done, settle included) ``keep(position)`` decides whether
        the run goes on.

        Returns (the torso's (x, y, z) where the run stopped, m; the steps run). The steps are
        ``final_position``'s, in stretches (``_drive``), and reading the position changes
        nothing, so a run that goes on ends at the same bits (tested); one that stops at a look
        holds exactly the first steps of the full run up to it.
        """
        gait = as_gait(gait)
        rows = self._control_rows(gait, steps)
        checks = [int(c) for c in np.atleast_1d(check_step)]
        looks = [c - self.settle_steps for c in checks]
        if not looks or any(not 0 < look < len(rows) for look in looks) or looks != sorted(set(looks)):
            raise PhysicsError(f"check_step must be one step count, or increasing ones, after the settle "
                               f"({self.settle_steps}) and before steps ({steps}), got {check_step!r}")
        self._reset(visuals=False)
        done = 0
        for look, check in zip(looks, checks):
            self._drive(rows[done:look], gait.force)
            done = look
            position = self._torso()
            if not keep(position):
                return position, check
        self._drive(rows[done:], gait.force)
        return self._torso(), int(steps)

    def _drive(self, rows, force: float) -> None:
        """Step the world once per row of joint targets (rad), every motor held to ``force`` N*m."""
        client, body = self._client, self.body
        forces = [force] * N_JOINTS
        control, step = p.setJointMotorControlArray, p.stepSimulation
        mode, joints = p.POSITION_CONTROL, _URDF_JOINTS
        for row in rows:
            control(body, joints, mode, targetPositions=row, forces=forces, physicsClientId=client)
            step(physicsClientId=client)

    def _torso(self) -> np.ndarray:
        """The torso's (x, y, z) now, m."""
        return np.array(p.getBasePositionAndOrientation(self.body, physicsClientId=self._client)[0])

    def rollout(self, gait, steps: int = EPISODE_STEPS, sample_every: int = 4,
                frame_every: int | None = None, camera=None) -> Rollout:
        """Run a gait and record it.

        Samples are taken at the settled state (step ``settle_steps``) and then
        every ``sample_every`` steps; the last step is always sampled. With
        ``frame_every``, a TinyRenderer frame is rendered that often (see
        ``quadlib.worlds.camera.Camera``).
        """
        gait = as_gait(gait)
        if int(sample_every) != sample_every or sample_every < 1:
            raise PhysicsError(f"sample_every must be a whole number >= 1, got {sample_every!r}")
        if frame_every is not None and (int(frame_every) != frame_every or frame_every < 1):
            raise PhysicsError(f"frame_every must be a whole number >= 1, got {frame_every!r}")
        rows = self._control_rows(gait, steps)
        self._reset()
        if frame_every is not None and camera is None:
            from quadlib.worlds.camera import Camera
            camera = Camera()
        recorder = _Recorder(self, camera)
        client, body = self._client, self.body
        forces = [gait.force] * N_JOINTS
        frame_every = frame_every or 0
        recorder.sample(self.settle_steps)
        if frame_every:
            recorder.frame()
        last = len(rows) - 1
        for t, row in enumerate(rows):
            p.setJointMotorControlArray(body, _URDF_JOINTS, p.POSITION_CONTROL, targetPositions=row,
                                        forces=forces, physicsClientId=client)
            p.stepSimulation(physicsClientId=client)
            done = t + 1
            if done % sample_every == 0 or t == last:
                recorder.sample(self.settle_steps + done)
            if frame_every and done % frame_every == 0:
                recorder.frame()
        return recorder.finish(gait, int(steps), sample_every)


class _Recorder:
    """Collects samples of one rollout (kept out of the fast path)."""

    def __init__(self, world: World3D, camera):
        self.world, self.camera = world, camera
        self.steps, self.pos, self.orn = [], [], []
        self.q, self.qd, self.tau, self.feet, self.torso = [], [], [], [], []
        self.frames = []

    def frame(self):
        w = self.world
        pos, _ = p.getBasePositionAndOrientation(w.body, physicsClientId=w.client)
        self.frames.append(self.camera.capture(w.client, pos))

    def sample(self, step: int):
        w = self.world
        client, body = w.client, w.body
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=client)
        states = p.getJointStates(body, _URDF_JOINTS, physicsClientId=client)
        touching = {c[3] for c in p.getContactPoints(bodyA=body, bodyB=w.plane, physicsClientId=client)}
        self.steps.append(step)
        self.pos.append(pos)
        self.orn.append(orn)
        self.q.append([states[j][0] for j in _PAPER_COLUMNS])
        self.qd.append([states[j][1] for j in _PAPER_COLUMNS])
        self.tau.append([states[j][3] for j in _PAPER_COLUMNS])
        self.feet.append([link in touching for link in _FOOT_LINK_LIST])
        self.torso.append(-1 in touching)

    def finish(self, gait: Gait, steps: int, sample_every: int) -> Rollout:
        w = self.world
        pos = np.array(self.pos, dtype=float)
        orn = np.array(self.orn, dtype=float)
        nonfinite = not (np.isfinite(pos).all() and np.isfinite(orn).all())
        rollout = Rollout(
            world="3d", gait=gait, steps=steps, settle_steps=w.settle_steps, dt=w.physics.time_step,
            sample_every=sample_every, step_index=np.array(self.steps), base_position=pos,
            base_orientation=orn, joint_angles=np.array(self.q), joint_velocities=np.array(self.qd),
            joint_torques=np.array(self.tau), foot_contacts=np.array(self.feet, dtype=bool),
            final_position=pos[-1].copy(), final_orientation=orn[-1].copy(), fell=False,
            nonfinite=nonfinite, frames=self.frames,
            extras={"torso_contact": np.array(self.torso, dtype=bool),
                    "morphology": w.morphology.to_dict()},
        )
        rollout.fell = bool(rollout.up_z[-1] < 0) if not nonfinite else False
        return rollout


def simulate(gait, steps: int = EPISODE_STEPS, morphology: Morphology = PAPER_BODY,
             physics: Physics = PAPER_PHYSICS, **rollout_options) -> Rollout:
    """Build a world, run one gait, close the world. See ``World3D.rollout``."""
    with World3D(morphology, physics=physics) as world:
        return world.rollout(gait, steps=steps, **rollout_options)


def original_final_positions() -> dict[str, list[float]]:
    """The original simulator's own final (x, y, z), m, of the paper's four gaits after 2500 steps.

    Measured by running the author's code headless on this stack (``data/reference_positions.json``;
    docs/reference-model.md, "Bit for bit"). ``World3D`` ends at exactly these floats.
    """
    data = json.loads(shipped("", "reference_positions.json").read_text())
    return {name: list(entry["final_position"]) for name, entry in data["gaits"].items()}
