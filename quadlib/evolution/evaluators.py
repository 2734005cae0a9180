"""Evaluators: the one way quadlib runs work serially, on a process pool or on Dask.

An evaluator runs a *task* on genomes: ``evaluate(genomes (k, n)) -> fitness (k,)``.
The task is either

- a ``WorldSpec``: each genome is a gait run in the spec's world, scored by the
  spec's fitness (what the GA evolves in), or
- any picklable callable ``task(genome) -> fitness`` or ``-> (fitness, worlds_built)``
  (co-evolution's body+gait genomes, robust gaits' perturbed worlds, a sweep's
  final x).

``map(fn, items)`` runs any picklable function on any picklable items the same
way (the sensitivity sweep's records), in order. After each ``evaluate``,
``evaluations`` counts the genomes evaluated and ``worlds_built`` the worlds built
for them (summed over processes).

Worlds come from this thread's cache (``quadlib.worlds.cache``); every run starts
from an empty world, so every evaluator gives the same results for the same
inputs, bit for bit, serial or parallel.

- ``SerialEvaluator(task)``: in this process.
- ``PoolEvaluator(task, workers=2)``: a process pool kept for the whole run (spawned
  processes). Each worker builds its world when it starts, ignores Ctrl-C (the
  parent shuts the pool down) and watches its parent: when the parent dies
  (SIGKILL, SIGTERM, a crash) the worker exits within about a second.
- ``ExecutorEvaluator(task, executor)``: any ``concurrent.futures.Executor``
  (threads do not run pybullet in parallel; processes do).
- ``DaskEvaluator(task, client)``: a ``distributed.Client`` -- an instructor's
  cluster or a ``LocalCluster``.

A worker that dies (killed, out of memory, a crash in C) raises
``WorkerDiedError``; any other failure inside a worker raises ``EvaluationError``.
"""

from __future__ import annotations

import multiprocessing
import os
import re
import signal
import sys
import threading
import time
from concurrent.futures import BrokenExecutor, Executor, ProcessPoolExecutor
from pathlib import Path

import numpy as np

from quadlib.errors import ConfigError, EvaluationError, WorkerDiedError
from quadlib.worlds.spec import WorldSpec, evaluate_genome, warm_up

PARENT_POLL = 0.25  # s between a pool worker's checks that its parent is alive
_DIED = "it was killed or crashed (out of memory? a crash in the simulator?)"
_GUARD = re.compile(r"""__name__\s*==\s*['"]__main__['"]|['"]__main__['"]\s*==\s*__name__""")


def why_workers_died() -> str:
    """The likely cause of a dead pool, for its error message.

    A script that starts a pool at its top level, without ``if __name__ == "__main__":``,
    is re-run from the top by every spawned worker, which then dies trying to start a pool
    of its own: that is named when the main script's text has no such guard.
    """
    script = getattr(sys.modules.get("__main__"), "__file__", None)
    try:
        text = Path(script).read_text() if script and Path(script).suffix == ".py" else None
    except (OSError, UnicodeDecodeError):
        text = None
    if text is not None and not _GUARD.search(text):
        return (f"the script {script} starts the pool without `if __name__ == \"__main__\":` -- every worker "
                "re-runs the script from the top and dies starting a pool of its own; put the script's work "
                "under that guard")
    return _DIED


def as_batch(genomes) -> np.ndarray:
    """Genomes as a (k, n_genes) float array; anything else is a ValueError naming the shape."""
    genomes = np.asarray(genomes, dtype=float)
    if genomes.ndim != 2:
        raise ValueError(f"evaluate() takes a (k, n_genes) array of genomes, got shape {genomes.shape}")
    return genomes


def _as_result(value) -> tuple[float, int]:
    if isinstance(value, tuple):
        fitness, built = value
        return float(fitness), int(built)
    return float(value), 0


def run_task(task, genomes) -> list[tuple[float, int]]:
    """What a worker runs for one chunk: ``(fitness, worlds built)`` of each genome under ``task``."""
    if isinstance(task, WorldSpec):
        return [_as_result(evaluate_genome(task, g)) for g in genomes]
    return [_as_result(task(g)) for g in genomes]


def call_each(fn, items) -> list:
    """``[fn(item) for item in items]``: what a worker runs for one chunk of ``map``."""
    return [fn(item) for item in items]


def _chunks(items, size: int) -> list:
    return [items[i:i + size] for i in range(0, len(items), size)]


