"""Evaluators: turn genomes (k, 26) into fitness (k,), serially or in parallel.

Every evaluator calls ``worlds.fitness_of(spec, genome)`` in some process, which
keeps one world per process alive across generations (for the 3D world: built
and settled once, ``saveState`` once, ``restoreState`` per genome). The worlds
are deterministic and restoring does not depend on what ran before, so every
evaluator gives the same fitness for the same genome, bit for bit.

- ``SerialEvaluator(spec)``: in this process.
- ``PoolEvaluator(spec, workers=2)``: a process pool kept for the whole run; each
  worker builds its world when it starts.
- ``ExecutorEvaluator(spec, executor)``: any ``concurrent.futures.Executor``
  (threads do not run pybullet in parallel; processes do).
- ``DaskEvaluator(spec, client)``: a ``distributed.Client`` -- an instructor's
  cluster or a ``LocalCluster``.

A worker that dies (killed, out of memory, a crash in C) raises
``WorkerDiedError``; any other failure inside a worker raises ``EvaluationError``.
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import BrokenExecutor, Executor, ProcessPoolExecutor

import numpy as np

from quadlib.errors import EvaluationError, WorkerDiedError
from quadlib.worlds.spec import WorldSpec, fitness_of, fitness_of_many, warm_up


def as_batch(genomes) -> np.ndarray:
    """Genomes as a (k, n_genes) float array; anything else is a ValueError naming the shape."""
    genomes = np.asarray(genomes, dtype=float)
    if genomes.ndim != 2:
        raise ValueError(f"evaluate() takes a (k, n_genes) array of genomes, got shape {genomes.shape}")
    return genomes


def run_chunks(executor: Executor, fn, first, genomes, chunksize: int = 1) -> list:
    """``fn(first, chunk)`` for chunks of ``chunksize`` genomes on ``executor``; results flattened, in order.

    A worker process that dies raises ``WorkerDiedError``; any other failure in a
    worker ``EvaluationError`` (the pending chunks are cancelled).
    """
    chunks = [genomes[i:i + chunksize] for i in range(0, len(genomes), chunksize)]
    futures = []
    try:
        futures = [executor.submit(fn, first, chunk) for chunk in chunks]
        results = [f.result() for f in futures]
    except BrokenExecutor as exc:
        raise WorkerDiedError(f"a worker process died while evaluating ({exc}); "
                              "it was killed or crashed (out of memory? a crash in the simulator?)") from None
    except Exception as exc:
        for f in futures:
            f.cancel()
        raise EvaluationError(f"a worker failed: {type(exc).__name__}: {exc}") from exc
    return [r for chunk in results for r in chunk]


class Evaluator:
    """Base: ``evaluate(genomes) -> fitness``, ``close()``, usable as a context manager."""

    spec: WorldSpec

    def evaluate(self, genomes) -> np.ndarray:
        raise NotImplementedError

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.spec.world}, {self.spec.fitness}, {self.spec.steps} steps)"


class SerialEvaluator(Evaluator):
    """One world in this process, genomes one after another."""

    def __init__(self, spec: WorldSpec):
        self.spec = spec

    def evaluate(self, genomes) -> np.ndarray:
        return np.array([fitness_of(self.spec, g) for g in as_batch(genomes)], dtype=float)


class ExecutorEvaluator(Evaluator):
    """Genomes as tasks of any ``concurrent.futures.Executor``, ``chunksize`` genomes per task."""

    def __init__(self, spec: WorldSpec, executor: Executor, chunksize: int = 1, shutdown: bool = False):
        if int(chunksize) < 1:
            raise ValueError(f"chunksize must be >= 1, got {chunksize!r}")
        self.spec, self.executor, self.chunksize = spec, executor, int(chunksize)
        self._shutdown = shutdown  # close() shuts the executor down (when we made it)

    def evaluate(self, genomes) -> np.ndarray:
        results = run_chunks(self.executor, fitness_of_many, self.spec, as_batch(genomes), self.chunksize)
        return np.array(results, dtype=float)

    def close(self) -> None:
        if self._shutdown:
            self.executor.shutdown(wait=True, cancel_futures=True)


class PoolEvaluator(ExecutorEvaluator):
    """A pool of ``workers`` processes kept alive for the whole run, one world each.

    ``start_method`` "spawn" (default: safe beside threads and an open pybullet
    client), "forkserver" or "fork". With "spawn", a script (not a notebook) must
    start the run under ``if __name__ == "__main__":``, as for any process pool.
    """

    def __init__(self, spec: WorldSpec, workers: int = 2, start_method: str = "spawn", chunksize: int = 1):
        if int(workers) < 1:
            raise ValueError(f"workers must be >= 1, got {workers!r}")
        self.workers = int(workers)
        executor = ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context(start_method),
                                       initializer=warm_up, initargs=(spec,))
        super().__init__(spec, executor, chunksize=chunksize, shutdown=True)

    def __repr__(self) -> str:
        return f"PoolEvaluator({self.spec.world}, {self.workers} workers)"


class DaskEvaluator(Evaluator):
    """Genomes as tasks on a Dask cluster through a ``distributed.Client``.

    Each Dask worker process keeps its own world between tasks (the same
    process-global cache). The client is the caller's: ``close()`` leaves it open.
    """

    def __init__(self, spec: WorldSpec, client, chunksize: int = 1):
        if int(chunksize) < 1:
            raise ValueError(f"chunksize must be >= 1, got {chunksize!r}")
        self.spec, self.client, self.chunksize = spec, client, int(chunksize)

    def evaluate(self, genomes) -> np.ndarray:
        from distributed import KilledWorker

        genomes = as_batch(genomes)
        chunks = [genomes[i:i + self.chunksize] for i in range(0, len(genomes), self.chunksize)]
        futures = self.client.map(fitness_of_many, [self.spec] * len(chunks), chunks, pure=False)
        try:
            results = self.client.gather(futures)
        except KilledWorker as exc:
            raise WorkerDiedError(f"a Dask worker died while evaluating ({exc}); "
                                  "it was killed or crashed (out of memory? a crash in the simulator?)") from None
        except Exception as exc:
            raise EvaluationError(f"a Dask task failed: {type(exc).__name__}: {exc}") from exc
        finally:
            self.client.cancel(futures)
        return np.array([f for chunk in results for f in chunk], dtype=float)

    def __repr__(self) -> str:
        address = getattr(getattr(self.client, "scheduler", None), "address", "?")
        return f"DaskEvaluator({self.spec.world}, {address})"


def make_evaluator(spec: WorldSpec, workers: int = 1, client=None) -> Evaluator:
    """Serial for 1 worker, a process pool for more, Dask when given a client."""
    if client is not None:
        return DaskEvaluator(spec, client)
    if int(workers) <= 1:
        return SerialEvaluator(spec)
    return PoolEvaluator(spec, workers=workers)
