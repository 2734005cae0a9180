"""Co-evolving the body with the gait: a genome of 26 gait genes and 5 body genes.

The paper "was also optimizing for the shape of the quadruped, but it was taking
too long for the computer to converge on a gait, so I settled for a static
design". Here the body comes back into the genome::

    [26 gait genes (quadlib.gait) | prox_length, dist_length, prox_mass, dist_mass, hip_mode]

Body genes (ranges are our choice: about half to double the paper's body, which
lies inside them):

==================  ==============  =====  ==============================================
gene                range           unit   decodes to
==================  ==============  =====  ==============================================
body.prox_length    0.025 .. 0.10   m      ``Morphology.prox_length`` (paper 0.05)
body.dist_length    0.01 .. 0.06    m      ``Morphology.dist_length`` (paper 0.02)
body.prox_mass      0.1 .. 0.4      kg     ``Morphology.prox_mass`` (paper 0.2)
body.dist_mass      0.1 .. 0.4      kg     ``Morphology.dist_mass`` (paper 0.2)
body.hip_mode       0 .. 1          --     < 0.5: ``"paper"`` hips, >= 0.5: ``"conventional"``
==================  ==============  =====  ==============================================

Every other body field (torso, radii, friction) stays the paper's. The same GA
(``quadlib.evolution.GeneticAlgorithm``) evolves the 31 genes: its two-cut
crossover and point mutation work on any genome length; the hip-mode gene is a
number like the others and only its side of 0.5 matters.

Each distinct body needs its own ``World3D`` (a pybullet client with that body's
URDF): ``CoevolutionTask`` keeps the last few per thread (``quadlib.worlds.cache``).
Children that inherit their body genes from a parent reuse its world; a new body
costs one build (about 0.04 s) on top of the evaluation (about 0.1 s for 2500
steps). Every run starts from an empty world, so a reused world gives the same bits.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

import numpy as np

from quadlib.bounds import PAPER_FREQUENCY, GeneBounds
from quadlib.evolution import GAConfig, GeneticAlgorithm, WorldSpec, make_evaluator
from quadlib.fitness import DEFAULT_FITNESS
from quadlib.gait import GENE_NAMES, N_GENES, Gait, GaitError, as_gait
from quadlib.body.morphology import PAPER_BODY, Morphology
from quadlib.fitness import score
from quadlib.worlds.cache import MAX_WORLDS, cached_world3d
from quadlib.worlds.episode import EPISODE_STEPS
from quadlib.course.experiments.beyond.budget import run_budget


@dataclass(frozen=True)
class BodyGene:
    """One body gene: its name, range and the ``Morphology`` field it sets."""

    name: str
    low: float
    high: float
    unit: str
    field: str


BODY_GENES = (
    BodyGene("body.prox_length", 0.025, 0.10, "m", "prox_length"),
    BodyGene("body.dist_length", 0.01, 0.06, "m", "dist_length"),
    BodyGene("body.prox_mass", 0.1, 0.4, "kg", "prox_mass"),
    BodyGene("body.dist_mass", 0.1, 0.4, "kg", "dist_mass"),
    BodyGene("body.hip_mode", 0.0, 1.0, "", "hip_mode"),
)
BODY_GENE_NAMES = tuple(g.name for g in BODY_GENES)
N_BODY_GENES = len(BODY_GENES)
COEVOLUTION_GENE_NAMES = GENE_NAMES + BODY_GENE_NAMES  # 31
HIP_THRESHOLD = 0.5  # hip_mode gene: below -> "paper", at or above -> "conventional"


def coevolution_bounds(frequency: float = PAPER_FREQUENCY) -> GeneBounds:
    """The paper's 26 gait bounds (frequency fixed) followed by the body genes' ranges."""
    gait = GeneBounds.paper(frequency=frequency)
    low = np.concatenate([gait.low, [g.low for g in BODY_GENES]])
    high = np.concatenate([gait.high, [g.high for g in BODY_GENES]])
    return GeneBounds(low, high, names=COEVOLUTION_GENE_NAMES)


def _body_vector(body_genes) -> np.ndarray:
    genes = np.asarray(body_genes, dtype=float).reshape(-1)
    if genes.size != N_BODY_GENES:
        raise GaitError(f"a body has {N_BODY_GENES} genes ({', '.join(BODY_GENE_NAMES)}), got {genes.size}")
    bad = np.flatnonzero(~np.isfinite(genes))
    if bad.size:
        raise GaitError(f"body gene {N_GENES + int(bad[0])} ({BODY_GENE_NAMES[bad[0]]}) is not finite")
    return genes


def decode_body(body_genes, base: Morphology = PAPER_BODY) -> Morphology:
    """The 5 body genes -> a ``Morphology`` (the other fields from ``base``).

    Lengths and masses are used as they are (a length must be positive: the
    ``Morphology`` says which is not); the hip-mode gene is thresholded at 0.5.
    """
    genes = _body_vector(body_genes)
    changes = {g.field: float(v) for g, v in zip(BODY_GENES, genes) if g.field != "hip_mode"}
    changes["hip_mode"] = "conventional" if genes[-1] >= HIP_THRESHOLD else "paper"
    return base.replace(**changes)


def encode_body(morphology: Morphology) -> np.ndarray:
    """A ``Morphology`` -> its 5 body genes (hip mode as 0.0 or 1.0). Inverse of ``decode_body``."""
    values = [getattr(morphology, g.field) for g in BODY_GENES[:-1]]
    return np.array(values + [1.0 if morphology.hip_mode == "conventional" else 0.0])


def decode(genome) -> tuple[Gait, Morphology]:
    """A 31-gene genome -> (its gait, its body)."""
    genome = np.asarray(genome, dtype=float).reshape(-1)
    if genome.size != N_GENES + N_BODY_GENES:
        raise GaitError(f"a co-evolution genome has {N_GENES} gait genes and {N_BODY_GENES} body genes "
                        f"({N_GENES + N_BODY_GENES} in all), got {genome.size}")
    return Gait(genome[:N_GENES]), decode_body(genome[N_GENES:])


def encode(gait, morphology: Morphology = PAPER_BODY) -> np.ndarray:
    """(gait, body) -> a 31-gene genome. ``encode("trot")`` is the Trot on the paper's body."""
    return np.concatenate([as_gait(gait).genes, encode_body(morphology)])


