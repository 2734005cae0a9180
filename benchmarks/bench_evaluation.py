"""Evaluation benchmarks of the evolution engine (scripts, not tests; results in README.md).

    python benchmarks/bench_evaluation.py all          # everything below
    python benchmarks/bench_evaluation.py throughput   # pool evaluator vs the original's loop (goal >= 1.25x)
    python benchmarks/bench_evaluation.py step-share   # share of 3D evaluation time in stepSimulation (>= 0.92)
    python benchmarks/bench_evaluation.py call-shares  # the same, for every pybullet call an evaluation makes
    python benchmarks/bench_evaluation.py speedup      # 2 pool workers vs serial on 30 genomes (>= 1.85x)
    python benchmarks/bench_evaluation.py memory       # RSS growth over 1000 evaluations (< 20 MB)

All use the same 30 random genomes in the paper's bounds (seed 0), the exact 3D
world (an empty world per evaluation), the paper's 2500 steps and |x| - |y|.
Timed comparisons take turns generation by generation, so that a shared
machine's noise hits both sides alike; ``--generations`` sets how many
generations each side runs (medians are reported).
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import os
import sys
import tempfile
import time

import numpy as np

from quadlib.body.morphology import PAPER_BODY, PAPER_INDEX_OF_URDF_JOINT
from quadlib.bounds import GeneBounds
from quadlib.evolution import PoolEvaluator, SerialEvaluator, WorldSpec
from quadlib.fitness import abs_x_minus_abs_y
from quadlib.gait import Gait
from quadlib.worlds._pybullet import p
from quadlib.worlds._silence import silenced
from quadlib.worlds.cache import cached_world
from quadlib.worlds.episode import EPISODE_STEPS, SETTLE_STEPS
from quadlib.worlds.spec import fitness_of
from quadlib.worlds.world3d import SPAWN_POSITION

SPEC = WorldSpec("3d")
N_GENOMES = 30


def genomes(n: int = N_GENOMES) -> np.ndarray:
    return GeneBounds.paper(0.12).sample(np.random.default_rng(0), n)


# -- the original's loop (the paper's own code: its evaluation and its parallelism), as a baseline ------
_LOCK = None
_URDF_PATH = os.path.join(tempfile.gettempdir(), "quadlib-bench-seed-style.urdf")


def _init_seed_worker(lock):
    global _LOCK
    _LOCK = lock


def seed_style_fitness(genome) -> float:
    """One evaluation exactly as the original did it: a new client, the URDF written to one shared file
    under a lock, 200 settle steps, then 8 ``setJointMotorControl2`` calls per step.

    The original's arithmetic too (radians = degrees * math.pi / 180.0, then
    math.sin(t * frequency + phase) * amplitude + offset, per joint and step) and its URDF text
    (``PAPER_BODY.to_urdf()``), and no engine parameter set: its fitness equals quadlib's bit for bit.
    """
    gait = Gait(genome)
    with silenced():
        client = p.connect(p.DIRECT)
    try:
        p.setGravity(0, 0, -10, physicsClientId=client)
        plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client)
        p.createMultiBody(0, plane, physicsClientId=client)
        with _LOCK:
            with open(_URDF_PATH, "w") as handle:
                handle.write(PAPER_BODY.to_urdf())
            with silenced():
                body = p.loadURDF(_URDF_PATH, SPAWN_POSITION, physicsClientId=client)
        triplets = [[float(v) * math.pi / 180.0 for v in row] for row in gait.triplets]
        frequency, force = float(gait.frequency), float(gait.force)
        for i in range(EPISODE_STEPS):
            if i >= SETTLE_STEPS:
                t = i - SETTLE_STEPS
                for j in range(8):
                    amp, off, ph = triplets[PAPER_INDEX_OF_URDF_JOINT[j]]
                    target = math.sin(t * frequency + ph) * amp + off
                    p.setJointMotorControl2(body, j, p.POSITION_CONTROL, targetPosition=target, force=force,
                                            physicsClientId=client)
            p.stepSimulation(physicsClientId=client)
        x, y, _ = p.getBasePositionAndOrientation(body, physicsClientId=client)[0]
        return abs_x_minus_abs_y(x, y)
    finally:
        p.disconnect(client)


def seed_style_generation(batch, workers: int) -> np.ndarray:
    """A new pool every generation, as the original did."""
    ctx = multiprocessing.get_context("spawn")
    lock = ctx.Lock()
    with ctx.Pool(workers, initializer=_init_seed_worker, initargs=(lock,)) as pool:
        return np.array(pool.map(seed_style_fitness, list(batch)))


# -- the benchmarks ---------------------------------------------------------------------------
def _timed(run):
    started = time.perf_counter()
    out = run()
    return out, time.perf_counter() - started


def bench_throughput(generations: int, workers: int = 2) -> dict:
    """Generations of both loops taking turns (seed-style first, then the pool); medians of s per generation.

    The pool is made inside its first generation's timing (process start-up and world building counted
    there); ``speedup_total`` compares the sums, start-up included, as a run of that length would pay it.
    """
    batch = genomes()
    seed_s, pool_s, pool = [], [], None
    try:
        for _ in range(generations):
            seed_fit, s = _timed(lambda: seed_style_generation(batch, workers))
            started = time.perf_counter()
            pool = pool or PoolEvaluator(SPEC, workers=workers)
            pool_fit = pool.evaluate(batch)
            seed_s.append(s)
            pool_s.append(time.perf_counter() - started)
    finally:
        if pool is not None:
            pool.close()
    identical = bool(np.array_equal(seed_fit, pool_fit))
    assert identical, "the original-style loop and the pool evaluator disagree"
    seed_med, pool_med = float(np.median(seed_s)), float(np.median(pool_s))
    return {"seed_style_s_per_generation": seed_med, "pool_s_per_generation": pool_med,
            "pool_first_generation_s": pool_s[0], "speedup": seed_med / pool_med,
            "speedup_total": sum(seed_s) / sum(pool_s), "identical_fitness": identical}


def _timed_calls(function, inside: list):
    """``function`` wrapped: each call's wall time is added to ``inside[0]``; ``inside[1]`` counts calls."""
    clock = time.perf_counter

    def timed(*args, **kwargs):
        t0 = clock()
        out = function(*args, **kwargs)
        inside[0] += clock() - t0
        inside[1] += 1
        return out

    return timed


