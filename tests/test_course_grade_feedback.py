"""What a student reads when a check fails: the machinery of ``quadlib.course.selfcheck`` (the same for every
exercise) and ``quadlib.course.otter_feedback`` (how otter shows a failed test). An exercise still ``...`` is
told it is not done yet; messages print plain numbers; otter shows a failed check's message and no traceback;
a notebook saved under another name says so in one sentence and still gets its grader."""

import shutil

import nbformat
import numpy as np
import pytest
from nbformat.v4 import new_notebook

from quadlib.course import otter_feedback
from quadlib.course.selfcheck import (CheckFailed, blanks, check_function, is_skeleton, otter_grader, plain,
                                      require)

otter = pytest.importorskip("otter")


def double_check(fn):
    """A check as the notebooks' are: a wrong value, a None, named."""
    def body(report):
        got = fn(3)
        if got is None:
            return report.fail("double returned None: did you forget the `return`?")
        report.expect(got == 6, "double(3) is 6.", f"double(3,) should be 6, got {got!r}.")
    return check_function("double", fn, "double(x)", lambda f: body)


def said(capsys, fn) -> str:
    double_check(fn)
    return capsys.readouterr().out


# -- not done yet ---------------------------------------------------------------------------------
def untouched(x):
    """Twice x."""
    ...


def half_blank(x):
    twice = ...
    return twice + 0


def returns_a_blank(x):
    return ...


def indexes_with_ellipsis(x):
    return np.asarray(x)[..., 0] + np.asarray(x)[...]


def test_a_function_whose_body_is_still_dots_is_a_skeleton():
    assert is_skeleton(untouched) and not is_skeleton(half_blank)


def test_an_ellipsis_that_indexes_an_array_is_not_a_blank():
    assert blanks(indexes_with_ellipsis) == 0 and blanks(half_blank) == 1


def test_an_untouched_exercise_is_told_it_is_not_done_yet(capsys):
    out = said(capsys, untouched)
    assert "double: not done yet." in out and "the body of `untouched` is still `...`" in out
    assert "forget the `return`" not in out


def test_a_blank_that_raises_about_ellipsis_is_told_it_is_not_done_yet(capsys):
    out = said(capsys, half_blank)
    assert "not done yet" in out and "a blank `...` is still in your code" in out


def test_a_skeleton_that_returns_its_blank_is_told_it_is_not_done_yet(capsys):
    out = said(capsys, returns_a_blank)
    assert "not done yet" in out and "`returns_a_blank` still has a blank `...`" in out


def test_dots_passed_in_place_of_a_function_are_told_they_are_not_done_yet(capsys):
    assert "replace the `...` with your function, double(x)" in said(capsys, ...)


def test_a_finished_but_wrong_function_gets_the_check_s_own_message(capsys):
    out = said(capsys, lambda x: x + 2)
    assert "double: not yet." in out and "should be 6, got 5" in out


# -- plain numbers --------------------------------------------------------------------------------
def test_messages_print_numpy_scalars_as_plain_numbers(capsys):
    out = said(capsys, lambda x: np.float64(x) * 3)
    assert "got 9.0" in out and "np.float64" not in out


def test_a_call_with_one_argument_is_printed_without_a_trailing_comma():
    assert plain("hertz_of(0.12,) returned None; (3,) stays a tuple") == "hertz_of(0.12) returned None; (3,) stays a tuple"


# -- what otter shows -------------------------------------------------------------------------------
def test_require_raises_a_check_failed_carrying_the_report():
    with pytest.raises(CheckFailed) as failed:
        require(double_check, lambda x: x + 2)
    assert failed.value.report.startswith("double: not yet.")


def test_otter_shows_a_failed_check_s_message_first_and_no_traceback():
    passed, text = otter_feedback.run_doctest("units 0", ">>> require(double_check, lambda x: x + 2)\n",
                                              {"require": require, "double_check": double_check})
    assert not passed and text.startswith("double: not yet.") and "Traceback" not in text


def test_otter_shows_a_plain_assert_by_its_message():
    passed, text = otter_feedback.run_doctest("t 0", '>>> assert 1 == 2, "one is not two"\n', {})
    assert not passed and text.strip() == "one is not two"


def test_a_function_that_is_not_defined_gets_one_line_with_a_hint():
    passed, text = otter_feedback.run_doctest("t 0", ">>> require(double_check, double)\n",
                                              {"require": require, "double_check": double_check})
    assert not passed and "raised NameError: name 'double' is not defined (run the cells above" in text
    assert text.count("\n") == 1


def test_a_passing_test_reports_nothing():
    assert otter_feedback.run_doctest("t 0", ">>> require(double_check, lambda x: 2 * x)\n",
                                      {"require": require, "double_check": double_check}) == (True, "")


def test_the_feedback_is_installed_in_otter_s_ok_tests():
    from otter.test_files import ok_test
    assert otter_feedback.install() and ok_test.run_doctest is otter_feedback.run_doctest


# -- a renamed notebook ----------------------------------------------------------------------------
def edition(path):
    nb = new_notebook()
    nb.metadata["otter"] = {"OK_FORMAT": True, "tests": {}}
    nbformat.write(nb, path)


def test_a_notebook_under_its_own_name_gets_its_grader_silently(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("JPY_SESSION_NAME", raising=False)
    edition(tmp_path / "01-synthetic.ipynb")
    assert isinstance(otter_grader("01-synthetic.ipynb"), otter.Notebook) and capsys.readouterr().out == ""


def test_a_renamed_notebook_says_so_in_one_sentence_and_gets_its_grader(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("JPY_SESSION_NAME", raising=False)
    edition(tmp_path / "01-synthetic.ipynb")
    shutil.move(tmp_path / "01-synthetic.ipynb", tmp_path / "01-synthetic-Copy1.ipynb")
    grader = otter_grader("01-synthetic.ipynb")
    out = capsys.readouterr().out
    assert out.count("\n") == 1 and out.startswith("This notebook is saved as 01-synthetic-Copy1.ipynb, not as "
                                                   "01-synthetic.ipynb")
    assert grader._notebook == "01-synthetic-Copy1.ipynb"
