"""Sweep a gait's force and frequency in the 2D world: a distance map (notebook 02).

Each cell of the map is one run of the gait with its ``force`` (N*m) and
``frequency`` (rad/step) genes replaced, everything else kept; the value stored
is the torso's final x (m, signed: most of the paper's gaits walk towards -x).
The paper's fitness in 2D is |x| (there is no y).

Command line (writes the JSON that notebook 02 loads)::

    quadlib sweep2d --gait trot --forces 0.25 5 40 --frequencies 0.02 0.4 40 \\
        --workers 2 --out data/results/nb02_sweep_trot.json

``--forces LOW HIGH N`` and ``--frequencies LOW HIGH N`` are ``numpy.linspace`` grids.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from quadlib.evolution.evaluators import make_evaluator
from quadlib.errors import ConfigError
from quadlib.gait import Gait, as_gait, gene_index
from quadlib.io import read_json, saved_file
from quadlib.worlds.episode import EPISODE_STEPS, TIME_STEP
from quadlib.worlds.world2d import World2D


@dataclass
class Sweep:
    """A force x frequency map of final x positions.

    ``x[i, j]`` is the final x (m) with ``frequencies[i]`` and ``forces[j]``.
    """

    gait: Gait
    forces: np.ndarray  # N*m
    frequencies: np.ndarray  # rad/step
    x: np.ndarray  # (len(frequencies), len(forces)) m
    steps: int = EPISODE_STEPS
    command: str | None = None  # how the saved file was made
    seconds: float | None = None  # wall time it took

    @property
    def distance(self) -> np.ndarray:
        """|x|: the paper's fitness |x| - |y| in a world with no y."""
        return np.abs(self.x)

    def best(self) -> dict:
        """The cell that went farthest: its force, frequency, x and distance."""
        i, j = np.unravel_index(np.nanargmax(self.distance), self.x.shape)
        return {"force": float(self.forces[j]), "frequency": float(self.frequencies[i]),
                "x": float(self.x[i, j]), "distance": float(self.distance[i, j])}

    def median_over_forces(self, min_force: float = 0.0) -> np.ndarray:
        """Each frequency's median distance |x| (m) over the forces >= ``min_force`` (N*m): one per row."""
        strong = self.forces >= min_force
        if not strong.any():
            raise ConfigError(f"min_force={min_force} N*m is above every force of the sweep "
                            f"(largest {self.forces.max():g} N*m)")
        return np.nanmedian(self.distance[:, strong], axis=1)

    def to_dict(self) -> dict:
        return {"gait": self.gait.to_dict(), "forces": self.forces.tolist(),
                "frequencies": self.frequencies.tolist(), "x": self.x.tolist(), "steps": self.steps,
                "command": self.command, "seconds": self.seconds}

    @classmethod
    def from_dict(cls, data: dict) -> "Sweep":
        return cls(gait=Gait.from_dict(data["gait"]), forces=np.array(data["forces"], dtype=float),
                   frequencies=np.array(data["frequencies"], dtype=float),
                   x=np.array(data["x"], dtype=float), steps=int(data["steps"]),
                   command=data.get("command"), seconds=data.get("seconds"))

    def save(self, path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.to_dict(), indent=1) + "\n")
        return path


def load_sweep(name_or_path) -> Sweep:
    """A saved sweep: a file path, or the name of one shipped in ``data/results`` (e.g. ``"nb02_sweep_trot"``)."""
    return Sweep.from_dict(read_json(saved_file(name_or_path, "results", "saved sweep"), "saved sweep"))


def _grid(values, label: str) -> np.ndarray:
    arr = np.asarray(values, dtype=float).reshape(-1)
    if arr.size == 0 or not np.isfinite(arr).all():
        raise ConfigError(f"{label} must be a non-empty list of finite numbers")
    return arr


@dataclass(frozen=True)
class FinalX:
    """A sweep's task: a genome's final torso x (m, signed) in ``world`` after ``steps`` steps (picklable)."""

    world: object
    steps: int = EPISODE_STEPS

    def __call__(self, genome) -> float:
        return float(self.world.final_position(Gait(genome), steps=self.steps)[0])


def grid_genomes(gait: Gait, forces, frequencies) -> np.ndarray:
    """The sweep as genomes: ``gait`` with each (frequency, force) pair, frequencies outer, (n, 26)."""
    genomes = np.tile(gait.genes, (len(frequencies) * len(forces), 1))
    genomes[:, gene_index("force")] = np.tile(forces, len(frequencies))
    genomes[:, gene_index("frequency")] = np.repeat(frequencies, len(forces))
    return genomes


def sweep_force_frequency(gait, forces, frequencies, world=None, steps: int = EPISODE_STEPS,
                          workers: int = 1, progress=None, client=None) -> Sweep:
    """Run ``gait`` on every (frequency, force) pair; returns a ``Sweep``.

    ``world``: anything picklable with ``final_position(gait, steps)`` (a
    ``World2D()`` by default). The cells are genomes evaluated by
    ``quadlib.evolution.make_evaluator``: ``workers`` > 1 spreads each row over
    that many processes, a Dask ``client`` over its cluster (same numbers: each run
    is deterministic). ``progress``: a stream to print one line per row to.
    """
    gait = as_gait(gait)
    forces, frequencies = _grid(forces, "forces"), _grid(frequencies, "frequencies")
    if (forces < 0).any():
        raise ConfigError("forces must be >= 0 N*m")
    task = FinalX(World2D() if world is None else world, int(steps))
    started = time.perf_counter()
    rows = grid_genomes(gait, forces, frequencies).reshape(len(frequencies), len(forces), -1)
    x = np.empty((len(frequencies), len(forces)))
    with make_evaluator(task, workers=workers, client=client) as evaluator:
        for i, frequency in enumerate(frequencies):
            x[i] = evaluator.evaluate(rows[i])
            if progress is not None:
                print(f"frequency {frequency:.4f} rad/step done ({i + 1}/{len(frequencies)})", file=progress)
    return Sweep(gait, forces, frequencies, x, steps=steps, seconds=time.perf_counter() - started)


def plot_sweep(sweep: Sweep, ax=None, mark_gait: bool = True, vmax: float | None = None):
    """Heat map of the distance |x| over force (x axis) and frequency (y axis); returns the axes.

    With ``mark_gait`` a white cross marks the gait's own force and frequency.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(6.5, 4.5))
    image = ax.pcolormesh(sweep.forces, sweep.frequencies, sweep.distance, shading="nearest", cmap="viridis",
                          vmin=0, vmax=vmax)
    ax.figure.colorbar(image, ax=ax, label="distance |x| after the run (m)")
    if mark_gait:
        ax.plot(sweep.gait.force, sweep.gait.frequency, "wx", markersize=10, markeredgewidth=2,
                label=f"{sweep.gait.name or 'gait'} as published")
        ax.legend(loc="upper right", fontsize="small")
    ax.set_xlabel("force: motor torque limit (N·m)")
    ax.set_ylabel("frequency (rad/step)")
    seconds = sweep.steps * TIME_STEP
    ax.set_title(f"{sweep.gait.name or 'gait'} in 2D: distance after {sweep.steps} steps ({seconds:.1f} s), "
                 f"{sweep.x.size} runs", fontsize="medium")
    return ax