def _wrapper_cost(calls: int = 50_000) -> float:
    """Seconds the timing wrapper adds per call (measured around a C no-op, ``abs(0)``)."""
    wrapped = _timed_calls(abs, [0.0, 0])
    started = time.perf_counter()
    for _ in range(calls):
        abs(0)
    bare = time.perf_counter() - started
    started = time.perf_counter()
    for _ in range(calls):
        wrapped(0)
    return max(0.0, (time.perf_counter() - started - bare) / calls)


def _time_evaluations(generations: int, inside: dict) -> float:
    """Wall time of ``generations`` x 30 evaluations in this process, the pybullet calls named in ``inside``
    ({name: [seconds, calls]}) timed into it. The client is made first, once, as in every worker."""
    batch = genomes()
    cached_world(SPEC)
    real = {name: getattr(p, name) for name in inside}
    for name in inside:
        setattr(p, name, _timed_calls(real[name], inside[name]))
    try:
        started = time.perf_counter()
        for _ in range(generations):
            for g in batch:
                fitness_of(SPEC, g)
        return time.perf_counter() - started
    finally:
        for name in inside:
            setattr(p, name, real[name])


def bench_step_share(generations: int) -> dict:
    """Time inside ``stepSimulation`` (settle and control steps) over all of ``fitness_of``'s, one process.

    Wall clock (``perf_counter``): waiting for a core hits inside and outside alike. The wrapper's own
    cost per step (two clock reads, a Python call; measured around a no-op) is taken out of the total
    for ``share``; ``share_raw`` leaves it in.
    """
    inside = {"stepSimulation": [0.0, 0]}
    total = _time_evaluations(generations, inside)
    inside = inside["stepSimulation"]
    overhead = _wrapper_cost() * inside[1]
    return {"evaluations": generations * N_GENOMES, "total_s": total, "step_s": inside[0],
            "wrapper_s": overhead, "share": inside[0] / (total - overhead), "share_raw": inside[0] / total}