@dataclass(frozen=True)
class CoevolutionTask:
    """Fitness of a 31-gene genome: its gait run on its body (one cached world per body).

    Returns ``(fitness, worlds_built)``: any evaluator of ``quadlib.evolution`` runs it.
    """

    steps: int = EPISODE_STEPS
    fitness: str = DEFAULT_FITNESS
    max_worlds: int = MAX_WORLDS

    def __call__(self, genome) -> tuple[float, int]:
        gait, body = decode(genome)
        world, built = cached_world3d(body, max_worlds=self.max_worlds)
        return score(world.final_position(gait, steps=self.steps), self.fitness), int(built)


def describe_body(morphology: Morphology, digits: int | None = None) -> dict:
    """The evolved body's genes, total mass (kg) and foot depth (m) as a small plain dict (for tables and JSON).

    ``digits`` rounds the numbers (for reading); None keeps them exact.
    """
    data = {g.field: getattr(morphology, g.field) for g in BODY_GENES}
    data["total_mass"] = float(morphology.total_mass)
    data["foot_depth"] = float(morphology.foot_depth)
    if digits is not None:
        data = {k: round(v, digits) if isinstance(v, float) else v for k, v in data.items()}
    return data


# -- the experiment: co-evolution against gait-only evolution at equal evaluations -----------------
def coevolve_experiment(seeds=(1, 2, 3), budget: int = 450, steps: int = EPISODE_STEPS, workers: int = 2,
                        frequency: float = PAPER_FREQUENCY, stream=sys.stdout) -> dict:
    """The paper's GA on body+gait genomes and on gait genomes alone, ``budget`` evaluations per seed.

    Both arms use the same GA settings (population 30, the paper's operators)
    and the same seeds; the gait-only arm runs on the paper's body through the
    engine's own evaluator. Afterwards each seed's best co-evolved gait is also
    run on the paper's body, to see how much of its distance its body gives it.
    """
    body_config = GAConfig(bounds=coevolution_bounds(frequency))
    gait_config = GAConfig.paper(frequency)
    runs = []
    with make_evaluator(CoevolutionTask(steps=steps), workers=workers) as body_eval, \
            make_evaluator(WorldSpec(steps=steps), workers=workers) as gait_eval:
        for seed in seeds:
            built_before = body_eval.worlds_built
            run = run_budget(GeneticAlgorithm(body_config, seed=seed), body_eval, budget, "body+gait", seed, stream)
            run.extras["worlds_built"] = body_eval.worlds_built - built_before
            runs.append(run)
            runs.append(run_budget(GeneticAlgorithm(gait_config, seed=seed), gait_eval, budget, "gait only",
                                   seed, stream))
    return {"settings": {"seeds": list(seeds), "budget": budget, "steps": steps, "workers": workers,
                         "frequency": frequency, "ga": body_config.to_dict()},
            "runs": [r.to_dict() for r in runs],
            "best_bodies": [_best_body_report(r, steps) for r in runs if r.label == "body+gait"]}


def _best_body_report(run, steps: int) -> dict:
    gait, body = decode(run.best_genome)
    own, _ = cached_world3d(body)
    paper, _ = cached_world3d(PAPER_BODY)
    on_own = own.final_position(gait, steps=steps)
    on_paper = paper.final_position(gait, steps=steps)
    return {"seed": run.seed, "body": describe_body(body), "final_position": on_own.tolist(),
            "fitness": score(on_own, DEFAULT_FITNESS),
            "on_paper_body": {"final_position": on_paper.tolist(), "fitness": score(on_paper, DEFAULT_FITNESS)}}
