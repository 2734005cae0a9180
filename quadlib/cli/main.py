"""``python -m quadlib``: reproduce the paper's gaits, simulate one gait, evolve new ones.

The sub-command names and their JSON outputs are a contract (instructors' scripts use them):

- ``reproduce --out DIR [--no-gif]``: the four paper gaits, a table, DIR/paper_gaits.json, DIR/<gait>.gif
- ``simulate NAME_OR_JSON_FILE [--steps N] [--json] [--world 3d|2d]``
- ``evolve ...``: see ``quadlib.cli.evolve``

Bad input (unknown name, missing file, broken JSON, wrong length, NaN) exits with
status 2 and one line on stderr; no traceback.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from quadlib.gait import PAPER_GAITS, GaitError, load_gait, resolve_gait
from quadlib.rollout import format_table

EXIT_BAD_INPUT = 2


class CliError(Exception):
    """Bad input: printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, not argparse's usage block
        raise CliError(message)


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a number >= 1, got {value}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python -m quadlib", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    rep = sub.add_parser("reproduce", help="replay the paper's four gaits: table, JSON and GIFs")
    rep.add_argument("--out", required=True, type=Path, help="folder for paper_gaits.json and the GIFs")
    rep.add_argument("--no-gif", action="store_true", help="skip the GIFs (faster)")
    rep.add_argument("--steps", type=_positive_int, default=None, help="simulation steps (default 2500)")

    sim = sub.add_parser("simulate", help="run one gait: a paper gait's name or a JSON file")
    sim.add_argument("gait", metavar="NAME_OR_JSON_FILE")
    sim.add_argument("--steps", type=_positive_int, default=None, help="simulation steps (default 2500)")
    sim.add_argument("--json", action="store_true", help="print the result as JSON")
    sim.add_argument("--world", choices=("3d", "2d"), default="3d")
    sim.add_argument("--gif", type=Path, default=None, help="also write a GIF of the run here")

    try:
        from quadlib.cli import evolve as cli_evolve
    except ImportError:
        cli_evolve = None
    if cli_evolve is not None:
        cli_evolve.add_parser(sub)
    return parser


def _run_gait(gait, world: str, steps, gif: bool):
    frame_every = 25 if gif else None
    if world == "2d":
        from quadlib.worlds.world2d import simulate2d
        kwargs = {"steps": steps} if steps else {}
        return simulate2d(gait, **kwargs)
    from quadlib.worlds.world3d import EPISODE_STEPS, simulate
    return simulate(gait, steps=steps or EPISODE_STEPS, frame_every=frame_every)


def cmd_simulate(args) -> int:
    gait = resolve_gait(args.gait)
    rollout = _run_gait(gait, args.world, args.steps, gif=args.gif is not None)
    if args.gif is not None:
        _write_gif(rollout, args.gif)
    if args.json:
        print(json.dumps(rollout.summary()))
    else:
        print(format_table({gait.name or args.gait: rollout}))
    return 0


def cmd_reproduce(args) -> int:
    out: Path = args.out
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CliError(f"cannot create output folder {out}: {exc.strerror}") from None
    started = time.perf_counter()
    rollouts = {}
    for name in PAPER_GAITS:
        rollouts[name] = _run_gait(load_gait(name), "3d", args.steps, gif=not args.no_gif)
        if not args.no_gif:
            _write_gif(rollouts[name], out / f"{name}.gif")
    results = {name: r.summary() for name, r in rollouts.items()}
    (out / "paper_gaits.json").write_text(json.dumps(results, indent=2) + "\n")
    print(format_table(rollouts))
    print(f"\nwrote {out / 'paper_gaits.json'}"
          + ("" if args.no_gif else f" and {len(rollouts)} GIFs") + f" in {time.perf_counter() - started:.1f} s")
    return 0


def _write_gif(rollout, path: Path):
    from quadlib.viz.render import frame_fps, save_gif
    if rollout.frames:
        save_gif(rollout.frames, path, fps=frame_fps(rollout, 25))
    elif rollout.world == "2d":
        from quadlib.viz.draw2d import save_gif as save_gif2d
        save_gif2d(rollout, path)


COMMANDS = {"simulate": cmd_simulate, "reproduce": cmd_reproduce}


def main(argv=None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        handler = COMMANDS.get(args.command) or getattr(args, "handler", None)
        return handler(args)
    except (CliError, GaitError) as exc:
        print(f"quadlib: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("quadlib: interrupted", file=sys.stderr)
        return 130
