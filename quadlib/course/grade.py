"""Grading a class with an autograder of ``quadlib course build`` (``otter run``, no container).

``grade(autograder, submissions, out)`` grades each submission from the top in a fresh kernel, then runs
every test of the autograder (hidden ones too) on its final state, and files what it found under
``out/<student>/``:

- ``results.json``: otter's file, per question ``score``, ``max_score`` and the output of the failed tests;
- ``grade.json``: quadlib's record: the student, the submission, ``status`` (``graded``, ``timed out``,
  ``kernel died``, ``otter failed``), the ``reason`` where it did not finish, the per-question scores,
  the cells that raised, the failed checks' messages, the seconds it took;
- ``log.txt``: what otter and the kernel printed.

The student is the name of the submission's folder (``submissions/alice/03-genetic-algorithm.ipynb`` is
alice's), or the name a ``roster`` CSV gives its file. An earlier result of the same student is never
overwritten: it is moved beside the new one, into ``out/<student>/earlier-N/`` (N = 1, 2, ...).

Each submission runs in a child process (``quadlib.course.otter_run``) in a fresh temporary copy of its
folder; past ``timeout`` seconds that process and its kernel are killed, and the submission is recorded
with its reason and a zero. A dead kernel is recorded the same way. Either way the batch goes on.
``jobs`` submissions run side by side. After each one, ``out/gradebook.csv`` (one row per student in
``out``) is rewritten, so a run that is stopped keeps what it graded. A cell that raises is listed in the
record and the printed line; ``strict=True`` also gives such a submission (and one that did not finish)
a zero.

The submission's code runs with the rights of the user who grades (no container): see the README for
otter's container route (``otter grade``) for a class whose code is not trusted.
"""

from __future__ import annotations

import ast
import csv
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import zipfile
from collections import Counter, defaultdict
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from datetime import datetime, timezone
from pathlib import Path

from quadlib.errors import ConfigError
from quadlib.io import check_writable_folder, read_json

DEFAULT_TIMEOUT_S = 600.0  # a course notebook runs in <= 2 min idle; grading runs it again, hidden tests too
GRADEBOOK = "gradebook.csv"
RECORD = "grade.json"
FILED = ("results.json", RECORD, "log.txt")
EARLIER = "earlier-"
FAILED_MARK = "❌ Test case failed"


@dataclass
class Graded:
    """One submission's grade: ``scores`` maps each question to (score, max_score); see the module docstring."""

    student: str
    submission: str
    notebook: str
    status: str
    scores: dict[str, tuple[float, float]]
    reason: str | None = None
    raised: list[dict] = field(default_factory=list)
    failed: dict[str, list[str]] = field(default_factory=dict)
    seconds: float = 0.0
    strict: bool = False
    graded_at: str = ""
    folder: Path | None = None
    earlier: Path | None = None

    @property
    def total(self) -> tuple[float, float]:
        return (sum(s for s, _ in self.scores.values()), sum(m for _, m in self.scores.values()))

    @property
    def counted(self) -> bool:
        """Do its scores count? Not when it did not finish, nor when a cell raised under ``--strict``."""
        return self.status == "graded" and not (self.strict and self.raised)

    def why_zero(self) -> str | None:
        """Why the submission scores zero, if it does for a reason other than its answers."""
        if self.status != "graded":
            return self.reason or self.status
        if self.strict and self.raised:
            more = f" and {len(self.raised) - 1} more" if len(self.raised) > 1 else ""
            return f"{self.cells_raised().split('; ')[0]}{more} (--strict)"
        return None

    def cells_raised(self) -> str:
        return "; ".join(f"cell {r['cell']} raised {r['error']}" for r in self.raised)

    def line(self) -> str:
        """The line printed for this submission: the student's name first."""
        score, most = self.total
        text = f"{self.student}: {score:g} / {most:g}"
        if self.why_zero():
            text += f": {self.why_zero()}"
        if self.status == "graded":
            text += " (" + ", ".join(f"{name} {s:g}/{m:g}" for name, (s, m) in self.scores.items()) + ")"
        if self.raised:
            text += f"; {self.cells_raised()}"
        text += f" -> {self.folder}"
        if self.earlier is not None:
            text += f" (the earlier result is kept in {self.earlier})"
        return text

    def to_json(self) -> dict:
        record = asdict(self)
        record["scores"] = {name: {"score": s, "max_score": m} for name, (s, m) in self.scores.items()}
        for key in ("folder", "earlier"):
            record.pop(key)
        return record

    @classmethod
    def from_json(cls, record: dict, folder: Path) -> Graded:
        known = {k: v for k, v in record.items() if k in cls.__dataclass_fields__}
        known["scores"] = {name: (float(v["score"]), float(v["max_score"])) for name, v in record["scores"].items()}
        return cls(**known, folder=folder)


