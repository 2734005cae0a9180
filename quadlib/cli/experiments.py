"""The course's experiments as ``quadlib`` sub-commands; each writes a JSON result that records its command.

::

    quadlib sweep2d --gait trot --forces 0.25 5 40 --frequencies 0.02 0.4 40 --workers 2 \\
        --out data/results/nb02_sweep_trot.json
    quadlib ga-baseline --world 2d --generations 100 --seeds 1 2 3 4 5 --workers 2 \\
        --out data/results/nb03_ga_vs_random_2d.json
    quadlib sensitivity --n 30 --out data/results/paper_sensitivity.json
    quadlib beyond coevolve --out data/results/beyond_coevolve.json --seeds 1 2 3 --budget 450 --workers 2
    quadlib beyond compare  --out data/results/beyond_compare.json  --seeds 1 2 3 --budget 450 --workers 2
    quadlib beyond robust   --out data/results/beyond_robust.json   --seeds 1 --budget 450 --workers 2
    quadlib beyond fidelity --out data/results/beyond_fidelity.json --seeds 0

Every number is checked before any work starts (seeds >= 0, counts >= 1, ``--workers`` and
``--steps`` within ``quadlib.cli.args``' bounds), and so is the ``--out`` file's folder.
The result's ``"command"`` is the command line as typed after ``quadlib``, quoted for a shell.
"""

from __future__ import annotations

import json
import math
import shlex
import sys
import time
from pathlib import Path

from quadlib.cli.args import MAX_GRID, CliError, Parser, count, frequency, out_file, real, seed, steps, workers
from quadlib.fitness import DEFAULT_FITNESS, FITNESSES
from quadlib.gait import PAPER_GAITS, is_gait_name, resolve_gait

BEYOND = {
    "coevolve": "body genes beside the gait genes, against gait-only evolution",
    "compare": "the paper's GA against CMA-ES and random search",
    "robust": "fitness over perturbed worlds, tested on held-out worlds",
    "fidelity": "solver iterations and time step: run time against rank agreement",
}
ONE_SEED = ("robust", "fidelity")  # the others take several


def add_parsers(sub) -> None:
    """Register ``sweep2d``, ``ga-baseline``, ``sensitivity`` and ``beyond`` on the CLI's sub-parsers."""
    _add_sweep2d(sub)
    _add_ga_baseline(sub)
    _add_sensitivity(sub)
    beyond = sub.add_parser("beyond", help="notebook 07's experiments: coevolve, compare, robust, fidelity")
    experiments = beyond.add_subparsers(dest="experiment", metavar="EXPERIMENT", parser_class=Parser)
    experiments.required = True
    for name in BEYOND:
        _add_beyond(experiments, name)


def command_line(args) -> str:
    """What a result records: ``quadlib`` and the arguments as given, quoted for a shell."""
    return shlex.join(["quadlib", *args.argv])


def _out(parser, what: str) -> None:
    parser.add_argument("--out", required=True, type=Path, metavar="FILE", help=f"the {what}, JSON")


# -- sweep2d ---------------------------------------------------------------------------------------
def _add_sweep2d(sub) -> None:
    from quadlib.worlds.world2d import EPISODE_STEPS
    sw = sub.add_parser("sweep2d", help="a gait's distance over a force x frequency grid in 2D (notebook 02)")
    sw.add_argument("--gait", default="trot", help="a paper gait's name or a gait JSON file (default trot)")
    sw.add_argument("--forces", nargs=3, default=["0.25", "5", "20"], metavar=("LOW", "HIGH", "N"),
                    help="numpy.linspace grid of forces, N*m >= 0 (default 0.25 5 20)")
    sw.add_argument("--frequencies", nargs=3, default=["0.02", "0.4", "20"], metavar=("LOW", "HIGH", "N"),
                    help="numpy.linspace grid of frequencies, rad/step >= 0 (default 0.02 0.4 20)")
    sw.add_argument("--steps", type=steps, default=EPISODE_STEPS, help=f"steps per run (default {EPISODE_STEPS})")
    sw.add_argument("--workers", type=workers, default=1, help="processes (default 1)")
    _out(sw, "sweep")
    sw.set_defaults(handler=run_sweep2d)


