"""``python -m quadlib evolve``: evolve a gait from the command line (the paper's GA by default).

::

    python -m quadlib evolve --world 3d --frequency 0.12 --fitness abs_x_minus_abs_y \\
        --population 30 --generations 20 --seed 1 --workers 2 --out run.json \\
        [--checkpoint run.ckpt.json] [--resume] [--steps 2500] [--scheduler tcp://host:8786]
        [--mutation point|gaussian] [--mutation-rate P]
        [--method paper-ga|gaussian-ga|cmaes|random|live|live-v2|live-v1] [--space full|mirror|template]
        [--time-limit SECONDS] [--target FITNESS]

``--method`` picks the optimiser (``quadlib.evolution.methods.EVOLVE_METHODS``; ``paper-ga``,
the default, is the paper's GA exactly as without it); each has its own population, which
``--population`` changes; ``--space`` what it searches (``quadlib.evolution.spaces.SPACES``;
default the method's own; the saved best is always the 26 genes). ``--time-limit`` and ``--target`` stop the run when reached (with
neither, and no ``--generations``, the run is 20 generations). Every history row records
``elapsed_s`` and ``evaluations`` (cumulative); ``config`` records the method and its settings.

``--out`` gets ``{"history": [...], "best_genome": [26 numbers], "best_fitness", "config", "command"}``;
replay the best with ``python -m quadlib simulate run.json``. The option names are a contract.
Bad arguments exit with status 2 and one line on stderr; a failed run (a worker died) with 1.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from quadlib.cli.args import CliError, count, finite, frequency, out_file, positive, probability, seed, steps, workers
from quadlib.evolution.methods import EVOLVE_METHODS
from quadlib.evolution.operators import MUTATIONS
from quadlib.evolution.spaces import SPACES
from quadlib.fitness import FITNESSES
from quadlib.gait import GaitError

EXIT_BAD_INPUT = 2
EXIT_RUN_FAILED = 1


DEFAULT_RATES = {"point": 0.01, "gaussian": 0.1}  # the paper's per-child rate; ours per gene


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``evolve`` on the CLI's sub-parsers."""
    ev = subparsers.add_parser("evolve", help="evolve a gait with the paper's genetic algorithm",
                               description=__doc__.split("\n\n")[0])
    ev.add_argument("--world", choices=("3d", "2d"), default="3d", help="the world to evolve in (default 3d)")
    ev.add_argument("--frequency", type=frequency, default=0.12,
                    help="the fixed frequency, rad/step (default 0.12, the paper's Trot)")
    ev.add_argument("--fitness", choices=tuple(FITNESSES), default="abs_x_minus_abs_y",
                    help="fitness of the final position (default abs_x_minus_abs_y, the paper's code)")
    ev.add_argument("--method", choices=tuple(EVOLVE_METHODS), default="paper-ga", metavar="NAME",
                    help="the optimiser: " + "; ".join(f"{name}: {text}" for name, (text, _) in EVOLVE_METHODS.items())
                    .replace("%", "%%") + " (default paper-ga)")
    ev.add_argument("--space", choices=tuple(SPACES), default=None, metavar="NAME",
                    help="the genome encoding searched: " + "; ".join(
                        f"{name}: {space.dim} numbers" for name, space in SPACES.items())
                    + " (default: the method's own; the best is saved as 26 genes)")
    ev.add_argument("--population", type=count, default=None,
                    help="individuals per generation (default: the method's; 30 for paper-ga)")
    ev.add_argument("--generations", type=count, default=None,
                    help="generations in all (default 20 when neither --time-limit nor --target is given)")
    ev.add_argument("--time-limit", type=positive, default=None, metavar="SECONDS",
                    help="stop after this much wall time, s (checked between generations)")
    ev.add_argument("--target", type=finite, default=None, metavar="FITNESS",
                    help="stop once the best fitness reaches this (e.g. 9.0576, the Trot's)")
    ev.add_argument("--seed", type=seed, default=1, help="random seed (default 1)")
    ev.add_argument("--workers", type=workers, default=None,
                    help="processes evaluating in parallel (default 1: serial)")
    ev.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="evaluate on a Dask cluster instead (e.g. tcp://10.0.0.5:8786)")
    ev.add_argument("--mutation", choices=tuple(MUTATIONS), default="point",
                    help="mutation operator (default point: the paper's; gaussian: small steps, not the paper's)")
    ev.add_argument("--mutation-rate", type=probability, default=None,
                    help="per child for point (default 0.01, the paper's), per gene for gaussian (default 0.1)")
    ev.add_argument("--steps", type=steps, default=2500, help="simulation steps per evaluation (default 2500)")
    ev.add_argument("--out", required=True, type=Path, metavar="FILE", help="the result, JSON")
    ev.add_argument("--checkpoint", type=Path, default=None, metavar="FILE",
                    help="the run's state after every generation, JSON")
    ev.add_argument("--resume", action="store_true", help="continue the run saved in --checkpoint")
    ev.add_argument("--quiet", action="store_true", help="no progress lines")
    ev.set_defaults(handler=run)
    return ev