def _check_chunksize(chunksize) -> int:
    if isinstance(chunksize, bool) or int(chunksize) != chunksize or chunksize < 1:
        raise ConfigError(f"chunksize must be a whole number >= 1, got {chunksize!r}")
    return int(chunksize)


def run_chunks(executor: Executor, fn, first, chunks) -> list:
    """``fn(first, chunk)`` for each chunk on ``executor``: one result per chunk, in order.

    A worker process that dies raises ``WorkerDiedError``; any other failure in a
    worker ``EvaluationError`` (the pending chunks are cancelled).
    """
    futures = []
    try:
        futures = [executor.submit(fn, first, chunk) for chunk in chunks]
        return [f.result() for f in futures]
    except BrokenExecutor as exc:
        raise WorkerDiedError(f"a worker process died while evaluating ({exc}); {why_workers_died()}") from None
    except Exception as exc:
        for f in futures:
            f.cancel()
        raise EvaluationError(f"a worker failed: {type(exc).__name__}: {exc}") from exc


class Evaluator:
    """Base: ``evaluate(genomes) -> fitness``, ``map(fn, items) -> list``, ``close()``; a context manager.

    ``task``: a ``WorldSpec`` or a picklable ``task(genome)`` (see the module
    docstring); None for an evaluator that only ``map``s. ``spec`` is the same object.
    Subclasses implement ``_run(fn, first, chunks)``: ``fn(first, chunk)`` per chunk, in order.
    """

    def __init__(self, task=None, chunksize: int = 1):
        self.task, self.chunksize = task, _check_chunksize(chunksize)
        self.evaluations = self.worlds_built = 0

    @property
    def spec(self):
        return self.task

    def _run(self, fn, first, chunks) -> list:
        raise NotImplementedError

    def evaluate(self, genomes) -> np.ndarray:
        if self.task is None:
            raise ConfigError(f"{type(self).__name__} was made without a task or WorldSpec: it can only map()")
        chunks = _chunks(as_batch(genomes), self.chunksize)
        results = [r for chunk in self._run(run_task, self.task, chunks) for r in chunk]
        self.evaluations += len(results)
        self.worlds_built += sum(built for _, built in results)
        return np.array([fitness for fitness, _ in results], dtype=float)

    def map(self, fn, items, chunksize: int | None = None) -> list:
        """``[fn(item) for item in items]``, run where this evaluator runs its work, in order."""
        size = self.chunksize if chunksize is None else _check_chunksize(chunksize)
        return [r for chunk in self._run(call_each, fn, _chunks(list(items), size)) for r in chunk]

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _describe(self) -> str:
        task = self.task
        if isinstance(task, WorldSpec):
            return f"{task.world}, {task.fitness}, {task.steps} steps"
        return "no task" if task is None else type(task).__name__

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self._describe()})"


class SerialEvaluator(Evaluator):
    """One world per task in this process, genomes one after another (errors propagate as they are)."""

    def _run(self, fn, first, chunks) -> list:
        return [fn(first, chunk) for chunk in chunks]


class ExecutorEvaluator(Evaluator):
    """Chunks of ``chunksize`` genomes (or items) as tasks of any ``concurrent.futures.Executor``."""

    def __init__(self, task, executor: Executor, chunksize: int = 1, shutdown: bool = False):
        super().__init__(task, chunksize)
        self.executor = executor
        self._shutdown = shutdown  # close() shuts the executor down (when we made it)

    def _run(self, fn, first, chunks) -> list:
        return run_chunks(self.executor, fn, first, chunks)

    def close(self) -> None:
        if self._shutdown:
            self.executor.shutdown(wait=True, cancel_futures=True)


