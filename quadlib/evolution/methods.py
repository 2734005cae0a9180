"""The optimisers by name, and several of them at equal numbers of evaluations.

- ``METHODS``: "ga" (the paper's GA with the config given), "cma-es" (``CMAES``
  on the config's bounds), "random" (``RandomSearch`` in the config's bounds,
  a batch of the config's population).
- ``optimizer_for(method, config, seed)``: one of them.
- ``at_equal_evaluations(...)``: every method with every seed for exactly the same
  number of evaluations on one evaluator -- the GA against random search (notebook
  03) and against CMA-ES (notebook 07) both run through it.

"Equal evaluations" counts simulations, not generations: the GA does not
re-simulate its elites (28 new genomes a generation after the first 30), CMA-ES
asks 13 at a time in 25 dimensions; a last batch that would go over is cut.
"""

from __future__ import annotations

import sys

from quadlib.errors import ConfigError
from quadlib.evolution.cmaes import CMAES
from quadlib.evolution.config import GAConfig
from quadlib.evolution.driver import Limits, Run, drive
from quadlib.evolution.ga import GeneticAlgorithm
from quadlib.evolution.random_search import RandomSearch

METHODS = ("ga", "cma-es", "random")
REPORT_EVERY = 100  # evaluations between two progress lines of a compared run


def optimizer_for(method: str, config: GAConfig, seed):
    """The optimiser named ``method`` (one of ``METHODS``) over ``config``'s bounds, seeded with ``seed``."""
    if method == "ga":
        return GeneticAlgorithm(config, seed=seed)
    if method == "cma-es":
        return CMAES(config.bounds, seed=seed)
    if method == "random":
        return RandomSearch(config.bounds, seed=seed, batch=config.population)
    raise ConfigError(f"unknown method {method!r}; methods are {', '.join(METHODS)}")


def at_equal_evaluations(config: GAConfig, evaluator, evaluations: int, seeds, methods=METHODS,
                         stream=sys.stdout) -> list[Run]:
    """Every method with every seed (seed by seed, methods in the order given) for ``evaluations`` evaluations.

    Each ``Run`` is labelled with its method; one shared ``evaluator``.
    """
    runs = []
    for seed in seeds:
        for method in methods:
            runs.append(drive(optimizer_for(method, config, seed), evaluator, Limits(evaluations=evaluations),
                              label=method, seed=seed, stream=stream, report_every=REPORT_EVERY))
    return runs
