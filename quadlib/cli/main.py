"""``quadlib`` (also ``python -m quadlib``): reproduce the paper's gaits, simulate one, evolve new ones,
and run the course's experiments.

The sub-command names and their JSON outputs are a contract (instructors' scripts use them):

- ``reproduce --out DIR [--no-gif]``: the four paper gaits, a table, DIR/paper_gaits.json, DIR/<gait>.gif
- ``simulate NAME_OR_JSON_FILE [--steps N] [--json] [--world 3d|2d]``: see ``quadlib.cli.simulate``
- ``evolve ...``: see ``quadlib.cli.evolve``
- ``course build --out DIR``, ``course grade ...``: the student edition and autograders, see ``quadlib.cli.course``
- ``sweep2d``, ``ga-baseline``, ``sensitivity``, ``beyond {coevolve,compare,robust,fidelity}``: the
  experiments behind the notebooks' saved results, see ``quadlib.cli.experiments``

Bad input (an unknown name, a missing, binary or empty file, broken JSON, a file of another kind,
a number out of its bound, a folder that cannot be written) exits with status 2 and one line on
stderr naming it; no traceback. A run that fails on its own (a worker died) exits with 1.
"""

from __future__ import annotations

import sys

from quadlib import __version__
from quadlib.cli import course, experiments, simulate
from quadlib.cli.args import EXIT_BAD_INPUT, CliError, Parser
from quadlib.errors import ConfigError, EvaluationError, GaitError, ResultError

EXIT_RUN_FAILED = 1
INPUT_ERRORS = (CliError, GaitError, ConfigError, ResultError)


def build_parser() -> Parser:
    parser = Parser(prog="quadlib", description="Reproduce the paper's gaits, simulate one, evolve new ones, "
                                                "and run the course's experiments.")
    parser.add_argument("--version", action="version", version=f"quadlib {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True
    simulate.add_parsers(sub)
    from quadlib.cli import evolve as cli_evolve
    cli_evolve.add_parser(sub)
    experiments.add_parsers(sub)
    course.add_parser(sub)
    return parser


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        args.argv = argv
        return args.handler(args)
    except SystemExit as stop:  # --help, --version
        return stop.code if isinstance(stop.code, int) else 0
    except INPUT_ERRORS as exc:
        return _error(exc, EXIT_BAD_INPUT)
    except EvaluationError as exc:
        return _error(exc, EXIT_RUN_FAILED)
    except OSError as exc:
        return _error(f"{exc.filename or ''}: {exc.strerror or exc}".lstrip(": "), EXIT_RUN_FAILED)
    except KeyboardInterrupt:
        print("quadlib: interrupted", file=sys.stderr)
        return 130


def _error(message, status: int) -> int:
    text = " ".join(str(message).split())  # one line, whatever the message held
    print(f"quadlib: error: {text}", file=sys.stderr)
    return status
