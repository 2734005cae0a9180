"""What the engine evaluates in: a picklable ``WorldSpec`` that builds a world by name.

The engine never imports a world itself. A spec names one (``"3d"``, ``"2d"``,
a toy world below, or any ``"module:Class"``), and ``fitness_of(spec, genome)``
builds that world once per thread (``quadlib.worlds.cache``, keyed by the spec),
runs ``world.final_position(gait, steps=...)`` and scores the final (x, y) with a
fitness of ``quadlib.fitness``. Pool and Dask workers call the
same function, so each keeps its world alive across generations.

A world class is built as ``World(morphology=...)`` (``morphology`` only when the
spec has one) and has ``final_position(gait, steps) -> (x, y, z)``.
"""

from __future__ import annotations

import importlib
import os
from dataclasses import asdict, dataclass, field

import numpy as np

from quadlib.errors import WorldError
from quadlib.fitness import FITNESSES, score
from quadlib.gait import Gait
from quadlib.worlds.cache import cached, cached_world
from quadlib.worlds.episode import EPISODE_STEPS

WORLDS = {
    "3d": "quadlib.worlds.world3d:World3D",
    "2d": "quadlib.worlds.world2d:World2D",
    "sphere": "quadlib.worlds.toy:SphereWorld",
    "crash": "quadlib.worlds.toy:CrashWorld",
}
DEFAULT_STEPS = EPISODE_STEPS  # the paper's headless evaluation, settle included


@dataclass(frozen=True)
class WorldSpec:
    """Which world evaluates a genome, and how it is scored.

    world: a key of ``WORLDS`` or ``"module:Class"``.
    steps: simulation steps per evaluation, settle included (the paper's 2500).
    fitness: a key of ``quadlib.fitness.FITNESSES`` (the paper's code: |x| - |y|).
    morphology: ``Morphology`` fields as a dict, or None for the world's default body.
    options: more keyword arguments for the world's constructor (plain JSON values).
    """

    world: str = "3d"
    steps: int = DEFAULT_STEPS
    fitness: str = "abs_x_minus_abs_y"
    morphology: tuple | None = None  # stored as sorted (name, value) pairs: hashable
    options: tuple = field(default=())

    def __post_init__(self):
        if not isinstance(self.world, str) or (self.world not in WORLDS and ":" not in self.world):
            raise WorldError(f"unknown world {self.world!r}; worlds are {', '.join(WORLDS)} (or 'module:Class')")
        if isinstance(self.steps, bool) or int(self.steps) != self.steps or self.steps < 1:
            raise WorldError(f"steps must be a whole number >= 1, got {self.steps!r}")
        object.__setattr__(self, "steps", int(self.steps))
        if self.fitness not in FITNESSES:
            raise WorldError(f"unknown fitness {self.fitness!r}; choose one of {', '.join(FITNESSES)}")
        for name in ("morphology", "options"):
            value = getattr(self, name)
            if isinstance(value, dict):
                object.__setattr__(self, name, tuple(sorted(value.items())))
        if hasattr(self.morphology, "to_dict"):  # a Morphology object
            object.__setattr__(self, "morphology", tuple(sorted(self.morphology.to_dict().items())))

    def world_class(self):
        """Import the world's class (lazily: a missing world fails here, with its name)."""
        target = WORLDS.get(self.world, self.world)
        module, _, name = target.partition(":")
        try:
            return getattr(importlib.import_module(module), name)
        except ImportError as exc:
            raise WorldError(f"world {self.world!r} is not available: cannot import {module} ({exc})") from None
        except AttributeError:
            raise WorldError(f"world {self.world!r} is not available: {module} has no {name}") from None

    def build(self):
        """A new world object (callers usually want ``cached_world(spec)``)."""
        kwargs = dict(self.options)
        if self.morphology is not None:
            from quadlib.body.morphology import Morphology
            kwargs["morphology"] = Morphology(**dict(self.morphology))
        return self.world_class()(**kwargs)

    def score(self, final_position) -> float:
        """The spec's fitness of a final position; NaN if it is not finite."""
        return score(final_position, self.fitness)

    def to_dict(self) -> dict:
        data = asdict(self)
        data["morphology"] = None if self.morphology is None else dict(self.morphology)
        data["options"] = dict(self.options)
        return data

    @classmethod
    def from_dict(cls, data: dict) -> "WorldSpec":
        return cls(**data)


def evaluate_genome(spec: WorldSpec, genome) -> tuple[float, bool]:
    """Fitness of one genome in this thread's world for ``spec``, and whether that world was built for it."""
    gait = Gait(np.asarray(genome, dtype=float))
    world, built = cached(spec, spec.build)
    return spec.score(world.final_position(gait, steps=spec.steps)), built


def fitness_of(spec: WorldSpec, genome) -> float:
    """Fitness of one genome in this thread's world for ``spec``. NaN for a non-finite outcome."""
    return evaluate_genome(spec, genome)[0]


def warm_up(spec: WorldSpec) -> int:
    """Build this process's world now (a pool initializer); returns the process id."""
    cached_world(spec)
    return os.getpid()
