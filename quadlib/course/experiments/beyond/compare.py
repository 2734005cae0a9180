"""The paper's GA against CMA-ES and random search, at equal numbers of evaluations.

Three ask/tell optimisers over the same genes and bounds (the paper's, the
frequency fixed at 0.12 rad/step), run by ``budget.run_budget``:

- the paper's GA: ``quadlib.evolution.GeneticAlgorithm`` (population 30);
- ``CMAES``: the ``cma`` package's CMA-ES on the free genes scaled to [0, 1]
  (force / 5, angles / 25, phases / 360: one step size fits all), started at the
  middle of the box with sigma0 = 0.25 (our choice: a quarter of each range), its
  default population (13 for 25 genes), its ``bounds`` option keeping every
  candidate inside [0, 1]; it minimises, so it is told -fitness;
- ``RandomSearch``: genomes drawn uniformly in the bounds, 30 at a time.

Seeds: ``cma`` draws from numpy's *global* generator, seeded by its ``'seed'``
option (and takes 0 to mean "fresh entropy", so seeds start at 1 here). To keep
numpy's global state nobody else's business, ``CMAES`` swaps its own stream in
around every call into ``cma`` and swaps the caller's back: the same seed gives
the same run whatever else used ``np.random`` in between.
"""

from __future__ import annotations

import sys
import warnings
from contextlib import contextmanager

import numpy as np

from quadlib.bounds import PAPER_FREQUENCY, GeneBounds
from quadlib.evolution import GAConfig, GeneticAlgorithm, WorldSpec, make_evaluator
from quadlib.worlds.world3d import EPISODE_STEPS
from quadlib.course.experiments.beyond.budget import run_budget

CMA_SIGMA0 = 0.25  # in units of each gene's range (our choice)
RANDOM_BATCH = 30  # genomes per ask: the GA's population
WORST = 1e9  # what CMA-ES is told for a non-finite fitness (it minimises -fitness)


class CMAES:
    """CMA-ES (package ``cma``) as an ask/tell optimiser over a ``GeneBounds``' genes.

    Fixed genes (zero width, e.g. the frequency) are not searched: they are set
    on every genome ``ask`` returns. ``seed`` >= 1.
    """

    def __init__(self, bounds: GeneBounds, seed: int, sigma0: float = CMA_SIGMA0, popsize: int | None = None):
        import cma

        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 1:
            raise ValueError(f"CMAES needs a whole-number seed >= 1 (cma takes 0 as 'fresh entropy'), got {seed!r}")
        if not 0 < sigma0 <= 1:
            raise ValueError(f"sigma0 is in units of each gene's range: 0 < sigma0 <= 1, got {sigma0!r}")
        self.bounds = bounds
        self.free = np.flatnonzero(~bounds.fixed)
        if self.free.size < 2:
            raise ValueError("CMA-ES needs at least 2 genes that can vary")
        options = {"seed": int(seed), "bounds": [0.0, 1.0], "verbose": -9, "verb_disp": 0, "verb_log": 0}
        if popsize is not None:
            options["popsize"] = int(popsize)
        self._state = None
        self._asked = None
        with self._own_random():
            self.es = cma.CMAEvolutionStrategy(np.full(self.free.size, 0.5), float(sigma0), options)
        self.popsize = int(self.es.popsize)

    @contextmanager
    def _own_random(self):
        outer = np.random.get_state()
        if self._state is not None:
            np.random.set_state(self._state)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # cma's notes on bounds and restarts, not for a student's screen
                yield
        finally:
            self._state = np.random.get_state()
            np.random.set_state(outer)

    def to_genomes(self, unit) -> np.ndarray:
        """Points of the unit cube of the free genes -> full genomes."""
        unit = np.atleast_2d(np.asarray(unit, dtype=float))
        genomes = np.tile(self.bounds.low, (len(unit), 1))
        genomes[:, self.free] = self.bounds.low[self.free] + unit * self.bounds.width[self.free]
        return genomes

    def ask(self) -> np.ndarray:
        with self._own_random():
            self._asked = self.es.ask()
        return self.to_genomes(np.clip(self._asked, 0.0, 1.0))

    def tell(self, fitness) -> None:
        if self._asked is None:
            raise RuntimeError("tell() before ask()")
        fitness = np.asarray(fitness, dtype=float).reshape(-1)
        if fitness.size != len(self._asked):
            raise ValueError(f"tell() needs {len(self._asked)} fitness values, got {fitness.size}")
        losses = np.where(np.isfinite(fitness), -fitness, WORST)
        with self._own_random():
            self.es.tell(self._asked, losses.tolist())
        self._asked = None


class RandomSearch:
    """Uniform random genomes in the bounds, ``batch`` per ask; ``tell`` learns nothing."""

    def __init__(self, bounds: GeneBounds, seed, batch: int = RANDOM_BATCH):
        if int(batch) < 1:
            raise ValueError(f"batch must be >= 1, got {batch!r}")
        self.bounds, self.batch = bounds, int(batch)
        self.rng = np.random.default_rng(seed)

    def ask(self) -> np.ndarray:
        return self.bounds.sample(self.rng, self.batch)

    def tell(self, fitness) -> None:
        pass


METHODS = ("ga", "cma-es", "random")


def make_optimizer(method: str, seed: int, frequency: float = PAPER_FREQUENCY):
    """One of ``METHODS`` on the paper's bounds with the frequency fixed."""
    bounds = GeneBounds.paper(frequency=frequency)
    if method == "ga":
        return GeneticAlgorithm(GAConfig(bounds=bounds), seed=seed)
    if method == "cma-es":
        return CMAES(bounds, seed=seed)
    if method == "random":
        return RandomSearch(bounds, seed=seed)
    raise ValueError(f"unknown method {method!r}; methods are {', '.join(METHODS)}")


def compare_experiment(seeds=(1, 2, 3), budget: int = 450, steps: int = EPISODE_STEPS, workers: int = 2,
                       frequency: float = PAPER_FREQUENCY, methods=METHODS, spec: WorldSpec | None = None,
                       stream=sys.stdout) -> dict:
    """Every method with every seed for ``budget`` evaluations in the same world (one shared evaluator)."""
    spec = spec if spec is not None else WorldSpec(steps=steps)
    runs = []
    with make_evaluator(spec, workers=workers) as evaluator:
        for seed in seeds:
            for method in methods:
                runs.append(run_budget(make_optimizer(method, seed, frequency), evaluator, budget, method, seed,
                                       stream))
    return {"settings": {"seeds": list(seeds), "budget": budget, "steps": spec.steps, "workers": workers,
                         "frequency": frequency, "methods": list(methods), "world": spec.to_dict(),
                         "cma_sigma0": CMA_SIGMA0, "random_batch": RANDOM_BATCH},
            "runs": [r.to_dict() for r in runs]}