def linspace_grid(words, option: str, unit: str):
    """``numpy.linspace(LOW, HIGH, N)`` from three words: LOW, HIGH finite and >= 0, N in 1..MAX_GRID."""
    import numpy as np
    low, high, n = words
    try:
        low_value, high_value, n_value = float(low), float(high), int(n)
    except ValueError:
        n_value = low_value = math.nan
        high_value = 0.0
    if not (all(math.isfinite(v) and v >= 0 for v in (low_value, high_value)) and 1 <= n_value <= MAX_GRID):
        raise CliError(f"argument {option}: expected LOW HIGH N, LOW and HIGH finite numbers >= 0 {unit} and "
                       f"N a whole number in 1..{MAX_GRID}, got {' '.join(words)}")
    return np.linspace(low_value, high_value, n_value)


def run_sweep2d(args) -> int:
    from quadlib.course.experiments.sweep2d import sweep_force_frequency
    gait = resolve_gait(args.gait)
    forces = linspace_grid(args.forces, "--forces", "N*m")
    frequencies = linspace_grid(args.frequencies, "--frequencies", "rad/step")
    out_file(args.out)
    result = sweep_force_frequency(gait, forces, frequencies, steps=args.steps, workers=args.workers,
                                   progress=sys.stdout)
    result.command = command_line(args)
    result.save(args.out)
    best = result.best()
    print(f"wrote {args.out} in {result.seconds:.1f} s; farthest: {best['distance']:.2f} m at "
          f"force {best['force']:.3g} N*m, frequency {best['frequency']:.3g} rad/step")
    return 0


# -- ga-baseline -----------------------------------------------------------------------------------
def _add_ga_baseline(sub) -> None:
    from quadlib.bounds import PAPER_FREQUENCY
    from quadlib.worlds.spec import DEFAULT_STEPS
    ga = sub.add_parser("ga-baseline", help="the paper's GA against random search at equal evaluations (notebook 03)")
    ga.add_argument("--world", choices=("2d", "3d"), default="2d", help="default 2d")
    ga.add_argument("--fitness", choices=tuple(FITNESSES), default=DEFAULT_FITNESS, help=f"default {DEFAULT_FITNESS}")
    ga.add_argument("--frequency", type=frequency, default=PAPER_FREQUENCY,
                    help=f"fixed, rad/step (default {PAPER_FREQUENCY})")
    ga.add_argument("--generations", type=count, default=100, help="GA generations per seed (default 100)")
    ga.add_argument("--seeds", type=seed, nargs="+", default=[1, 2, 3, 4, 5], help="default 1 2 3 4 5")
    ga.add_argument("--steps", type=steps, default=DEFAULT_STEPS, help=f"steps per evaluation (default {DEFAULT_STEPS})")
    ga.add_argument("--workers", type=workers, default=1, help="processes (default 1)")
    _out(ga, "comparison")
    ga.set_defaults(handler=run_ga_baseline)


def run_ga_baseline(args) -> int:
    from quadlib.course.experiments.ga_baseline import compare_with_random
    from quadlib.evolution import GAConfig, WorldSpec
    spec = WorldSpec(args.world, steps=args.steps, fitness=args.fitness)
    config = GAConfig.paper(args.frequency)
    out_file(args.out)
    result = compare_with_random(spec, config, args.generations, args.seeds, args.workers)
    result["command"] = command_line(args)
    args.out.write_text(json.dumps(result) + "\n")
    print(f"wrote {args.out} in {result['elapsed_s']:.0f} s")
    return 0


# -- sensitivity -----------------------------------------------------------------------------------
def _gait_name(text: str) -> str:
    import argparse
    if not is_gait_name(text):
        raise argparse.ArgumentTypeError(f"expected a paper gait's name ({', '.join(PAPER_GAITS)}), got {text!r}")
    return text


_scale = real(lambda v: 0 <= v < 1, "a relative scale in [0, 1)")


