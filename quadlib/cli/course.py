"""``quadlib course``: the course's student edition and autograders, and grading with them.

::

    quadlib course build --out DIR [--notebooks 01 03 ...] [--masters FOLDER]
    quadlib course grade --autograder DIR/autograder/NN-name.zip --out RESULTS [--timeout S] [--jobs N]
                         [--roster CSV] [--strict] SUBMISSION ...

``build`` runs Otter Assign on each master (default: ``notebooks/`` of the source checkout) and writes
``DIR/student/NN-name.ipynb``, ``DIR/autograder/NN-name.zip``, ``DIR/solutions/NN-name.ipynb`` and
``DIR/README.md`` (see ``quadlib.course.build``). ``grade`` runs ``otter run`` on each submission (each in
a child process with a time limit, ``--jobs`` side by side) and writes ``RESULTS/<student>/results.json``
and ``grade.json``, and ``RESULTS/gradebook.csv`` (see ``quadlib.course.grade``). A master otter cannot
use, a missing notebook or an unwritable folder: one line on stderr, exit 2. Under ``--strict``, a
submission in which a cell raised, or which did not finish: exit 1 once the batch is done.
"""

from __future__ import annotations

import sys
from pathlib import Path

from quadlib.cli.args import Parser
from quadlib.course.grade import DEFAULT_TIMEOUT_S


def add_parser(sub) -> None:
    """Register ``course build`` and ``course grade`` on the CLI's sub-parsers."""
    course = sub.add_parser("course", help="the course's student edition and autograders (Otter), and grading")
    actions = course.add_subparsers(dest="action", metavar="ACTION", parser_class=Parser)
    actions.required = True
    build = actions.add_parser("build", help="student editions and autograders of the course's notebooks")
    build.add_argument("--out", required=True, type=Path, metavar="DIR", help="folder for student/, autograder/ ...")
    build.add_argument("--notebooks", nargs="+", metavar="NN", help="the notebooks' numbers (default: all)")
    build.add_argument("--masters", type=Path, metavar="FOLDER",
                       help="the masters' folder (default: notebooks/ of the source checkout)")
    build.set_defaults(handler=run_build)
    grade = actions.add_parser("grade", help="grade submissions with an autograder zip (otter run)")
    grade.add_argument("--autograder", required=True, type=Path, metavar="ZIP", help="DIR/autograder/NN-name.zip")
    grade.add_argument("--out", required=True, type=Path, metavar="DIR", help="folder for the results (made)")
    grade.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT_S, metavar="SECONDS",
                       help=f"per submission; past it, a zero and the reason (default {DEFAULT_TIMEOUT_S:g})")
    grade.add_argument("--jobs", type=int, default=1, metavar="N", help="submissions graded side by side (default 1)")
    grade.add_argument("--roster", type=Path, metavar="CSV",
                       help="a CSV 'file,student' naming each submission's student (default: its folder's name)")
    grade.add_argument("--strict", action="store_true",
                       help="a submission in which a cell raises scores zero, and the exit status is 1")
    grade.add_argument("submissions", nargs="+", type=Path, metavar="SUBMISSION", help="submitted notebooks")
    grade.set_defaults(handler=run_grade)


def run_build(args) -> int:
    from quadlib.course.build import build_course
    masters = build_course(args.out, args.masters, args.notebooks, progress=sys.stdout)
    total = sum(len(m.exercises) for m in masters)
    print(f"wrote {len(masters)} student editions and autograders ({total} graded exercises) to {args.out}; "
          f"how to hand out and grade: {args.out / 'README.md'}")
    return 0


def run_grade(args) -> int:
    from quadlib.course.grade import grade
    graded = grade(args.autograder, args.submissions, args.out, strict=args.strict, timeout=args.timeout,
                   jobs=args.jobs, roster=args.roster, progress=sys.stdout)
    zero = [f"{g.student} ({g.why_zero()})" for g in graded if not g.counted]
    if args.strict and zero:
        print(f"--strict: {len(zero)} submission(s) scored zero: {'; '.join(zero)}", file=sys.stderr)
        return 1
    return 0
