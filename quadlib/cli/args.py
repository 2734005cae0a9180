"""What every ``quadlib`` sub-command's arguments must be: the types and bounds, in one place.

A bad argument is a ``CliError``: ``quadlib.cli.main`` prints it as one line naming the
argument and the bound, and exits with status 2 (no traceback, no usage block).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from quadlib.errors import ResultError
from quadlib.gait import STEPS_PER_SECOND
from quadlib.io import check_writable_folder
from quadlib.worlds.world3d import SETTLE_STEPS  # the 2D world's is the same (tests/test_cli_args.py)

EXIT_BAD_INPUT = 2
MAX_STEPS = STEPS_PER_SECOND * 600  # ten simulated minutes: an upper bound on any one run
MAX_WORKERS = 256  # local processes; more is a typo, not a machine
MAX_GRID = 500  # points per sweep axis: a 500 x 500 map is 250,000 runs, days on one core


class CliError(Exception):
    """Bad input: printed as one line, exit status 2."""


class Parser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose errors are one ``CliError`` line, not argparse's usage block."""

    def error(self, message):
        raise CliError(message)


def whole(minimum: int, maximum: int | None = None, what: str = "a whole number"):
    """An argparse type: an int in ``[minimum, maximum]``; the message states the bound."""
    bound = f">= {minimum}" if maximum is None else f"in {minimum}..{maximum}"

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what} {bound}, got {text!r}") from None
        if value < minimum or (maximum is not None and value > maximum):
            raise argparse.ArgumentTypeError(f"expected {what} {bound}, got {value}")
        return value
    parse.__name__ = "whole number"
    return parse


def real(accept, expected: str):
    """An argparse type: a float for which ``accept(value)`` holds, else "expected <expected>"."""
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not accept(value):
            raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}")
        return value
    parse.__name__ = "number"
    return parse


steps = whole(SETTLE_STEPS, MAX_STEPS, "a whole number of simulation steps (settle included)")
seed = whole(0, None, "a seed, a whole number")
workers = whole(1, MAX_WORKERS, "a number of processes")
count = whole(1)
frequency = real(lambda v: math.isfinite(v) and v > 0, "a positive number of rad/step")
probability = real(lambda v: 0.0 <= v <= 1.0, "a probability in [0, 1]")
non_negative = real(lambda v: math.isfinite(v) and v >= 0, "a finite number >= 0")
positive = real(lambda v: math.isfinite(v) and v > 0, "a finite number > 0")
finite = real(math.isfinite, "a finite number")


def out_file(path: Path, option: str = "--out") -> Path:
    """Check, before any work, that the result file ``path`` can be written: its folder is made and
    tried, and ``path`` itself is not a folder. Raises ``CliError`` naming ``option``."""
    if path.is_dir():
        raise CliError(f"{option} {path} is a folder, not a file")
    try:
        check_writable_folder(path.parent if str(path.parent) else Path("."), f"folder of {option}")
    except ResultError as exc:
        raise CliError(str(exc)) from None
    return path


def out_folder(path: Path, option: str = "--out") -> Path:
    """Check, before any work, that files can be written in the folder ``path`` (made if missing)."""
    try:
        return check_writable_folder(path, f"{option} folder")
    except ResultError as exc:
        raise CliError(str(exc)) from None
