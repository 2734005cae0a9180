"""The perturbation scale as a slider: one gait walked in a few worlds perturbed more or less.

``scaled_ranges(scale)`` shrinks or widens every range of ``robust.PERTURBATION_RANGES`` about the
paper's value (scale 0: the paper's world only; 1: the robust experiment's ranges; 2: twice as wide,
friction clipped at 0). ``ScaleExplorer(gait, worlds, seed)`` is the draw callback of notebook 07's
slider: ``explorer(scale)`` walks the gait in ``worlds`` perturbed worlds and returns a matplotlib
Figure of their torso paths from above, beside the path in the paper's world. The worlds come from
the same uniform draws at every scale (a fresh ``numpy.random.default_rng(seed)`` each call), so
moving the slider moves each world continuously away from the paper's.
"""

from __future__ import annotations

import numpy as np

from quadlib.course.experiments.beyond.robust import NOMINAL_VALUES, PERTURBATION_RANGES, draw_perturbations
from quadlib.errors import ConfigError
from quadlib.fitness import score
from quadlib.gait import as_gait
from quadlib.worlds.episode import EPISODE_STEPS
from quadlib.worlds.perturbation import NOMINAL
from quadlib.worlds.world3d import World3D


def scaled_ranges(scale: float) -> dict:
    """``PERTURBATION_RANGES`` with each range's distance from the paper's value times ``scale`` (>= 0)."""
    scale = float(scale)
    if not scale >= 0:
        raise ConfigError(f"the perturbation scale must be a number >= 0, got {scale!r}")
    ranges = {}
    for name, (low, high) in PERTURBATION_RANGES.items():
        nominal = NOMINAL_VALUES[name]
        ranges[name] = (max(0.0, nominal - scale * (nominal - low)), nominal + scale * (high - nominal))
    return ranges


class ScaleExplorer:
    """``explorer(scale) -> Figure``: ``gait``'s torso path in ``worlds`` worlds drawn at ``scale``, from above.

    steps: simulation steps per walk (the paper's 2500 by default). Each call simulates
    ``worlds`` episodes (about 0.2 s each on an idle core); the paper's world is simulated once.
    """

    def __init__(self, gait="trot", worlds: int = 3, seed: int = 0, steps: int = EPISODE_STEPS):
        self.gait, self.worlds, self.seed, self.steps = as_gait(gait), int(worlds), int(seed), int(steps)
        self._nominal = None

    def perturbations(self, scale: float) -> tuple:
        """The ``worlds`` perturbations at ``scale`` (the same draws at every scale)."""
        return draw_perturbations(np.random.default_rng(self.seed), self.worlds, scaled_ranges(scale))

    def path(self, perturbation) -> np.ndarray:
        """The torso's (x, y) path, m, of one walk in ``perturbation``'s world."""
        with World3D(perturbation.morphology(), physics=perturbation.physics()) as world:
            return world.rollout(self.gait, steps=self.steps, sample_every=20).base_position[:, :2]

    def __call__(self, scale: float = 1.0):
        import matplotlib.pyplot as plt

        if self._nominal is None:
            self._nominal = self.path(NOMINAL)
        fig, ax = plt.subplots(figsize=(6.5, 4.2), layout="constrained")
        ax.plot(*self._nominal.T, color="black", linewidth=2.5, label="the paper's world")
        for i, perturbation in enumerate(self.perturbations(scale)):
            xy = self.path(perturbation)
            fitness = score((*xy[-1], 0.0), "abs_x_minus_abs_y")
            masses = ", ".join(f"{k.split('_')[0]} x{v:.2f}" for k, v in perturbation.factors)
            ax.plot(*xy.T, color=f"C{i}", label=f"friction {perturbation.ground_friction:.2f}, {masses}: "
                                                 f"|x| - |y| = {fitness:.2f} m")
        ax.plot(0, 0, "ko")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(f"{self.gait.name or 'the gait'} in {self.worlds} worlds at perturbation scale {scale:g}")
        ax.legend(fontsize="x-small", loc="best")
        ax.grid(alpha=0.3)
        return fig
