"""Robust gaits: evolve under randomised friction and masses, test on held-out worlds.

A ``Perturbation`` (``quadlib.worlds.perturbation``) changes the world a gait walks in:

- ``ground_friction``: the plane's lateral friction (pybullet's default for the
  plane is 0.5, ``quadlib.worlds.episode.PLANE_FRICTION``; Bullet multiplies it by
  the body's 1.0, so this is the contact's friction coefficient);
- factors on the paper's ``torso_mass``, ``prox_mass`` and ``dist_mass`` (the same
  factor for all four legs' segments of a kind).

``draw_perturbations(rng, k)`` draws them uniformly in ``PERTURBATION_RANGES``
(our choice: friction 0.25 .. 0.75, masses x0.7 .. x1.3).

Robust fitness (``RobustTask``): the mean of the paper's |x| - |y| over K
perturbed worlds. The K training worlds are drawn **once per run** from the
run's seed and kept for every generation. Why not new worlds every generation:
the engine's GA keeps its 2 elites *with their fitness* (it does not re-simulate
them), which is only right when the fitness of a genome does not change; with
fresh worlds each generation a lucky elite would keep a lucky score for ever.
The held-out worlds come from another seed and are never seen in evolution.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

import numpy as np

from quadlib.bounds import PAPER_FREQUENCY
from quadlib.errors import ConfigError
from quadlib.evolution import GAConfig, GeneticAlgorithm
from quadlib.evolution.evaluators import make_evaluator
from quadlib.fitness import DEFAULT_FITNESS, score
from quadlib.gait import Gait, as_gait, load_gait
from quadlib.worlds.cache import cached_world3d
from quadlib.worlds.episode import EPISODE_STEPS, PLANE_FRICTION
from quadlib.worlds.perturbation import NOMINAL, Perturbation
from quadlib.worlds.world3d import World3D
from quadlib.course.experiments.beyond.budget import run_budget
from quadlib.analysis.stats import summary

PERTURBATION_RANGES = {  # uniform ranges (our choice): the ground's friction, then factors on the masses
    "ground_friction": (0.25, 0.75),
    "torso_mass": (0.7, 1.3),
    "prox_mass": (0.7, 1.3),
    "dist_mass": (0.7, 1.3),
}
TRAIN_WORLDS = 4  # K: perturbed worlds per robust evaluation
HELD_OUT_WORLDS = 30
HELD_OUT_SEED = 2024  # the held-out worlds' seed: the same for every gait compared
NOMINAL_VALUES = {"ground_friction": PLANE_FRICTION, "torso_mass": 1.0, "prox_mass": 1.0, "dist_mass": 1.0}


def draw_perturbations(rng: np.random.Generator, k: int, ranges: dict | None = None) -> tuple[Perturbation, ...]:
    """``k`` perturbations, each field uniform in its range, drawn in a fixed order from ``rng``."""
    ranges = PERTURBATION_RANGES if ranges is None else ranges
    unknown = sorted(set(ranges) - set(PERTURBATION_RANGES))
    if unknown:
        raise ConfigError(f"unknown perturbation field(s) {unknown}; fields are {sorted(PERTURBATION_RANGES)}")
    names = list(PERTURBATION_RANGES)
    low = np.array([ranges.get(n, (NOMINAL_VALUES[n],) * 2)[0] for n in names])
    high = np.array([ranges.get(n, (NOMINAL_VALUES[n],) * 2)[1] for n in names])
    draws = low + rng.random((int(k), len(names))) * (high - low)
    return tuple(Perturbation(dict(zip(names[1:], map(float, row[1:]))), ground_friction=float(row[0]))
                 for row in draws)


def final_positions(gait, perturbations, steps: int = EPISODE_STEPS) -> np.ndarray:
    """Final (x, y, z) of one gait in each perturbed world, m: shape (k, 3)."""
    return final_positions_many([gait], perturbations, steps)[0]


def final_positions_many(gaits, perturbations, steps: int = EPISODE_STEPS) -> np.ndarray:
    """Final (x, y, z) of each gait in each perturbed world, m: shape (gaits, k, 3).

    World by world: each is built, runs every gait and is closed, so only one
    pybullet client (about 35 MB) is alive at a time, however many worlds.
    """
    gaits = [as_gait(g) for g in gaits]
    out = np.empty((len(gaits), len(perturbations), 3))
    for j, pert in enumerate(perturbations):
        with World3D(pert.morphology(), physics=pert.physics()) as world:
            for i, gait in enumerate(gaits):
                out[i, j] = world.final_position(gait, steps=steps)
    return out


@dataclass(frozen=True)
class RobustTask:
    """Mean fitness of a 26-gene genome over the perturbed worlds (each cached once per process)."""

    perturbations: tuple
    steps: int = EPISODE_STEPS
    fitness: str = DEFAULT_FITNESS

    def __call__(self, genome) -> tuple[float, int]:
        gait = Gait(np.asarray(genome, dtype=float))
        values, built = [], 0
        for pert in self.perturbations:
            world, new = cached_world3d(pert.morphology(), pert.physics(), max_worlds=max(8, len(self.perturbations)))
            built += new
            values.append(score(world.final_position(gait, steps=self.steps), self.fitness))
        return float(np.mean(values)), built


def held_out_report(gaits: dict, perturbations, steps: int = EPISODE_STEPS) -> dict:
    """For each named gait: its fitness and distance on every held-out world, and their summaries."""
    positions = final_positions_many(list(gaits.values()), tuple(perturbations) + (NOMINAL,), steps)
    report = {}
    for name, gait, pos in zip(gaits, gaits.values(), positions):
        nominal, pos = pos[-1], pos[:-1]
        fitness = [score(p, DEFAULT_FITNESS) for p in pos]
        distance = np.hypot(pos[:, 0], pos[:, 1])
        report[name] = {"genes": as_gait(gait).to_vector(), "final_positions": pos.tolist(), "fitness": fitness,
                        "distance": distance.tolist(), "fitness_summary": summary(fitness),
                        "distance_summary": summary(distance), "nominal_final_position": nominal.tolist(),
                        "nominal_fitness": score(nominal, DEFAULT_FITNESS)}
    return report


def robust_experiment(seed: int = 1, budget: int = 450, k: int = TRAIN_WORLDS, held_out: int = HELD_OUT_WORLDS,
                      held_out_seed: int = HELD_OUT_SEED, steps: int = EPISODE_STEPS, workers: int = 2,
                      frequency: float = PAPER_FREQUENCY, stream=sys.stdout) -> dict:
    """Evolve one gait in the nominal world and one over ``k`` perturbed worlds, then test both and the Trot.

    Both runs are the paper's GA with the same seed and ``budget`` evaluations (a
    robust evaluation is ``k`` simulations). Training worlds:
    ``default_rng([seed, 0])``; held-out worlds: ``default_rng(held_out_seed)``.
    """
    train = draw_perturbations(np.random.default_rng([seed, 0]), k)
    test = draw_perturbations(np.random.default_rng(held_out_seed), held_out)
    config = GAConfig.paper(frequency)
    arms = {"nominal": (NOMINAL,), "robust": train}
    runs = {}
    for name, perturbations in arms.items():
        with make_evaluator(RobustTask(perturbations, steps=steps), workers=workers) as evaluator:
            runs[name] = run_budget(GeneticAlgorithm(config, seed=seed), evaluator, budget, name, seed, stream)
    gaits = {"trot": load_gait("trot"), "nominal GA": Gait(runs["nominal"].best_genome),
             "robust GA": Gait(runs["robust"].best_genome)}
    return {"settings": {"seed": seed, "budget": budget, "k": k, "held_out": held_out,
                         "held_out_seed": held_out_seed, "steps": steps, "workers": workers, "frequency": frequency,
                         "ranges": {n: list(r) for n, r in PERTURBATION_RANGES.items()}, "resample": "per run",
                         "train_perturbations": [p.to_dict() for p in train]},
            "runs": {name: run.to_dict() for name, run in runs.items()},
            "held_out": held_out_report(gaits, test, steps)}
