"""Progress of a run: one line per generation on stdout, and callbacks for notebooks.

A line reads::

    gen  3 ( 4/20)  best    2.418  mean   0.3071  28 evals  13.1 evals/s  elapsed 0:00:09  ETA 0:00:36

(``gen`` is the history's 0-based generation, then how many of the run's are done.)

``ETA`` is the generations left times the mean wall time of the generations
run so far in this session. A callback is called after each generation as
``callback(record, ga)``: ``record`` is the history entry (plain dict) plus
``elapsed_s``, ``evals_per_s`` and ``eta_s``; ``ga`` is the ``GeneticAlgorithm``.
"""

from __future__ import annotations

import datetime
import sys
import time


def _fmt(value) -> str:
    return "   n/a" if value is None else f"{value:8.4g}"


def format_line(record: dict, generations: int) -> str:
    eta = datetime.timedelta(seconds=round(record["eta_s"])) if record.get("eta_s") is not None else "?"
    elapsed = datetime.timedelta(seconds=round(record.get("elapsed_s", 0)))
    nonfinite = f"  {record['nonfinite']} non-finite" if record.get("nonfinite") else ""
    width = len(str(generations))
    g = record["generation"]
    return (f"gen {g:>{width}} ({g + 1:>{width}}/{generations})  best {_fmt(record['best_fitness'])}  "
            f"mean {_fmt(record['mean_fitness'])}  {record['evaluations']} evals  "
            f"{record['evals_per_s']:.1f} evals/s  elapsed {elapsed}  ETA {eta}{nonfinite}")


class Progress:
    """Times generations and reports each: a line to ``stream`` (None: silent) and the callbacks."""

    def __init__(self, generations: int, stream=sys.stdout, callbacks=()):
        self.generations = generations
        self.stream = stream
        self.callbacks = [c for c in callbacks if c is not None]
        self._started = time.perf_counter()
        self._done = 0  # generations timed in this session
        self._generation_started = self._started

    @property
    def elapsed_s(self) -> float:
        """Wall time since this progress started (the run's session), s."""
        return time.perf_counter() - self._started

    def start_generation(self) -> None:
        self._generation_started = time.perf_counter()

    def end_generation(self, record: dict, ga) -> dict:
        now = time.perf_counter()
        self._done += 1
        seconds = now - self._generation_started
        left = self.generations - (record["generation"] + 1)
        report = dict(record, elapsed_s=now - self._started,
                      evals_per_s=record["evaluations"] / seconds if seconds > 0 else float("inf"),
                      eta_s=max(left, 0) * (now - self._started) / self._done)
        if self.stream is not None:
            print(format_line(report, self.generations), file=self.stream, flush=True)
        for callback in self.callbacks:
            callback(report, ga)
        return report
