"""quadlib: evolving legged locomotion, from sinusoids to a 3D quadruped.

The modules, in the order data flows through them:

- ``quadlib.gait``: the paper's 26-number gait model (units, names, validation);
  ``quadlib.bounds``: the paper's GA bounds.
- ``quadlib.body.morphology``: the body's dimensions and masses, its hip modes and its URDF.
- ``quadlib.worlds.world3d``: the PyBullet world; ``quadlib.worlds.world2d`` (with ``walker2d``): the
  pymunk side view. Both return a ``quadlib.rollout.Rollout``.
- ``quadlib.fitness``: the three fitness measures.
- ``quadlib.evolution``: the paper's GA (ask/tell), evaluators, checkpoints;
  ``quadlib.course.experiments.ga_baseline``: random search at equal evaluations.
- ``quadlib.analysis``: footfalls, duty factors, couplings, gait names, cost of transport.
- ``quadlib.viz.render`` (3D), ``quadlib.viz.draw2d`` (2D), ``quadlib.viz.gait_plots``, ``quadlib.viz.analysis_plots``,
  ``quadlib.viz.evolution_plots``, ``quadlib.viz.anatomy``: pictures.
- ``quadlib.course.experiments.sweep2d``, ``quadlib.course.experiments.sensitivity``, ``quadlib.course.experiments.evolved_gaits``, ``quadlib.course.experiments.beyond``:
  the course's experiments, each with a command that remakes its saved results.
- ``quadlib.course.selfcheck``: the notebooks' exercise checks.
"""

from quadlib.gait import (GENE_NAMES, JOINT_NAMES, N_GENES, PAPER_GAITS, Gait, GaitError, gait_names,
                   load_gait)
from quadlib.bounds import GeneBounds

__all__ = ["GENE_NAMES", "JOINT_NAMES", "N_GENES", "PAPER_GAITS", "Gait", "GaitError", "GeneBounds",
           "gait_names", "load_gait"]
__version__ = "0.1.0"  # the one version source: pyproject.toml reads it (dynamic version)
