"""The speed/fidelity trade-off: fewer solver iterations or a longer time step, against rank agreement.

An evaluation costs about 0.1 s (2500 steps at 1/240 s, pybullet's 50 solver
iterations per step). A cheaper simulator is worth it for evolution if it ranks
genomes in the same order, since the GA only uses the order (selection weights
use fitness differences, but sorting and elites use ranks). So for each
``Fidelity`` setting we run a fixed sample of genomes and compare the fitness to
the default setting's with Spearman's rank correlation.

What is held fixed when the time step changes: the *simulated time* (2500 x 1/240
= 10.4 s in all, the first 200 x 1/240 = 0.83 s settling) and the gait's
frequency in **Hz** (the frequency gene is in rad/step, so it is multiplied by
dt / (1/240)). Amplitudes, offsets and phases are unchanged. pybullet's motor
gains are per step and were not retuned: that is part of what a longer step costs.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass

import numpy as np

from quadlib.bounds import GeneBounds
from quadlib.fitness import DEFAULT_FITNESS
from quadlib.gait import PAPER_GAITS, Gait, as_gait, load_gait
from quadlib.body.morphology import PAPER_BODY
from quadlib.worlds.episode import EPISODE_STEPS, SETTLE_STEPS, TIME_STEP
from quadlib.worlds.world3d import Physics, World3D
from quadlib.fitness import score
from quadlib.analysis.stats import spearman

PAPER_SOLVER_ITERATIONS = 50  # pybullet's default numSolverIterations (the paper never set it)
WALKER_THRESHOLD = 0.5  # m of |fitness|: a genome that "walks" (our choice)


@dataclass(frozen=True)
class Fidelity:
    """Solver iterations per step and the time step (s); defaults are the paper's."""

    solver_iterations: int = PAPER_SOLVER_ITERATIONS
    time_step: float = TIME_STEP

    @property
    def physics(self) -> Physics:
        return Physics(time_step=self.time_step, solver_iterations=self.solver_iterations)

    @property
    def step_ratio(self) -> float:
        """How many default steps one of these steps lasts."""
        return self.time_step / TIME_STEP

    def steps(self, default_steps: int = EPISODE_STEPS) -> int:
        """Steps that last as long as ``default_steps`` steps of 1/240 s."""
        return int(round(default_steps / self.step_ratio))

    def gait(self, gait) -> Gait:
        """The gait with its frequency rescaled to keep its Hz at this time step."""
        gait = as_gait(gait)
        return gait.with_gene("frequency", gait.frequency * self.step_ratio)

    @property
    def label(self) -> str:
        return f"{self.solver_iterations} it, dt 1/{1 / self.time_step:.0f} s"

    def to_dict(self) -> dict:
        return {"solver_iterations": self.solver_iterations, "time_step": self.time_step, "label": self.label}


DEFAULT = Fidelity()
ITERATIONS = (2, 5, 10, 20, 50, 100)
TIME_STEPS = (1 / 60, 1 / 120, 1 / 240, 1 / 480)


def default_settings() -> list[Fidelity]:
    """Solver iterations varied at 1/240 s, then time steps varied at 50 iterations (default once)."""
    settings = [Fidelity(solver_iterations=n) for n in ITERATIONS]
    settings += [Fidelity(time_step=dt) for dt in TIME_STEPS if dt != TIME_STEP]
    return settings


def genome_sample(seed: int = 0, n_random: int = 40) -> tuple[np.ndarray, list[str]]:
    """``n_random`` genomes uniform in the paper's bounds (frequency 0.12) plus the 4 paper gaits, and labels."""
    random = GeneBounds.paper().sample(np.random.default_rng(seed), n_random)
    paper = np.stack([load_gait(name).genes for name in PAPER_GAITS])
    labels = [f"random {i}" for i in range(n_random)] + list(PAPER_GAITS)
    return np.concatenate([random, paper]), labels


