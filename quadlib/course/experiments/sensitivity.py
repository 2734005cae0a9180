"""How sensitive the paper's gaits are to tiny changes of the body and the ground.

A *perturbation* multiplies some numbers by ``1 + scale * u``, one ``u`` drawn
uniformly from [-1, 1] for each number:

- ``"mass"``: the torso, proximal and distal masses (``Morphology``);
- ``"geometry"``: the torso's three sides and the capsules' lengths and radii;
- ``"friction"``: the ground's lateral friction (pybullet's default 0.5,
  ``quadlib.worlds.episode.PLANE_FRICTION``).

The factors make a ``quadlib.worlds.perturbation.Perturbation`` (``from_factors``).

Each perturbed run builds its own world and records the final position, the net
distance, the paper's fitness |x| - |y| and the name the gait classifier gives.
Random draws come from ``numpy.random.default_rng([seed, gait, kind, scale])``:
the same seed gives the same runs, in any order, serial or parallel (the runs
go through ``quadlib.evolution.evaluators``, so a process pool or Dask works too).

The committed sweep was made with (1080 perturbed runs; its file records the time it took)::

    quadlib sensitivity --n 30 --workers 2 --out data/results/paper_sensitivity.json
"""

from __future__ import annotations

import json
import math
import time
from importlib import resources
from pathlib import Path

import numpy as np

from quadlib.evolution.evaluators import make_evaluator
from quadlib.gait import PAPER_GAITS, GaitError, as_gait
from quadlib.body.morphology import PAPER_BODY, Morphology
from quadlib.worlds.perturbation import Perturbation
from quadlib.worlds.world3d import PAPER_PHYSICS, Physics, World3D
PERTURBATIONS = {
    "mass": ("torso_mass", "prox_mass", "dist_mass"),
    "geometry": ("torso_length", "torso_width", "torso_height", "prox_length", "prox_radius", "dist_length",
                 "dist_radius"),
    "friction": ("ground_friction",),
}
KINDS = tuple(PERTURBATIONS)
SWEEP_SCALES = (0.001, 0.01, 0.05)  # relative: 0.1 %, 1 %, 5 %
RESULTS_FILE = "paper_sensitivity.json"
PROGRESS_EVERY = 50  # runs between progress lines (and between batches sent to the workers)


def draw_factors(kind: str, scale: float, rng: np.random.Generator) -> dict:
    """Random factors for one kind's fields: each ``1 + scale * U(-1, 1)``, drawn in the kind's field order."""
    if kind not in PERTURBATIONS:
        raise GaitError(f"unknown perturbation kind {kind!r}; kinds are {list(PERTURBATIONS)}")
    if not 0 <= scale < 1:
        raise GaitError(f"a perturbation scale is a fraction in [0, 1), got {scale!r}")
    fields = PERTURBATIONS[kind]
    u = rng.uniform(-1.0, 1.0, len(fields))
    return {f: float(1 + scale * v) for f, v in zip(fields, u)}


def draw_perturbation(kind: str, scale: float, rng: np.random.Generator) -> Perturbation:
    """A random perturbation of one kind (``draw_factors`` as a ``Perturbation``)."""
    return Perturbation.from_factors(draw_factors(kind, scale, rng))


def _sample_every(gait) -> int:
    from quadlib.analysis import recommended_sample_every
    return min(4, recommended_sample_every(gait.frequency))


def run_gait(gait, morphology: Morphology = PAPER_BODY, physics: Physics = PAPER_PHYSICS,
             classify: bool = True) -> dict:
    """One full run: final (x, y), net distance, |x| - |y| and (optionally) the classifier's name."""
    from quadlib.analysis import classify_rollout

    gait = as_gait(gait)
    with World3D(morphology, physics=physics) as world:
        if classify:
            rollout = world.rollout(gait, sample_every=_sample_every(gait))
            x, y = rollout.final_position[:2]
            name = classify_rollout(rollout).name
        else:
            x, y = world.final_position(gait)[:2]
            name = None
    x, y = float(x), float(y)
    return {"x": x, "y": y, "distance": math.hypot(x, y), "abs_x_minus_abs_y": abs(x) - abs(y), "name": name}


def run_perturbed(gait, kind: str, scale: float, factors: dict, classify: bool = True) -> dict:
    """One run of a gait on a body or ground changed by ``factors`` (from ``draw_factors``), recorded with them."""
    morphology, physics = Perturbation.from_factors(factors).apply()
    record = {"kind": kind, "scale": float(scale), "factors": factors}
    record.update(run_gait(gait, morphology, physics, classify=classify))
    return record


def perturbation_sample(gait, n: int = 15, kinds=KINDS, scale: float = 0.01, seed: int = 0,
                        classify: bool = True) -> list[dict]:
    """``n`` perturbed runs of one gait, cycling through ``kinds`` (a small live sample)."""
    gait = as_gait(gait)
    rng = np.random.default_rng(seed)
    runs = []
    for i in range(n):
        kind = kinds[i % len(kinds)]
        runs.append(run_perturbed(gait, kind, scale, draw_factors(kind, scale, rng), classify))
    return runs


def magnitude_ladder(gait, field_name: str = "torso_mass", exponents=range(1, 10)) -> list[dict]:
    """Runs with one body field times ``1 + 10**-k`` for each k: how small a change still matters."""
    gait = as_gait(gait)
    rows = []
    for k in exponents:
        body = PAPER_BODY.scaled(**{field_name: 1 + 10.0 ** -k})
        rows.append({"relative_change": 10.0 ** -k, **run_gait(gait, body, classify=False)})
    return rows


