"""``python -m quadlib.course.experiments.beyond <experiment>``: the experiments behind notebook 07, saved as JSON.

::

    python -m quadlib.course.experiments.beyond coevolve --out data/results/beyond_coevolve.json --seeds 1 2 3 --budget 450 --workers 2
    python -m quadlib.course.experiments.beyond compare  --out data/results/beyond_compare.json  --seeds 1 2 3 --budget 450 --workers 2
    python -m quadlib.course.experiments.beyond robust   --out data/results/beyond_robust.json   --seeds 1 --budget 450 --workers 2
    python -m quadlib.course.experiments.beyond fidelity --out data/results/beyond_fidelity.json --seeds 0

The file records the exact command (``"command"``). Defaults are the saved runs' settings
(``quadlib.course.experiments.beyond.experiments.DEFAULTS``).
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time

from quadlib.course.experiments.beyond.experiments import DEFAULTS, run_experiment
from quadlib.course.experiments.beyond.results import EXPERIMENTS, save_result


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m quadlib.course.experiments.beyond", description=__doc__.split("\n\n")[0])
    parser.add_argument("experiment", choices=EXPERIMENTS)
    parser.add_argument("--out", required=True, help="the result file, JSON")
    parser.add_argument("--seeds", type=int, nargs="+", default=None,
                        help="seeds (default 1 2 3; robust: 1; fidelity: 0, the genome sample's seed)")
    parser.add_argument("--budget", type=int, default=None, help="evaluations per run (default 450)")
    parser.add_argument("--steps", type=int, default=None, help="simulation steps per evaluation (default 2500)")
    parser.add_argument("--workers", type=int, default=None, help="processes evaluating in parallel (default 2)")
    parser.add_argument("--k", type=int, default=None, help="robust: perturbed worlds per evaluation (default 4)")
    parser.add_argument("--held-out", type=int, default=None, help="robust: held-out worlds (default 30)")
    parser.add_argument("--n-random", type=int, default=None, help="fidelity: random genomes (default 40)")
    return parser


def _overrides(args, parser) -> dict:
    given = {k: v for k, v in vars(args).items() if v is not None and k not in ("experiment", "out", "seeds")}
    unknown = sorted(set(given) - set(DEFAULTS[args.experiment]))
    if unknown:
        parser.error(f"{args.experiment} has no option(s) {', '.join('--' + u.replace('_', '-') for u in unknown)}")
    if args.seeds is not None:
        if "seed" in DEFAULTS[args.experiment]:
            if len(args.seeds) != 1:
                parser.error(f"{args.experiment} takes one seed, got {len(args.seeds)}")
            given["seed"] = args.seeds[0]
        else:
            given["seeds"] = tuple(args.seeds)
    return given


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = _parser()
    args = parser.parse_args(argv)
    overrides = _overrides(args, parser)
    command = shlex.join(["python", "-m", "quadlib.course.experiments.beyond", *argv])
    started = time.perf_counter()
    result = run_experiment(args.experiment, **overrides)
    save_result(args.out, args.experiment, command, result, time.perf_counter() - started)
    print(f"wrote {args.out} in {time.perf_counter() - started:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
