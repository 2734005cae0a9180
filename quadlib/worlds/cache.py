"""This process's worlds, kept for reuse: the one world cache.

Building a world costs time (a 3D world: a pybullet client, its URDF written
once), so evaluators, tasks and experiments keep worlds here between genomes:

- ``cached_world(spec)``: the world a ``WorldSpec`` names (what the evaluators use);
- ``cached_world3d(morphology, physics, settle_steps)``: a ``World3D`` for a body and
  physics (co-evolution's bodies, robust gaits' perturbed worlds);
- ``cached(key, build)``: the cache itself, for any hashable key and builder.

One cache per thread (a world must not run two gaits at once); least recently
used worlds are closed beyond ``max_worlds``. Every world starts each run from
an empty world (the 3D world calls ``resetSimulation``, the 2D world builds a new
space), so a cached world gives the same bits as a freshly built one: the cache
only saves time.
"""

from __future__ import annotations

import threading
from collections import OrderedDict

MAX_WORLDS = 8  # worlds kept per thread: a 3D world's pybullet client holds about 35 MB (measured)

_LOCAL = threading.local()


def _worlds() -> OrderedDict:
    cache = getattr(_LOCAL, "worlds", None)
    if cache is None:
        cache = _LOCAL.worlds = OrderedDict()
    return cache


def _close(world) -> None:
    getattr(world, "close", lambda: None)()


def cached(key, build, max_worlds: int = MAX_WORLDS):
    """This thread's world for ``key`` (``build()`` on first use) and whether it was built just now."""
    cache = _worlds()
    world = cache.get(key)
    if world is not None:
        cache.move_to_end(key)
        return world, False
    while len(cache) >= max(1, int(max_worlds)):
        _close(cache.popitem(last=False)[1])
    world = cache[key] = build()
    return world, True


def cached_world(spec, max_worlds: int = MAX_WORLDS):
    """This thread's world for a ``WorldSpec`` (built with ``spec.build()`` on first use)."""
    return cached(spec, spec.build, max_worlds)[0]


def cached_world3d(morphology=None, physics=None, settle_steps: int | None = None,
                   max_worlds: int = MAX_WORLDS):
    """This thread's ``World3D`` for a body and physics (defaults: the paper's), and whether it was built now."""
    from quadlib.body.morphology import PAPER_BODY
    from quadlib.worlds.episode import SETTLE_STEPS
    from quadlib.worlds.world3d import PAPER_PHYSICS, World3D

    morphology = PAPER_BODY if morphology is None else morphology
    physics = PAPER_PHYSICS if physics is None else physics
    settle_steps = SETTLE_STEPS if settle_steps is None else int(settle_steps)
    key = ("3d", morphology, physics, settle_steps)
    return cached(key, lambda: World3D(morphology, settle_steps=settle_steps, physics=physics), max_worlds)


def cached_count() -> int:
    """How many worlds this thread keeps now."""
    return len(_worlds())


def clear_worlds() -> None:
    """Close every world this thread keeps."""
    cache = _worlds()
    while cache:
        _close(cache.popitem()[1])


__all__ = ["MAX_WORLDS", "cached", "cached_count", "cached_world", "cached_world3d", "clear_worlds"]
