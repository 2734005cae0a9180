"""CMA-ES (the ``cma`` package) as an ask/tell optimiser over a ``GeneBounds``' genes.

It searches the free genes scaled to [0, 1] (force / 5, angles / 25, phases /
360 for the paper's bounds: one step size fits all), starting at the middle of
the box with sigma0 = 0.25 (our choice: a quarter of each range), with cma's
default population (13 for 25 genes) and its ``bounds`` option keeping every
candidate inside [0, 1]. cma minimises, so it is told -fitness (``WORST`` for a
non-finite one); the history and ``best`` keep the evaluator's own fitness.

Seeds: ``cma`` draws from numpy's *global* generator, seeded by its ``'seed'``
option (and takes 0 to mean "fresh entropy", so seeds start at 1 here). To keep
numpy's global state nobody else's business, ``CMAES`` swaps its own stream in
around every call into ``cma`` and swaps the caller's back: the same seed gives
the same run whatever else used ``np.random`` in between.

The interface of every optimiser here: ``ask() -> (k, n_genes)``,
``tell(fitness) -> history row``, ``best``, ``generation``, ``history``.
"""

from __future__ import annotations

import warnings
from contextlib import contextmanager

import numpy as np

from quadlib.bounds import GeneBounds
from quadlib.errors import ConfigError
from quadlib.evolution.history import batch_record, best_in_history, evaluations_done

CMA_SIGMA0 = 0.25  # in units of each gene's range (our choice)
WORST = 1e9  # what CMA-ES is told for a non-finite fitness (it minimises -fitness)


class CMAES:
    """CMA-ES over the free genes of ``bounds``; fixed genes (zero width, e.g. the frequency) are set on
    every genome ``ask`` returns. ``seed`` >= 1."""

    def __init__(self, bounds: GeneBounds, seed: int, sigma0: float = CMA_SIGMA0, popsize: int | None = None):
        import cma

        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 1:
            raise ConfigError(f"CMAES needs a whole-number seed >= 1 (cma takes 0 as 'fresh entropy'), got {seed!r}")
        if not 0 < sigma0 <= 1:
            raise ConfigError(f"sigma0 is in units of each gene's range: 0 < sigma0 <= 1, got {sigma0!r}")
        self.bounds = bounds
        self.free = np.flatnonzero(~bounds.fixed)
        if self.free.size < 2:
            raise ConfigError("CMA-ES needs at least 2 genes that can vary")
        options = {"seed": int(seed), "bounds": [0.0, 1.0], "verbose": -9, "verb_disp": 0, "verb_log": 0}
        if popsize is not None:
            options["popsize"] = int(popsize)
        self.generation = 0
        self.history: list[dict] = []
        self._state = None
        self._asked = None  # cma's points (unit cube) and the genomes made of them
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
        """The next ``popsize`` genomes (asking again before ``tell`` returns the same ones)."""
        if self._asked is None:
            with self._own_random():
                points = self.es.ask()
            self._asked = (points, self.to_genomes(np.clip(points, 0.0, 1.0)))
        return self._asked[1].copy()

    def tell(self, fitness) -> dict:
        """Tell cma the losses (-fitness); returns the generation's history row (the fitness as given)."""
        if self._asked is None:
            raise RuntimeError("tell() before ask(): ask for the genomes to evaluate first")
        points, genomes = self._asked
        fitness = np.asarray(fitness, dtype=float).reshape(-1)
        if fitness.size != len(points):
            raise ValueError(f"tell() needs {len(points)} fitness values (one per asked genome), got {fitness.size}")
        losses = np.where(np.isfinite(fitness), -fitness, WORST)
        with self._own_random():
            self.es.tell(points, losses.tolist())
        self._asked = None
        record = batch_record(self.generation, genomes, fitness, evaluations_done(self.history) + fitness.size)
        self.history.append(record)
        self.generation += 1
        return record

    @property
    def best(self) -> tuple[np.ndarray | None, float]:
        """The best (genome, fitness) told so far, as evaluated; (None, nan) while no fitness was finite."""
        return best_in_history(self.history)
