"""Random search: genomes drawn uniformly in the bounds, ``batch`` at a time; ``tell`` learns nothing.

The baseline any optimiser must beat. It draws with ``GeneBounds.sample`` from
``default_rng(seed)``, the way the GA draws its first generation, so with the
same seed and a batch of the GA's population its first batch *is* the GA's
first generation; after that the GA breeds and random search keeps drawing.
(``sample`` draws row after row, so the batch size does not change the genomes.)

The interface of every optimiser here: ``ask() -> (batch, n_genes)``,
``tell(fitness) -> history row``, ``best``, ``generation``, ``history``.
"""

from __future__ import annotations

import numpy as np

from quadlib.bounds import GeneBounds
from quadlib.errors import ConfigError
from quadlib.evolution.history import batch_record, best_in_history, evaluations_done

RANDOM_BATCH = 30  # genomes per ask: the paper's GA population


class RandomSearch:
    """Uniform random genomes in ``bounds``, ``batch`` per ask, from ``default_rng(seed)``."""

    def __init__(self, bounds: GeneBounds, seed=None, batch: int = RANDOM_BATCH):
        if isinstance(batch, bool) or int(batch) != batch or batch < 1:
            raise ConfigError(f"batch must be a whole number >= 1, got {batch!r}")
        self.bounds, self.batch = bounds, int(batch)
        self.rng = np.random.default_rng(seed)
        self.generation = 0
        self.history: list[dict] = []
        self._asked: np.ndarray | None = None

    def ask(self) -> np.ndarray:
        """The next ``batch`` genomes (asking again before ``tell`` returns the same ones)."""
        if self._asked is None:
            self._asked = self.bounds.sample(self.rng, self.batch)
        return self._asked.copy()

    def tell(self, fitness) -> dict:
        """Record the batch's fitness; returns its history row."""
        if self._asked is None:
            raise RuntimeError("tell() before ask(): ask for the genomes to evaluate first")
        fitness = np.asarray(fitness, dtype=float).reshape(-1)
        if fitness.size != len(self._asked):
            raise ValueError(f"tell() needs {len(self._asked)} fitness values (one per asked genome), "
                             f"got {fitness.size}")
        record = batch_record(self.generation, self._asked, fitness, evaluations_done(self.history) + fitness.size)
        self.history.append(record)
        self.generation += 1
        self._asked = None
        return record

    @property
    def best(self) -> tuple[np.ndarray | None, float]:
        """The best (genome, fitness) told so far; (None, nan) while no fitness was finite."""
        return best_in_history(self.history)
