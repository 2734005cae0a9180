"""quadlib: evolving legged locomotion, from sinusoids to a 3D quadruped.

The modules, in the order data flows through them:

- ``quadlib.gait``: the paper's 26-number gait model (units, names, validation).
- ``quadlib.bounds``: the paper's GA bounds.
- ``quadlib.morphology``: the body's dimensions and masses, and its URDF.
- ``quadlib.world3d``: the PyBullet world; ``quadlib.rollout``: what a run records.
- ``quadlib.fitness``: the three fitness measures.
- ``quadlib.render``: headless frames, GIFs and trajectory plots.
"""

from .gait import (GENE_NAMES, JOINT_NAMES, N_GENES, PAPER_GAITS, Gait, GaitError, gait_names,
                   load_gait)
from .bounds import GeneBounds

__all__ = ["GENE_NAMES", "JOINT_NAMES", "N_GENES", "PAPER_GAITS", "Gait", "GaitError", "GeneBounds",
           "gait_names", "load_gait"]
__version__ = "0.1.0"
