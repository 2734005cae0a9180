"""Beat the paper's Trot from scratch: time and evaluations to beat it, per method, as distributions.

::

    python benchmarks/bench_live.py rate                      # quiet throughput, 2 workers -> data/live/quiet_rate.json
    python benchmarks/bench_live.py run METHOD --seeds 1 2 3  # one run per seed -> data/live/METHOD_seedN.json
    python benchmarks/bench_live.py lever NAME --seeds 1 2 3  # a lever of the live method, one at a time
    python benchmarks/bench_live.py table                     # the tables of benchmarks/README.md
    python benchmarks/bench_live.py paper-ga-reach            # how often the paper's GA reaches its Trot
    python benchmarks/bench_live.py levers                    # best reached at equal episodes, lever by lever
    python benchmarks/bench_live.py equal --episodes 150 283  # issue 18's levers: median best at equal episodes
    python benchmarks/bench_live.py equal --round 3 --episodes 300 600 1132  # round 3's levers, and episodes to pass

Every run: the exact 3D world, frequency 0.12, |x| - |y| over 2500 steps, the paper's bounds,
2 pool workers, stopping when the best first exceeds the Trot (``TROT_FITNESS``) or at the
budget: the evaluations that 300 s take at the quiet rate (``rate``), in full-episode
equivalents (simulated steps / 2500; for every method but ``live`` that is the number of
evaluations). Wall time is recorded too, with the load average before and after.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shlex
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "data" / "live"
CAP_S = 300.0  # the cap on one run, s at the quiet rate


def load() -> float:
    """The 1-minute load average."""
    return round(os.getloadavg()[0], 2)


def measure_rate(genomes: int = 30, workers: int = 2) -> dict:
    """The quiet rate: ``workers`` / (CPU seconds of one evaluation), exact 3D world, random genomes.

    The CPU time of ``genomes`` serial evaluations in this process does not depend on the
    other engineers' load (wall time does); a warm pool of 2 scales by 2.09x
    (``bench_evaluation.py speedup``), taken here as 2x. The wall rate of the same genomes
    on a warm pool of ``workers`` is recorded beside it, with the load average.
    """
    from quadlib.bounds import GeneBounds
    from quadlib.evolution import PoolEvaluator, SerialEvaluator, WorldSpec

    batch = GeneBounds.paper(frequency=0.12).sample(np.random.default_rng(0), genomes)
    before = load()
    serial = SerialEvaluator(WorldSpec())
    serial.evaluate(batch[:1])  # the world built
    cpu, wall = time.process_time(), time.perf_counter()
    serial.evaluate(batch)
    cpu, serial_wall = time.process_time() - cpu, time.perf_counter() - wall
    with PoolEvaluator(WorldSpec(), workers=workers) as pool:
        pool.evaluate(batch[:workers])  # warm: workers started, worlds built
        started = time.perf_counter()
        pool.evaluate(batch)
        pool_wall = time.perf_counter() - started
    return {"evaluations_per_s": round(workers * genomes / cpu, 3), "cpu_s_per_evaluation": round(cpu / genomes, 4),
            "serial_wall_per_s": round(genomes / serial_wall, 3), "pool_wall_per_s": round(genomes / pool_wall, 3),
            "genomes": genomes, "workers": workers, "load_before": before, "load_after": load(),
            "measured": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}


def run_one(method: str, seed: int, budget: int, options: dict, name: str, command: str, workers: int = 2,
            time_limit: float | None = None) -> dict:
    """One run of ``method`` until the Trot is passed, ``budget`` episodes are spent or ``time_limit`` s of
    wall time have passed (checked between generations); saved under data/live/."""
    from quadlib.course.experiments.live import TROT_FITNESS
    from quadlib.evolution import WorldSpec, evolve

    before = load()
    path = OUT / f"{name}_seed{seed}.json"  # a name with a folder (levers/...) keeps levers out of saved_runs()
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_suffix(".partial.json")

    def keep_partial(report, optimizer) -> None:  # a run stopped from outside still leaves its history
        rows = [{k: v for k, v in r.items() if k != "best_genome"} for r in optimizer.history]
        partial.write_text(json.dumps({"method": method, "seed": seed, "options": options, "command": command,
                                       "budget_episodes": budget, "history": rows}))

    result = evolve(WorldSpec(), method=method, seed=seed, workers=workers, episodes=budget, target=TROT_FITNESS,
                    time_limit=time_limit,
                    method_options=options, stream=sys.stdout, report_every=100, callback=keep_partial)
    for row in result.history:  # small files: the best genome of the run is kept, not every row's
        row.pop("best_genome", None)
    result.extras.update(command=command, budget_episodes=budget, time_limit_s=time_limit, quiet_rate=quiet_rate(),
                         load_before=before, load_after=load())
    result.save(path)
    partial.unlink(missing_ok=True)
    return result.to_dict()


def quiet_rate() -> float:
    path = OUT / "quiet_rate.json"
    if not path.exists():
        sys.exit(f"run `python benchmarks/bench_live.py rate` first (no {path.relative_to(ROOT)})")
    return json.loads(path.read_text())["evaluations_per_s"]


LEVERS = {  # label -> file stem under data/live (seed N: STEM_seedN.json, or .partial.json while it runs)
    "live-v1 (the first round's live: full space)": ("levers/live_v1", "live"),  # after the idle run: moved
    "space mirror": "levers/space_mirror",
    "space template": "levers/space_template",
    "space template, population 20 (2 elites, 12 children, 6 immigrants)": "levers/template_population_20",
    "space mirror, population 20 (2 elites, 12 children, 6 immigrants)": "levers/mirror_population_20",
    "restarts after 3 stalled generations (stopped: no restart yet at 58 episodes)": "unfinished/restart_after_3",
}
ROUND3_LEVERS = {  # one change at a time on top of live-v2 (mirror space), seeds 1-5
    "live-v2 (round 2's live: mirror space; its idle runs, budget 1132)": "idle/live_v2",
    "fresh restarts after 10 stalled generations (budget 1440)": "levers/restart_fresh_10",
    "successive halving: looks at 400, 1000, 1600 steps keeping 30%, 50%, 50% (budget 1132)":
        "levers/halving_400_1000_1600",
}


def saved_stem(stems) -> str:
    """The file stem a lever's runs are saved under: ``stems`` itself, or of several the first that has files."""
    stems = (stems,) if isinstance(stems, str) else stems
    return next((s for s in stems if list(OUT.glob(f"{s}_seed*.json"))), stems[-1])