# -- the sweep ------------------------------------------------------------------------------
def _task(args):
    gait_name, kind, scale, seeds = args
    factors = draw_factors(kind, scale, np.random.default_rng(seeds))
    return run_perturbed(as_gait(gait_name), kind, scale, factors) | {"gait": gait_name}


def _tasks(gaits, n, kinds, scales, seed):
    tasks = []
    for g, name in enumerate(gaits):
        for k, kind in enumerate(kinds):
            for s, scale in enumerate(scales):
                for i in range(n):
                    tasks.append((name, kind, scale, [seed, g, k, s, i]))
    return tasks


def sweep(gaits=PAPER_GAITS, n: int = 30, kinds=KINDS, scales=SWEEP_SCALES, seed: int = 0, workers: int = 1,
          progress=None) -> dict:
    """Perturbed runs of each gait for each kind and scale, plus the unperturbed runs.

    Returns a JSON-ready dict: ``settings``, ``reference`` (per gait: the unperturbed
    ``quadlib`` run) and ``runs`` (one record per perturbed run).
    """
    gaits, kinds, scales = list(gaits), list(kinds), [float(s) for s in scales]
    started = time.perf_counter()
    reference = {name: {"quadlib": run_gait(name)} for name in gaits}
    tasks = _tasks(gaits, n, kinds, scales, seed)
    runs = []
    with make_evaluator(workers=workers) as evaluator:
        for start in range(0, len(tasks), PROGRESS_EVERY):
            runs += evaluator.map(_task, tasks[start:start + PROGRESS_EVERY], chunksize=5)
            if progress:
                progress(f"{len(runs)}/{len(tasks)} runs, {time.perf_counter() - started:.0f} s")
    return {"settings": {"gaits": gaits, "n": n, "kinds": kinds, "scales": scales, "seed": seed,
                         "perturbations": {k: list(PERTURBATIONS[k]) for k in kinds}},
            "reference": reference, "runs": runs, "seconds": round(time.perf_counter() - started, 1)}


def summarise(results: dict) -> list[dict]:
    """One row per (gait, kind, scale): the spread of distances and how often the classifier's name held."""
    rows = []
    settings = results["settings"]
    for gait in settings["gaits"]:
        ref = results["reference"][gait]["quadlib"]
        for kind in settings["kinds"]:
            for scale in settings["scales"]:
                runs = [r for r in results["runs"] if r["gait"] == gait and r["kind"] == kind and r["scale"] == scale]
                d = np.array([r["distance"] for r in runs])
                f = np.array([r["abs_x_minus_abs_y"] for r in runs])
                rows.append({"gait": gait, "kind": kind, "scale": scale, "n": len(runs),
                             "reference_distance": ref["distance"], "median": float(np.median(d)),
                             "p10": float(np.percentile(d, 10)), "p90": float(np.percentile(d, 90)),
                             "min": float(d.min()), "max": float(d.max()),
                             "reference_fitness": ref["abs_x_minus_abs_y"], "fitness_p10": float(np.percentile(f, 10)),
                             "fitness_median": float(np.median(f)), "fitness_p90": float(np.percentile(f, 90)),
                             "same_name": float(np.mean([r["name"] == ref["name"] for r in runs]))})
    return rows


def format_sweep(rows) -> str:
    """Distance (m) and fitness |x| - |y| (m): the unperturbed value, then 10th, 50th, 90th percentiles."""
    header = (f"{'gait':11}{'kind':9}{'scale':>6}{'n':>4} | {'distance: ref':>13}{'p10':>7}{'p50':>7}{'p90':>7} | "
              f"{'|x|-|y|: ref':>12}{'p10':>7}{'p50':>7}{'p90':>7} | same name")
    lines = [header, "-" * len(header)]
    for r in rows:
        lines.append(f"{r['gait']:11}{r['kind']:9}{r['scale']:6.3g}{r['n']:4} | {r['reference_distance']:13.2f}"
                     f"{r['p10']:7.2f}{r['median']:7.2f}{r['p90']:7.2f} | {r['reference_fitness']:12.2f}"
                     f"{r['fitness_p10']:7.2f}{r['fitness_median']:7.2f}{r['fitness_p90']:7.2f} | "
                     f"{r['same_name']:.0%}")
    return "\n".join(lines)


def findings(rows) -> list[str]:
    """One line per gait from ``summarise``'s rows: how often the name held, how far the distance's
    10th-90th percentiles strayed from the unperturbed run (m and share), and the median fitness against it."""
    lines = []
    for gait in dict.fromkeys(r["gait"] for r in rows):
        mine = [r for r in rows if r["gait"] == gait]
        ref_d, ref_f = mine[0]["reference_distance"], mine[0]["reference_fitness"]
        stray = max(max(abs(r["p10"] - ref_d), abs(r["p90"] - ref_d)) for r in mine)
        same, medians = [r["same_name"] for r in mine], [r["fitness_median"] for r in mine]
        lines.append(f"{gait}: same name in {min(same):.0%} to {max(same):.0%} of runs; distance p10..p90 within "
                     f"{stray:.2f} m of the unperturbed {ref_d:.2f} m ({stray / ref_d:.0%}); median |x| - |y| "
                     f"{min(medians):.2f} to {max(medians):.2f} m against the unperturbed {ref_f:.2f} m, below it in "
                     f"{sum(m < ref_f for m in medians)} of {len(mine)} rows")
    return lines


def load_results(path=None) -> dict:
    """The committed sweep (data/results/paper_sensitivity.json), or a file written by ``main``."""
    if path is None:
        text = resources.files("quadlib.data").joinpath("results", RESULTS_FILE).read_text()
    else:
        text = Path(path).read_text()
    return json.loads(text)
