"""Beat the paper's Trot live (notebook 06): evolution from random genomes that outwalks the paper's best gait.

- ``TROT_FITNESS``: the Trot's |x| - |y| after 2500 steps in the exact world (9.0576...),
  read from ``data/reference_positions.json`` (the original simulator's own final position).
- ``beat_the_trot(seconds=90, seed=1, workers=2, stream=sys.stdout)``: runs the ``live``
  method (``quadlib.evolution.methods.EVOLVE_METHODS``) from random genomes until its best
  passes the Trot or ``seconds`` have gone by; one plain progress line per generation
  (no widgets, no redrawing: safe under nbval).
- ``saved_runs()``: the runs saved under ``data/live/`` (``benchmarks/bench_live.py``), per method;
  ``success_rate(method)``: the share of them that passed the Trot within their budget;
  ``race_table()``: one row per method (runs, passed, median and range of seconds and episodes).
- ``print_tables()`` / ``print_frontier()`` / ``paper_ga_reach()``: the tables and the sentence of
  benchmarks/README.md (``print_frontier``: the best reached after 60, 120, 180 and 300 s of wall time).
"""

from __future__ import annotations

import json
import re
from importlib import resources
import statistics
import sys
import time

from quadlib.evolution import WorldSpec, evolve
from quadlib.evolution.methods import TROT_FITNESS
from quadlib.evolution.run import EvolutionResult, load_result
from quadlib.io import shipped, shipped_names

FOLDER = "live"
# evaluations/s of 2 warm workers on an idle machine, from CPU time (benchmarks/bench_live.py rate)
QUIET_RATE = float(json.loads(shipped(FOLDER, "quiet_rate.json").read_text())["evaluations_per_s"])
_RUN_NAME = re.compile(r"(?P<method>.+)_seed(?P<seed>\d+)")

__all__ = ["TROT_FITNESS", "beat_the_trot", "paper_ga_reach", "print_tables", "race_table", "saved_runs",
           "success_rate"]


def _printer(stream, started: float):
    def line(report, optimizer) -> None:
        best = report.get("run_best_fitness")
        best = "n/a" if best is None else f"{best:.3f}"
        print(f"{time.perf_counter() - started:5.0f} s  generation {report['generation']:3d}  best {best} m "
              f"(Trot {TROT_FITNESS:.3f})  {report['evaluations']} simulations", file=stream, flush=True)
    return line


def beat_the_trot(seconds: float = 90, seed: int = 1, workers: int = 2, stream=sys.stdout) -> EvolutionResult:
    """Evolve with the ``live`` method until the best passes the Trot or ``seconds`` (wall, s) have passed.

    The time is checked between generations, so a run may end a generation (a few
    seconds) late. Every reported fitness is the full 2500-step |x| - |y| of the exact
    world (the number ``quadlib simulate`` gives). ``result.extras["reached"]`` tells when
    the Trot was passed (None if not). stream: the progress lines (None: silent).
    """
    started = time.perf_counter()
    callback = None if stream is None else _printer(stream, started)
    return evolve(WorldSpec(), method="live", seed=seed, workers=workers, time_limit=seconds,
                  target=TROT_FITNESS, stream=None, callback=callback)


def _passed(result: EvolutionResult) -> bool:
    reached, budget = result.extras.get("reached"), result.extras.get("budget_episodes")
    return reached is not None and (budget is None or reached["episodes"] <= budget)


def saved_runs(folder: str = FOLDER) -> dict[str, list[EvolutionResult]]:
    """The saved races under ``data/live/``: {name: [result per seed, by seed]}; the name is the method's
    (``folder="live/levers"``: the levers of ``live``, by lever)."""
    runs: dict[str, list] = {}
    for stem in shipped_names(folder):
        match = _RUN_NAME.fullmatch(stem)
        if match is None:
            continue
        with resources.as_file(shipped(folder, f"{stem}.json")) as path:
            result = EvolutionResult.load(path)
        runs.setdefault(match["method"], []).append((int(match["seed"]), result))
    return {m: [r for _, r in sorted(pairs, key=lambda p: p[0])] for m, pairs in sorted(runs.items())}


def success_rate(method: str) -> float:
    """The share (0..1) of ``method``'s saved runs that passed the Trot within their budget."""
    runs = saved_runs().get(method)
    if not runs:
        raise KeyError(f"no saved runs of {method!r} under data/{FOLDER}; saved: {', '.join(saved_runs()) or 'none'}")
    return sum(_passed(r) for r in runs) / len(runs)


