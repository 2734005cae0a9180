"""Evaluating genomes that need more than the engine's one fixed world.

The engine (``quadlib.evolution``) evaluates a 26-gene genome in one world named
by a ``WorldSpec``. The experiments here need a world per body (co-evolution) or
several perturbed worlds per genome (robust gaits), so they use a *task*: a small
picklable object whose ``__call__(genome)`` returns ``(fitness, worlds_built)``
and gets its worlds from this process's cache (``world_for``).

``TaskEvaluator(task, workers)`` runs a task over a batch of genomes, in this
process or in a pool of ``workers`` processes kept for the whole run, and has
the engine's ``Evaluator`` interface (``evaluate(genomes) -> fitness``,
``close()``), so it plugs into ``GeneticAlgorithm`` ask/tell the same way.

Determinism: a ``World3D`` restores its settled snapshot before every rollout
(``deterministicOverlappingPairs``), so a world reused from the cache gives the
same bits as a freshly built one. The cache only saves time; serial and
parallel runs give the same fitness.
"""

from __future__ import annotations

import multiprocessing
from collections import OrderedDict
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from quadlib.evolution import Evaluator
from quadlib.evolution.evaluators import as_batch, run_chunks
from quadlib.body.morphology import Morphology
from quadlib.worlds.world3d import PAPER_PHYSICS, SETTLE_STEPS, Physics, World3D

MAX_WORLDS = 8  # worlds kept per process: each pybullet client holds about 35 MB (measured)

_WORLDS: OrderedDict = OrderedDict()


def world_for(morphology: Morphology, physics: Physics = PAPER_PHYSICS, settle_steps: int = SETTLE_STEPS,
              max_worlds: int = MAX_WORLDS) -> tuple[World3D, bool]:
    """This process's world for a body and physics, and whether it was built just now.

    Least recently used worlds are closed beyond ``max_worlds``. Building a world
    settles the body (``settle_steps``) and saves its snapshot once.
    """
    key = (morphology, physics, int(settle_steps))
    world = _WORLDS.get(key)
    if world is not None:
        _WORLDS.move_to_end(key)
        return world, False
    while len(_WORLDS) >= max(1, int(max_worlds)):
        _WORLDS.popitem(last=False)[1].close()
    world = _WORLDS[key] = World3D(morphology, settle_steps=settle_steps, physics=physics)
    return world, True


def clear_worlds() -> None:
    """Close every cached world of this process."""
    while _WORLDS:
        _WORLDS.popitem()[1].close()


def run_task(task, genomes) -> list[tuple[float, int]]:
    """``task(genome)`` for each genome (what a worker runs for one chunk)."""
    return [task(g) for g in genomes]


class TaskEvaluator(Evaluator):
    """Evaluate genomes with a task, serially (``workers=1``) or in a process pool.

    After each ``evaluate``: ``worlds_built`` counts the worlds built so far
    (summed over processes), ``evaluations`` the genomes evaluated.
    """

    def __init__(self, task, workers: int = 1, chunksize: int = 1):
        if int(workers) < 1:
            raise ValueError(f"workers must be >= 1, got {workers!r}")
        if int(chunksize) < 1:
            raise ValueError(f"chunksize must be >= 1, got {chunksize!r}")
        self.task, self.workers, self.chunksize = task, int(workers), int(chunksize)
        self.worlds_built = self.evaluations = 0
        self._pool = None
        if self.workers > 1:
            self._pool = ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"))

    def evaluate(self, genomes) -> np.ndarray:
        genomes = as_batch(genomes)
        if self._pool is None:
            results = run_task(self.task, genomes)
        else:
            results = run_chunks(self._pool, run_task, self.task, genomes, self.chunksize)
        self.evaluations += len(results)
        self.worlds_built += sum(built for _, built in results)
        return np.array([fitness for fitness, _ in results], dtype=float)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def __repr__(self) -> str:
        return f"TaskEvaluator({type(self.task).__name__}, {self.workers} worker(s))"
