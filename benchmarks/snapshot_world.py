"""The 3D world's old evaluation loop (the "snapshot" loop), kept as the baseline of the cost of exactness.

Before the 3D world was made exact, a world was built and settled once and every
evaluation restored that settled state: ``deterministicOverlappingPairs=1`` set
before anything was built, gravity, the plane, the body, 200 settle steps, one
``saveState``; then per genome ``restoreState`` and 2300 control steps, each one
``setJointMotorControlArray`` call (targets computed once per genome, numpy) and
one ``stepSimulation``. It is deterministic but not the original's physics: the
Trot ends near x = -8.97 m instead of the original's -9.2729 m. Written here with
pybullet calls directly, so that it does not depend on what the library does now.
"""

from __future__ import annotations

import os
import tempfile

import numpy as np

from quadlib.body.morphology import PAPER_BODY, PAPER_INDEX_OF_URDF_JOINT
from quadlib.gait import N_JOINTS, as_gait
from quadlib.worlds._pybullet import p
from quadlib.worlds._silence import silenced
from quadlib.worlds.episode import EPISODE_STEPS, GRAVITY, SETTLE_STEPS
from quadlib.worlds.world3d import SPAWN_POSITION

_JOINTS = list(range(N_JOINTS))
_COLUMNS = list(PAPER_INDEX_OF_URDF_JOINT)  # URDF joint j takes the gait's joint _COLUMNS[j]


class SnapshotWorld:
    """Build and settle once, ``saveState`` once; every run is ``restoreState`` + the control steps."""

    def __init__(self, urdf: str = PAPER_BODY.to_urdf()):
        with silenced():
            self.client = p.connect(p.DIRECT)
        client = self.client
        p.setPhysicsEngineParameter(deterministicOverlappingPairs=1, physicsClientId=client)
        p.setGravity(0, 0, GRAVITY, physicsClientId=client)
        plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client)
        p.createMultiBody(0, plane, physicsClientId=client)
        fd, path = tempfile.mkstemp(suffix=".urdf", prefix="bench-snapshot-")
        try:
            with os.fdopen(fd, "w") as handle:
                handle.write(urdf)
            with silenced():
                self.body = p.loadURDF(path, SPAWN_POSITION, physicsClientId=client)
        finally:
            os.unlink(path)
        for _ in range(SETTLE_STEPS):
            p.stepSimulation(physicsClientId=client)
        self.state = p.saveState(physicsClientId=client)  # once: each saveState keeps ~130 KB

    def final_position(self, gait, steps: int = EPISODE_STEPS) -> np.ndarray:
        """restoreState, then ``steps - 200`` control steps; the torso's final (x, y, z), m."""
        gait = as_gait(gait)
        rows = gait.targets(np.arange(steps - SETTLE_STEPS))[:, _COLUMNS].tolist()
        client, body = self.client, self.body
        p.restoreState(self.state, physicsClientId=client)
        forces = [gait.force] * N_JOINTS
        control, step, mode = p.setJointMotorControlArray, p.stepSimulation, p.POSITION_CONTROL
        for row in rows:
            control(body, _JOINTS, mode, targetPositions=row, forces=forces, physicsClientId=client)
            step(physicsClientId=client)
        return np.array(p.getBasePositionAndOrientation(body, physicsClientId=client)[0])

    def close(self):
        if self.client is not None:
            p.disconnect(self.client)
            self.client = None
