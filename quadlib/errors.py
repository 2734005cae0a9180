"""quadlib's errors: one family, so that a caller (the CLI) can catch what is the user's to fix.

Every message names what is wrong: the gene, field, bound, file or setting.

- ``QuadlibError``: the base.
  - ``GaitError``: a gait or gene that cannot be built (gene index, value, bound).
  - ``ConfigError``: a setting of a run, world, body, experiment or picture that cannot work.
    - ``PhysicsError``: an engine setting (time step, solver iterations, friction, force, steps).
    - ``WorldError``: a world spec that cannot be built.
  - ``ResultError``: a file that is not what it was given as (not JSON, another kind of result, truncated).
    - ``CheckpointError``: a checkpoint that cannot be read or does not match the run asking for it.
  - ``EvaluationError``: evaluating genomes failed (a worker raised).
    - ``WorkerDiedError``: a worker process died (killed, out of memory, a crash in C).

The input errors (gait, config, result) are also ``ValueError``s, as Python code expects.
"""

from __future__ import annotations


class QuadlibError(Exception):
    """Base of every error quadlib raises on purpose."""


class GaitError(QuadlibError, ValueError):
    """A gait that cannot be built: the message names the gene, field or bound at fault."""


class ConfigError(QuadlibError, ValueError):
    """A setting that cannot work; the message names the field."""


class PhysicsError(ConfigError):
    """An engine or episode setting that cannot work (time step, solver iterations, friction, force, steps)."""


class WorldError(ConfigError):
    """A world spec that cannot be built; the message names the field."""


class ResultError(QuadlibError, ValueError):
    """A saved file that cannot be read as what it was given as; the message names the file and why."""


class MissingResultError(ResultError, FileNotFoundError):
    """A saved result that is not there: the message names the path, or the shipped names to choose from."""


class CheckpointError(ResultError):
    """A checkpoint that cannot be read or does not match the run asking for it."""


class EvaluationError(QuadlibError, RuntimeError):
    """Evaluating a generation failed; the message says why."""


class WorkerDiedError(EvaluationError):
    """A worker process died while evaluating."""


__all__ = ["CheckpointError", "ConfigError", "EvaluationError", "GaitError", "PhysicsError", "QuadlibError",
           "ResultError", "WorkerDiedError", "WorldError"]
