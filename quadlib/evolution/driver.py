"""The one driver loop: ask, evaluate, tell, until the first of the run's limits.

::

    from quadlib.evolution import Limits, RandomSearch, SerialEvaluator, WorldSpec, drive
    run = drive(RandomSearch(bounds, seed=1), SerialEvaluator(WorldSpec("sphere")),
                Limits(evaluations=450, time_s=600))
    run.best_fitness, run.best_so_far, run.stopped_by

An optimiser is anything with ``ask() -> (k, n_genes)``, ``tell(fitness) ->
history row`` (``history.generation_record``), ``best`` -> (genome, fitness),
``generation`` and ``history``: ``GeneticAlgorithm``, ``CMAES``, ``RandomSearch``.

``Limits``: generations, evaluations, wall time (s) and a target fitness;
whichever comes first stops the run. The generation count and the evaluation
count include a resumed optimiser's earlier generations. A time limit is checked
between generations (the one under way finishes). With an evaluation budget, a
last batch that would go over it is cut: only its first genomes are evaluated,
and they are not told (the optimiser's state stops at its last whole generation).

An optimiser whose ``restarting`` is true after ``ask`` has started afresh (``GeneticAlgorithm``'s
restarts): the driver then calls the evaluator's ``restart()``, if it has one.

The driver adds ``elapsed_s`` to every row ``tell`` returns (the same dict as the
optimiser's ``history[-1]``), calls ``after_tell(optimizer)`` (``evolve`` writes
its checkpoint there) and reports progress (``progress``). An ``EvaluationError``
(a worker raised, or died) comes out as the same error naming the generation.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field

import numpy as np

from quadlib.errors import ConfigError, EvaluationError
from quadlib.io import json_float
from quadlib.evolution.history import best_so_far, elapsed_before, evaluations_done
from quadlib.evolution.progress import Progress


def _whole_or_none(name: str, value):
    if value is None:
        return None
    if isinstance(value, bool) or int(value) != value or value < 1:
        raise ConfigError(f"{name} must be a whole number >= 1, got {value!r}")
    return int(value)


@dataclass(frozen=True)
class Limits:
    """When a run stops: the first of these that is reached (None: no such limit; at least one is needed).

    generations: generations told, in all; evaluations: simulations, in all;
    time_s: wall time, s (checked between generations); target_fitness: stop
    once the best fitness is at least this; episodes: what the simulations cost, in
    whole episodes (a screened rollout that stopped early costs a fraction; rows
    without ``episodes`` count one per evaluation), checked between generations.
    """

    generations: int | None = None
    evaluations: int | None = None
    time_s: float | None = None
    target_fitness: float | None = None
    episodes: float | None = None  # simulated steps / steps per episode (history's "episodes", else "evaluations")

    def __post_init__(self):
        object.__setattr__(self, "generations", _whole_or_none("generations", self.generations))
        object.__setattr__(self, "evaluations", _whole_or_none("evaluations", self.evaluations))
        if self.time_s is not None and not (isinstance(self.time_s, (int, float)) and self.time_s > 0):
            raise ConfigError(f"time_s must be a number of seconds > 0, got {self.time_s!r}")
        if self.target_fitness is not None and not math.isfinite(self.target_fitness):
            raise ConfigError(f"target_fitness must be a finite number, got {self.target_fitness!r}")
        if self.episodes is not None and not (isinstance(self.episodes, (int, float)) and self.episodes > 0):
            raise ConfigError(f"episodes must be a number > 0, got {self.episodes!r}")
        if all(v is None for v in (self.generations, self.evaluations, self.time_s, self.target_fitness,
                                   self.episodes)):
            raise ConfigError("a run needs a limit: generations, evaluations, time_s, target_fitness or episodes")

    def reached(self, generation: int, evaluations: int, elapsed_s: float, best_fitness: float,
                episodes: float | None = None) -> str | None:
        """The name of the first limit reached (``"generations"``, ...), or None to go on."""
        if self.generations is not None and generation >= self.generations:
            return "generations"
        if self.evaluations is not None and evaluations >= self.evaluations:
            return "evaluations"
        if self.time_s is not None and elapsed_s >= self.time_s:
            return "time_s"
        if self.target_fitness is not None and math.isfinite(best_fitness) and best_fitness >= self.target_fitness:
            return "target_fitness"
        if self.episodes is not None and (evaluations if episodes is None else episodes) >= self.episodes:
            return "episodes"
        return None


@dataclass
class Run:
    """What one driven run did: every evaluation in order, the optimiser's history, why it stopped.

    ``fitness`` (evaluations,) is exactly what the evaluator returned (NaN where a
    simulation blew up), ``genomes`` (evaluations, n_genes) what it evaluated;
    ``batches``: generations told in this session; ``elapsed_s``: this session's wall time, s.
    """

    label: str
    seed: int | None
    fitness: np.ndarray
    genomes: np.ndarray
    batches: int
    elapsed_s: float
    history: list = field(default_factory=list)
    stopped_by: str | None = None
    extras: dict = field(default_factory=dict)

    @property
    def evaluations(self) -> int:
        return int(self.fitness.size)

    @property
    def best_so_far(self) -> np.ndarray:
        """Best fitness after each evaluation (non-finite values count as -inf)."""
        return best_so_far(self.fitness)

    @property
    def best_index(self) -> int:
        return int(np.argmax(np.where(np.isfinite(self.fitness), self.fitness, -np.inf)))

    @property
    def best_fitness(self) -> float:
        return float(self.fitness[self.best_index])

    @property
    def best_genome(self) -> np.ndarray:
        return self.genomes[self.best_index].copy()

    def to_dict(self) -> dict:
        """Plain JSON (genomes other than the best and the history are left out; NaN becomes null)."""
        return {"label": self.label, "seed": self.seed, "evaluations": self.evaluations, "batches": self.batches,
                "elapsed_s": round(self.elapsed_s, 3), "best_fitness": json_float(self.best_fitness),
                "best_genome": [float(g) for g in self.best_genome],
                "fitness": [json_float(f) for f in self.fitness], **self.extras}


def drive(optimizer, evaluator, limits: Limits, *, label: str = "", seed=None, stream=sys.stdout,
          callback=None, after_tell=None, report_every: int | None = None, failure_note=None) -> Run:
    """Ask, evaluate and tell until the first of ``limits``; returns the ``Run``.

    evaluator: ``evaluate(genomes) -> fitness`` (any engine ``Evaluator``).
    stream: progress lines (None: silent), one per generation or, with
        ``report_every``, about every that many evaluations.
    callback: ``callback(report, optimizer)`` after every generation (``progress``).
    after_tell: ``after_tell(optimizer)`` after every generation, before its progress line.
    failure_note: ``failure_note(optimizer) -> str``, added to an evaluation error's message.
    """
    history = optimizer.history
    heading = f"{label} seed {seed}".strip() if seed is not None else label
    progress = Progress(limits, stream=stream, callbacks=[callback], label=heading, every=report_every,
                        elapsed_before=elapsed_before(history), evaluations_before=evaluations_done(history))
    fitness_log, genome_log, batches = [], [], 0

    def reason():
        return limits.reached(optimizer.generation, evaluations_done(history), progress.elapsed_s,
                              optimizer.best[1], history[-1].get("episodes") if history else None)

    stopped_by = reason()
    while stopped_by is None:
        progress.start_generation()
        genomes = np.asarray(optimizer.ask(), dtype=float)
        if getattr(optimizer, "restarting", False) and hasattr(evaluator, "restart"):
            evaluator.restart()  # a screening evaluator judges the fresh genomes afresh
        if not len(genomes) and limits.generations is None and limits.time_s is None:
            raise ConfigError("the optimiser asks for no genomes, so the run would never end: "
                              "give it a limit of generations or time")
        room = None if limits.evaluations is None else limits.evaluations - evaluations_done(history)
        partial = room is not None and len(genomes) > room
        genomes = genomes[:room] if partial else genomes
        try:
            values = np.asarray(evaluator.evaluate(genomes), dtype=float).reshape(-1)
        except EvaluationError as exc:
            note = failure_note(optimizer) if failure_note is not None else ""
            raise type(exc)(f"generation {optimizer.generation} failed: {exc}{note}") from None
        fitness_log.append(values)
        genome_log.append(genomes)
        if partial:
            stopped_by = "evaluations"
            break
        record = optimizer.tell(values)
        record["elapsed_s"] = round(progress.elapsed_s, 3)
        batches += 1
        if after_tell is not None:
            after_tell(optimizer)
        stopped_by = reason()
        progress.end_generation(record, optimizer, run_best_fitness=json_float(optimizer.best[1]),
                                last=stopped_by is not None)
    n_genes = genome_log[0].shape[1] if genome_log else 0
    return Run(label, seed, np.concatenate(fitness_log) if fitness_log else np.empty(0),
               np.concatenate(genome_log) if genome_log else np.empty((0, n_genes)), batches,
               progress.session_s, history=history, stopped_by=stopped_by)
