"""Toy worlds: cheap, pure Python, for tests and for trying an optimiser without a simulator."""

from __future__ import annotations

import os

import numpy as np

from quadlib.worlds.spec import DEFAULT_STEPS

class SphereWorld:
    """A toy world: the gait "walks" x = 25 - (distance to a target genome)^2.

    Genes are measured in units of the paper's bounds (force / 5, angles / 25,
    phase / 360, frequency ignored), so x is at most 25, at the target
    (all genes at 0.7 of their bound) and y = 0. Deterministic and instant.
    """

    SCALE = np.array([1.0, 5.0] + [25.0, 25.0, 360.0] * 8)
    TARGET = 0.7

    def __init__(self, morphology=None):
        self.morphology = morphology

    def final_position(self, gait, steps: int = DEFAULT_STEPS) -> np.ndarray:
        genes = np.asarray(gait, dtype=float)[1:] / self.SCALE[1:]
        return np.array([25.0 - float(np.sum((genes - self.TARGET) ** 2)), 0.0, 0.0])


class CrashWorld(SphereWorld):
    """A toy world whose process dies (``os._exit``) at its ``after + 1``-th evaluation: to see a failed run."""

    def __init__(self, morphology=None, after: int = 0):
        super().__init__(morphology)
        self.after = int(after)
        self.evaluations = 0

    def final_position(self, gait, steps: int = DEFAULT_STEPS) -> np.ndarray:
        if self.evaluations >= self.after:
            os._exit(17)
        self.evaluations += 1
        return super().final_position(gait, steps)
