"""One submission graded by otter in this process: the child process ``quadlib course grade`` starts per submission.

::

    python -m quadlib.course.otter_run AUTOGRADER.zip SUBMISSION.ipynb FOLDER

runs ``otter run`` (no container; a cell that raises does not stop the notebook) and writes into
``FOLDER`` otter's ``results.json`` and ``run.json``::

    {"status": "graded" | "kernel died" | "otter failed", "reason": "..." or null,
     "raised": [{"cell": 14, "first_line": "x = f(1)", "error": "TypeError: ..."}, ...]}

``raised`` lists every cell of the submission that raised (``cell`` counts all of the notebook's
cells from 1, as a reader scrolling down would). The other files of the submission's folder, notebooks
aside, are copied beside the notebook, so it runs among the student's files; run it from a copy of that
folder (``quadlib.course.grade`` does). Time limits are the caller's business: this process and its kernel
are one process tree, killed together.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import sys
from pathlib import Path

import nbformat

from quadlib.course.widgets import STATIC_ENV

_ANSI = re.compile(r"\x1b\[[0-9;]*m")


def one_line(text: str) -> str:
    """``text`` without terminal colours, on one line."""
    return " ".join(_ANSI.sub("", str(text)).split())


def _same(submitted, executed) -> bool:
    """Is ``executed`` the run of ``submitted`` (otter may put a line of its own before a cell's code)?"""
    return submitted.cell_type == executed.cell_type and (
        executed.source == submitted.source or bool(submitted.source) and executed.source.endswith("\n" + submitted.source))


def raised_cells(submitted, executed) -> list[dict]:
    """The cells of ``submitted`` whose run in ``executed`` (otter's executed copy, with its own cells added:
    its set-up cells at the top, its checks) shows an error, numbered from 1 in ``submitted``."""
    cells, found, at = submitted.cells, [], 0
    for cell in executed.cells:
        match = next((i for i in range(at, len(cells)) if _same(cells[i], cell)), None)
        if match is None:
            continue  # a cell otter added
        at = match + 1
        for output in cell.get("outputs", []):
            if output.get("output_type") == "error":
                first = next((line for line in cells[match].source.splitlines() if line.strip()), "")
                found.append({"cell": match + 1, "first_line": first.strip()[:80],
                              "error": one_line(f"{output.get('ename', 'Error')}: {output.get('evalue', '')}")})
    return found


def _extra_files(folder: Path, notebook: Path) -> list[str]:
    """The folder's own files besides notebooks (names relative to it): otter copies them beside the submission.

    Only the folder's top level: otter 7.0.0 makes the wrong folder for a file in a subfolder
    (``AG/figures`` where it copies to ``AG/submission/figures``) and the whole run fails with
    FileNotFoundError, so subfolders (the editions' ``figures/``, which grading never reads) stay out.
    """
    return sorted(p.name for p in folder.iterdir() if p.is_file() and p.suffix != ".ipynb")


def run(autograder: Path, submission: Path, folder: Path) -> dict:
    """Grade ``submission`` with otter into ``folder``; return what ``run.json`` holds."""
    from otter.run import main as otter_run

    os.environ.setdefault(STATIC_ENV, "1")  # grading keeps no widget state: each slider's static figure
    folder.mkdir(parents=True, exist_ok=True)
    here = submission.resolve().parent
    os.chdir(here)  # otter copies the extra files named relative to the working folder
    chatter = io.StringIO()
    try:
        with contextlib.redirect_stdout(chatter):
            results = otter_run(str(submission.resolve()), autograder=str(autograder.resolve()),
                                output_dir=str(folder.resolve()), no_logo=True,
                                extra_submission_files=_extra_files(here, submission))
    except Exception as exc:  # nbclient's DeadKernelError, or otter could not run the notebook at all
        dead = type(exc).__name__ == "DeadKernelError"
        reason = "the kernel died (a crash, or memory ran out)" if dead else one_line(f"{type(exc).__name__}: {exc}")
        return {"status": "kernel died" if dead else "otter failed", "reason": reason, "raised": []}
    submitted = nbformat.read(submission, as_version=4)
    executed = getattr(results, "notebook", None)
    return {"status": "graded", "reason": None, "raised": raised_cells(submitted, executed) if executed else []}


def main(argv=None) -> int:
    autograder, submission, folder = (Path(a) for a in (argv or sys.argv[1:]))
    outcome = run(autograder, submission, folder)
    (folder / "run.json").write_text(json.dumps(outcome, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
