"""The paper's GA against CMA-ES and random search, at equal numbers of evaluations.

Three ask/tell optimisers of the engine (``quadlib.evolution``) over the same
genes and bounds (the paper's, the frequency fixed at 0.12 rad/step), run by the
engine's ``at_equal_evaluations`` -- the same comparison notebook 03 makes of
the GA and random search:

- the paper's GA: ``GeneticAlgorithm`` (population 30);
- ``CMAES``: the ``cma`` package's CMA-ES on the free genes scaled to [0, 1],
  sigma0 = 0.25 of each range, its default population (13 for 25 genes); it
  swaps its own seeded stream in and out of numpy's global generator around
  every call into ``cma`` (``quadlib.evolution.cmaes``);
- ``RandomSearch``: genomes drawn uniformly in the bounds, 30 at a time.
"""

from __future__ import annotations

import sys

from quadlib.bounds import PAPER_FREQUENCY
from quadlib.evolution import CMAES, METHODS, GAConfig, RandomSearch, WorldSpec, make_evaluator  # noqa: F401
from quadlib.evolution.cmaes import CMA_SIGMA0
from quadlib.evolution.methods import at_equal_evaluations, optimizer_for
from quadlib.evolution.random_search import RANDOM_BATCH
from quadlib.worlds.world3d import EPISODE_STEPS


def make_optimizer(method: str, seed: int, frequency: float = PAPER_FREQUENCY):
    """One of ``METHODS`` on the paper's bounds with the frequency fixed at ``frequency`` rad/step."""
    return optimizer_for(method, GAConfig.paper(frequency), seed)


def compare_experiment(seeds=(1, 2, 3), budget: int = 450, steps: int = EPISODE_STEPS, workers: int = 2,
                       frequency: float = PAPER_FREQUENCY, methods=METHODS, spec: WorldSpec | None = None,
                       stream=sys.stdout) -> dict:
    """Every method with every seed for ``budget`` evaluations in the same world (one shared evaluator)."""
    spec = spec if spec is not None else WorldSpec(steps=steps)
    with make_evaluator(spec, workers=workers) as evaluator:
        runs = at_equal_evaluations(GAConfig.paper(frequency), evaluator, budget, seeds, methods, stream)
    return {"settings": {"seeds": list(seeds), "budget": budget, "steps": spec.steps, "workers": workers,
                         "frequency": frequency, "methods": list(methods), "world": spec.to_dict(),
                         "cma_sigma0": CMA_SIGMA0, "random_batch": RANDOM_BATCH},
            "runs": [r.to_dict() for r in runs]}
