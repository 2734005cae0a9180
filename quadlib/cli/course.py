"""``quadlib course``: the course's student edition and autograders, and grading with them.

::

    quadlib course build --out DIR [--notebooks 01 03 ...] [--masters FOLDER]
    quadlib course grade --autograder DIR/autograder/NN-name.zip --out RESULTS [--strict] SUBMISSION ...

``build`` runs Otter Assign on each master (default: ``notebooks/`` of the source checkout) and writes
``DIR/student/NN-name.ipynb``, ``DIR/autograder/NN-name.zip``, ``DIR/solutions/NN-name.ipynb`` and
``DIR/README.md`` (see ``quadlib.course.build``). ``grade`` runs ``otter run`` on each submission and
writes ``RESULTS/<label>/results.json`` (see ``quadlib.course.grade``). A master otter cannot use,
a missing notebook or an unwritable folder: one line on stderr, exit 2. A submission that raises
under ``--strict``: exit 1.
"""

from __future__ import annotations

import sys
from pathlib import Path

from quadlib.cli.args import Parser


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
    grade.add_argument("--strict", action="store_true", help="a cell that raises stops that submission (exit 1)")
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
    grade(args.autograder, args.submissions, args.out, strict=args.strict, progress=sys.stdout)
    return 0
