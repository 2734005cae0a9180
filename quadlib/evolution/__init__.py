"""Evolution engine: optimisers behind one ask/tell interface, one driver loop, checkpoints and progress.

- ``config``: ``GAConfig``, the GA's settings (defaults: the paper's driver).
- ``operators``: selection, crossover, mutation, random genomes (plain functions).
- Optimisers, one file each, each with ``ask() -> (k, n_genes)``, ``tell(fitness) -> history row``,
  ``best`` -> (genome, fitness), ``generation``, ``history``:
  ``ga`` (``GeneticAlgorithm``, the paper's; also ``state_dict`` / ``from_state``),
  ``cmaes`` (``CMAES``, the ``cma`` package), ``random_search`` (``RandomSearch``).
- ``history``: the rows every optimiser records; ``best_so_far``.
- ``driver``: ``drive(optimizer, evaluator, Limits(...))``, the one loop (generations, evaluations,
  time or a target fitness: whichever comes first) -> ``Run``.
- ``methods``: the one registry of methods, ``EVOLVE_METHODS`` (settings as data: "paper-ga",
  "gaussian-ga", "cmaes", "random", "live", "live-v2", "live-v1"), ``build_optimizer``; ``at_equal_evaluations``
  compares the short names ``METHODS`` ("ga", "cma-es", "random").
- ``spaces``: ``SPACES`` / ``get_space``, genome encodings (full, mirror, template) from the unit cube to 26 genes.
- ``screening``: ``ScreenedEvaluator``, the fitness cache and screened rollouts of the ``live`` method.
- ``evaluators``: serial, process pool, any Executor, Dask.
- ``checkpoint``: atomic JSON checkpoints; ``progress``: the one progress line.
- ``run``: ``evolve``, a named method (default the paper's GA, with checkpoints and resume), through ``drive``:
  ``plan_run`` (arguments checked), ``run_plan`` (driven), ``assemble`` (the result).
"""

from quadlib.evolution.config import ConfigError, GAConfig
from quadlib.evolution.checkpoint import CheckpointError
from quadlib.evolution.evaluators import (DaskEvaluator, EvaluationError, Evaluator, ExecutorEvaluator, PoolEvaluator,
                         SerialEvaluator, WorkerDiedError, make_evaluator)
from quadlib.evolution.ga import GeneticAlgorithm
from quadlib.evolution.cmaes import CMAES
from quadlib.evolution.random_search import RandomSearch
from quadlib.evolution.history import best_so_far, without_timing
from quadlib.evolution.driver import Limits, Run, drive
from quadlib.evolution.methods import EVOLVE_METHODS, METHODS, TROT_FITNESS, at_equal_evaluations, optimizer_for
from quadlib.evolution.screening import ScreenedEvaluator
from quadlib.evolution.spaces import SPACES, get_space
from quadlib.evolution.run import EvolutionResult, RunInterrupted, evolve, load_result
from quadlib.worlds.spec import WORLDS, WorldError, WorldSpec

__all__ = ["CMAES", "CheckpointError", "ConfigError", "DaskEvaluator", "EvaluationError", "Evaluator",
           "EVOLVE_METHODS", "EvolutionResult", "ExecutorEvaluator", "GAConfig", "GeneticAlgorithm", "Limits", "METHODS",
           "PoolEvaluator", "RandomSearch", "Run", "RunInterrupted", "SPACES", "ScreenedEvaluator", "SerialEvaluator", "TROT_FITNESS", "WORLDS", "WorkerDiedError",
           "WorldError", "WorldSpec", "at_equal_evaluations", "best_so_far", "drive", "evolve", "get_space", "load_result",
           "make_evaluator", "optimizer_for", "without_timing"]