_CALLS = ("stepSimulation", "setJointMotorControlArray", "loadURDF", "resetSimulation", "createMultiBody",
          "createCollisionShape", "setGravity", "getBasePositionAndOrientation")


def bench_call_shares(generations: int) -> dict:
    """Share of ``fitness_of``'s wall time in each pybullet call it makes (the rest: Python), one process."""
    inside = {name: [0.0, 0] for name in _CALLS}
    total = _time_evaluations(generations, inside)
    total -= _wrapper_cost() * sum(calls for _, calls in inside.values())
    shares = {name: seconds / total for name, (seconds, _) in inside.items()}
    return {"evaluations": generations * N_GENOMES, **shares, "python": 1 - sum(shares.values())}


def bench_speedup(generations: int, workers: int = 2) -> dict:
    """Serial and warm-pool generations taking turns; medians of s per generation."""
    batch = genomes()
    serial = SerialEvaluator(SPEC)
    serial.evaluate(batch[:1])  # the client made outside the timing, as the pool's below
    serial_s, pool_s = [], []
    with PoolEvaluator(SPEC, workers=workers) as pool:
        pool.evaluate(batch[:workers * 2])  # warm: workers started, clients made
        for _ in range(generations):
            serial_fit, s = _timed(lambda: serial.evaluate(batch))
            pool_fit, q = _timed(lambda: pool.evaluate(batch))
            serial_s.append(s)
            pool_s.append(q)
    serial_med, pool_med = float(np.median(serial_s)), float(np.median(pool_s))
    return {"serial_s_per_generation": serial_med, "pool_s_per_generation": pool_med,
            "speedup": serial_med / pool_med, "identical_fitness": bool(np.array_equal(serial_fit, pool_fit))}


def _rss_mb() -> float:
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def bench_memory(evaluations: int = 1000, warm: int = 30) -> dict:
    """RSS after ``warm`` evaluations and after ``evaluations`` in all, one world (reset every run)."""
    batch = GeneBounds.paper(0.12).sample(np.random.default_rng(1), evaluations)
    for g in batch[:warm]:
        fitness_of(SPEC, g)
    before = _rss_mb()
    checkpoints = []
    for i, g in enumerate(batch[warm:], start=warm + 1):
        fitness_of(SPEC, g)
        if i % 250 == 0:
            checkpoints.append(f"{i}:{_rss_mb():.1f}")
            print(f"  memory: {checkpoints[-1]} MB after {i} evaluations", flush=True)
    after = _rss_mb()
    return {"evaluations": evaluations, "rss_after_warmup_mb": before, "rss_end_mb": after,
            "growth_mb": after - before, "rss_mb_at": " ".join(checkpoints)}


BENCHES = {"throughput": bench_throughput, "step-share": bench_step_share, "call-shares": bench_call_shares,
           "speedup": bench_speedup,
           "memory": bench_memory}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("bench", choices=(*BENCHES, "all"))
    parser.add_argument("--generations", type=int, default=3, help="generations each timing takes the median of")
    parser.add_argument("--evaluations", type=int, default=1000, help="evaluations of the memory benchmark")
    args = parser.parse_args(argv)
    names = list(BENCHES) if args.bench == "all" else [args.bench]
    print(f"load average before: {os.getloadavg()[0]:.2f} (2 cores)")
    for name in names:
        result = BENCHES[name](args.evaluations) if name == "memory" else BENCHES[name](args.generations)
        print(name + ": " + ", ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}"
                                      for k, v in result.items()), flush=True)
    print(f"load average after: {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
