"""``quadlib course grade`` end to end, with real ``otter run``s of small submissions of a synthetic master
(tests/test_course_build.py's): a class graded two at a time (full, half, untouched, looping, crashing,
raising, renamed), two students graded one at a time into one folder, ``--strict``.

A synthetic grading takes 40-60 s on the shared 2-core machine under load, so ``TIMEOUT_S`` leaves room for
that while the looping submission has to be stopped by it."""

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import pytest
from nbformat.v4 import new_code_cell as code

from test_course_build import NAME, synthetic_master

TIMEOUT_S = 150
NOTEBOOK = f"{NAME}.ipynb"


def quadlib_cli(*args):
    return subprocess.run([sys.executable, "-m", "quadlib", *map(str, args)], capture_output=True, text=True)


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    masters = tmp_path_factory.mktemp("course") / "notebooks"
    synthetic_master(masters, links=True)
    out = tmp_path_factory.mktemp("editions")
    result = quadlib_cli("course", "build", "--out", out, "--masters", masters)
    assert result.returncode == 0, result.stderr
    return out


def submit(folder: Path, student: str, edition: Path, change=None, extra: str | None = None, name=NOTEBOOK) -> Path:
    """A student's submission: ``edition`` with ``change(cell)`` applied to its code cells and ``extra`` as
    a code cell after its imports."""
    nb = nbformat.read(edition, as_version=4)
    for cell in nb.cells:
        if change is not None and cell.cell_type == "code":
            cell.source = change(cell.source)
    if extra is not None:
        nb.cells.insert(3, code(extra))
    path = folder / student / name
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)
    return path


def grade_cli(built, out, *submissions, options=()):
    return quadlib_cli("course", "grade", "--autograder", built / "autograder" / f"{NAME}.zip", "--out", out,
                       *options, *submissions)


def record(out, student) -> dict:
    return json.loads((out / student / "grade.json").read_text())


def gradebook(out) -> dict[str, dict]:
    with (out / "gradebook.csv").open() as handle:
        return {row["student"]: row for row in csv.DictReader(handle)}


# -- a class, two at a time -------------------------------------------------------------------------
@pytest.fixture(scope="module")
def klass(built, tmp_path_factory):
    """(out, the command's result) for seven submissions graded with --jobs 2."""
    subs, out = tmp_path_factory.mktemp("submissions"), tmp_path_factory.mktemp("class") / "results"
    student, solutions = built / "student" / NOTEBOOK, built / "solutions" / NOTEBOOK
    paths = [submit(subs, "full", solutions),
             submit(subs, "half", solutions, lambda s: s.replace("squared = x * x", "squared = x + x")),
             submit(subs, "untouched", student),
             submit(subs, "looping", student, extra="while True:\n    pass"),
             submit(subs, "crashing", student, extra="import os\nos._exit(1)"),
             submit(subs, "raising", solutions, extra="1 / 0"),
             submit(subs, "renamed", solutions, name=f"{NAME}-Copy1.ipynb")]
    result = grade_cli(built, out, *paths, options=("--jobs", "2", "--timeout", TIMEOUT_S))
    assert result.returncode == 0, result.stderr
    return out, result


def totals(out, student):
    scores = record(out, student)["scores"].values()
    return sum(s["score"] for s in scores), sum(s["max_score"] for s in scores)


@pytest.mark.parametrize("student, total", [("full", (5, 5)), ("half", (2, 5)), ("untouched", (0, 5)),
                                            ("raising", (5, 5)), ("renamed", (5, 5))])
def test_each_submission_that_runs_to_the_end_gets_its_own_scores(klass, student, total):
    assert totals(klass[0], student) == total


def test_a_looping_submission_is_stopped_by_the_timeout_and_recorded_with_a_zero(klass):
    graded = record(klass[0], "looping")
    assert graded["status"] == "timed out" and graded["reason"] == f"timed out after {TIMEOUT_S} s (stopped)"
    assert totals(klass[0], "looping") == (0, 5)


def test_a_submission_whose_kernel_dies_is_recorded_with_its_reason_and_a_zero(klass):
    graded = record(klass[0], "crashing")
    assert graded["status"] == "kernel died" and "the kernel died" in graded["reason"]
    assert totals(klass[0], "crashing") == (0, 5)


def test_a_cell_that_raises_is_listed_in_the_result_and_the_printed_line(klass):
    out, result = klass
    assert record(out, "raising")["raised"] == [{"cell": 4, "first_line": "1 / 0",
                                                 "error": "ZeroDivisionError: division by zero"}]
    line = next(line for line in result.stdout.splitlines() if line.startswith("raising:"))
    assert "cell 4 raised ZeroDivisionError: division by zero" in line


def test_a_renamed_notebook_runs_without_a_cell_raising(klass):
    assert record(klass[0], "renamed")["raised"] == []