def lever_histories(stems, seeds=range(1, 6)) -> dict:
    """seed -> (history rows, finished?) of the runs saved as ``stems`` (one stem, or several: the first
    that has files; a finished file before a partial one)."""
    stem = saved_stem(stems)
    found = {}
    for seed in seeds:
        for suffix, finished in ((".json", True), (".partial.json", False)):
            path = OUT / f"{stem}_seed{seed}{suffix}"
            if path.exists():
                data = json.loads(path.read_text())
                found[seed] = (data["history"], finished or data.get("stopped_by") is not None)
                break
    return found


def best_at_episodes(rows, episodes: float, finished: bool):
    """The best of the whole generations within ``episodes``; None if the run has not spent that much yet."""
    spent = [r.get("episodes", r["evaluations"]) for r in rows]
    if not finished and (not spent or spent[-1] < episodes):
        return None
    bests = [r["best_fitness"] for r, e in zip(rows, spent) if e <= episodes and r["best_fitness"] is not None]
    return max(bests) if bests else None


def print_equal(episodes=(150, 283), levers=None, stream=sys.stdout) -> None:
    """Markdown: each lever's median best (range) at equal episodes over its seeds, and how many passed the Trot."""
    from quadlib.evolution.methods import TROT_FITNESS

    levers = LEVERS if levers is None else levers
    head = " | ".join(f"best at {e:g} episodes ({e / quiet_rate():.0f} quiet s): median (range); passed" for e in episodes)
    print(f"| lever | seeds | {head} |", file=stream)
    print("| --- | ---: |" + " ---: |" * len(episodes), file=stream)
    for label, stem in levers.items():
        runs = lever_histories(stem)
        cells = []
        for e in episodes:
            bests = [b for rows, done in runs.values() if (b := best_at_episodes(rows, e, done)) is not None]
            if len(bests) < len(runs) or not bests:  # a median over the seeds that got there would flatter
                cells.append(f"({len(bests)} of {len(runs)} runs got there)")
                continue
            cells.append(f"{np.median(bests):.2f} ({min(bests):.2f}-{max(bests):.2f}); "
                         f"{sum(b >= TROT_FITNESS for b in bests)} of {len(bests)}")
        print(f"| {label} | {len(runs)} | " + " | ".join(cells) + " |", file=stream)


def print_equal_by_seed(episodes: float, levers=None, stream=sys.stdout) -> None:
    """Markdown: each lever's best at ``episodes``, seed by seed (the seeds pair the levers: same first draws)."""
    levers = LEVERS if levers is None else levers
    print(f"| lever (best at {episodes:g} episodes) | seed 1 | seed 2 | seed 3 | seed 4 | seed 5 |", file=stream)
    print("| --- |" + " ---: |" * 5, file=stream)
    for label, stem in levers.items():
        runs = lever_histories(stem)
        cells = ["-" if seed not in runs or (b := best_at_episodes(runs[seed][0], episodes, runs[seed][1])) is None
                 else f"{b:.2f}" for seed in range(1, 6)]
        print(f"| {label} | " + " | ".join(cells) + " |", file=stream)


