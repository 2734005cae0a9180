"""The GA's settings: one plain object whose defaults are the paper's driver.

``GAConfig()`` is the paper's GA (docs/reference-model.md, "Genetic algorithm (the driver)"):
population 30, the 2 best kept, 9 pairs of parents making 18 children, a 1%
point mutation per child, the rest (10) random immigrants, genes drawn in the
paper's bounds with the frequency fixed at 0.12 rad/step.

Every field can be changed (``config.replace(population=50)``); an operator is
named (a key of ``operators.SELECTIONS`` etc.), given as ``"module:function"``,
or passed as a function, which is stored by its ``module:qualname``.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field, fields, replace
from typing import Callable

from quadlib.errors import ConfigError
from quadlib.bounds import PAPER_FREQUENCY, GeneBounds
from quadlib.evolution import operators

PAPER_POPULATION = 30
PAPER_ELITES = 2
PAPER_PAIRS = 9  # 18 children: the paper's "60% of the creatures in the next epoch"
PAPER_MUTATION_RATE = 0.01  # per child


def _resolve(value, registry: dict, field_name: str) -> Callable:
    if callable(value):
        return value
    if not isinstance(value, str):
        raise ConfigError(f"{field_name} must be a name, 'module:function' or a function, got {value!r}")
    if value in registry:
        return registry[value]
    if ":" in value:
        module, _, attr = value.partition(":")
        try:
            obj = importlib.import_module(module)
            for part in attr.split("."):
                obj = getattr(obj, part)
        except (ImportError, AttributeError) as exc:
            raise ConfigError(f"{field_name} {value!r} cannot be imported: {exc}") from None
        return obj
    raise ConfigError(f"unknown {field_name} {value!r}; known: {', '.join(registry)} (or 'module:function')")


def _name_of(value, registry: dict) -> str:
    if isinstance(value, str):
        return value
    for name, fn in registry.items():
        if fn is value:
            return name
    return f"{value.__module__}:{value.__qualname__}"


@dataclass(frozen=True)
class GAConfig:
    """Settings of the genetic algorithm (defaults: the paper's driver).

    population: individuals per generation.
    elites: the best that pass unchanged (and are not re-evaluated).
    pairs: parent pairs per generation; each makes 2 children.
    mutation_rate: the mutation's rate: for the paper's "point", the probability that
        a child gets one point mutation; for "gaussian" (not the paper's), per gene.
    bounds: per-gene [low, high]; zero width fixes a gene (the frequency).
    selection(rng, fitness, n_pairs) -> (n_pairs, 2) indices.
    crossover(rng, p1, p2) -> (child1, child2).
    mutation(rng, genome, bounds, rate) -> genome.

    When ``elites + 2 * pairs`` exceeds the population, the next generation is
    cut to size: elites first, then children in the order made; immigrants fill
    whatever is left (none then).
    """

    population: int = PAPER_POPULATION
    elites: int = PAPER_ELITES
    pairs: int = PAPER_PAIRS
    mutation_rate: float = PAPER_MUTATION_RATE
    bounds: GeneBounds = field(default_factory=GeneBounds.paper)
    selection: str | Callable = "fitness_proportional"
    crossover: str | Callable = "two_cut"
    mutation: str | Callable = "point"

    def __post_init__(self):
        for name in ("population", "elites", "pairs"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise ConfigError(f"{name} must be a whole number >= 0, got {value!r}")
        if self.population < 1:
            raise ConfigError(f"population must be at least 1, got {self.population}")
        if not 0.0 <= float(self.mutation_rate) <= 1.0:
            raise ConfigError(f"mutation_rate must be a probability in [0, 1], got {self.mutation_rate!r}")
        if not isinstance(self.bounds, GeneBounds):
            raise ConfigError(f"bounds must be a GeneBounds, got {type(self.bounds).__name__}")
        self.select_fn, self.crossover_fn, self.mutation_fn  # resolve now: fail early on a bad name

    @classmethod
    def paper(cls, frequency: float = PAPER_FREQUENCY, **changes) -> "GAConfig":
        """The paper's GA with the frequency fixed at ``frequency`` rad/step."""
        return cls(bounds=GeneBounds.paper(frequency=frequency), **changes)

    # -- operators as functions ----------------------------------------------------
    @property
    def select_fn(self) -> Callable:
        return _resolve(self.selection, operators.SELECTIONS, "selection")

    @property
    def crossover_fn(self) -> Callable:
        return _resolve(self.crossover, operators.CROSSOVERS, "crossover")

    @property
    def mutation_fn(self) -> Callable:
        return _resolve(self.mutation, operators.MUTATIONS, "mutation")

    # -- sizes of one generation ---------------------------------------------------
    @property
    def n_elites(self) -> int:
        return min(self.elites, self.population)

    @property
    def n_children(self) -> int:
        """Children that fit after the elites (0 if the population is below 2: no distinct parents)."""
        if self.population < 2:
            return 0
        return min(2 * self.pairs, self.population - self.n_elites)

    @property
    def n_immigrants(self) -> int:
        return self.population - self.n_elites - self.n_children

    @property
    def frequency(self) -> float | None:
        """The fixed frequency (rad/step), or None if the bounds let it evolve."""
        return float(self.bounds.low[0]) if self.bounds.fixed[0] else None

    def replace(self, **changes) -> "GAConfig":
        return replace(self, **changes)

    # -- JSON --------------------------------------------------------------------------
    def to_dict(self) -> dict:
        return {
            "population": self.population,
            "elites": self.elites,
            "pairs": self.pairs,
            "mutation_rate": float(self.mutation_rate),
            "bounds": self.bounds.to_dict(),
            "selection": _name_of(self.selection, operators.SELECTIONS),
            "crossover": _name_of(self.crossover, operators.CROSSOVERS),
            "mutation": _name_of(self.mutation, operators.MUTATIONS),
        }

    @classmethod
    def from_dict(cls, data: dict) -> "GAConfig":
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ConfigError(f"unknown GA setting(s) {unknown}; settings are {sorted(known)}")
        data = dict(data)
        if "bounds" in data:
            data["bounds"] = GeneBounds.from_dict(data["bounds"])
        return cls(**data)
