"""Evolution engine: the paper's GA with pluggable evaluators, checkpoints and progress.

- ``config``: ``GAConfig``, the GA's settings (defaults: the paper's driver).
- ``operators``: selection, crossover, mutation, random genomes (plain functions).
- ``ga``: ``GeneticAlgorithm``, the ask/tell core.
- ``worlds``: ``WorldSpec``, which world evaluates a genome and how it is scored.
- ``evaluators``: serial, process pool, any Executor, Dask.
- ``checkpoint``: atomic JSON checkpoints; ``progress``: one line per generation.
- ``run``: ``evolve``, the loop that ties them together.
"""

from quadlib.evolution.config import ConfigError, GAConfig
from quadlib.evolution.checkpoint import CheckpointError
from quadlib.evolution.evaluators import (DaskEvaluator, EvaluationError, Evaluator, ExecutorEvaluator, PoolEvaluator,
                         SerialEvaluator, WorkerDiedError, make_evaluator)
from quadlib.evolution.ga import GeneticAlgorithm
from quadlib.evolution.run import EvolutionResult, evolve, load_result
from quadlib.worlds.spec import WORLDS, WorldError, WorldSpec

__all__ = ["CheckpointError", "ConfigError", "DaskEvaluator", "EvaluationError", "Evaluator", "EvolutionResult",
           "ExecutorEvaluator", "GAConfig", "GeneticAlgorithm", "PoolEvaluator", "SerialEvaluator", "WORLDS",
           "WorkerDiedError", "WorldError", "WorldSpec", "evolve", "load_result", "make_evaluator"]
