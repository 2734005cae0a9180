"""The cost of exactness in the 3D world (a script, not a test; results in README.md).

    python benchmarks/bench_world3d.py cost [--repeats 3]       # exact path vs the old snapshot loop (goal <= 1.10x)
    python benchmarks/bench_world3d.py profile [--repeats 2]    # where an exact evaluation's time goes
    python benchmarks/bench_world3d.py proposals [--repeats 2]  # bit-preserving speed-ups vs the exact path

The exact path is ``World3D.final_position`` (an empty world per run: reset, plane,
body, 200 settle steps, 2300 control steps); the baseline is the old snapshot loop
(``snapshot_world.SnapshotWorld``: restoreState + 2300 control steps). Both run in
one process, interleaved genome by genome (the order alternates), so that the
machine's noise hits both alike. Gaits: 30 random genomes in the paper's bounds
(``GeneBounds.paper(0.12)``, seed 0) and the paper's four.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import time

import numpy as np
from snapshot_world import SnapshotWorld
from world3d_variants import ForkedWorld, NoVisualsWorld

from quadlib.bounds import GeneBounds
from quadlib.gait import PAPER_GAITS, Gait, load_gait
from quadlib.worlds._pybullet import p
from quadlib.worlds.episode import SETTLE_STEPS
from quadlib.worlds.world3d import _URDF_COLUMNS, _URDF_JOINTS, SPAWN_POSITION, World3D

GOAL = 1.10  # exact / snapshot, s per evaluation


def gait_sets() -> dict:
    """Name -> list of gaits: the 30 random genomes, then each paper gait alone."""
    sets = {"30 random genomes": [Gait(g) for g in GeneBounds.paper(0.12).sample(np.random.default_rng(0), 30)]}
    sets.update({name: [load_gait(name)] for name in PAPER_GAITS})
    return sets


def _cpu() -> float:
    """CPU seconds of this process and its waited-for children (a forked evaluation counts)."""
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def interleaved(worlds: dict, gaits: list, repeats: int) -> dict:
    """Time ``final_position`` of every world on every gait, ``repeats`` times, worlds taking turns.

    Returns name -> {"wall": (repeats, gaits) s, "cpu": same, "final": (gaits, 3) m}.
    """
    names = list(worlds)
    out = {n: {"wall": np.zeros((repeats, len(gaits))), "cpu": np.zeros((repeats, len(gaits))),
               "final": [None] * len(gaits)} for n in names}
    for r in range(repeats):
        for i, gait in enumerate(gaits):
            shift = (r * len(gaits) + i) % len(names)
            for name in names[shift:] + names[:shift]:  # who goes first rotates
                c0, t0 = _cpu(), time.perf_counter()
                final = worlds[name].final_position(gait)
                out[name]["wall"][r, i], out[name]["cpu"][r, i] = time.perf_counter() - t0, _cpu() - c0
                out[name]["final"][i] = final
    for name in names:
        out[name]["final"] = np.array(out[name]["final"])
    return out


def _row(label: str, times: dict, base: str, others: list) -> str:
    cells = [f"{np.median(times[base]['wall']):.4f}", f"{np.median(times[base]['cpu']):.4f}"]
    for name in others:
        wall, cpu = times[name]["wall"], times[name]["cpu"]
        paired = np.median(wall / times[base]["wall"])
        cells += [f"{np.median(wall):.4f}", f"{np.median(wall) / np.median(times[base]['wall']):.3f}",
                  f"{paired:.3f}", f"{np.median(cpu) / np.median(times[base]['cpu']):.3f}"]
    return f"| {label} | " + " | ".join(cells) + " |"


def report(worlds: dict, base: str, repeats: int) -> dict:
    """Print one table row per gait set; returns name -> whether it gave ``base``'s bits on every gait."""
    others = [n for n in worlds if n != base]
    head = [f"{base} s/eval", f"{base} CPU s/eval"] + [c for n in others for c in (f"{n} s/eval", f"{n}/{base} (medians)",
                                                             "median of paired ratios", "CPU-time ratio")]
    print("| gaits | " + " | ".join(head) + " |")
    print("|" + " --- |" * (len(head) + 1))
    identical = dict.fromkeys(others, True)
    for label, gaits in gait_sets().items():
        times = interleaved(worlds, gaits, repeats)
        print(_row(label, times, base, others), flush=True)
        for name in others:
            identical[name] &= bool(np.array_equal(times[name]["final"], times[base]["final"]))
    return identical


def bench_cost(repeats: int) -> None:
    exact, snapshot = World3D(), SnapshotWorld()
    try:
        trot = load_gait("trot")
        print(f"Trot final x: exact {exact.final_position(trot)[0]!r} m, snapshot {snapshot.final_position(trot)[0]!r} m")
        report({"snapshot": snapshot, "exact": exact}, "snapshot", repeats)
        print(f"goal: exact/snapshot <= {GOAL}")
    finally:
        exact.close()
        snapshot.close()