def test_the_gradebook_has_a_row_per_student_with_the_reason_where_one_did_not_finish(klass):
    rows = gradebook(klass[0])
    assert sorted(rows) == sorted(["full", "half", "untouched", "looping", "crashing", "raising", "renamed"])
    assert (rows["half"]["double"], rows["half"]["square"], rows["half"]["total"]) == ("2", "0", "2")
    assert rows["looping"]["reason"].startswith("timed out") and rows["full"]["reason"] == ""


def test_each_printed_line_starts_with_the_student_s_name_and_a_summary_follows(klass):
    out, result = klass
    lines = result.stdout.splitlines()
    assert sorted(line.split(":")[0] for line in lines[:7]) == sorted(gradebook(out))
    assert any(line.startswith("double") and "/ 2" in line for line in lines[7:])
    assert "the checks that failed most" in result.stdout


def test_the_looping_submission_leaves_no_process_behind(klass):
    assert not processes_of("looping")


# -- one at a time into one folder ------------------------------------------------------------------
@pytest.fixture(scope="module")
def separately(built, tmp_path_factory):
    """(out, [each run's result]): bob, then alice, then alice again (a second try), each graded alone."""
    subs, out = tmp_path_factory.mktemp("one-by-one"), tmp_path_factory.mktemp("separately") / "results"
    bob = submit(subs, "bob", built / "student" / NOTEBOOK)
    alice = submit(subs, "alice", built / "solutions" / NOTEBOOK)
    runs = [grade_cli(built, out, bob), grade_cli(built, out, alice)]
    submit(subs, "alice", built / "solutions" / NOTEBOOK, lambda s: s.replace("squared = x * x", "squared = x"))
    runs.append(grade_cli(built, out, alice))
    assert all(run.returncode == 0 for run in runs), [run.stderr for run in runs]
    return out, runs


def test_two_students_graded_one_at_a_time_into_one_folder_keep_their_own_results(separately):
    out, _ = separately
    assert totals(out, "bob") == (0, 5) and totals(out, "alice") == (2, 5)
    assert sorted(gradebook(out)) == ["alice", "bob"]


def test_a_student_graded_again_keeps_the_earlier_result_beside_the_new_one(separately):
    out, runs = separately
    assert json.loads((out / "alice" / "earlier-1" / "grade.json").read_text())["scores"]["square"]["score"] == 3
    assert "the earlier result is kept in" in runs[2].stdout


def test_a_submission_graded_alone_is_printed_under_its_student_s_name(separately):
    assert [run.stdout.split(":")[0] for run in separately[1]] == ["bob", "alice", "alice"]


# -- strict, and bad input --------------------------------------------------------------------------
def test_strict_gives_a_submission_whose_cell_raised_a_zero_and_exit_1(built, tmp_path):
    submission = submit(tmp_path / "subs", "alice", built / "solutions" / NOTEBOOK, extra="1 / 0")
    result = grade_cli(built, tmp_path / "results", submission, options=("--strict",))
    assert result.returncode == 1
    assert "alice (cell 4 raised ZeroDivisionError: division by zero (--strict))" in result.stderr.splitlines()[-1]
    assert totals(tmp_path / "results", "alice") == (0, 5)


def test_grade_of_a_missing_submission_exits_2_naming_it(built, tmp_path):
    result = grade_cli(built, tmp_path / "results", tmp_path / "nobody" / NOTEBOOK)
    assert result.returncode == 2 and "no such submission" in result.stderr and "nobody" in result.stderr


@pytest.mark.parametrize("options, message", [(("--jobs", "0"), "--jobs 0: at least 1"),
                                              (("--timeout", "0"), "--timeout 0: a number of seconds > 0"),
                                              (("--roster", "nowhere.csv"), "--roster nowhere.csv: no such file")])
def test_bad_grading_options_exit_2_with_one_line(built, tmp_path, options, message):
    submission = submit(tmp_path / "subs", "alice", built / "student" / NOTEBOOK)
    result = grade_cli(built, tmp_path / "results", submission, options=options)
    assert result.returncode == 2 and result.stderr.count("\n") == 1 and message in result.stderr


def processes_of(student: str) -> list[str]:
    """The processes (a grading process, its kernel) working in ``student``'s temporary folder."""
    found = []
    for proc in Path("/proc").glob("[0-9]*"):
        try:
            where = os.readlink(proc / "cwd") + (proc / "cmdline").read_text()
        except OSError:
            continue
        if f"quadlib-grade-{student}-" in where:
            found.append(proc.name)
    return found


def test_an_interrupted_batch_files_nothing_and_leaves_no_process(built, tmp_path):
    submission = submit(tmp_path / "subs", "stopped", built / "student" / NOTEBOOK, extra="while True:\n    pass")
    command = [sys.executable, "-m", "quadlib", "course", "grade", "--autograder",
               str(built / "autograder" / f"{NAME}.zip"), "--out", str(tmp_path / "results"), str(submission)]
    batch = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    for _ in range(600):
        if processes_of("stopped"):
            break
        time.sleep(0.5)
    time.sleep(5)
    batch.send_signal(signal.SIGINT)
    batch.communicate(timeout=60)
    time.sleep(2)
    assert not processes_of("stopped") and not (tmp_path / "results" / "stopped").exists()
