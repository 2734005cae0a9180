"""``evolve``: an optimiser (the paper's GA by default), an evaluator, checkpoints and progress, through the one driver loop.

::

    from quadlib.evolution import GAConfig, WorldSpec, evolve
    result = evolve(WorldSpec("3d", fitness="abs_x_minus_abs_y"), GAConfig.paper(0.12),
                    generations=20, seed=1, workers=2, checkpoint="run.ckpt.json")
    result.best_genome, result.history

The history depends only on the settings and the seed, not on the evaluator:
serial, a process pool and Dask give the same numbers (``history.without_timing``
leaves out the wall times). A checkpoint is written after every generation;
``resume=True`` continues it to the same result an uninterrupted run reaches,
and refuses a checkpoint made with other settings, or one that is damaged,
without touching it.

Stopping: Ctrl-C (``KeyboardInterrupt``) comes out as ``RunInterrupted`` (still a
``KeyboardInterrupt``) naming the checkpoint and the generations it holds: the last
completed one, never half a generation. Run from the main thread, the first Ctrl-C waits for
the end of the generation under way (and its checkpoint), so that the signal never lands inside
the engine's step or the checkpoint's write (a KeyboardInterrupt raised in pymunk's callbacks
could abort the process); a second Ctrl-C stops at once. A worker that dies comes out as
``WorkerDiedError`` naming the generation and the checkpoint left intact.
"""

from __future__ import annotations

import contextlib
import json
import math
import numbers
import signal
import sys
import threading
from dataclasses import dataclass, field
from pathlib import Path

from quadlib.errors import CheckpointError, ConfigError, QuadlibError
from quadlib.evolution.checkpoint import check_settings, load_checkpoint, save_checkpoint
from quadlib.evolution.config import GAConfig
from quadlib.evolution.driver import Limits, drive
from quadlib.evolution.evaluators import Evaluator, make_evaluator
from quadlib.evolution.ga import GeneticAlgorithm
from quadlib.evolution.history import elapsed_before, evaluations_done, upgrade_history
from quadlib.evolution.methods import MethodPlan, first_reached, plan_method, record_costs
from quadlib.io import read_json, saved_file, write_json_atomic
from quadlib.worlds.spec import WorldSpec


class RunInterrupted(KeyboardInterrupt):
    """Ctrl-C during ``evolve``: ``generation`` was under way; ``checkpoint`` (or None) holds ``saved`` generations.

    ``saved`` is read back from the file on disk (None when there is none).
    """

    def __init__(self, generation: int, checkpoint, saved: int | None):
        self.generation, self.checkpoint, self.saved = generation, checkpoint, saved
        where = ("no checkpoint" if checkpoint is None else
                 f"no checkpoint was written yet ({checkpoint})" if not saved else
                 f"the checkpoint {checkpoint} holds {saved} generations")
        super().__init__(f"interrupted in generation {generation}; {where}")


def saved_generations(checkpoint) -> int | None:
    """Generations in the checkpoint on disk (None if there is none, or it cannot be read)."""
    if checkpoint is None or not Path(checkpoint).exists():
        return None
    try:
        return int(load_checkpoint(checkpoint)["state"]["generation"])
    except QuadlibError:
        return None


def run_settings(spec: WorldSpec, config: GAConfig, seed) -> dict:
    """What fixes a run's result (a resume must match it): GA config, world spec, seed."""
    return {"ga": config.to_dict(), "world": spec.to_dict(), "seed": seed}


@dataclass
class EvolutionResult:
    """A finished (or stopped) run: history, best genome, settings. ``save`` writes the CLI's JSON."""

    history: list
    best_genome: list
    best_fitness: float | None
    config: dict
    evaluations: int = 0  # simulated in the whole run, over every session (elites are not re-simulated)
    elapsed_s: float = 0.0  # wall time of the whole run, over every session, s (as in the history's rows)
    wall_s: list = field(default_factory=list)  # s since this session started, at the end of each of its generations
    extras: dict = field(default_factory=dict)  # e.g. "command", "evaluator"

    _FIELDS = ("history", "best_genome", "best_fitness", "config", "evaluations", "elapsed_s", "wall_s")

    def to_dict(self) -> dict:
        return {**{k: getattr(self, k) for k in self._FIELDS}, **self.extras}

    def save(self, path) -> None:
        write_json_atomic(path, self.to_dict())

    @classmethod
    def load(cls, path) -> "EvolutionResult":
        """A saved result (a ``ResultError`` naming the file if it cannot be read); older histories are upgraded."""
        data = read_json(path, "evolution result")
        known = {k: data.pop(k) for k in cls._FIELDS if k in data}
        known["history"] = upgrade_history(known.get("history", []), known.get("wall_s"))
        return cls(**known, extras=data)

    @property
    def best_curve(self) -> list:
        """Best fitness per generation (None where no fitness was finite)."""
        return [r["best_fitness"] for r in self.history]


