"""The paper's own experiment: frequency 0.12, |x| - |y|, population 30. When does it beat Trot?

    python benchmarks/reference_evolution.py run [--generations 400] [--seed 1] [--workers 2]
    python benchmarks/reference_evolution.py summary [FILE]

``run`` runs the CLI command below and saves the result in data/evolved/ (with
the command and seed inside); ``summary`` replays the paper's Trot gait with the
same fitness in the same world and reports the first generation whose best beats
it, with the wall time it took, and the best-fitness curve.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = Path("data/evolved/paper_ga_trot_seed1.json")  # relative to the repository (as in the command)


def command(generations: int, seed: int, workers: int, out: Path) -> list[str]:
    return [sys.executable, "-m", "quadlib", "evolve", "--world", "3d", "--frequency", "0.12",
            "--fitness", "abs_x_minus_abs_y", "--population", "30", "--generations", str(generations),
            "--seed", str(seed), "--workers", str(workers), "--out", str(out)]


def trot_fitness(spec) -> float:
    from quadlib.gait import load_gait
    world = spec.build()
    try:
        return spec.score(world.final_position(load_gait("trot"), steps=spec.steps))
    finally:
        world.close()


def summary(path: Path) -> int:
    from quadlib.evolution import WorldSpec, load_result
    result = load_result(path if path.exists() else ROOT / path)
    spec = WorldSpec.from_dict(result.config["world"])
    trot = trot_fitness(spec)
    print(f"{path}: {len(result.history)} generations, best {result.best_fitness:.4f}; "
          f"Trot replayed: {trot:.4f} ({spec.fitness}, {spec.steps} steps)")
    print(f"command: {result.extras.get('command', '?')}")
    beat = next((r["generation"] for r in result.history
                 if r["best_fitness"] is not None and r["best_fitness"] > trot), None)
    if beat is None:
        print(f"the best never beat Trot in {len(result.history)} generations ({result.elapsed_s / 60:.1f} min)")
    else:
        minutes = result.wall_s[beat] / 60 if result.wall_s else float("nan")
        print(f"beat Trot at generation {beat} ({beat + 1} generations evaluated), after {minutes:.1f} min")
    print("generation  best_fitness  mean_fitness  minutes")
    marks = sorted({0, *range(0, len(result.history), 25), len(result.history) - 1} | ({beat} if beat else set()))
    for g in marks:
        r = result.history[g]
        wall = f"{result.wall_s[g] / 60:7.1f}" if result.wall_s else "      ?"
        print(f"{g:>10}  {r['best_fitness']:>12.4f}  {r['mean_fitness']:>12.4f}  {wall}")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="what", required=True)
    run = sub.add_parser("run")
    run.add_argument("--generations", type=int, default=400)
    run.add_argument("--seed", type=int, default=1)
    run.add_argument("--workers", type=int, default=2)
    run.add_argument("--out", type=Path, default=DEFAULT_OUT)
    show = sub.add_parser("summary")
    show.add_argument("file", nargs="?", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args(argv)
    if args.what == "run":
        done = subprocess.run(command(args.generations, args.seed, args.workers, args.out), cwd=ROOT)
        if done.returncode:
            return done.returncode
        return summary(ROOT / args.out)
    return summary(args.file)


if __name__ == "__main__":
    sys.exit(main())