# -- what otter writes -------------------------------------------------------------------------------
def question_scores(results_json) -> dict[str, tuple[float, float]]:
    """Per question (score, max_score) from otter's results.json (its "Public Tests" summary row left out)."""
    data = read_json(results_json, "otter results file")
    return {t["name"]: (float(t.get("score") or 0.0), float(t["max_score"]))
            for t in data.get("tests", []) if t.get("max_score") is not None}


def failed_messages(output: str) -> list[str]:
    """The teaching messages of the failed test cases in one question's output of results.json: each check's
    ``- ...`` lines (the last line of the case, for a test that is not one of the course's checks)."""
    messages, case = [], None
    for line in (output or "").splitlines() + [""]:
        text = line.strip()
        if text == FAILED_MARK or text.endswith(" result:") or text.startswith("✅") or line == "":
            if case:
                bullets = [t[2:] for t in case if t.startswith("- ")]
                messages += bullets or [case[-1]]
            case = [] if text == FAILED_MARK else None
        elif case is not None and text:
            case.append(text)
    return messages


def failed_checks(results_json) -> dict[str, list[str]]:
    """{question: its failed checks' messages} from otter's results.json."""
    data = read_json(results_json, "otter results file")
    return {t["name"]: failed_messages(t.get("output", "")) for t in data.get("tests", [])
            if t.get("max_score") is not None and float(t.get("score") or 0) < float(t["max_score"])}


def autograder_questions(autograder: Path) -> dict[str, float]:
    """{question: points} from the OK-format test files in an autograder zip (read as data, not run)."""
    found = {}
    with zipfile.ZipFile(autograder) as zipped:
        for name in sorted(n for n in zipped.namelist() if n.startswith("tests/") and n.endswith(".py")):
            tree = ast.parse(zipped.read(name).decode())
            spec = next((ast.literal_eval(node.value) for node in tree.body if isinstance(node, ast.Assign)
                         and any(getattr(t, "id", None) == "test" for t in node.targets)), None)
            if not isinstance(spec, dict) or "name" not in spec:
                continue
            points = spec.get("points")
            cases = spec.get("suites", [{}])[0].get("cases", [])
            found[spec["name"]] = float(sum(points) if isinstance(points, list) else
                                        points if points is not None else len(cases))
    return found


# -- who submitted what ------------------------------------------------------------------------------
def _check_name(name: str, where: str) -> str:
    name = name.strip()
    if not name or name.startswith(".") or "/" in name or "\\" in name or name == GRADEBOOK:
        raise ConfigError(f"{where}: {name!r} cannot name a student's results folder")
    return name


def read_roster(path) -> dict[Path, str]:
    """{submission file (resolved): student} from a CSV with a header row naming columns ``file`` and
    ``student``; a relative ``file`` is read from the CSV's folder."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"--roster {path}: no such file")
    with path.open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    if not rows or not {"file", "student"} <= set(rows[0]):
        raise ConfigError(f"--roster {path}: a CSV with a header row 'file,student' and one row per submission")
    return {(path.parent / row["file"].strip()).resolve(): _check_name(row["student"] or "", f"--roster {path}")
            for row in rows}


def student_names(submissions: list[Path], roster=None) -> list[str]:
    """The student of each submission: its folder's name, or its name in ``roster`` (``read_roster``)."""
    if roster is not None:
        named = read_roster(roster)
        missing = [str(p) for p in submissions if p.resolve() not in named]
        if missing:
            raise ConfigError(f"--roster {roster} names no student for {', '.join(missing)}")
        names = [named[p.resolve()] for p in submissions]
    else:
        names = [_check_name(p.resolve().parent.name, str(p)) for p in submissions]
    twice = sorted(name for name, n in Counter(names).items() if n > 1)
    if twice:
        raise ConfigError(f"two submissions belong to {', '.join(twice)}: put each student's notebook in its own "
                          "folder (submissions/alice/NN-name.ipynb), or name them with --roster")
    return names


def _check_inputs(autograder: Path, submissions: list[Path], timeout: float, jobs: int) -> None:
    if not autograder.is_file() or autograder.suffix != ".zip":
        raise ConfigError(f"--autograder {autograder}: no such autograder zip")
    missing = [str(p) for p in submissions if not p.is_file()]
    if missing:
        raise ConfigError(f"no such submission: {', '.join(missing)}")
    if not timeout > 0:
        raise ConfigError(f"--timeout {timeout:g}: a number of seconds > 0")
    if jobs < 1:
        raise ConfigError(f"--jobs {jobs}: at least 1")