@contextlib.contextmanager
def _ctrl_c_at_generation_end(stream):
    """Defer Ctrl-C to the end of the generation: yields ``pending()``, True once Ctrl-C was pressed.

    Only where Python's own SIGINT handler is in place and this is the main thread (elsewhere a
    handler cannot be set, or is someone else's): there a second Ctrl-C raises at once.
    """
    if (threading.current_thread() is not threading.main_thread()
            or signal.getsignal(signal.SIGINT) is not signal.default_int_handler):
        yield lambda: False
        return
    pressed = []

    def handler(signum, frame):
        if pressed:
            raise KeyboardInterrupt
        pressed.append(signum)
        if stream is not None:
            print("Ctrl-C: stopping at the end of this generation (Ctrl-C again to stop now)", file=stream, flush=True)
    signal.signal(signal.SIGINT, handler)
    try:
        yield lambda: bool(pressed)
    finally:
        signal.signal(signal.SIGINT, signal.default_int_handler)


def _start(spec, config, seed, checkpoint, resume) -> GeneticAlgorithm:
    if not resume:
        return GeneticAlgorithm(config, seed=seed)
    if checkpoint is None:
        raise ValueError("resume=True needs the checkpoint file to resume from")
    data = load_checkpoint(checkpoint)
    current = json.loads(json.dumps(run_settings(spec, config, seed)))  # as JSON has it: tuples become lists
    check_settings(checkpoint, data["settings"], current)
    try:
        return GeneticAlgorithm.from_state(config, data["state"])
    except (KeyError, TypeError, ValueError) as exc:
        raise CheckpointError(f"checkpoint {checkpoint} is damaged: its state cannot be restored ({exc})") from None


def _kept(checkpoint, ga: GeneticAlgorithm) -> str:
    """What a failed run leaves behind, for its error message."""
    if checkpoint is None:
        return ""
    if ga.generation == 0 or not Path(checkpoint).exists():
        return "; no checkpoint was written yet"
    return (f"; the last checkpoint ({checkpoint}, {ga.generation} generations) is intact: "
            "resume it (resume=True, or --resume)")


def evolve(spec: WorldSpec | None = None, config: GAConfig | None = None, generations: int | None = None, seed=0,
           evaluator: Evaluator | None = None, workers: int = 1, client=None, checkpoint=None,
           resume: bool = False, callback=None, stream=sys.stdout, *, method: str | None = None,
           time_limit: float | None = None, target: float | None = None, evaluations: int | None = None,
           episodes: float | None = None, method_options: dict | None = None,
           report_every: int | None = None, space: str | None = None) -> EvolutionResult:
    """Run an optimiser until the first of its limits; by default the paper's GA for 20 generations.

    spec: the world and fitness (default: the evaluator's, else ``WorldSpec()``: 3D, |x| - |y|, 2500 steps).
    config: the GA (default ``GAConfig()``: the paper's); with a ``method`` other
        than the GAs, only its bounds are used (the frequency).
    method: a key of ``methods.EVOLVE_METHODS`` -- "paper-ga" (the default),
        "gaussian-ga", "cmaes", "live" (their settings: ``methods.EVOLVE_METHODS``);
        ``method_options`` change its settings (e.g. ``{"population": 20}``).
    space: what the optimiser searches (a key of ``spaces.SPACES``; None: the method's own,
        "full" for all but the ones that say otherwise); the result's genomes are 26 genes whatever it is.
    generations / evaluations / episodes / time_limit (s) / target (a fitness): the
        limits, whichever comes first (``driver.Limits``); with none of them, 20 generations.
    seed: an int (or None for fresh entropy: not reproducible; cmaes needs >= 1).
    evaluator: any ``Evaluator`` (left open); else one is made from ``workers`` /
        ``client`` (1: serial, more: a process pool, a Dask client: Dask) and closed.
    checkpoint: a JSON file written after every generation; ``resume`` continues it
        (the two GAs only).
    callback: ``callback(report, optimizer)`` after every generation (see ``progress``).
    Ctrl-C raises ``RunInterrupted``; a dead worker ``WorkerDiedError`` (both name the checkpoint).
    stream: where the progress lines go (None: silent); ``report_every``: a line about
        every that many evaluations instead of every generation.

    The result's ``best_genome`` / ``best_fitness`` are the best the run ever evaluated (with any
    method and any number of elites). Its ``config`` holds ``method``, ``space`` and
    ``method_settings``; with a ``target``,
    ``extras["reached"]`` says when the best first reached it (``methods.first_reached``).
    """
    planned = plan_run(spec, config, generations, seed, evaluator, checkpoint, resume, method=method,
                       time_limit=time_limit, target=target, evaluations=evaluations, episodes=episodes,
                       method_options=method_options, space=space)
    own = evaluator is None
    if own:
        evaluator = make_evaluator(planned.spec, workers=workers, client=client)
    try:
        done = run_plan(planned, evaluator, stream=stream, callback=callback, report_every=report_every)
    finally:
        if own:
            evaluator.close()
    return assemble(planned, done)