# -- pool workers: watch the parent, leave Ctrl-C to it ------------------------------------------
def _parent_alive(parent: int, ppid: int) -> bool:
    if os.getppid() != ppid:  # reparented: the process that started this one has died
        return False
    try:
        os.kill(parent, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass
    return True


def _watch_parent(parent: int, ppid: int, poll: float) -> None:
    while _parent_alive(parent, ppid):
        time.sleep(poll)
    os._exit(1)  # the parent died: nobody will collect this worker's results


def start_worker(task, parent: int, poll: float = PARENT_POLL) -> int:
    """A pool worker's initializer: watch ``parent``, ignore Ctrl-C, build the task's world. Returns the pid.

    When ``parent`` (the evaluator's process) dies or this process is reparented
    (SIGKILL, SIGTERM, a crash) a daemon thread ends this process within ``poll``
    seconds. Ctrl-C
    reaches the whole process group; the parent handles it and shuts the pool down.
    """
    watch = threading.Thread(target=_watch_parent, args=(parent, os.getppid(), poll), daemon=True,
                             name="quadlib-parent-watch")
    watch.start()
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if isinstance(task, WorldSpec):
        warm_up(task)
    return os.getpid()


class PoolEvaluator(ExecutorEvaluator):
    """A pool of ``workers`` processes kept alive for the whole run, one world each.

    ``start_method`` "spawn" (default: safe beside threads and an open pybullet
    client) or "forkserver". With "spawn", a script (not a notebook) must start the
    run under ``if __name__ == "__main__":``, as for any process pool. Workers exit
    by themselves when this process dies (see ``start_worker``).
    """

    def __init__(self, task=None, workers: int = 2, start_method: str = "spawn", chunksize: int = 1):
        if isinstance(workers, bool) or int(workers) != workers or workers < 1:
            raise ConfigError(f"workers must be a whole number >= 1, got {workers!r}")
        self.workers = int(workers)
        executor = ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context(start_method),
                                       initializer=start_worker, initargs=(task, os.getpid()))
        super().__init__(task, executor, chunksize=chunksize, shutdown=True)

    def worker_pids(self) -> list[int]:
        """The pids of the worker processes started so far."""
        return sorted(getattr(self.executor, "_processes", None) or {})

    def __repr__(self) -> str:
        return f"PoolEvaluator({self._describe()}, {self.workers} workers)"


# -- Dask ----------------------------------------------------------------------------------------
def software_versions() -> dict:
    """The quadlib and pybullet versions of this process (what a Dask worker must share with its client)."""
    from importlib.metadata import PackageNotFoundError, version

    import quadlib

    try:
        pybullet = version("pybullet")
    except PackageNotFoundError:
        pybullet = None
    return {"quadlib": quadlib.__version__, "pybullet": pybullet}


def check_worker_versions(client) -> None:
    """Raise ``ConfigError`` naming the versions when a Dask worker's quadlib or pybullet differs from ours."""
    ours = software_versions()
    for address, theirs in sorted(client.run(software_versions).items()):
        for name, mine in ours.items():
            if theirs.get(name) != mine:
                raise ConfigError(f"Dask worker {address} has {name} {theirs.get(name)}, this client has {name} "
                                  f"{mine}: install the same versions on the workers (gaits are chaotic: "
                                  "another simulator gives other fitness)")


class DaskEvaluator(Evaluator):
    """Chunks of genomes (or items) as tasks on a Dask cluster through a ``distributed.Client``.

    Before the first batch it checks that every worker has this client's quadlib
    and pybullet versions (``ConfigError`` naming both otherwise). Each Dask worker
    thread keeps its own worlds between tasks. The client is the caller's:
    ``close()`` leaves it open.

    Start workers with one thread each (pybullet holds the GIL while it steps, so
    threads do not run worlds in parallel; processes do)::

        dask scheduler                                   # prints its ADDRESS, tcp://host:8786
        dask worker ADDRESS --nworkers N --nthreads 1    # on each machine, N = its cores
    """

    def __init__(self, task, client, chunksize: int = 1):
        super().__init__(task, chunksize)
        self.client = client
        self._checked = False

    def _run(self, fn, first, chunks) -> list:
        from distributed import KilledWorker

        if not self._checked:
            check_worker_versions(self.client)
            self._checked = True
        futures = self.client.map(fn, [first] * len(chunks), chunks, pure=False)
        try:
            return self.client.gather(futures)
        except KilledWorker as exc:
            raise WorkerDiedError(f"a Dask worker died while evaluating ({exc}); {_DIED}") from None
        except Exception as exc:
            raise EvaluationError(f"a Dask task failed: {type(exc).__name__}: {exc}") from exc
        finally:
            self.client.cancel(futures)

    def __repr__(self) -> str:
        address = getattr(getattr(self.client, "scheduler", None), "address", "?")
        return f"DaskEvaluator({self._describe()}, {address})"


def make_evaluator(task=None, workers: int = 1, client=None) -> Evaluator:
    """Serial for 1 worker, a process pool for more, Dask when given a client."""
    if client is not None:
        return DaskEvaluator(task, client)
    if int(workers) <= 1:
        return SerialEvaluator(task)
    return PoolEvaluator(task, workers=workers)