def bench_proposals(repeats: int) -> None:
    worlds = {"exact": World3D(), "no-visuals": NoVisualsWorld(), "forked": ForkedWorld(), "snapshot": SnapshotWorld()}
    try:
        identical = report(worlds, "exact", repeats)
        print("the exact path's final positions (equal floats) on all 34 gaits: "
              + ", ".join(f"{name} {same}" for name, same in identical.items()))
    finally:
        for world in worlds.values():
            world.close()


# -- profile: where the exact path's time goes ---------------------------------------------------
def _first_contact_step(world: World3D) -> int:
    """Settle steps before the body first touches the plane (deterministic: the same every run)."""
    client = world.client
    p.resetSimulation(physicsClientId=client)
    p.setGravity(0, 0, world.physics.gravity, physicsClientId=client)
    plane = p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client), physicsClientId=client)
    body = p.loadURDF(world._urdf_path, SPAWN_POSITION, physicsClientId=client)
    for i in range(SETTLE_STEPS):
        p.stepSimulation(physicsClientId=client)
        if p.getContactPoints(bodyA=body, bodyB=plane, physicsClientId=client):
            return i + 1
    return SETTLE_STEPS


def _profiled_run(world: World3D, gait: Gait, touch: int) -> dict:
    """One exact evaluation, as ``World3D.final_position`` does it, with a CPU clock around each part (s).

    CPU time of this process, not wall time: on a shared machine the wall clock also counts waiting for a core.
    """
    client, tick, parts = world.client, time.process_time, {}
    t0 = tick()
    rows = gait.targets(np.arange(2300))[:, _URDF_COLUMNS].tolist()
    t1 = tick()
    p.resetSimulation(physicsClientId=client)
    p.setGravity(0, 0, world.physics.gravity, physicsClientId=client)
    t2 = tick()
    p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client), physicsClientId=client)
    t3 = tick()
    body = p.loadURDF(world._urdf_path, SPAWN_POSITION, physicsClientId=client)
    t4 = tick()
    for _ in range(touch):
        p.stepSimulation(physicsClientId=client)
    t5 = tick()
    for _ in range(SETTLE_STEPS - touch):
        p.stepSimulation(physicsClientId=client)
    t6 = tick()
    forces = [gait.force] * 8
    for row in rows:
        p.setJointMotorControlArray(body, _URDF_JOINTS, p.POSITION_CONTROL, targetPositions=row, forces=forces,
                                    physicsClientId=client)
    t7 = tick()
    for _ in rows:
        p.stepSimulation(physicsClientId=client)
    t8 = tick()
    parts.update({"targets (numpy, once)": t1 - t0, "resetSimulation + setGravity": t2 - t1,
                  "plane (createCollisionShape + createMultiBody)": t3 - t2, "loadURDF (body)": t4 - t3,
                  f"settle steps 1-{touch} (falling, no contact)": t5 - t4,
                  f"settle steps {touch + 1}-{SETTLE_STEPS} (feet on the ground)": t6 - t5,
                  "2300 setJointMotorControlArray calls": t7 - t6, "2300 control steps": t8 - t7})
    return parts


def bench_profile(repeats: int) -> None:
    """Medians over the 30 random genomes x ``repeats``. The control calls are timed apart from the steps
    (all commands of a run first, then its steps: same cost per call, the physics differs, only time counts)."""
    world, snapshot = World3D(), SnapshotWorld()
    try:
        touch = _first_contact_step(world)
        gaits = gait_sets()["30 random genomes"]
        runs, restores = [], []
        for _ in range(repeats):
            for gait in gaits:
                runs.append(_profiled_run(world, gait, touch))
                t0 = time.process_time()
                p.restoreState(snapshot.state, physicsClientId=snapshot.client)
                restores.append(time.process_time() - t0)
        parts = {k: np.median([r[k] for r in runs]) for k in runs[0]}
        total = sum(parts.values())
        print("| part of an exact evaluation | CPU ms (median) | share | ms per step |")
        print("| --- | ---: | ---: | ---: |")
        for name, s in parts.items():
            n = _steps_in(name, touch)
            print(f"| {name} | {s * 1e3:.2f} | {s / total:.1%} | {s * 1e3 / n:.4f} |" if n else
                  f"| {name} | {s * 1e3:.2f} | {s / total:.1%} | |")
        print(f"| sum | {total * 1e3:.1f} | | |")
        print(f"snapshot's restoreState: {np.median(restores) * 1e3:.3f} ms (median)")
    finally:
        world.close()
        snapshot.close()


def _steps_in(name: str, touch: int) -> int:
    if name.startswith("settle steps 1-"):
        return touch
    if name.startswith("settle steps"):
        return SETTLE_STEPS - touch
    return 2300 if name.startswith("2300") else 0


BENCHES = {"cost": bench_cost, "profile": bench_profile, "proposals": bench_proposals}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("bench", choices=BENCHES)
    parser.add_argument("--repeats", type=int, default=3, help="times each gait is run per world")
    args = parser.parse_args(argv)
    print(f"load average before: {os.getloadavg()[0]:.2f} (2 cores)", flush=True)
    started = time.perf_counter()
    BENCHES[args.bench](args.repeats)
    print(f"load average after: {os.getloadavg()[0]:.2f}; {time.perf_counter() - started:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
