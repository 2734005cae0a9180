"""Progress of a run: one line per generation (the same for every optimiser), and callbacks for notebooks.

A line reads::

    gen  3 ( 4/20)  best    2.418  mean   0.3071  114 evals  13.1 evals/s  elapsed 0:00:09  ETA 0:00:36

``gen`` is the history's 0-based generation, then how many of the run's
generations are done (when it has a number of generations); ``best`` is the best
fitness so far, ``mean`` the generation's mean; ``evals`` counts simulations since
the run started (``114/450 evals`` when it has a budget of evaluations);
``evals/s`` is this generation's speed. A run with a label (``ga seed 1``)
starts its lines with it.

``ETA`` is the soonest of the run's limits: the generations left times the mean
wall time of a generation so far in this session, the evaluations left at this
session's speed, the time left. A callback is called after each generation as
``callback(report, optimizer)``: ``report`` is the history row (plain dict) plus
``run_best_fitness`` (the best fitness of the run so far), ``evals_per_s`` and ``eta_s``.
"""

from __future__ import annotations

import datetime
import sys
import time


def _fmt(value) -> str:
    return "   n/a" if value is None else f"{value:8.4g}"


def _clock(seconds) -> str:
    return "?" if seconds is None else str(datetime.timedelta(seconds=round(seconds)))


def format_line(report: dict, generations: int | None = None, evaluations: int | None = None,
                label: str = "") -> str:
    """The one progress line of a generation's report (see the module's docstring)."""
    g = report["generation"]
    width = len(str(generations)) if generations else 1
    done = f" ({g + 1:>{width}}/{generations})" if generations else ""
    evals = f"{report['evaluations']}" + (f"/{evaluations}" if evaluations else "")
    nonfinite = f"  {report['nonfinite']} non-finite" if report.get("nonfinite") else ""
    best = report.get("run_best_fitness", report["best_fitness"])
    rate = report.get("evals_per_s")
    return (f"{label + '  ' if label else ''}gen {g:>{width}}{done}  best {_fmt(best)}  "
            f"mean {_fmt(report['mean_fitness'])}  {evals} evals  "
            f"{'?' if rate is None else f'{rate:.1f}'} evals/s  elapsed {_clock(report.get('elapsed_s'))}  "
            f"ETA {_clock(report.get('eta_s'))}{nonfinite}")


class Progress:
    """Times a run's generations and reports each: a line to ``stream`` (None: silent) and the callbacks.

    limits: the run's ``driver.Limits`` (for the count and the ETA).
    every: print a line only once ``every`` more evaluations are done (and at the
        last generation); None: every generation. Callbacks get every generation.
    elapsed_before / evaluations_before: what a resumed run had already spent.
    """

    def __init__(self, limits, stream=sys.stdout, callbacks=(), label: str = "", every: int | None = None,
                 elapsed_before: float = 0.0, evaluations_before: int = 0):
        self.limits = limits
        self.stream = stream
        self.callbacks = [c for c in callbacks if c is not None]
        self.label = label
        self.every = every
        self.elapsed_before = float(elapsed_before)
        self._evaluations_before = int(evaluations_before)
        self._next_line = evaluations_before + (every or 0)
        self._started = time.perf_counter()
        self._generations = 0  # generations timed in this session
        self._generation_started = self._started
        self._generation_evaluations = int(evaluations_before)

    @property
    def session_s(self) -> float:
        """Wall time since this progress started (the run's session), s."""
        return time.perf_counter() - self._started

    @property
    def elapsed_s(self) -> float:
        """Wall time spent on the run, over every session, s."""
        return self.elapsed_before + self.session_s

    def start_generation(self) -> None:
        self._generation_started = time.perf_counter()

    def eta_s(self, record: dict) -> float | None:
        """Seconds until the soonest limit at this session's pace (None if no limit can be timed)."""
        limits, session = self.limits, self.session_s
        estimates = []
        if limits.generations is not None and self._generations:
            estimates.append(max(limits.generations - record["generation"] - 1, 0) * session / self._generations)
        done = record["evaluations"] - self._evaluations_before
        if limits.evaluations is not None and done > 0:
            estimates.append(max(limits.evaluations - record["evaluations"], 0) * session / done)
        if limits.time_s is not None:
            estimates.append(max(limits.time_s - self.elapsed_s, 0.0))
        return min(estimates) if estimates else None

    def end_generation(self, record: dict, optimizer, run_best_fitness=None, last: bool = False) -> dict:
        """Report a told generation; returns the report (the row plus speed, ETA and best so far)."""
        seconds = time.perf_counter() - self._generation_started
        self._generations += 1
        new = record["evaluations"] - self._generation_evaluations
        self._generation_evaluations = record["evaluations"]
        report = dict(record, run_best_fitness=run_best_fitness, evals_per_s=new / seconds if seconds > 0 else None)
        report["eta_s"] = 0.0 if last else self.eta_s(record)
        if self.stream is not None and (self.every is None or last or record["evaluations"] >= self._next_line):
            print(format_line(report, self.limits.generations, self.limits.evaluations, self.label),
                  file=self.stream, flush=True)
            self._next_line = record["evaluations"] + (self.every or 0)
        for callback in self.callbacks:
            callback(report, optimizer)
        return report
