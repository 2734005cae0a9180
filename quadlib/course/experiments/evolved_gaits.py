"""What evolved gaits do: a run's progress, its best gait measured, and gaits carried across worlds (notebook 06).

- ``first_generation_beating(history, threshold)``: when a run first did better than a number.
- ``best_at(result, generation)``: the best genome of a saved run at any generation, as a ``Gait``.
- ``paper_gait_fitness(spec, name)``: a paper gait replayed in a run's world, scored by the run's fitness.
- ``describe(rollout)``: which way a gait walks, how straight, what the classifier calls it, all three fitnesses.
- ``across_worlds(gaits)``: the same genomes in the 2D and the 3D world.

A saved run's history keeps the best genome of every generation, so a 400-generation
run also holds what a 30-generation run with the same seed and settings would have
found: the GA draws the same numbers whatever it is asked to run for.
"""

from __future__ import annotations

import math

from quadlib.analysis import classify_rollout, locomotion
from quadlib.fitness import FITNESSES
from quadlib.gait import Gait, as_gait, load_gait
from quadlib.worlds.episode import EPISODE_STEPS


def first_generation_beating(history, threshold: float) -> int | None:
    """The ``generation`` of the first history record whose best fitness is strictly above ``threshold``.

    None if no generation beats it. A record with no finite fitness
    (``best_fitness`` None) beats nothing.
    """
    for record in history:
        best = record["best_fitness"]
        if best is not None and best > threshold:
            return int(record["generation"])
    return None


def best_at(result, generation: int | None = None, name: str | None = None) -> Gait:
    """The best gait of a saved run (an ``EvolutionResult``) after ``generation`` (default: the last)."""
    history = result.history
    if generation is None:
        generation = len(history) - 1
    if not 0 <= generation < len(history):
        raise IndexError(f"generation {generation} is outside the run's 0 .. {len(history) - 1}")
    label = name or f"best of generation {generation}"
    return Gait(history[generation]["best_genome"], name=label)


def paper_gait_fitness(spec, name: str = "trot") -> float:
    """A paper gait replayed in ``spec``'s world (its steps, its body), scored with ``spec``'s fitness.

    ``spec`` is a ``WorldSpec`` (e.g. ``WorldSpec.from_dict(result.config["world"])``).
    """
    world = spec.build()
    try:
        return spec.score(world.final_position(load_gait(name), steps=spec.steps))
    finally:
        world.close()


def describe(rollout) -> dict:
    """Where a rollout went and what it was, as one flat row.

    - ``x``, ``y``: final torso position (m, from the spawn point); the three fitnesses of it;
    - ``walks``: ``"forwards"`` or ``"backwards"``: whether the body travelled the way
      its torso faced at the start (within 90 deg) or away from it;
    - ``off_axis_deg``: how far the net displacement points off the x axis, 0..90 deg
      (the fitnesses' |y| punishes this);
    - ``straightness``: net distance / path length, 1 for a straight line;
    - ``yaw_change_deg``: how far the torso turned (deg, positive to the left);
    - ``name``: the classifier's name (``quadlib.analysis.classify_rollout``) and the
      ``nearest`` textbook pattern.
    """
    motion = locomotion(rollout)
    verdict = classify_rollout(rollout)
    x, y = float(rollout.final_position[0]), float(rollout.final_position[1])
    return {"gait": rollout.gait.name or "gait", "world": rollout.world, "x": x, "y": y, **rollout.fitness,
            "walks": "backwards" if motion.backwards else "forwards",
            "off_axis_deg": math.degrees(math.atan2(abs(motion.dy), abs(motion.dx))),
            "straightness": motion.distance / motion.path_length if motion.path_length > 0 else math.nan,
            "yaw_change_deg": motion.yaw_change_deg, "name": verdict.name, "nearest": verdict.nearest}


def format_rows(rows, label: str = "gait") -> str:
    """A text table of ``describe`` rows."""
    header = (f"{label:<24}{'x (m)':>7}{'y (m)':>7}{'|x|-|y|':>9}{'x-|y|':>7}{'euclid':>8}  {'walks':<10}"
              f"{'off axis':>8}{'straight':>9}{'turned':>7}  name")
    lines = [header, "-" * len(header)]
    for r in rows:
        lines.append(f"{r['gait']:<24}{r['x']:7.2f}{r['y']:7.2f}{r['abs_x_minus_abs_y']:9.2f}{r['x_minus_abs_y']:7.2f}"
                     f"{r['euclidean']:8.2f}  {r['walks']:<10}{r['off_axis_deg']:7.0f}°{r['straightness']:9.2f}"
                     f"{r['yaw_change_deg']:6.0f}°  {r['name']}" + (f" (nearest {r['nearest']})" if r['name'] == "none"
                                                                    else ""))
    return "\n".join(lines)


def across_worlds(gaits: dict, steps: int = EPISODE_STEPS) -> list[dict]:
    """Each gait (name -> ``Gait`` or genome) run in the 2D and the 3D world: final positions and |x| - |y|.

    The 26 genes mean the same in both worlds (the 2D world flips the sign of its
    angles, so a gait walks the same way in both).
    """
    from quadlib.worlds.world2d import World2D
    from quadlib.worlds.world3d import World3D

    abs_fitness = FITNESSES["abs_x_minus_abs_y"]
    rows = []
    world2d = World2D()
    with World3D() as world3d:
        for label, gait in gaits.items():
            gait = as_gait(gait)
            x2 = float(world2d.final_position(gait, steps=steps)[0])
            x3, y3, _ = (float(v) for v in world3d.final_position(gait, steps=steps))
            rows.append({"gait": label, "x_2d": x2, "fitness_2d": abs_fitness(x2, 0.0), "x_3d": x3, "y_3d": y3,
                         "fitness_3d": abs_fitness(x3, y3)})
    return rows


def format_worlds(rows) -> str:
    """A text table of ``across_worlds`` rows."""
    header = f"{'gait':<34}{'2D x (m)':>9}{'3D x (m)':>10}{'3D y (m)':>10}{'|x|-|y| 2D':>12}{'|x|-|y| 3D':>12}"
    lines = [header, "-" * len(header)]
    for r in rows:
        lines.append(f"{r['gait']:<34}{r['x_2d']:9.2f}{r['x_3d']:10.2f}{r['y_3d']:10.2f}{r['fitness_2d']:12.2f}"
                     f"{r['fitness_3d']:12.2f}")
    return "\n".join(lines)