def measure(settings, genomes, default_steps: int = EPISODE_STEPS, stream=sys.stdout) -> list[dict]:
    """Fitness and time per evaluation of every genome under every setting.

    All worlds are built first; then genome by genome, each setting runs in
    turn (interleaved, so a busy machine slows every setting alike). Wall and CPU
    time (``time.process_time``: this process only) exclude building.
    """
    settings = list(settings)
    worlds = [World3D(PAPER_BODY, settle_steps=int(round(SETTLE_STEPS / s.step_ratio)), physics=s.physics)
              for s in settings]
    fitness = np.full((len(settings), len(genomes)), np.nan)
    wall, cpu = np.zeros(len(settings)), np.zeros(len(settings))
    try:
        for j, genome in enumerate(np.asarray(genomes, dtype=float)):
            for i, (setting, world) in enumerate(zip(settings, worlds)):
                gait, steps = setting.gait(genome), setting.steps(default_steps)
                w0, c0 = time.perf_counter(), time.process_time()
                position = world.final_position(gait, steps=steps)
                wall[i] += time.perf_counter() - w0
                cpu[i] += time.process_time() - c0
                fitness[i, j] = score(position, DEFAULT_FITNESS)
            if stream is not None and (j + 1) % 10 == 0:
                print(f"fidelity: {j + 1}/{len(genomes)} genomes", file=stream, flush=True)
    finally:
        for world in worlds:
            world.close()
    n = max(len(genomes), 1)
    return [{"setting": s.to_dict(), "steps": s.steps(default_steps), "fitness": fitness[i].tolist(),
             "wall_s_per_eval": float(wall[i] / n), "cpu_s_per_eval": float(cpu[i] / n)}
            for i, s in enumerate(settings)]


def _setting_of(row) -> Fidelity:
    return Fidelity(row["setting"]["solver_iterations"], row["setting"]["time_step"])


def agreement(rows: list[dict], reference: Fidelity = DEFAULT,
              walker_threshold: float = WALKER_THRESHOLD) -> list[dict]:
    """Each setting against the reference: Spearman correlation, speed-up, typical fitness change.

    ``spearman_walkers`` uses only the genomes that move at least
    ``walker_threshold`` m (|fitness|) under the reference: most random genomes
    shuffle within a few tens of centimetres, where their order is close to noise.
    """
    ref = next(r for r in rows if _setting_of(r) == reference)
    ref_fit = np.array(ref["fitness"], dtype=float)
    walkers = np.abs(ref_fit) >= walker_threshold
    out = []
    for r in rows:
        fit = np.array(r["fitness"], dtype=float)
        finite = np.isfinite(fit) & np.isfinite(ref_fit)
        out.append({"label": r["setting"]["label"], "spearman": spearman(fit, ref_fit),
                    "spearman_walkers": spearman(fit[walkers], ref_fit[walkers]) if walkers.sum() > 2 else math.nan,
                    "walkers": int(walkers.sum()),
                    "speedup_wall": float(ref["wall_s_per_eval"] / r["wall_s_per_eval"]),
                    "speedup_cpu": float(ref["cpu_s_per_eval"] / r["cpu_s_per_eval"]),
                    "median_abs_change": float(np.median(np.abs(fit[finite] - ref_fit[finite]))) if finite.any()
                    else math.nan,
                    "nonfinite": int((~np.isfinite(fit)).sum())})
    return out


def rank_matrix(rows: list[dict]) -> np.ndarray:
    """Spearman correlation between every pair of settings: (settings, settings)."""
    fits = [np.array(r["fitness"], dtype=float) for r in rows]
    return np.array([[spearman(a, b) for b in fits] for a in fits])


def fidelity_experiment(seed: int = 0, n_random: int = 40, steps: int = EPISODE_STEPS, settings=None,
                        stream=sys.stdout) -> dict:
    """``measure`` every setting on ``genome_sample(seed, n_random)``, in one process, then ``agreement``."""
    settings = default_settings() if settings is None else list(settings)
    if DEFAULT not in settings:
        settings.insert(0, DEFAULT)
    genomes, labels = genome_sample(seed, n_random)
    rows = measure(settings, genomes, steps, stream)
    return {"settings": {"seed": seed, "n_random": n_random, "steps": steps, "held_fixed":
                         "simulated time (steps x dt) and gait frequency in Hz"},
            "labels": labels, "rows": rows, "agreement": agreement(rows)}
