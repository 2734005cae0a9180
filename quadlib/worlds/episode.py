"""An episode's constants, once: every world, experiment and sweep imports them from here.

Where each number comes from (the paper's code, ``REFERENCE-MODEL.md``):

- ``TIME_STEP``: 1/240 s, pybullet's default step (the paper never sets it);
  ``quadlib.gait.STEPS_PER_SECOND`` (240) is the same number seen from the gait.
- ``GRAVITY``: -10 m/s^2 along the vertical axis (the paper's ``setGravity(0, 0, -10)``).
- ``SETTLE_STEPS``: 200 steps of drop and settling with no command before control starts.
- ``EPISODE_STEPS``: 2500 steps in all, settle included (the paper's headless evaluation).
- ``PLANE_FRICTION``: 0.5, pybullet's default lateral friction of the ground plane
  (measured with ``getDynamicsInfo``; the paper never sets it). Bullet multiplies it
  by the body's 1.0, so it is the contact's friction coefficient; the 2D world
  uses it for its ground too.
"""

from __future__ import annotations

from quadlib.gait import STEPS_PER_SECOND

TIME_STEP = 1.0 / STEPS_PER_SECOND  # s: 1/240
GRAVITY = -10.0  # m/s^2
SETTLE_STEPS = 200  # steps before the first command
EPISODE_STEPS = 2500  # steps in all, settle included
PLANE_FRICTION = 0.5  # the ground plane's lateral friction, pybullet's default

__all__ = ["EPISODE_STEPS", "GRAVITY", "PLANE_FRICTION", "SETTLE_STEPS", "TIME_STEP"]
