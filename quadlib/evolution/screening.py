"""Cheaper evaluations that keep every reported fitness exact: a fitness cache and screened rollouts.

``ScreenedEvaluator(base, spec, check_step=..., keep_fraction=...)`` wraps any
engine evaluator and evaluates genomes in ``spec``'s world:

- **Cache.** The world is deterministic (every run starts from an empty world), so
  a genome seen before -- the same 26 floats, bit for bit -- gets its earlier
  result back without a simulation. Clones are common in a GA: elites, and
  children whose crossover swapped equal genes.
- **Screening** (multi-fidelity in one pass). Every rollout is looked at after
  ``check_step`` steps (settle included). If its |x| - |y| there is below the
  threshold, the rollout stops and the genome is *screened out*: its fitness is
  NaN (no fitness is made up for it) and the optimiser ranks it last. Otherwise
  the same rollout goes on to ``spec.steps``: its fitness is the full episode's,
  the same float ``quadlib simulate`` gives (``World3D.final_position_screened``
  runs ``final_position``'s loop step for step). The threshold of a batch is the
  ``1 - keep_fraction`` quantile of the partial scores of the batch before
  (``-inf`` for the first batch: everyone runs the whole episode), so about
  ``keep_fraction`` of a batch goes on; after an optimiser's restart (``restart()``) the
  next batch again runs whole. Why it is safe enough: on 80 random genomes in
  the exact world, keeping the top half by |x| - |y| after 400 of the 2300 control
  steps kept 9 of the final top 10, after 1200 steps 10 of 10 (measured when the
  issue was filed).

A world without ``final_position_screened`` (the 2D world, the toys) is always
run to the end; only the cache applies there.

Counters: ``evaluations`` (rollouts run, whole or stopped), ``episodes``
(simulated steps / ``spec.steps``: what the rollouts cost, in whole episodes),
``hits`` (answered from the cache), ``screened`` (stopped early), ``costs`` (the
episodes each returned genome cost, in order: 0 for a cache hit), ``last_screened``
(the last batch's genomes whose NaN means "screened out", cached ones included).
"""

from __future__ import annotations

import math
from functools import partial

import numpy as np

from quadlib.errors import ConfigError
from quadlib.evolution.evaluators import as_batch
from quadlib.gait import Gait
from quadlib.worlds.cache import cached_world
from quadlib.worlds.spec import WorldSpec


def screened_rollout(spec: WorldSpec, check_step, threshold: float, genome) -> tuple[float, int, float]:
    """One genome in this thread's world: (fitness, or NaN if screened out; steps run; score at check_step).

    ``check_step`` None (or a world that cannot look on the way) runs the whole episode
    and gives NaN as the partial score.
    """
    world = cached_world(spec)
    gait = Gait(np.asarray(genome, dtype=float))
    look = getattr(world, "final_position_screened", None)
    if check_step is None or look is None:
        return spec.score(world.final_position(gait, steps=spec.steps)), spec.steps, math.nan
    seen = []

    def keep(position) -> bool:
        seen.append(spec.score(position))
        return seen[0] >= threshold  # NaN (a blown-up body) is never kept

    position, ran = look(gait, spec.steps, check_step, keep)
    fitness = spec.score(position) if ran == spec.steps else math.nan
    return fitness, ran, seen[0]


class ScreenedEvaluator:
    """Cache + screening around ``base`` (an engine ``Evaluator``, whose ``map`` runs the rollouts).

    check_step: steps (settle included) after which a rollout is looked at; None: no screening.
    keep_fraction: the share of a batch that should go on (the threshold is the
        batch before's ``1 - keep_fraction`` quantile of partial scores).
    cache: reuse earlier results of the same genome.
    own_base: ``close()`` closes ``base`` too.
    """

    def __init__(self, base, spec: WorldSpec, check_step: int | None = None, keep_fraction: float = 0.5,
                 cache: bool = True, own_base: bool = False):
        if check_step is not None and not (isinstance(check_step, int) and 0 < check_step < spec.steps):
            raise ConfigError(f"check_step must be a whole number of steps between 0 and {spec.steps}, "
                              f"got {check_step!r}")
        if not 0.0 < float(keep_fraction) <= 1.0:
            raise ConfigError(f"keep_fraction must be in (0, 1], got {keep_fraction!r}")
        self.base, self.task = base, spec
        self.check_step, self.keep_fraction, self.use_cache = check_step, float(keep_fraction), bool(cache)
        self._own = own_base
        self._cache: dict[bytes, tuple[float, float, bool]] = {}  # genome bytes -> (fitness, partial, screened out)
        self._ran: dict[bytes, int] = {}  # steps run for the genomes of the batch under way
        self.threshold = -math.inf
        self.evaluations = self.hits = self.screened = self.last_screened = 0
        self.episodes = 0.0
        self.costs: list[float] = []

    @property
    def spec(self) -> WorldSpec:
        return self.task

    def evaluate(self, genomes) -> np.ndarray:
        """Fitness of each genome (NaN: screened out, or a non-finite outcome), in order."""
        genomes = as_batch(genomes)
        keys = [g.tobytes() for g in genomes]
        todo = {}
        for key, genome in zip(keys, genomes):
            if key not in todo and not (self.use_cache and key in self._cache):
                todo[key] = genome
        task = partial(screened_rollout, self.spec, self.check_step, self.threshold)
        results = self.base.map(task, list(todo.values())) if todo else []
        fresh = {}
        for key, (fitness, ran, partial_score) in zip(todo, results):
            fresh[key] = (fitness, partial_score, ran < self.spec.steps)
            self.evaluations += 1
            self.episodes += ran / self.spec.steps
            self.screened += int(ran < self.spec.steps)
            self._ran[key] = ran
        known = {**self._cache, **fresh}
        for key in keys:  # a new genome's cost goes to its first appearance in the batch
            ran = self._ran.pop(key, 0)
            self.hits += int(ran == 0)
            self.costs.append(ran / self.spec.steps)
        if self.use_cache:
            self._cache.update(fresh)
        self.last_screened = sum(known[k][2] for k in keys)
        self._next_threshold([known[k][1] for k in keys])
        return np.array([known[k][0] for k in keys], dtype=float)

    def _next_threshold(self, partials) -> None:
        values = np.asarray(partials, dtype=float)
        values = values[np.isfinite(values)]
        if self.check_step is not None and values.size:
            self.threshold = float(np.quantile(values, 1.0 - self.keep_fraction))

    def restart(self) -> None:
        """The optimiser starts afresh: its next batch is not screened (as the first batch is not), since
        the batch before's partial scores say nothing about new random genomes. The cache is kept."""
        self.threshold = -math.inf

    def close(self) -> None:
        if self._own:
            self.base.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self) -> str:
        look = "no screening" if self.check_step is None else \
            f"screened at step {self.check_step}, keeping {self.keep_fraction:g}"
        return f"ScreenedEvaluator({look}, cache {'on' if self.use_cache else 'off'}, around {self.base!r})"
