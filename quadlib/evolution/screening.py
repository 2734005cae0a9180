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

- **Several looks** (``check_step=(400, 1000, 1600)``, successive halving): at each look
  the rollout goes on only if its score is at least that look's threshold, the
  ``1 - keep_fraction`` quantile of the scores there of the batch before's genomes that
  reached it (``keep_fraction`` one share for all looks, or one per look).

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


def screened_rollout(spec: WorldSpec, check_steps, thresholds, genome) -> tuple[float, int, list]:
    """One genome in this thread's world: (fitness, or NaN if screened out; steps run; score at each
    check step, NaN for the looks it did not reach).

    ``check_steps`` None (or a world that cannot look on the way) runs the whole episode.
    At the k-th look the rollout goes on only if its score is at least ``thresholds[k]``.
    """
    world = cached_world(spec)
    gait = Gait(np.asarray(genome, dtype=float))
    look = getattr(world, "final_position_screened", None)
    if check_steps is None or look is None:
        n = 0 if check_steps is None else len(check_steps)
        return spec.score(world.final_position(gait, steps=spec.steps)), spec.steps, [math.nan] * n
    seen = []

    def keep(position) -> bool:
        seen.append(spec.score(position))
        return seen[-1] >= thresholds[len(seen) - 1]  # NaN (a blown-up body) is never kept

    position, ran = look(gait, spec.steps, list(check_steps), keep)
    fitness = spec.score(position) if ran == spec.steps else math.nan
    return fitness, ran, seen + [math.nan] * (len(check_steps) - len(seen))


class ScreenedEvaluator:
    """Cache + screening around ``base`` (an engine ``Evaluator``, whose ``map`` runs the rollouts).

    check_step: steps (settle included) after which a rollout is looked at, or increasing step
        counts for several looks (successive halving); None: no screening.
    keep_fraction: the share of a batch that should go on at each look, one for all or one per look
        (the threshold is the
        batch before's ``1 - keep_fraction`` quantile of partial scores).
    cache: reuse earlier results of the same genome.
    own_base: ``close()`` closes ``base`` too.
    """

    def __init__(self, base, spec: WorldSpec, check_step=None, keep_fraction=0.5,
                 cache: bool = True, own_base: bool = False):
        checks = None if check_step is None else list(np.atleast_1d(check_step))
        if checks is not None and not (checks and all(isinstance(c, (int, np.integer)) and not isinstance(c, bool)
                                                      and 0 < c < spec.steps for c in checks)
                                       and checks == sorted(set(checks))):
            raise ConfigError(f"check_step must be a whole number of steps between 0 and {spec.steps}, or "
                              f"increasing ones, got {check_step!r}")
        fractions = [float(f) for f in np.atleast_1d(keep_fraction)]
        if checks is not None and len(fractions) == 1:
            fractions *= len(checks)
        if checks is not None and len(fractions) != len(checks):
            raise ConfigError(f"keep_fraction needs one share per check step ({len(checks)}), got {keep_fraction!r}")
        if not all(0.0 < f <= 1.0 for f in fractions):
            raise ConfigError(f"keep_fraction must be in (0, 1], got {keep_fraction!r}")
        self.base, self.task = base, spec
        self.check_steps = None if checks is None else [int(c) for c in checks]
        self.keep_fractions, self.use_cache = fractions, bool(cache)
        self._own = own_base
        self._cache: dict[bytes, tuple] = {}  # genome bytes -> (fitness, partial scores, screened out)
        self._ran: dict[bytes, int] = {}  # steps run for the genomes of the batch under way
        self.evaluations = self.hits = self.screened = self.last_screened = 0
        self.episodes = 0.0
        self.costs: list[float] = []
        self.restart()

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
        task = partial(screened_rollout, self.spec, self.check_steps, list(self.thresholds))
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
        """Each look's threshold for the next batch: the ``1 - keep_fraction`` quantile of this batch's
        scores at that look, over the genomes that reached it."""
        if self.check_steps is None or not len(partials):
            return
        scores = np.asarray(partials, dtype=float).reshape(len(partials), -1)
        for k, fraction in enumerate(self.keep_fractions):
            values = scores[:, k][np.isfinite(scores[:, k])]
            if values.size:
                self.thresholds[k] = float(np.quantile(values, 1.0 - fraction))

    def restart(self) -> None:
        """The optimiser starts afresh: its next batch is not screened (as the first batch is not), since
        the batch before's partial scores say nothing about new random genomes. The cache is kept."""
        self.thresholds = [-math.inf] * (0 if self.check_steps is None else len(self.check_steps))

    def close(self) -> None:
        if self._own:
            self.base.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self) -> str:
        look = "no screening" if self.check_steps is None else \
            "screened " + ", ".join(f"at step {c} keeping {f:g}" for c, f in zip(self.check_steps, self.keep_fractions))
        return f"ScreenedEvaluator({look}, cache {'on' if self.use_cache else 'off'}, around {self.base!r})"