def _best_until(result: EvolutionResult, spent, limit: float) -> float | None:
    """The best fitness of the rows whose ``spent(row)`` is at most ``limit`` (whole generations only)."""
    bests = [r["best_fitness"] for r in result.history
             if r["best_fitness"] is not None and (cost := spent(r)) is not None and cost <= limit]
    return max(bests) if bests else None


def best_at(result: EvolutionResult, episodes: float) -> float | None:
    """The best fitness a run had reached once it had spent ``episodes`` (its rows' ``episodes``, else
    ``evaluations``; whole generations only); None if its first generation cost more."""
    return _best_until(result, lambda r: r.get("episodes", r["evaluations"]), episodes)


def best_within(result: EvolutionResult, seconds: float) -> float | None:
    """The best fitness a run had reached after ``seconds`` of wall time (its rows' ``elapsed_s``; whole
    generations only); None if its first generation took longer."""
    return _best_until(result, lambda r: r.get("elapsed_s"), seconds)


def print_frontier(runs: dict | None = None, seconds=(60, 120, 180, 300), stream=sys.stdout) -> None:
    """The best reached by wall time, per method: median (range) over its saved races (markdown).

    A race that had stopped (passed the Trot, or its budget spent) before a time keeps its last best
    there; "-" where a run's first generation took longer.
    """
    runs = saved_runs() if runs is None else runs
    print("| method | seeds | " + " | ".join(f"best after {t} s: median (range)" for t in seconds) + " |", file=stream)
    print("| --- | ---: |" + " ---: |" * len(seconds), file=stream)
    for method, results in runs.items():
        cells = []
        for t in seconds:
            values = [v for v in (best_within(r, t) for r in results) if v is not None]
            cells.append(f"{_median(values):.2f} ({min(values):.2f}-{max(values):.2f})" if values else "-")
        print(f"| {method} | {len(results)} | " + " | ".join(cells) + " |", file=stream)


def print_levers(budgets=(283, 566), stream=sys.stdout) -> None:
    """Best reached at equal episodes: the levers of ``live`` (data/live/levers), the saved races, and the
    saved GA runs of data/evolved (seed 1), one row a run (markdown)."""
    rows = [(f"live lever: {name}", r) for name, runs in saved_runs("live/levers").items() for r in runs]
    rows += [(name, r) for name, runs in saved_runs().items() for r in runs]
    rows += [(f"saved {stem}", load_result(stem)) for stem in ("paper_ga_trot_seed1", "gaussian_ga_trot_seed1")]
    print("| run | seed | " + " | ".join(f"best at {b} episodes ({b / QUIET_RATE:.0f} quiet s)" for b in budgets)
          + " |", file=stream)
    print("| --- | ---: |" + " ---: |" * len(budgets), file=stream)
    for name, result in rows:
        values = [best_at(result, b) for b in budgets]
        spent = result.history[-1].get("episodes", result.history[-1]["evaluations"]) if result.history else 0
        cells = [("-" if v is None or spent < b * 0.98 else f"{v:.2f}") for v, b in zip(values, budgets)]
        print(f"| {name} | {result.config.get('seed')} | " + " | ".join(cells) + " |", file=stream)


def _median(values) -> float:
    return statistics.median(values) if values else float("nan")


def race_row(method: str, runs: list[EvolutionResult]) -> dict:
    """One method's distribution: runs, passed, and (over the runs that passed) median and range of the
    wall seconds, episodes and quiet-equivalent seconds (episodes / the quiet rate); the load seen; the
    shortest and longest run (wall s, whether it passed or ran out of budget); the budget in episodes and
    the time limit (wall s, None if the runs had none), both from the first run."""
    passed = [r for r in runs if _passed(r)]
    wall = [r.extras["reached"]["elapsed_s"] for r in passed]
    episodes = [r.extras["reached"]["episodes"] for r in passed]
    quiet = [e / r.extras["quiet_rate"] for e, r in zip(episodes, passed)]
    loads = [x for r in runs for x in (r.extras.get("load_before"), r.extras.get("load_after")) if x is not None]
    ran = [r.history[-1]["elapsed_s"] for r in runs if r.history and r.history[-1].get("elapsed_s") is not None]
    over = len(runs) - len(passed)  # runs that did not pass count as longer than any that did
    return {"method": method, "runs": len(runs), "passed": len(passed),
            "median_wall_s": _median(wall + [float("inf")] * over), "wall_s": (min(wall), max(wall)) if wall else None,
            "median_episodes": _median(episodes + [float("inf")] * over),
            "episodes": (min(episodes), max(episodes)) if episodes else None,
            "median_quiet_s": _median(quiet + [float("inf")] * over), "quiet_s": (min(quiet), max(quiet)) if quiet else None,
            "within_180_quiet_s": sum(q <= 180 for q in quiet), "within_180_wall_s": sum(w <= 180 for w in wall),
            "median_best": _median([r.best_fitness for r in runs]),
            "best": (min(r.best_fitness for r in runs), max(r.best_fitness for r in runs)) if runs else None, "load": (min(loads), max(loads)) if loads else None,
            "budget_episodes": runs[0].extras.get("budget_episodes") if runs else None,
            "time_limit_s": runs[0].extras.get("time_limit_s") if runs else None,  # wall s, or None: no limit
            "run_wall_s": (min(ran), max(ran)) if ran else None}


