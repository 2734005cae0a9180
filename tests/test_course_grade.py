"""``quadlib.course.grade``'s bookkeeping, without otter runs: who a submission belongs to, where its result is
filed (an earlier one is kept), the gradebook, the summary, what a results.json's failed checks say, and which
cells of a submission raised (``quadlib.course.otter_run.raised_cells``). The real runs are
tests/test_course_grade_runs.py."""

import csv
import json
import zipfile

import nbformat
import pytest
from nbformat.v4 import new_code_cell as code, new_markdown_cell as md, new_notebook, new_output

from quadlib.course.grade import (GRADEBOOK, Graded, autograder_questions, failed_checks, failed_messages,
                                  file_result, question_scores, student_names, summary, write_gradebook)
from quadlib.course.otter_run import _extra_files, raised_cells
from quadlib.errors import ConfigError

NAME = "01-synthetic.ipynb"


def record(student, scores, status="graded", **more) -> Graded:
    return Graded(student, f"/subs/{student}/{NAME}", "01-synthetic", status, scores, **more)


def filed(out, graded: Graded):
    folder = out / graded.student
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "grade.json").write_text(json.dumps(graded.to_json()))


# -- who submitted what --------------------------------------------------------------------------
def test_a_submission_belongs_to_the_student_named_by_its_folder(tmp_path):
    assert student_names([tmp_path / "alice" / NAME, tmp_path / "bob" / NAME]) == ["alice", "bob"]


def test_a_submission_graded_alone_still_belongs_to_its_folder_s_student(tmp_path):
    assert student_names([tmp_path / "alice" / NAME]) == ["alice"]


def test_two_submissions_of_one_folder_are_refused_naming_the_student(tmp_path):
    with pytest.raises(ConfigError, match="two submissions belong to alice"):
        student_names([tmp_path / "alice" / NAME, tmp_path / "alice" / "01-synthetic-Copy1.ipynb"])


def test_a_roster_names_the_student_of_each_file(tmp_path):
    (tmp_path / "roster.csv").write_text("file,student\nsubs/a.ipynb,alice\nsubs/b.ipynb,bob\n")
    submissions = [tmp_path / "subs" / "b.ipynb", tmp_path / "subs" / "a.ipynb"]
    assert student_names(submissions, tmp_path / "roster.csv") == ["bob", "alice"]


def test_a_submission_missing_from_the_roster_is_refused_naming_it(tmp_path):
    (tmp_path / "roster.csv").write_text("file,student\nsubs/a.ipynb,alice\n")
    with pytest.raises(ConfigError, match=r"names no student for .*c\.ipynb"):
        student_names([tmp_path / "subs" / "c.ipynb"], tmp_path / "roster.csv")


def test_a_roster_without_its_header_is_refused(tmp_path):
    (tmp_path / "roster.csv").write_text("subs/a.ipynb,alice\n")
    with pytest.raises(ConfigError, match="a CSV with a header row 'file,student'"):
        student_names([tmp_path / "subs" / "a.ipynb"], tmp_path / "roster.csv")


def test_a_student_name_that_is_not_a_folder_name_is_refused(tmp_path):
    (tmp_path / "roster.csv").write_text("file,student\na.ipynb,../eve\n")
    with pytest.raises(ConfigError, match="cannot name a student's results folder"):
        student_names([tmp_path / "a.ipynb"], tmp_path / "roster.csv")


# -- filing a result -------------------------------------------------------------------------------
def new_result(tmp_path, text):
    made = tmp_path / "made"
    made.mkdir(exist_ok=True)
    (made / "results.json").write_text(text)
    return made


def test_a_first_result_is_filed_in_the_student_s_folder(tmp_path):
    folder, earlier = file_result(new_result(tmp_path, "first"), tmp_path / "out" / "alice")
    assert (folder / "results.json").read_text() == "first" and earlier is None


def test_an_earlier_result_is_kept_beside_the_new_one(tmp_path):
    file_result(new_result(tmp_path, "first"), tmp_path / "out" / "alice")
    folder, earlier = file_result(new_result(tmp_path, "second"), tmp_path / "out" / "alice")
    assert (folder / "results.json").read_text() == "second"
    assert earlier == folder / "earlier-1" and (earlier / "results.json").read_text() == "first"


def test_each_earlier_result_gets_its_own_folder(tmp_path):
    for text in ("first", "second", "third"):
        folder, _ = file_result(new_result(tmp_path, text), tmp_path / "out" / "alice")
    assert [(folder / f"earlier-{n}" / "results.json").read_text() for n in (1, 2)] == ["first", "second"]


# -- the lines, the gradebook and the summary -------------------------------------------------------
def test_the_printed_line_starts_with_the_student_s_name_and_lists_the_cells_that_raised(tmp_path):
    graded = record("alice", {"double": (2, 2)}, raised=[{"cell": 4, "first_line": "1 / 0",
                                                          "error": "ZeroDivisionError: division by zero"}])
    graded.folder = tmp_path / "alice"
    line = graded.line()
    assert line.startswith("alice: 2 / 2") and "cell 4 raised ZeroDivisionError: division by zero" in line


def test_a_cell_that_raised_under_strict_scores_zero_and_says_why():
    graded = record("alice", {"double": (2, 2)}, strict=True,
                    raised=[{"cell": 4, "first_line": "1 / 0", "error": "ZeroDivisionError: division by zero"}])
    assert not graded.counted and graded.why_zero() == "cell 4 raised ZeroDivisionError: division by zero (--strict)"


