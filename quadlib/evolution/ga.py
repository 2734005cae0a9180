"""The paper's genetic algorithm as an ask/tell object: any evaluator fits between.

::

    ga = GeneticAlgorithm(GAConfig(), seed=1)
    for _ in range(20):
        genomes = ga.ask()                 # the genomes that need a fitness
        ga.tell(evaluator.evaluate(genomes))
    ga.best                                # (genome, fitness): the best so far

It has the interface of every optimiser here (``ask() -> (k, n_genes)``,
``tell(fitness) -> history row``, ``best``, ``generation``, ``history``) and,
for checkpoints, ``state_dict`` / ``from_state``.

One generation (``ask`` after a ``tell``): the evaluated population, sorted best
first, gives its ``elites`` unchanged -- with their fitness, so they are not
simulated again (the simulator is deterministic: same result, less work) --
then ``pairs`` crossovers of parents drawn by ``selection``, each child mutated,
then random immigrants up to the population size. The first ``ask`` draws the
whole population at random.

NaN and inf fitness rank as the worst (kept as given in ``fitness``, counted in
the history's ``nonfinite``); the history's best and mean use finite values only
(``quadlib.evolution.history``).
"""

from __future__ import annotations

import numpy as np

from quadlib.io import floats_from_json, json_float
from quadlib.evolution.config import GAConfig
from quadlib.evolution.history import best_in_history, evaluations_done, generation_record
from quadlib.evolution.operators import random_genomes, ranking_key


