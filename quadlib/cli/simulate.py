"""``quadlib simulate`` and ``quadlib reproduce``: run gaits and print the table.

``simulate NAME_OR_JSON_FILE`` takes a paper gait's name, a gait file (26 numbers or a gait
object) or an evolution result (``quadlib evolve --out``). A result replays *as evolved*: in
the world, for the steps and scored with the fitness its ``config.world`` records, and the
text output ends with that fitness beside the one the evolution reported. ``--world`` may not
contradict the result; ``--steps`` may (a longer look), and the last line says so.
"""

from __future__ import annotations

import json
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

from quadlib.bounds import GeneBounds
from quadlib.cli.args import CliError, out_folder, steps as steps_type
from quadlib.errors import GaitError, ResultError
from quadlib.gait import (PAPER_GAITS, Gait, check_simulatable, gait_from_data, is_gait_name, load_gait,
                          resolve_gait)
from quadlib.io import read_json, write_json_atomic
from quadlib.rollout import format_table
from quadlib.worlds.spec import DEFAULT_STEPS, WorldSpec
from quadlib.worlds.reference import compare_with_original, the_verdict

REPLAYABLE_WORLDS = ("3d", "2d")
GIF_FRAME_EVERY = 25  # steps between GIF frames (9.6 frames per simulated second)


def add_parsers(sub) -> None:
    """Register ``reproduce`` and ``simulate`` on the CLI's sub-parsers."""
    rep = sub.add_parser("reproduce", help="replay the paper's four gaits: table, JSON and GIFs")
    rep.add_argument("--out", required=True, type=Path, help="folder for paper_gaits.json and the GIFs")
    rep.add_argument("--no-gif", action="store_true", help="skip the GIFs (faster)")
    rep.add_argument("--steps", type=steps_type, default=None, help=f"simulation steps (default {DEFAULT_STEPS})")
    rep.add_argument("--strict", action="store_true",
                     help="exit 1 unless all four final positions equal the original's floats (CI on the reference "
                          "build); without it a different build prints which gaits differ and exits 0")
    rep.set_defaults(handler=cmd_reproduce)

    sim = sub.add_parser("simulate", help="run one gait: a paper gait's name, a gait file or an evolution result",
                         description=__doc__.split("\n\n")[1])
    sim.add_argument("gait", metavar="NAME_OR_JSON_FILE")
    sim.add_argument("--steps", type=steps_type, default=None,
                     help=f"simulation steps (default {DEFAULT_STEPS}; a result's own)")
    sim.add_argument("--json", action="store_true", help="print the result as JSON")
    sim.add_argument("--world", choices=REPLAYABLE_WORLDS, default=None, help="default 3d; a result's own")
    sim.add_argument("--gif", type=Path, default=None, help="also write a GIF of the run here")
    sim.set_defaults(handler=cmd_simulate)


@dataclass
class Replay:
    """What ``simulate`` runs: a gait, in a world, and what the evolution reported (results only)."""

    gait: Gait
    label: str
    spec: WorldSpec | None = None  # None: a plain gait, run where the user says
    reported: float | None = None  # the evolution's best_fitness


def load_replay(argument: str) -> Replay:
    """A paper gait by name, a gait file, or an evolution result with the world it was evolved in."""
    if is_gait_name(argument) or (Path(argument).suffix.lower() != ".json" and not _is_file(argument)):
        gait = resolve_gait(argument)  # a name, or its clear "unknown gait" error
        return Replay(gait, gait.name or argument)
    path = Path(argument)
    data = read_json(path, "gait or evolution result file")
    label = path.stem
    try:
        if _is_evolution_result(data):
            return Replay(gait_from_data(data), label, _recorded_spec(data["config"]["world"]),
                          _reported(data.get("best_fitness")))
        return Replay(check_simulatable(gait_from_data(data)), label)
    except (GaitError, ResultError) as exc:
        raise type(exc)(f"{path}: {exc}") from None


def _is_file(argument: str) -> bool:
    try:
        return Path(argument).is_file()
    except (OSError, ValueError):
        return False


def _is_evolution_result(data) -> bool:
    if not isinstance(data, Mapping) or "best_genome" not in data:
        return False
    config = data.get("config")
    return isinstance(config, Mapping) and isinstance(config.get("world"), Mapping)


def _recorded_spec(world: Mapping) -> WorldSpec:
    """The run's ``WorldSpec``, checked by building its world once (a junk body or option fails here)."""
    try:
        spec = WorldSpec.from_dict(dict(world))
        if spec.world in REPLAYABLE_WORLDS:
            getattr(spec.build(), "close", lambda: None)()
    except (TypeError, ValueError, OverflowError) as exc:  # unknown fields, or a WorldError naming the field
        raise ResultError(f"config.world is not a world this quadlib can build: {exc}") from None
    if spec.world not in REPLAYABLE_WORLDS:
        raise ResultError(f"the run was evolved in the world {spec.world!r}; simulate replays "
                          f"{' and '.join(REPLAYABLE_WORLDS)} runs")
    return spec


