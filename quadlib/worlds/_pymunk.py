"""pymunk's private API, in one place, and the public calls that give the same bits.

The 2D world's step loop is its whole cost, and pymunk's public wrappers add
about 1 us of Python per call (``Space.step`` runs its bookkeeping every step).
So the loop calls Chipmunk's C functions straight through pymunk's cffi handle
(``pymunk._chipmunk_cffi.lib``) on the C pointers pymunk keeps in ``Space._space``,
``Constraint._constraint`` and ``Body._body``. Those names are pymunk's private
API as of pymunk 7.x (checked with 7.3.1); nothing else in quadlib touches them.

With any other pymunk (``PRIVATE_API`` False) every function here falls back to
the public API: ``Space.step``, ``GearJoint.phase`` and ``Body.position`` /
``angle`` / ``angular_velocity`` call the same C functions, so the numbers are the
same bits either way, only slower (tested: ``tests/test_world2d_pymunk.py``).
"""

from __future__ import annotations

import numpy as np
import pymunk

WRITTEN_FOR = 7  # pymunk's major version whose private names this module uses


def _private_lib(version: str = pymunk.version):
    """Chipmunk's cffi ``lib`` when pymunk is the version this module was written for, else None."""
    try:
        major = int(str(version).split(".")[0])
    except ValueError:
        return None
    if major != WRITTEN_FOR:
        return None
    try:
        from pymunk._chipmunk_cffi import lib
    except ImportError:
        return None
    needed = ("cpSpaceStep", "cpGearJointSetPhase", "cpBodyGetPosition", "cpBodyGetAngle",
              "cpBodyGetAngularVelocity")
    return lib if all(hasattr(lib, name) for name in needed) else None


_cp = _private_lib()
PRIVATE_API = _cp is not None


class Loop:
    """Steps a space and sets its servos' phases: 8 phases and one step per simulation step.

    ``servos`` are the walker's 8 ``GearJoint``s in paper joint order; ``private``
    False uses the public API (same bits, slower).
    """

    def __init__(self, space: pymunk.Space, servos, dt: float, private: bool = PRIVATE_API):
        self.dt, self.private = dt, bool(private and PRIVATE_API)
        self._space, self._servos = space, tuple(servos)
        if self.private:
            self._c_space = space._space
            self._c_servos = [servo._constraint for servo in servos]

    def idle(self, steps: int):
        """``steps`` steps with no new command."""
        if not self.private:
            for _ in range(steps):
                self._space.step(self.dt)
            return
        step, space, dt = _cp.cpSpaceStep, self._c_space, self.dt
        for _ in range(steps):
            step(space, dt)

    def drive(self, phases):
        """One step per row of ``phases`` (8 servo phases, rad), each set before its step."""
        if not self.private:
            space, servos, dt = self._space, self._servos, self.dt
            for row in phases:
                for servo, phase in zip(servos, row):
                    servo.phase = phase
                space.step(dt)
            return
        step, space, dt, set_phase = _cp.cpSpaceStep, self._c_space, self.dt, _cp.cpGearJointSetPhase
        s0, s1, s2, s3, s4, s5, s6, s7 = self._c_servos
        for p0, p1, p2, p3, p4, p5, p6, p7 in phases:
            set_phase(s0, p0)
            set_phase(s1, p1)
            set_phase(s2, p2)
            set_phase(s3, p3)
            set_phase(s4, p4)
            set_phase(s5, p5)
            set_phase(s6, p6)
            set_phase(s7, p7)
            step(space, dt)


class StateReader:
    """Reads x, y, angle, angular velocity of some bodies: an (n, 4) array.

    Chipmunk's getters directly cost a third of pymunk's properties.
    """

    def __init__(self, bodies, private: bool = PRIVATE_API):
        self.private = bool(private and PRIVATE_API)
        self._bodies = tuple(bodies)
        if self.private:
            self._handles = [body._body for body in bodies]

    def __call__(self) -> np.ndarray:
        if not self.private:
            return np.array([(b.position.x, b.position.y, b.angle, b.angular_velocity) for b in self._bodies])
        get_p, get_a, get_w = _cp.cpBodyGetPosition, _cp.cpBodyGetAngle, _cp.cpBodyGetAngularVelocity
        rows = []
        for body in self._handles:
            v = get_p(body)
            rows.append((v.x, v.y, get_a(body), get_w(body)))
        return np.array(rows)


__all__ = ["Loop", "PRIVATE_API", "StateReader", "WRITTEN_FOR"]