def _add_sensitivity(sub) -> None:
    from quadlib.course.experiments.sensitivity import KINDS, SWEEP_SCALES
    se = sub.add_parser("sensitivity", help="the paper's gaits on slightly perturbed bodies and ground")
    se.add_argument("--n", type=count, default=30, help="perturbed runs per gait, kind and scale (default 30)")
    se.add_argument("--scales", type=_scale, nargs="+", default=list(SWEEP_SCALES),
                    help=f"relative scales in [0, 1) (default {' '.join(map(str, SWEEP_SCALES))})")
    se.add_argument("--kinds", nargs="+", choices=KINDS, default=list(KINDS), help="default all")
    se.add_argument("--gaits", type=_gait_name, nargs="+", default=list(PAPER_GAITS), help="default the four")
    se.add_argument("--seed", type=seed, default=0, help="default 0")
    se.add_argument("--workers", type=workers, default=1, help="processes (default 1)")
    _out(se, "sweep")
    se.set_defaults(handler=run_sensitivity)


def run_sensitivity(args) -> int:
    from quadlib.course.experiments.sensitivity import format_sweep, summarise, sweep
    out_file(args.out)
    results = sweep(args.gaits, args.n, args.kinds, args.scales, args.seed, args.workers,
                    progress=lambda m: print(m, flush=True))
    results = {"command": command_line(args), **results}
    args.out.write_text(json.dumps(results, indent=1) + "\n")
    print(format_sweep(summarise(results)))
    print(f"wrote {args.out} in {results['seconds']} s")
    return 0


# -- beyond ----------------------------------------------------------------------------------------
BEYOND_OPTIONS = {  # option -> (setting, type, help); each experiment takes those of its DEFAULTS
    "--budget": ("budget", count, "evaluations per run"),
    "--steps": ("steps", steps, "simulation steps per evaluation"),
    "--workers": ("workers", workers, "processes evaluating in parallel"),
    "--k": ("k", count, "perturbed worlds per evaluation"),
    "--held-out": ("held_out", count, "held-out worlds"),
    "--n-random": ("n_random", count, "random genomes"),
}


def _add_beyond(experiments, name: str) -> None:
    from quadlib.course.experiments.beyond.experiments import DEFAULTS
    defaults = DEFAULTS[name]
    ex = experiments.add_parser(name, help=BEYOND[name], description=f"{BEYOND[name]}; the defaults are the "
                                f"settings of the shipped result data/results/beyond_{name}.json")
    _out(ex, "result")
    if name in ONE_SEED:
        ex.add_argument("--seeds", type=seed, nargs="+", default=None, metavar="SEED",
                        help=f"one seed (default {defaults['seed']})")
    else:
        ex.add_argument("--seeds", type=seed, nargs="+", default=None,
                        help=f"seeds (default {' '.join(map(str, defaults['seeds']))})")
    for option, (setting, kind, text) in BEYOND_OPTIONS.items():
        if setting in defaults:
            ex.add_argument(option, type=kind, default=None, dest=setting, help=f"{text} (default {defaults[setting]})")
    ex.set_defaults(handler=run_beyond)


def beyond_overrides(args) -> dict:
    """The settings given on the command line, as ``run_experiment`` keywords."""
    from quadlib.course.experiments.beyond.experiments import DEFAULTS
    given = {k: getattr(args, k) for k in DEFAULTS[args.experiment]
             if k not in ("seed", "seeds") and getattr(args, k) is not None}
    if args.seeds is not None:
        if args.experiment in ONE_SEED:
            if len(args.seeds) != 1:
                raise CliError(f"argument --seeds: {args.experiment} takes one seed, got {len(args.seeds)}")
            given["seed"] = args.seeds[0]
        else:
            given["seeds"] = tuple(args.seeds)
    return given


def run_beyond(args) -> int:
    from quadlib.course.experiments.beyond.experiments import run_experiment
    from quadlib.course.experiments.beyond.results import save_result
    overrides = beyond_overrides(args)
    out_file(args.out)
    started = time.perf_counter()
    result = run_experiment(args.experiment, **overrides)
    save_result(args.out, args.experiment, command_line(args), result, time.perf_counter() - started)
    print(f"wrote {args.out} in {time.perf_counter() - started:.0f} s")
    return 0