def race_table(runs: dict | None = None) -> list[dict]:
    """``race_row`` of every saved method (or of ``runs``, as ``saved_runs`` gives them)."""
    runs = saved_runs() if runs is None else runs
    return [race_row(method, results) for method, results in runs.items()]


def _span(pair, digits: int = 0) -> str:
    return "-" if pair is None else f"{pair[0]:.{digits}f}-{pair[1]:.{digits}f}"


def _value(x, digits: int = 0) -> str:
    return "> budget" if x == float("inf") else "-" if x != x else f"{x:.{digits}f}"


def print_tables(runs: dict | None = None, stream=sys.stdout) -> None:
    """The table of benchmarks/README.md (markdown), one row per saved method."""
    print("| method | seeds | passed the Trot | median (range) wall s | median (range) episodes | "
          "median (range) quiet-equivalent s | within 180 s: wall, quiet | best at the end: median (range) | "
          "budget, episodes | load average |", file=stream)
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |", file=stream)
    for row in race_table(runs):
        print(f"| {row['method']} | {row['runs']} | {row['passed']} | {_value(row['median_wall_s'])} "
              f"({_span(row['wall_s'])}) | {_value(row['median_episodes'])} ({_span(row['episodes'])}) | "
              f"{_value(row['median_quiet_s'])} ({_span(row['quiet_s'])}) | {row['within_180_wall_s']}, "
              f"{row['within_180_quiet_s']} | "
              f"{_value(row['median_best'], 2)} ({_span(row['best'], 2)}) | {row['budget_episodes']} | "
              f"{_span(row['load'], 1)} |", file=stream)


def _is_prefix(short: EvolutionResult, long: EvolutionResult) -> bool:
    """Whether ``short``'s generations are ``long``'s first ones (same seed, same bests)."""
    n = len(short.history)
    return (short.config.get("seed") == long.config.get("seed") and len(long.history) >= n
            and short.best_curve == long.best_curve[:n])


def paper_ga_reach(runs: dict | None = None) -> str:
    """How often the paper's own GA reaches its own Trot: its saved races and its saved long run, in one sentence.

    A saved run that is the start of one of the races (the same seed: the GA is deterministic)
    is that race, not another one, and is not counted twice.
    """
    races = (saved_runs() if runs is None else runs).get("paper-ga", [])
    long_run = load_result("paper_ga_trot_seed1")
    best = max(r["best_fitness"] for r in long_run.history if r["best_fitness"] is not None)
    long_text = (f"its saved run paper_ga_trot_seed1 ({len(long_run.history)} generations, {long_run.evaluations} "
                 f"evaluations from random genomes) {'passed it' if best > TROT_FITNESS else f'ended at {best:.2f}'}")
    if not races:
        return (f"The paper's GA reached its own Trot ({TROT_FITNESS:.3f}) in 0 of 1 runs: {long_text}; "
                "no race of it from scratch is saved under data/live yet.")
    budget = races[0].extras.get("budget_episodes")
    took = race_row("paper-ga", races)["run_wall_s"]
    took = "" if took is None else f"; they took {took[0]:.0f} to {took[1]:.0f} s on 2 workers"
    bests = ", ".join(f"{r.best_fitness:.2f}" for r in races)
    same = next((r for r in races if _is_prefix(long_run, r) or _is_prefix(r, long_run)), None)
    passed = sum(_passed(r) for r in races)
    if same is None:
        passed += int(best > TROT_FITNESS)
        return (f"The paper's GA reached its own Trot ({TROT_FITNESS:.3f}) in {passed} of {len(races) + 1} runs: "
                f"{len(races)} race{'s' * (len(races) != 1)} from scratch of at most {budget} evaluations each{took} (best "
                f"reached {bests}), and {long_text}.")
    return (f"The paper's GA reached its own Trot ({TROT_FITNESS:.3f}) in {passed} of {len(races)} race{'s' * (len(races) != 1)} from "
            f"scratch of at most {budget} evaluations each{took} (best reached {bests}); {long_text}, and is the "
            f"same run as the race of seed {same.config.get('seed')}, stopped "
            f"{'earlier' if len(long_run.history) <= len(same.history) else 'later'}.")
