"""Bit-preserving speed-ups of the exact 3D evaluation, as World3D subclasses (measured by bench_world3d.py).

Each must give the exact path's final positions, equal floats (the benchmark checks
it on every gait it times). They are proposals for ``quadlib.worlds.world3d``,
kept here so that their gain can be measured against the library as it is.

NoVisualsWorld
    The body is loaded with ``URDF_IGNORE_VISUAL_SHAPES``: in a DIRECT client
    pybullet otherwise hands every <visual> to its TinyRenderer (meshes, colours),
    which an evaluation never draws.
ForkedWorld
    The empty world is built and settled once (200 steps, as every run does);
    every evaluation then forks the process and runs its 2300 control steps in
    the child, which starts from a memory-identical copy of that freshly settled
    world. The parent's world is never stepped again, so each child starts from
    exactly the state a new ``_reset`` would give: same bits, without repeating
    the build and the settle. POSIX only; the child sends (x, y, z) back through
    a pipe.
"""

from __future__ import annotations

import contextlib
import functools
import os
import struct

import numpy as np

from quadlib.errors import EvaluationError
from quadlib.gait import N_JOINTS, as_gait
from quadlib.worlds._pybullet import p
from quadlib.worlds.episode import EPISODE_STEPS
from quadlib.worlds.world3d import _URDF_JOINTS, World3D


@contextlib.contextmanager
def _urdf_flags(flags: int):
    """Inside the block, ``p.loadURDF`` gets ``flags`` (a benchmark shortcut, not how a patch would do it)."""
    real = p.loadURDF
    p.loadURDF = functools.partial(real, flags=flags)
    try:
        yield
    finally:
        p.loadURDF = real


class NoVisualsWorld(World3D):
    def _reset(self):
        with _urdf_flags(p.URDF_IGNORE_VISUAL_SHAPES):
            super()._reset()


def _control(client: int, body: int, rows: list, force: float) -> tuple:
    forces = [force] * N_JOINTS
    control, step, mode = p.setJointMotorControlArray, p.stepSimulation, p.POSITION_CONTROL
    for row in rows:
        control(body, _URDF_JOINTS, mode, targetPositions=row, forces=forces, physicsClientId=client)
        step(physicsClientId=client)
    return p.getBasePositionAndOrientation(body, physicsClientId=client)[0]


def in_child(run) -> np.ndarray:
    """Fork; the child runs ``run()`` -> 3 floats, writes them to a pipe and exits. The parent is untouched."""
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:
        status = 1
        try:
            os.close(read_fd)
            os.write(write_fd, struct.pack("3d", *run()))
            status = 0
        finally:
            os._exit(status)
    os.close(write_fd)
    data = b""
    try:
        while len(data) < 24:
            chunk = os.read(read_fd, 24 - len(data))
            if not chunk:
                break
            data += chunk
    finally:
        os.close(read_fd)
        os.waitpid(pid, 0)
    if len(data) != 24:
        raise EvaluationError("the forked 3D evaluation died before sending its final position")
    return np.array(struct.unpack("3d", data))


class ForkedWorld(World3D):
    def final_position(self, gait, steps: int = EPISODE_STEPS) -> np.ndarray:
        gait = as_gait(gait)
        rows = self._control_rows(gait, steps)  # the constructor's _reset left the world freshly settled
        return in_child(functools.partial(_control, self._client, self.body, rows, gait.force))
