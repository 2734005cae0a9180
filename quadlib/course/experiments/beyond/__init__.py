"""Beyond the paper: the experiments of notebook 07.

- ``coevolve``: body genes beside the gait genes (``decode`` -> (Gait, Morphology)),
  one cached world per body, against gait-only evolution at equal evaluations.
- ``compare``: the paper's GA against CMA-ES (``cma``) and random search.
- ``robust``: fitness averaged over perturbed worlds (friction, masses); held-out tests.
- ``fidelity``: solver iterations and time step against time and rank agreement.
- ``budget``: any ask/tell optimiser for a fixed number of evaluations (the engine's driver).
- ``experiments``: the four by name with the saved runs' settings; ``results``: the saved JSON results.
- ``report``: the notebook's text tables (its figures: ``quadlib.viz.experiment_plots``; ranks and
  correlations: ``quadlib.analysis.stats``).

Run the long experiments with ``quadlib beyond <experiment> --out FILE``.
"""

from quadlib.course.experiments.beyond.budget import run_budget
from quadlib.course.experiments.beyond.coevolve import (BODY_GENE_NAMES, BODY_GENES, COEVOLUTION_GENE_NAMES, CoevolutionTask, coevolution_bounds,
                       decode, decode_body, encode, encode_body)
from quadlib.course.experiments.beyond.compare import CMAES, RandomSearch, make_optimizer
from quadlib.course.experiments.beyond.fidelity import Fidelity
from quadlib.course.experiments.beyond.results import load_result
from quadlib.course.experiments.beyond.robust import NOMINAL, Perturbation, RobustTask, draw_perturbations
from quadlib.analysis.stats import rankdata, spearman
from quadlib.evolution.history import best_so_far

__all__ = ["BODY_GENES", "BODY_GENE_NAMES", "CMAES", "COEVOLUTION_GENE_NAMES", "CoevolutionTask",
           "Fidelity", "NOMINAL", "Perturbation", "RandomSearch", "RobustTask", "best_so_far",
           "coevolution_bounds", "decode", "decode_body", "draw_perturbations", "encode", "encode_body",
           "load_result", "make_optimizer", "rankdata", "run_budget", "spearman"]