def _reported(value) -> float | None:
    """The evolution's ``best_fitness`` as a float; None if it recorded none (or junk)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    try:
        return float(value)
    except OverflowError:
        return None


def replay_spec(replay: Replay, world: str | None, steps: int | None) -> WorldSpec:
    """The spec to run: the result's own (``--world`` must agree), or the options' for a gait."""
    if replay.spec is None:
        return WorldSpec(world=world or "3d", steps=steps or DEFAULT_STEPS)
    if world is not None and world != replay.spec.world:
        raise CliError(f"--world {world}: {replay.label} was evolved in the {replay.spec.world} world; "
                       f"drop --world to replay it there")
    if steps is None:
        return replay.spec
    return WorldSpec(**{**replay.spec.to_dict(), "steps": steps})


def run_gait(gait: Gait, spec: WorldSpec, gif: bool = False):
    """One recorded run of ``gait`` in a fresh world built from ``spec`` (frames for a GIF in 3D)."""
    world = spec.build()
    try:
        if spec.world == "3d":
            return world.rollout(gait, steps=spec.steps, frame_every=GIF_FRAME_EVERY if gif else None)
        return world.rollout(gait, steps=spec.steps)
    finally:
        getattr(world, "close", lambda: None)()


MAX_FREQUENCY = math.pi  # rad/step: two steps per cycle, the fastest sinusoid a step can show


def bounds_warning(gait: Gait) -> str | None:
    """One line naming the genes outside the paper's GA bounds (frequency: (0, pi] rad/step), or None."""
    bad = [f"{v.name} = {v.value:.6g}" for v in GeneBounds.paper(frequency=gait.frequency).violations(gait)]
    if not 0 < gait.frequency <= MAX_FREQUENCY:
        bad.insert(0, f"frequency = {gait.frequency:.6g}")
    if not bad:
        return None
    return ("quadlib: warning: the gait lies outside the paper's bounds (force 0-5 N*m, max angle and offset "
            f"0-25 deg, phase 0-360 deg, frequency up to pi rad/step); simulated anyway: {', '.join(bad)}")


def cmd_simulate(args) -> int:
    replay = load_replay(args.gait)
    spec = replay_spec(replay, args.world, args.steps)
    warning = bounds_warning(replay.gait)
    if warning:
        print(warning, file=sys.stderr)
    if args.gif is not None:
        _check_gif_path(args.gif)
    rollout = run_gait(replay.gait, spec, gif=args.gif is not None)
    if args.gif is not None:
        write_gif(rollout, args.gif)
    if args.json:
        print(json.dumps(rollout.summary()))
        return 0
    print(format_table({replay.label: rollout}))
    if replay.spec is not None:
        print(replay_line(replay, spec, spec.score(rollout.final_position)))
    return 0


def replay_line(replay: Replay, spec: WorldSpec, value: float) -> str:
    """The last line of a result's replay: its fitness now, and what the evolution reported."""
    reported = "no finite fitness" if replay.reported is None else f"{replay.reported:.4f} m"
    line = (f"replayed as evolved: {spec.world} world, {spec.steps} steps; {spec.fitness} = {value:.4f} m "
            f"(the evolution reported {reported})")
    if spec.steps != replay.spec.steps:
        line += f"; it was evolved with {replay.spec.steps} steps, so the two need not agree"
    return line


def _check_gif_path(path: Path) -> None:
    if path.is_dir():
        raise CliError(f"--gif {path} is a folder, not a file")
    out_folder(path.parent if str(path.parent) else Path("."), "--gif")


def cmd_reproduce(args) -> int:
    """The four gaits: table, JSON, GIFs, then the verdict against the original's floats.

    Exit status 0 whatever the verdict (a build whose floats differ still walks; the verdict says
    which gaits differ, by how much and why); with ``--strict``, 1 unless all four are bit for bit.
    """
    steps = args.steps or DEFAULT_STEPS
    if args.strict and steps != DEFAULT_STEPS:
        raise CliError(f"--strict compares with the original's runs of {DEFAULT_STEPS} steps; drop --steps {steps}")
    out = out_folder(args.out)
    started = time.perf_counter()
    spec = WorldSpec(world="3d", steps=steps)
    rollouts = {}
    for name in PAPER_GAITS:
        rollouts[name] = run_gait(load_gait(name), spec, gif=not args.no_gif)
        if not args.no_gif:
            write_gif(rollouts[name], out / f"{name}.gif")
    results = {name: r.summary() for name, r in rollouts.items()}
    write_json_atomic(out / "paper_gaits.json", results, indent=2)
    print(format_table(rollouts))
    status = 0
    if spec.steps == DEFAULT_STEPS:
        differences = compare_with_original({name: r.final_position for name, r in rollouts.items()})
        print("\n" + the_verdict(differences, spec.steps))
        if args.strict and not all(d.equal for d in differences):
            status = 1
    print(f"wrote {out / 'paper_gaits.json'}"
          + ("" if args.no_gif else f" and {len(rollouts)} GIFs") + f" in {time.perf_counter() - started:.1f} s")
    return status


def write_gif(rollout, path: Path) -> None:
    """A GIF of a run: its rendered frames (3D) or the 2D drawing."""
    from quadlib.viz.render import frame_fps, save_gif
    if rollout.frames:
        save_gif(rollout.frames, path, fps=frame_fps(rollout, GIF_FRAME_EVERY))
    elif rollout.world == "2d":
        from quadlib.viz.draw2d import save_rollout_gif as save_gif2d
        save_gif2d(rollout, path)


__all__ = ["Replay", "add_parsers", "cmd_reproduce", "cmd_simulate", "load_replay", "run_gait"]