def command_line(args) -> str:
    """The canonical command that reproduces ``args`` (saved in the result)."""
    words = ["python", "-m", "quadlib", "evolve", "--world", args.world, "--frequency", repr(args.frequency),
             "--fitness", args.fitness]
    if args.method != "paper-ga":
        words += ["--method", args.method]
    if args.space is not None:
        words += ["--space", args.space]
    if population(args) is not None:
        words += ["--population", str(population(args))]
    if generations(args) is not None:
        words += ["--generations", str(generations(args))]
    for option, value in (("--time-limit", args.time_limit), ("--target", args.target)):
        if value is not None:
            words += [option, repr(value)]
    words += ["--seed", str(args.seed), "--steps", str(args.steps)]
    if args.mutation != "point" or args.mutation_rate is not None:
        words += ["--mutation", args.mutation, "--mutation-rate", repr(mutation_rate(args))]
    if args.workers is not None:
        words += ["--workers", str(args.workers)]
    if args.scheduler:
        words += ["--scheduler", args.scheduler]
    words += ["--out", str(args.out)]
    if args.checkpoint is not None:
        words += ["--checkpoint", str(args.checkpoint)]
    return shlex.join(words)


def population(args) -> int | None:
    """The population given, or the paper's 30 for paper-ga (as before ``--method``); None: the method's own."""
    return args.population if args.population is not None or args.method != "paper-ga" else 30


def generations(args) -> int | None:
    """The generations given, or 20 when no other limit is (as before ``--time-limit`` and ``--target``)."""
    if args.generations is None and args.time_limit is None and args.target is None:
        return 20
    return args.generations


def mutation_rate(args) -> float:
    return DEFAULT_RATES[args.mutation] if args.mutation_rate is None else args.mutation_rate


def _error(message: str, status: int = EXIT_BAD_INPUT) -> int:
    print(f"quadlib: error: {message}", file=sys.stderr)
    return status


def _check_writable(path: Path, what: str) -> str | None:
    """None if ``path`` can be written (its folder is made and tried now, before the run), else why not."""
    try:
        out_file(path, what)
    except CliError as exc:
        return str(exc)
    return None


def run(args) -> int:
    """Run ``evolve`` from parsed arguments; returns the exit status."""
    from quadlib.evolution import (CheckpointError, ConfigError, EvaluationError, GAConfig, WorldError, WorldSpec,
                            evolve)

    if args.resume and args.checkpoint is None:
        return _error("--resume needs --checkpoint FILE (the run to continue)")
    if args.scheduler and args.workers is not None:
        return _error("give --workers (local processes) or --scheduler (a Dask cluster), not both")
    checkpoint = None if args.resume else args.checkpoint  # a resumed one is checked as it is read
    for path, what in ((args.out, "--out"), (checkpoint, "--checkpoint")):
        problem = path is not None and _check_writable(path, what)
        if problem:
            return _error(problem)
    try:
        spec = WorldSpec(world=args.world, steps=args.steps, fitness=args.fitness)
        spec.world_class()  # a world that is not there fails now, not in a worker
        if args.method == "paper-ga":
            config, options = GAConfig.paper(frequency=args.frequency, population=population(args),
                                             mutation=args.mutation, mutation_rate=mutation_rate(args)), None
        elif args.mutation != "point" or args.mutation_rate is not None:
            return _error(f"--mutation and --mutation-rate are settings of --method paper-ga, not {args.method}")
        else:
            config = GAConfig.paper(frequency=args.frequency)  # the bounds; the method has its own settings
            options = None if args.population is None else {"population": args.population}
    except (WorldError, ConfigError, GaitError) as exc:
        return _error(str(exc))
    client = None
    if args.scheduler:
        try:
            from distributed import Client
        except ImportError:
            return _error("--scheduler needs Dask: pip install distributed")
        try:
            client = Client(args.scheduler, timeout=20)
        except (OSError, TimeoutError, ValueError) as exc:
            return _error(f"cannot reach the Dask scheduler at {args.scheduler}: {exc}")
    try:
        result = evolve(spec, config, generations=generations(args), seed=args.seed, workers=args.workers or 1,
                        client=client, checkpoint=args.checkpoint, resume=args.resume,
                        stream=None if args.quiet else sys.stdout, method=args.method, time_limit=args.time_limit,
                        target=args.target, method_options=options, space=args.space)
    except (CheckpointError, ConfigError) as exc:
        return _error(str(exc))
    except (EvaluationError, OSError) as exc:
        return _error(str(exc), EXIT_RUN_FAILED)
    except KeyboardInterrupt:  # Ctrl-C: the checkpoint on disk is the last completed generation, never half of one
        from quadlib.evolution.run import saved_generations
        saved = saved_generations(args.checkpoint)
        if args.checkpoint is None:
            print("quadlib: interrupted; nothing was saved (give --checkpoint FILE to be able to resume)",
                  file=sys.stderr)
        elif not saved:
            print(f"quadlib: interrupted before the first checkpoint; start again with: {command_line(args)}",
                  file=sys.stderr)
        else:
            print(f"quadlib: interrupted; {args.checkpoint} holds {saved} of {generations(args)} generations; "
                  f"resume with: {command_line(args)} --resume", file=sys.stderr)
        return 130  # 128 + SIGINT, as a shell reports an interrupted command
    finally:
        if client is not None:
            client.close()
    result.extras["command"] = command_line(args)
    try:
        result.save(args.out)
    except OSError as exc:
        return _error(f"cannot write --out {args.out}: {exc.strerror}", EXIT_RUN_FAILED)
    if not args.quiet:
        best = "n/a" if result.best_fitness is None else f"{result.best_fitness:.4f}"
        print(f"best {args.fitness} = {best} after {len(result.history)} generations; wrote {args.out} "
              f"(replay: python -m quadlib simulate {shlex.quote(str(args.out))})")
    return 0
