"""Speed of the 2D world (a script, not a test; results in README.md, section "2D world").

    python benchmarks/bench_world2d.py              # ~30 s on an idle core
    python benchmarks/bench_world2d.py --repeats 7

Goal: >= 150,000 simulation steps per second on one core, control included.
A "step" is one 1/240 s step of the space; every figure counts the paper's 2500
steps per run (settle included), and the time includes everything a run does:
building a fresh space, the 200 settle steps, computing the targets, and 8 servo
phase updates + one ``cpSpaceStep`` per control step.

Rows:
- ``final_position``: the evaluation fast path, per gait (the four paper gaits, and
  30 random genomes in the paper's bounds, seed 0).
- ``rollout``: the same run recording every 4th step (the notebook's path).
- ``space step only``: ``cpSpaceStep`` on a settled walker with no control and
  no Python besides the loop: the bound on what any control code can reach.

Each figure is the median of ``--repeats`` timings, with the best one, both in
wall-clock time, and the median in CPU time of this process (``time.process_time``):
on a machine shared with other jobs the wall clock also counts the time the
process waited for a core, the CPU time does not.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import numpy as np

from quadlib import load_gait
from quadlib.bounds import GeneBounds
from quadlib.gait import PAPER_GAITS, Gait
from quadlib.worlds._pymunk import Loop
from quadlib.worlds.world2d import EPISODE_STEPS, World2D


def timed(fn, repeats: int) -> list[tuple[float, float]]:
    """(wall, cpu) seconds of each of ``repeats`` calls."""
    out = []
    for _ in range(repeats):
        wall, cpu = time.perf_counter(), time.process_time()
        fn()
        out.append((time.perf_counter() - wall, time.process_time() - cpu))
    return out


def rate(steps: int, seconds: list[tuple[float, float]]) -> tuple[float, float, float]:
    """(median, best) steps per wall-clock second, and the median per CPU second."""
    wall = [w for w, _ in seconds]
    cpu = [c for _, c in seconds]
    return steps / statistics.median(wall), steps / min(wall), steps / statistics.median(cpu)


def bench(repeats: int) -> list[tuple]:
    world = World2D()
    rows = []
    for name in PAPER_GAITS:
        gait = load_gait(name)
        world.final_position(gait)  # warm up
        rows.append((f"final_position, {name}", *rate(EPISODE_STEPS, timed(lambda: world.final_position(gait),
                                                                            repeats))))
    genomes = [Gait(g) for g in GeneBounds.paper(0.12).sample(np.random.default_rng(0), 30)]

    def all_genomes():
        for gait in genomes:
            world.final_position(gait)

    rows.append(("final_position, 30 random genomes", *rate(30 * EPISODE_STEPS, timed(all_genomes, repeats))))
    trot = load_gait("trot")
    rows.append(("rollout (sample_every=4), trot", *rate(EPISODE_STEPS, timed(lambda: world.rollout(trot),
                                                                             repeats))))
    walker = world.settled()
    loop, n = Loop(walker.space, walker.servos, walker.dt), 20000

    def bare():
        loop.idle(n)

    rows.append(("space step only (settled, no control)", *rate(n, timed(bare, repeats))))
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args(argv)
    print(f"python {platform.python_version()}, {platform.machine()}, repeats={args.repeats}")
    print()
    print("| run | steps/s, wall (median) | wall (best) | steps per CPU second (median) |")
    print("| --- | ---: | ---: | ---: |")
    for label, median, best, cpu in bench(args.repeats):
        print(f"| {label} | {median:,.0f} | {best:,.0f} | {cpu:,.0f} |")


if __name__ == "__main__":
    main()