class GeneticAlgorithm:
    """Ask/tell core of the paper's GA. All randomness comes from one seeded generator.

    Attributes after a ``tell``: ``population`` (n, 26) sorted best first,
    ``fitness`` (n,), ``generation`` (how many generations were evaluated),
    ``history`` (one ``history.generation_record`` per generation; ``evaluations``
    there is cumulative: the elites are not counted again).
    """

    def __init__(self, config: GAConfig | None = None, seed=None, restart_after: int | None = None,
                 restart_keep: int | None = None):
        """``restart_after`` (not the paper's; None: never): once the best has not improved for that
        many generations (counted from the last improvement or restart), the next generation is a
        restart: the ``restart_keep`` best kept (None: the config's elites; 0: a fresh start, as the
        first generation), everyone else a random immigrant (its history row has ``restart``).
        After a restart the stall is judged by the new population's own progress; the best ever
        evaluated stays the run's best (``best``)."""
        if restart_after is not None and (isinstance(restart_after, bool) or not isinstance(restart_after, int)
                                          or restart_after < 1):
            raise ValueError(f"restart_after must be a whole number of generations >= 1 (or None), got {restart_after!r}")
        self.config = config if config is not None else GAConfig()
        population = self.config.population
        if restart_keep is not None and (isinstance(restart_keep, bool) or not isinstance(restart_keep, int)
                                         or not 0 <= restart_keep < population):
            raise ValueError(f"restart_keep must be a whole number from 0 to {population - 1} (or None), "
                             f"got {restart_keep!r}")
        self.restart_after, self.restart_keep = restart_after, restart_keep
        self.rng = np.random.default_rng(seed)
        self.generation = 0
        self.population: np.ndarray | None = None
        self.fitness: np.ndarray | None = None
        self.history: list[dict] = []
        self._pending = None  # (genomes, fitness with NaN where unknown, mask of the unknown)
        self._restarting = False  # the pending generation is a restart

    # -- the loop ---------------------------------------------------------------------
    def ask(self) -> np.ndarray:
        """The genomes (k, 26) whose fitness ``tell`` expects next, in that order.

        Asking twice without telling returns the same genomes.
        """
        if self._pending is None:
            self._pending = self._initial() if self.population is None else self._next_generation()
        genomes, _, unknown = self._pending
        return genomes[unknown].copy()

    def tell(self, fitness) -> dict:
        """Give the fitness of the genomes from ``ask``; returns the generation's history entry."""
        if self._pending is None:
            raise RuntimeError("tell() before ask(): ask for the genomes to evaluate first")
        genomes, known, unknown = self._pending
        fitness = np.asarray(fitness, dtype=float).reshape(-1)
        if fitness.size != unknown.sum():
            raise ValueError(f"tell() needs {int(unknown.sum())} fitness values (one per asked genome), "
                             f"got {fitness.size}")
        full = known.copy()
        full[unknown] = fitness
        order = np.argsort(-ranking_key(full), kind="stable")
        self.population, self.fitness = genomes[order], full[order]
        self._pending = None
        record = generation_record(self.generation, self.fitness, evaluations_done(self.history) + fitness.size,
                                   self.population[0])
        if self._restarting:
            record["restart"] = True
        self.history.append(record)
        self.generation += 1
        return record

    # -- results ------------------------------------------------------------------------
    @property
    def best(self) -> tuple[np.ndarray | None, float]:
        """The best (genome, fitness) evaluated so far; (None, nan) while no fitness was finite.

        With elites (the paper's 2) this is also ``best_genome``, ``best_fitness``.
        """
        return best_in_history(self.history)

    @property
    def best_genome(self) -> np.ndarray:
        """The first of the current population (sorted best first)."""
        self._require_evaluated()
        return self.population[0].copy()

    @property
    def best_fitness(self) -> float:
        self._require_evaluated()
        return float(self.fitness[0])

    def _require_evaluated(self):
        if self.population is None:
            raise RuntimeError("no generation has been evaluated yet: ask() and tell() first")

    # -- one generation ---------------------------------------------------------------------
    def _initial(self):
        n = self.config.population
        genomes = random_genomes(self.rng, self.config.bounds, n)
        return genomes, np.full(n, np.nan), np.ones(n, dtype=bool)

    @property
    def restarting(self) -> bool:
        """Whether the genomes ``ask`` gives now are a restart's (a screening evaluator starts afresh)."""
        return self._pending is not None and self._restarting

    def stalled_for(self) -> int:
        """Generations since the best last improved, or since the last restart, whichever is later
        (after a restart, "improved" means above the best since that restart)."""
        best, since = None, 0
        for i, row in enumerate(self.history):
            if row.get("restart"):
                best, since = row["best_fitness"], i
                continue
            if row["best_fitness"] is not None and (best is None or row["best_fitness"] > best):
                best, since = row["best_fitness"], i
        return len(self.history) - 1 - since

    def _next_generation(self):
        cfg, rng = self.config, self.rng
        n_elites, n_children = cfg.n_elites, cfg.n_children
        self._restarting = self.restart_after is not None and self.stalled_for() >= self.restart_after
        if self._restarting:
            n_children = 0
            n_elites = n_elites if self.restart_keep is None else self.restart_keep
        children = []
        if n_children:
            pairs = cfg.select_fn(rng, self.fitness, (n_children + 1) // 2)
            for i, j in pairs:
                for child in cfg.crossover_fn(rng, self.population[i], self.population[j]):
                    if len(children) < n_children:
                        children.append(cfg.mutation_fn(rng, child, cfg.bounds, cfg.mutation_rate))
        immigrants = random_genomes(rng, cfg.bounds, cfg.population - n_elites - len(children))
        genomes = np.concatenate([self.population[:n_elites], np.reshape(children, (-1, self.population.shape[1])),
                                  immigrants])
        known = np.full(cfg.population, np.nan)
        known[:n_elites] = self.fitness[:n_elites]
        unknown = np.arange(cfg.population) >= n_elites
        return genomes, known, unknown

    # -- state, for checkpoints ---------------------------------------------------------------
    def state_dict(self) -> dict:
        """Plain-JSON state after a ``tell`` (population, fitness, RNG state, history)."""
        if self._pending is not None:
            raise RuntimeError("the state is saved between tell() and the next ask(), not in the middle")
        return {
            "generation": self.generation,
            "population": None if self.population is None else self.population.tolist(),
            "fitness": None if self.fitness is None else [json_float(f) for f in self.fitness],
            "rng": self.rng.bit_generator.state,
            "history": self.history,
        }

    def load_state(self, state: dict) -> None:
        """Inverse of ``state_dict`` (a missing fitness, JSON null, comes back as NaN)."""
        self.generation = int(state["generation"])
        if state["population"] is None:
            self.population = self.fitness = None
        else:
            self.population = np.array(state["population"], dtype=float)
            self.fitness = floats_from_json(state["fitness"])
        rng_state = state["rng"]
        bit_generator = getattr(np.random, rng_state["bit_generator"])()
        bit_generator.state = rng_state
        self.rng = np.random.Generator(bit_generator)
        self.history = [dict(r) for r in state["history"]]
        self._pending = None

    @classmethod
    def from_state(cls, config: GAConfig, state: dict) -> "GeneticAlgorithm":
        ga = cls(config)
        ga.load_state(state)
        return ga