def test_the_gradebook_has_a_row_per_student_with_each_question_the_total_and_the_reason(tmp_path):
    filed(tmp_path, record("alice", {"double": (2, 2), "square": (1.5, 3)}))
    filed(tmp_path, record("bob", {"double": (0, 2), "square": (0, 3)}, status="timed out",
                           reason="timed out after 600 s (stopped)"))
    with write_gradebook(tmp_path).open() as handle:
        rows = list(csv.DictReader(handle))
    assert [(r["student"], r["double"], r["square"], r["total"], r["max"], r["reason"]) for r in rows] == [
        ("alice", "2", "1.5", "3.5", "5", ""), ("bob", "0", "0", "0", "5", "timed out after 600 s (stopped)")]


def test_the_gradebook_is_rewritten_from_every_student_in_the_folder(tmp_path):
    filed(tmp_path, record("alice", {"double": (2, 2)}))
    write_gradebook(tmp_path)
    filed(tmp_path, record("bob", {"double": (1, 2)}))
    write_gradebook(tmp_path)
    assert [r["student"] for r in csv.DictReader((tmp_path / GRADEBOOK).open())] == ["alice", "bob"]


def test_the_summary_gives_each_question_s_mean_and_the_checks_that_failed_most(tmp_path):
    often, once = "the body of `double` is still `...`", "square(3) is 9"
    filed(tmp_path, record("alice", {"double": (2, 2), "square": (0, 3)}, failed={"square": [once]}))
    filed(tmp_path, record("bob", {"double": (0, 2), "square": (0, 3)}, failed={"double": [often]}))
    filed(tmp_path, record("carol", {"double": (0, 2), "square": (3, 3)}, failed={"double": [often, often]}))
    lines = summary(tmp_path).splitlines()
    assert "double    0.67 / 2" in lines and "square    1.00 / 3" in lines
    assert lines.index(f"  2: double: {often}") < lines.index(f"  1: square: {once}")


# -- what otter wrote ------------------------------------------------------------------------------
OUTPUT = """units results:
    units - 1 result:
        ❌ Test case failed
        hertz_of: not yet.
          - one cycle is 2 pi rad: divide by 2 * pi as well.

    units - 2 result:
        ✅ Test case passed

    units - 3 result:
        ❌ Test case failed
        cycle_length(frequency) raised NameError: name 'cycle_length' is not defined"""


def test_the_failed_checks_messages_are_read_from_a_question_s_output():
    assert failed_messages(OUTPUT) == ["one cycle is 2 pi rad: divide by 2 * pi as well.",
                                       "cycle_length(frequency) raised NameError: name 'cycle_length' is not defined"]


def test_failed_checks_are_read_for_the_questions_short_of_full_marks(tmp_path):
    path = tmp_path / "results.json"
    path.write_text(json.dumps({"tests": [{"name": "Public Tests"},
                                          {"name": "units", "score": 1, "max_score": 3, "output": OUTPUT},
                                          {"name": "double", "score": 2, "max_score": 2, "output": ""}]}))
    assert list(failed_checks(path)) == ["units"]


def test_question_scores_leave_out_otter_s_public_tests_row(tmp_path):
    path = tmp_path / "results.json"
    path.write_text(json.dumps({"tests": [{"name": "Public Tests"}, {"name": "double", "score": 0, "max_score": 2.0}]}))
    assert question_scores(path) == {"double": (0.0, 2.0)}


def test_an_autograder_s_questions_and_points_are_read_from_its_test_files(tmp_path):
    path = tmp_path / "autograder.zip"
    with zipfile.ZipFile(path, "w") as zipped:
        zipped.writestr("tests/double.py", "OK_FORMAT = True\n\ntest = {'name': 'double', 'points': 2, 'suites': "
                                           "[{'cases': [{'code': '>>> 1'}, {'code': '>>> 2'}]}]}\n")
        zipped.writestr("tests/square.py", "OK_FORMAT = True\n\ntest = {'name': 'square', 'points': [1, 2], "
                                           "'suites': [{'cases': [{'code': '>>> 1'}, {'code': '>>> 2'}]}]}\n")
    assert autograder_questions(path) == {"double": 2.0, "square": 3.0}


def test_the_cells_that_raised_are_numbered_in_the_submission_past_the_cells_otter_added():
    submitted = new_notebook(cells=[md("# Title"), code("x = 1"), code("1 / 0"), code("y = 2")])
    executed = nbformat.reads(nbformat.writes(submitted), as_version=4)
    executed.cells.insert(0, code("import sys\nsys.path.append('.')"))
    executed.cells[3].outputs = [new_output("error", ename="ZeroDivisionError", evalue="division by zero",
                                            traceback=[])]
    assert raised_cells(submitted, executed) == [{"cell": 3, "first_line": "1 / 0",
                                                   "error": "ZeroDivisionError: division by zero"}]


def test_the_files_beside_a_submission_are_its_folder_s_top_level_files_without_notebooks(tmp_path):
    # otter 7.0.0 cannot copy a file of a subfolder (it makes the folder in the wrong place and fails)
    (tmp_path / "01-x.ipynb").write_text("{}")
    (tmp_path / "02-y.ipynb").write_text("{}")
    (tmp_path / "data.csv").write_text("1,2\n")
    (tmp_path / "figures").mkdir()
    (tmp_path / "figures" / "nb01-a.svg").write_text("<svg/>")
    assert _extra_files(tmp_path, tmp_path / "01-x.ipynb") == ["data.csv"]
