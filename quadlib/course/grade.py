"""Grading submissions with an autograder of ``quadlib course build`` (``otter run``, no container).

``grade(autograder, submissions, out)`` runs each submission from the top in a fresh kernel, then
every test of the autograder (hidden ones too) on its final state, and writes
``out/<label>/results.json`` (otter's file: per question ``score`` and ``max_score``). The label is
the submission's file name without ``.ipynb`` when the names differ, else its folder's name (one
folder per student, each holding ``NN-name.ipynb``).

``strict=True`` is otter's debug mode: the first cell that raises stops the run and is reported (a
submission that crashes fails instead of being graded on what ran).
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
from dataclasses import dataclass
from pathlib import Path

from quadlib.course.widgets import STATIC_ENV
from quadlib.errors import ConfigError, EvaluationError
from quadlib.io import check_writable_folder, read_json

_ANSI = re.compile(r"\x1b\[[0-9;]*m")


@dataclass
class Graded:
    """One submission's grade: its label, results file and per-question (score, max_score)."""

    label: str
    results: Path
    scores: dict[str, tuple[float, float]]

    @property
    def total(self) -> tuple[float, float]:
        return (sum(s for s, _ in self.scores.values()), sum(m for _, m in self.scores.values()))

    def line(self) -> str:
        score, most = self.total
        each = ", ".join(f"{name} {s:g}/{m:g}" for name, (s, m) in self.scores.items())
        return f"{self.label}: {score:g} / {most:g} ({each}) -> {self.results}"


def question_scores(results_json) -> dict[str, tuple[float, float]]:
    """Per question (score, max_score) from otter's results.json (its "Public Tests" summary row left out)."""
    data = read_json(results_json, "otter results file")
    return {t["name"]: (float(t.get("score") or 0.0), float(t["max_score"]))
            for t in data.get("tests", []) if t.get("max_score") is not None}


def labels(submissions: list[Path]) -> list[str]:
    """A results folder name per submission: its stem if the stems differ, else its folder's name."""
    stems = [p.stem for p in submissions]
    if len(set(stems)) == len(stems):
        return stems
    folders = [p.resolve().parent.name for p in submissions]
    if len(set(folders)) != len(folders):
        raise ConfigError("two submissions share a file name and a folder name; put each student's "
                          "notebook in its own folder")
    return folders


def _check_inputs(autograder: Path, submissions: list[Path]) -> None:
    if not autograder.is_file() or autograder.suffix != ".zip":
        raise ConfigError(f"--autograder {autograder}: no such autograder zip")
    missing = [str(p) for p in submissions if not p.is_file()]
    if missing:
        raise ConfigError(f"no such submission: {', '.join(missing)}")


def _crash_line(exc: Exception) -> str:
    ename, evalue = getattr(exc, "ename", type(exc).__name__), getattr(exc, "evalue", str(exc))
    return _ANSI.sub("", f"{ename}: {evalue}")


def grade_one(autograder: Path, submission: Path, folder: Path, strict: bool = False) -> dict:
    """Grade one submission with otter; its results.json goes into ``folder`` (made)."""
    from otter.run import main as otter_run

    folder.mkdir(parents=True, exist_ok=True)
    os.environ.setdefault(STATIC_ENV, "1")  # grading keeps no widget state: each slider's static figure
    chatter = io.StringIO()
    try:
        with contextlib.redirect_stdout(chatter):
            otter_run(str(submission), autograder=str(autograder), output_dir=str(folder), no_logo=True, debug=strict)
    except Exception as exc:  # a cell of the submission raised (strict), or otter could not run it
        raise EvaluationError(f"{submission}: the run stopped: {_crash_line(exc)}") from None
    return question_scores(folder / "results.json")


def grade(autograder, submissions, out, strict: bool = False, progress=None) -> list[Graded]:
    """Grade every submission with ``autograder`` into ``out/<label>/results.json``; see the module docstring."""
    try:
        import otter  # noqa: F401
    except ImportError:
        raise ConfigError("otter-grader is not installed: pip install 'quadlib[course]'") from None
    autograder, submissions = Path(autograder), [Path(p) for p in submissions]
    _check_inputs(autograder, submissions)
    out = check_writable_folder(out, "grading results folder")
    graded = []
    for label, submission in zip(labels(submissions), submissions):
        folder = out / label
        graded.append(Graded(label, folder / "results.json", grade_one(autograder, submission, folder, strict)))
        if progress is not None:
            print(graded[-1].line(), file=progress, flush=True)
    (out / "scores.json").write_text(json.dumps({g.label: {name: {"score": s, "max_score": m} for name, (s, m) in g.scores.items()}
                                                   for g in graded}, indent=1) + "\n")
    return graded
