"""The paper's genetic operators, one small plain function each.

Every function takes the ``numpy.random.Generator`` it draws from as its first
argument and draws a fixed number of values per call in a fixed order, so a seed
fixes the whole run. Genomes are float arrays of the 26 genes (``quadlib.gait``).

What comes from where (docs/reference-model.md, "Genetic algorithm (the driver)"):

- ``random_genomes``: the driver's random individuals, uniform in the bounds.
- ``selection_weights`` / ``select_parents``: two distinct parents drawn with
  probability proportional to fitness minus the minimum (the driver's rule).
  NaN and inf fitness count as the worst (weight 0) -- our choice; the driver
  did not guard them. When the weights left to draw from are all zero (all
  fitnesses equal, or only one individual above the minimum), the draw is
  uniform over the remaining individuals with a finite fitness (over all
  remaining, if none is finite) -- our choice: the driver divided 0 by 0 there.
- ``two_cut_crossover``: the listing in the paper's Figure 2, cut ranges included.
- ``point_mutation``: with probability ``rate`` one gene, chosen uniformly among
  all 26, is re-drawn uniformly in its bound (a fixed gene, like the frequency,
  is re-set to its value).

Not the paper's, for comparison: ``gaussian_mutation`` (small steps on many genes).
"""

from __future__ import annotations

import numpy as np

from quadlib.bounds import GeneBounds


def random_genomes(rng: np.random.Generator, bounds: GeneBounds, n: int) -> np.ndarray:
    """``n`` random genomes, uniform in [low, high) per gene: shape (n, 26)."""
    return bounds.sample(rng, n)


def ranking_key(fitness) -> np.ndarray:
    """Fitness with NaN and +/-inf replaced by -inf: the value selection and sorting use."""
    fitness = np.asarray(fitness, dtype=float)
    return np.where(np.isfinite(fitness), fitness, -np.inf)


def selection_weights(fitness) -> np.ndarray:
    """Fitness minus the minimum finite fitness; 0 for non-finite fitness.

    The worst individual (and every non-finite one) gets weight 0, as in the
    paper's driver. All zeros when no two finite fitnesses differ.
    """
    fitness = np.asarray(fitness, dtype=float)
    finite = np.isfinite(fitness)
    if not finite.any():
        return np.zeros(fitness.shape)
    weights = np.where(finite, fitness - fitness[finite].min(), 0.0)
    return weights


def _draw_one(rng: np.random.Generator, weights: np.ndarray, fallback: np.ndarray) -> int:
    """One index drawn proportionally to ``weights``; uniform over ``fallback`` if they sum to 0."""
    total = weights.sum()
    if total > 0:
        return int(rng.choice(weights.size, p=weights / total))
    candidates = np.flatnonzero(fallback)
    return int(candidates[rng.integers(candidates.size)])


def select_parents(rng: np.random.Generator, fitness, n_pairs: int) -> np.ndarray:
    """``n_pairs`` pairs of distinct parent indices: shape (n_pairs, 2).

    Each pair is drawn without replacement, proportionally to
    ``selection_weights(fitness)``; see the module docstring for the fallback.
    Needs at least 2 individuals.
    """
    fitness = np.asarray(fitness, dtype=float)
    if fitness.size < 2 and n_pairs > 0:
        raise ValueError(f"choosing two distinct parents needs at least 2 individuals, got {fitness.size}")
    base = selection_weights(fitness)
    finite = np.isfinite(fitness)
    pairs = np.empty((n_pairs, 2), dtype=int)
    for k in range(n_pairs):
        weights = base.copy()
        remaining = np.ones(fitness.size, dtype=bool)
        for slot in range(2):
            fallback = remaining & finite if (remaining & finite).any() else remaining
            i = _draw_one(rng, weights, fallback)
            pairs[k, slot] = i
            weights[i] = 0.0
            remaining[i] = False
    return pairs


def two_cut_crossover(rng: np.random.Generator, p1, p2) -> tuple[np.ndarray, np.ndarray]:
    """The paper's two-cut crossover (Figure 2), with its cut ranges.

    ``cut1 = randint(0, len - 1)`` and ``cut2 = randint(cut1 + 1, len)``, with
    numpy's exclusive high, so 0 <= cut1 <= len - 2 and cut1 < cut2 <= len - 1;
    the children swap the genes ``cut1 + 1 .. cut2`` (inclusive)::

        off1 = p1[:cut1 + 1] + p2[cut1 + 1:cut2 + 1] + p1[cut2 + 1:]
        off2 = p2[:cut1 + 1] + p1[cut1 + 1:cut2 + 1] + p2[cut2 + 1:]

    Gene 0 (the frequency) always comes from the first parent.
    """
    p1 = np.asarray(p1, dtype=float)
    p2 = np.asarray(p2, dtype=float)
    n = p1.size
    cut1 = int(rng.integers(0, n - 1))
    cut2 = int(rng.integers(cut1 + 1, n))
    off1 = np.concatenate([p1[:cut1 + 1], p2[cut1 + 1:cut2 + 1], p1[cut2 + 1:]])
    off2 = np.concatenate([p2[:cut1 + 1], p1[cut1 + 1:cut2 + 1], p2[cut2 + 1:]])
    return off1, off2


def point_mutation(rng: np.random.Generator, genome, bounds: GeneBounds, rate: float) -> np.ndarray:
    """With probability ``rate``, one gene re-drawn uniformly in [low, high) of its bound.

    Returns a new array; always draws one number, plus two when it mutates.
    """
    genome = np.array(genome, dtype=float)
    if rng.random() < rate:
        i = int(rng.integers(genome.size))
        genome[i] = bounds.low[i] + rng.random() * bounds.width[i]
    return genome


def gaussian_mutation(rng: np.random.Generator, genome, bounds: GeneBounds, rate: float,
                      sigma: float = 0.1) -> np.ndarray:
    """Not the paper's: each gene, with probability ``rate``, moves by N(0, (sigma * width)^2), clipped to its bound.

    Fixed genes (zero width) never move. Draws 2 numbers per gene, always.
    """
    genome = np.array(genome, dtype=float)
    hit = rng.random(genome.size) < rate
    step = rng.normal(0.0, 1.0, genome.size) * sigma * bounds.width
    return np.clip(np.where(hit, genome + step, genome), bounds.low, bounds.high)


# Names a GAConfig can refer to (so a config stays plain JSON); a notebook may pass
# its own function instead, or a "module:function" string.
SELECTIONS = {"fitness_proportional": select_parents}
CROSSOVERS = {"two_cut": two_cut_crossover}
MUTATIONS = {"point": point_mutation, "gaussian": gaussian_mutation}