# -- one submission, in a child process --------------------------------------------------------------
def _descendants(pid: int) -> list[int]:
    """The processes below ``pid`` (Linux: read from /proc; elsewhere none are found)."""
    children = defaultdict(list)
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            parent = int(stat.read_text().rsplit(")", 1)[1].split()[1])
        except (OSError, IndexError, ValueError):
            continue
        children[parent].append(int(stat.parent.name))
    found, todo = [], [pid]
    while todo:
        below = children[todo.pop()]
        found += below
        todo += below
    return found


def kill_tree(process: subprocess.Popen) -> None:
    """Kill a child process and everything it started (its Jupyter kernel runs in a session of its own)."""
    for pid in [process.pid, *_descendants(process.pid)]:
        try:
            os.kill(pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
    process.wait()


def _copy_folder(submission: Path, into: Path) -> Path:
    """A fresh copy of the submission's folder (other notebooks and checkpoints left out); the copied notebook."""
    def ignore(folder, names):
        return [n for n in names if n == ".ipynb_checkpoints"
                or (n.endswith(".ipynb") and Path(folder, n).resolve() != submission.resolve())]
    shutil.copytree(submission.resolve().parent, into, ignore=ignore, symlinks=True)
    return into / submission.name


class Batch:
    """The child processes running now, so that an interrupted batch leaves none behind."""

    def __init__(self):
        self.running: set[subprocess.Popen] = set()
        self.lock = threading.Lock()
        self.stopped = False

    def run(self, autograder: Path, submission: Path, result: Path, timeout: float) -> tuple[dict, float]:
        """Run ``quadlib.course.otter_run`` on a copy of the submission's folder; (its run.json, seconds)."""
        if self.stopped:
            raise KeyboardInterrupt
        scratch = result.parent
        notebook = _copy_folder(submission, scratch / "submission")
        result.mkdir()
        env = dict(os.environ, TMPDIR=str(scratch), PYTHONUNBUFFERED="1")
        started = time.monotonic()
        with (result / "log.txt").open("w") as log:
            process = subprocess.Popen([sys.executable, "-m", "quadlib.course.otter_run", str(autograder.resolve()),
                                        str(notebook), str(result)], cwd=notebook.parent, env=env,
                                       stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                       start_new_session=True)
            with self.lock:
                self.running.add(process)
            try:
                process.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                kill_tree(process)
                for name in ("results.json", "run.json"):  # written as the time ran out: not a whole run
                    (result / name).unlink(missing_ok=True)
                return ({"status": "timed out", "reason": f"timed out after {timeout:g} s (stopped)", "raised": []},
                        time.monotonic() - started)
            finally:
                with self.lock:
                    self.running.discard(process)
        seconds = time.monotonic() - started
        if self.stopped:  # the batch was interrupted: nothing of this run is filed
            raise KeyboardInterrupt
        if not (result / "run.json").is_file():
            last = ((result / "log.txt").read_text().strip().splitlines() or [f"exit status {process.returncode}"])[-1]
            return {"status": "otter failed", "reason": f"the grading process stopped: {last}", "raised": []}, seconds
        return json.loads((result / "run.json").read_text()), seconds

    def stop(self) -> None:
        with self.lock:
            self.stopped = True
            for process in list(self.running):
                kill_tree(process)


def grade_one(batch: Batch, autograder: Path, submission: Path, student: str, out: Path, timeout: float,
              strict: bool) -> Graded:
    """Grade one submission in a temporary folder; file its result under ``out/<student>/``."""
    questions = autograder_questions(autograder)
    with tempfile.TemporaryDirectory(prefix=f"quadlib-grade-{student}-") as scratch:
        result = Path(scratch) / "result"
        run, seconds = batch.run(autograder, submission, result, timeout)
        results = result / "results.json"
        graded = run["status"] == "graded" and results.is_file()
        status = "otter failed" if run["status"] == "graded" and not graded else run["status"]
        reason = run.get("reason") or (None if graded else "otter wrote no results.json")
        scores = question_scores(results) if graded else {name: (0.0, most) for name, most in questions.items()}
        record = Graded(student, str(submission.resolve()), autograder.stem, status, scores, reason,
                        run.get("raised", []), failed_checks(results) if graded else {}, round(seconds, 1), strict,
                        datetime.now(timezone.utc).isoformat(timespec="seconds"))
        if not record.counted:
            record.scores = {name: (0.0, most) for name, (_, most) in record.scores.items()}
        (result / RECORD).write_text(json.dumps(record.to_json(), indent=1, ensure_ascii=False) + "\n")
        record.folder, record.earlier = file_result(result, out / student)
    return record


def file_result(made: Path, folder: Path) -> tuple[Path, Path | None]:
    """Move the files of a new result into ``folder``; an earlier result there goes to ``folder/earlier-N``."""
    folder.mkdir(parents=True, exist_ok=True)
    earlier = None
    if any((folder / name).exists() for name in FILED):
        n = 1
        while (folder / f"{EARLIER}{n}").exists():
            n += 1
        earlier = folder / f"{EARLIER}{n}"
        earlier.mkdir()
        for name in FILED:
            if (folder / name).exists():
                shutil.move(folder / name, earlier / name)
    for name in FILED:
        if (made / name).exists():
            shutil.move(made / name, folder / name)
    return folder, earlier


# -- the class view ----------------------------------------------------------------------------------
def gradebook_records(out: Path) -> list[Graded]:
    """Every student's latest record in ``out`` (``out/<student>/grade.json``), by name."""
    return [Graded.from_json(read_json(path, "grade record"), path.parent) for path in sorted(out.glob(f"*/{RECORD}"))]


def write_gradebook(out: Path) -> Path:
    """Write ``out/gradebook.csv`` from every record in ``out`` (atomically: a reader never sees half a file)."""
    records = gradebook_records(out)
    questions = list(dict.fromkeys(name for r in sorted(records, key=lambda r: not r.counted) for name in r.scores))
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(["student", "notebook", *questions, "total", "max", "status", "reason", "cells raised"])
    for r in records:
        score, most = r.total
        writer.writerow([r.student, r.notebook, *(f"{r.scores[q][0]:g}" if q in r.scores else "" for q in questions),
                         f"{score:g}", f"{most:g}", r.status, r.why_zero() or "", r.cells_raised()])
    path = out / GRADEBOOK
    partial = path.with_suffix(".csv.partial")
    partial.write_text(buffer.getvalue())
    partial.replace(path)
    return path


def summary(out: Path, top: int = 5) -> str:
    """Per question, the mean score of the students in ``out``; then the check messages that failed most."""
    records = gradebook_records(out)
    if not records:
        return f"{out / GRADEBOOK}: no student graded yet"
    unfinished = [f"{r.student} ({r.why_zero()})" for r in records if not r.counted]
    lines = [f"{out / GRADEBOOK}: {len(records)} students" +
             (f"; {len(unfinished)} scored zero without being graded: {', '.join(unfinished)}" if unfinished else "")]
    maxima = {}
    for r in records:
        for name, (_, most) in r.scores.items():
            maxima.setdefault(name, most)
    width = max(len(name) for name in [*maxima, "question"])
    lines.append(f"{'question':<{width}}  mean / max")
    for name, most in maxima.items():
        mean = sum(r.scores[name][0] for r in records if name in r.scores) / len(records)
        lines.append(f"{name:<{width}}  {mean:.2f} / {most:g}")
    lines.append(f"{'total':<{width}}  {sum(r.total[0] for r in records) / len(records):.2f} / {sum(maxima.values()):g}")
    failures = Counter((name, message) for r in records for name, messages in r.failed.items()
                       for message in dict.fromkeys(messages))
    if failures:
        lines.append("the checks that failed most (students: question: message):")
        lines += [f"  {n}: {name}: {message}" for (name, message), n in failures.most_common(top)]
    return "\n".join(lines)


def grade(autograder, submissions, out, strict: bool = False, timeout: float = DEFAULT_TIMEOUT_S, jobs: int = 1,
          roster=None, progress=None) -> list[Graded]:
    """Grade every submission with ``autograder`` into ``out/<student>/``; see the module docstring.
    Returns the records in the order of ``submissions``; ``progress`` gets one line per submission as it is
    filed, then the summary."""
    try:
        import otter  # noqa: F401
    except ImportError:
        raise ConfigError("otter-grader is not installed: pip install 'quadlib[course]'") from None
    autograder, submissions = Path(autograder), [Path(p) for p in submissions]
    _check_inputs(autograder, submissions, timeout, jobs)
    students = student_names(submissions, roster)
    out = check_writable_folder(out, "grading results folder")
    batch, filed = Batch(), threading.Lock()

    def work(job):
        submission, student = job
        record = grade_one(batch, autograder, submission, student, out, timeout, strict)
        with filed:
            write_gradebook(out)
            if progress is not None:
                print(record.line(), file=progress, flush=True)
        return record

    pool = ThreadPoolExecutor(jobs)
    try:
        graded = list(pool.map(work, zip(submissions, students)))
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)
        batch.stop()
        raise
    pool.shutdown()
    if progress is not None:
        print(summary(out), file=progress, flush=True)
    return graded