@dataclass(frozen=True)
class RunPlan:
    """What ``evolve`` will do, checked: the world, the method's plan, the limits, the seed, the checkpoint."""

    spec: WorldSpec
    method: MethodPlan
    limits: Limits
    seed: int | None
    generations: int | None
    checkpoint: object = None
    resume: bool = False

    @property
    def settings(self) -> dict:
        return run_settings(self.spec, self.method.config, self.seed)


def plan_run(spec, config, generations, seed, evaluator=None, checkpoint=None, resume=False, *, method=None,
             time_limit=None, target=None, evaluations=None, episodes=None, method_options=None,
             space=None) -> RunPlan:
    """``evolve``'s arguments checked and turned into a ``RunPlan`` (no simulation yet)."""
    if spec is None:
        spec = getattr(evaluator, "spec", None) or WorldSpec()
    elif evaluator is not None and getattr(evaluator, "spec", spec) != spec:
        raise ValueError(f"the evaluator evaluates {evaluator.spec}, not the run's {spec}: give one spec")
    if generations is not None and (int(generations) != generations or generations < 1):
        raise ValueError(f"generations must be a whole number >= 1, got {generations!r}")
    if all(v is None for v in (generations, evaluations, episodes, time_limit, target)):
        generations = 20
    generations = None if generations is None else int(generations)
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, numbers.Integral)):
        raise ValueError(f"seed must be a whole number (or None), got {seed!r}: it is saved in the checkpoint")
    plan = plan_method(method, config, method_options, space)
    limits = Limits(generations=generations, evaluations=evaluations, episodes=episodes, time_s=time_limit,
                    target_fitness=target)
    if checkpoint is not None and not plan.checkpoints:
        raise ConfigError(f"method {plan.name!r} with these settings keeps no checkpoints (only a GA over the "
                          "full space, without screening or restarts, does): leave out checkpoint")
    return RunPlan(spec, plan, limits, None if seed is None else int(seed), generations, checkpoint, resume)


@dataclass
class RunDone:
    """What running a plan left: the optimiser, the driven ``Run``, the evaluator it saw, where this session began."""

    optimizer: object
    run: object
    engine: object
    first: int  # the optimiser's generation when this session started
    before: float  # wall time of the earlier sessions, s


def run_plan(planned: RunPlan, evaluator: Evaluator, stream=sys.stdout, callback=None,
             report_every: int | None = None) -> RunDone:
    """Drive the plan's optimiser on ``evaluator`` (wrapped as the method says), with checkpoints and Ctrl-C."""
    plan, checkpoint, generations = planned.method, planned.checkpoint, planned.generations
    optimizer = _start(planned.spec, plan.config, planned.seed, checkpoint, planned.resume) if plan.checkpoints \
        else plan.optimizer(planned.seed)
    first, before = optimizer.generation, elapsed_before(optimizer.history)
    settings = planned.settings
    save = None if checkpoint is None else (lambda opt: save_checkpoint(checkpoint, settings, opt.state_dict()))
    engine = plan.wrap(evaluator, planned.spec)
    after = save if engine is evaluator else (lambda opt: record_costs(opt.history, engine))
    try:
        with _ctrl_c_at_generation_end(stream) as ctrl_c:
            def after_tell(opt):
                if after is not None:
                    after(opt)
                if ctrl_c() and (generations is None or opt.generation < generations):  # in the last one: done
                    raise KeyboardInterrupt
            run = drive(optimizer, engine, planned.limits, stream=stream, callback=callback, after_tell=after_tell,
                        report_every=report_every, failure_note=lambda opt: _kept(checkpoint, opt))
    except KeyboardInterrupt:
        raise RunInterrupted(optimizer.generation, checkpoint, saved_generations(checkpoint)) from None
    return RunDone(optimizer, run, engine, first, before)


def assemble(planned: RunPlan, done: RunDone) -> EvolutionResult:
    """The ``EvolutionResult`` of a finished (or stopped) run; its best is the best ever evaluated."""
    optimizer, run, plan = done.optimizer, done.run, planned.method
    genome, best = optimizer.best  # the best ever evaluated (not the last population's: elites=0 loses it)
    extras = {"evaluator": repr(done.engine), "stopped_by": run.stopped_by}
    target = planned.limits.target_fitness
    if target is not None:
        extras["reached"] = first_reached(run, optimizer.history, target, getattr(done.engine, "costs", None))
    return EvolutionResult(
        history=optimizer.history, best_genome=None if genome is None else [float(g) for g in genome],
        best_fitness=best if math.isfinite(best) else None,
        config={**planned.settings, "generations": planned.generations, "frequency": plan.config.frequency,
                "method": plan.name, "space": plan.settings["space"], "method_settings": plan.settings},
        evaluations=evaluations_done(optimizer.history), elapsed_s=done.before + run.elapsed_s,
        wall_s=[round(r["elapsed_s"] - done.before, 3) for r in optimizer.history[done.first:]], extras=extras)


def load_result(name_or_path) -> EvolutionResult:
    """A saved run: a JSON file, or the name of one shipped in ``data/evolved/`` (e.g. "paper_ga_trot_seed1");
    found by ``quadlib.io.saved_file``'s rule."""
    return EvolutionResult.load(saved_file(name_or_path, "evolved", "evolution result"))