def print_passes(levers, seeds=range(1, 6), within: float | None = None, stream=sys.stdout) -> None:
    """Markdown: the episodes after which each lever's run first passed the Trot, seed by seed ("no" and
    its best if it never did), how many passed within ``within`` episodes, and the median (a run that
    did not pass counts as longer than any)."""
    seeds = list(seeds)
    print("| lever | " + " | ".join(f"seed {s}" for s in seeds) + f" | passed within {within:g} | median |",
          file=stream)
    print("| --- |" + " ---: |" * (len(seeds) + 2), file=stream)
    for label, stems in levers.items():
        stem = saved_stem(stems)
        cells, spent = [], []
        for seed in seeds:
            path = OUT / f"{stem}_seed{seed}.json"
            if not path.exists():
                cells.append("-")
                continue
            data = json.loads(path.read_text())
            reached = data.get("reached")
            if reached:
                cells.append(f"{reached['episodes']:.0f}")
                spent.append(reached["episodes"])
            else:
                cells.append(f"no ({data['best_fitness']:.2f} at {data['history'][-1].get('episodes', 0):.0f})")
                spent.append(math.inf)
        passed = sum(e <= within for e in spent)
        median = float(np.median(spent)) if len(spent) == len(seeds) else math.nan
        print(f"| {label} | " + " | ".join(cells) + f" | {passed} of {len(spent)} | "
              + ("-" if math.isnan(median) else "no pass" if math.isinf(median) else f"{median:.0f}") + " |",
              file=stream)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="what", required=True)
    sub.add_parser("rate")
    run = sub.add_parser("run")
    run.add_argument("method")
    run.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    run.add_argument("--name", default=None, help="file stem under data/live (default: the method)")
    run.add_argument("--option", action="append", default=[], metavar="KEY=JSON",
                     help="a setting of the method (e.g. population=20)")
    run.add_argument("--workers", type=int, default=2,
                     help="pool workers (default 2; results at equal episodes do not depend on it, wall times do)")
    run.add_argument("--budget", type=float, default=None,
                     help="episodes (default: 300 s at the quiet rate); the levers use 566, 120 s")
    run.add_argument("--time-limit", type=float, default=None, metavar="S",
                     help="also stop after S s of wall time (the goal's 180 s; measure it on an idle machine)")
    sub.add_parser("table")
    sub.add_parser("paper-ga-reach")
    sub.add_parser("levers")
    equal = sub.add_parser("equal")
    equal.add_argument("--episodes", type=float, nargs="+", default=[150, 283])
    equal.add_argument("--by-seed", type=float, default=None, metavar="EPISODES",
                       help="also each lever's best at these episodes, seed by seed")
    equal.add_argument("--round", type=int, default=2, choices=(2, 3),
                       help="which round's levers (3: on top of live-v2, with the episodes to pass by seed)")
    args = parser.parse_args(argv)
    command = shlex.join(["python", "benchmarks/bench_live.py", *(sys.argv[1:] if argv is None else argv)])
    if args.what == "rate":
        rate = measure_rate()
        OUT.mkdir(exist_ok=True)
        (OUT / "quiet_rate.json").write_text(json.dumps({**rate, "command": command}, indent=1) + "\n")
        print(rate)
        return 0
    if args.what == "run":
        budget = int(round(CAP_S * quiet_rate())) if args.budget is None else int(args.budget)
        options = {k: json.loads(v) for k, v in (o.split("=", 1) for o in args.option)}
        for seed in args.seeds:
            data = run_one(args.method, seed, budget, options, args.name or args.method, command, args.workers,
                           args.time_limit)
            reached = data.get("reached") or {}
            print(json.dumps({"seed": seed, "episodes": reached.get("episodes"), "elapsed_s": reached.get("elapsed_s"),
                              "best": data["best_fitness"]}), flush=True)
        return 0
    if args.what == "equal":
        levers = LEVERS if args.round == 2 else ROUND3_LEVERS
        print_equal(args.episodes, levers)
        if args.by_seed is not None:
            print()
            print_equal_by_seed(args.by_seed, levers)
        if args.round == 3:
            print()
            print_passes(levers, within=max(args.episodes))
        return 0
    from quadlib.course.experiments.live import paper_ga_reach, print_frontier, print_levers, print_tables, saved_runs
    if args.what == "levers":
        print_levers()
        return 0
    if args.what == "table":
        print_tables()
        print("\nthe best reached by wall time:\n")
        print_frontier()
        print("\nlevers of live (data/live/levers/):\n")
        print_tables(saved_runs("live/levers"))
    else:
        print(paper_ga_reach())
    return 0


if __name__ == "__main__":
    sys.exit(main())
