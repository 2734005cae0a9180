"""otter's tests report a failed check by its teaching message, not by doctest's traceback (otter-grader 7.0).

otter runs each test case of an OK-format test file as a doctest (``otter.test_files.ok_test.run_doctest``)
and shows doctest's verbose report: the example, "Expecting nothing", a traceback of about 15 lines through
doctest and ``require``, and only then the check's message. ``install()`` puts in its place a function that
runs the same doctest and reports, for a failed example:

- a check's ``CheckFailed`` (raised by ``quadlib.course.selfcheck.require``): the check's report alone;
- a plain ``assert`` of a test: its message (else the line that failed);
- another exception: one line, the example and the exception (``NameError`` gets a hint);
- printed output where none was expected: doctest's own "Expected nothing / Got".

Passing and failing, and so the points, are otter's as before; so is the "Test case failed" line above the
report. This module is the course's one use of a private API of otter: ``install()`` checks the version it
was written for and leaves otter as it is on any other.
"""

from __future__ import annotations

import contextlib
import doctest
import io

WRITTEN_FOR = "7.0."  # otter-grader's version whose ok_test.run_doctest this replaces


class TeachingRunner(doctest.DocTestRunner):
    """A doctest runner whose failure reports are what a student reads first."""

    def report_start(self, out, test, example):
        pass

    def report_success(self, out, test, example, got):
        pass

    def report_failure(self, out, test, example, got):
        out(f"{example.source.strip()}\n" + self._checker.output_difference(example, got, self.optionflags))

    def report_unexpected_exception(self, out, test, example, exc_info):
        out(teaching_message(example.source.strip(), exc_info[1]) + "\n")


def teaching_message(source: str, exc: BaseException) -> str:
    """What a student reads for the exception ``exc`` raised by the test line ``source``."""
    report = getattr(exc, "report", None)
    if report:
        return report.rstrip()
    if isinstance(exc, AssertionError):
        return str(exc).strip() or f"{source} failed"
    text = f"{source} raised {type(exc).__name__}: {exc}"
    if isinstance(exc, NameError):
        text += (" (run the cells above it first, from the top: Run > Run All Above Selected Cell; "
                 "and keep the exercise's names as they are)")
    return text


def run_doctest(name: str, doctest_string: str, global_environment: dict) -> tuple[bool, str]:
    """otter's ``run_doctest``, reporting with ``TeachingRunner``: (passed, the report of what failed)."""
    from otter.utils import hide_outputs

    examples = doctest.DocTestParser().parse(doctest_string, name)
    test = doctest.DocTest([e for e in examples if isinstance(e, doctest.Example)], global_environment, name,
                           None, None, doctest_string)
    runner = TeachingRunner(verbose=False)
    report = io.StringIO()
    with contextlib.redirect_stdout(report), contextlib.redirect_stderr(report), hide_outputs():
        failed, _ = runner.run(test, out=report.write, clear_globs=False)
    return (True, "") if failed == 0 else (False, report.getvalue())


def install() -> bool:
    """Make otter's OK tests report with ``run_doctest`` above; False (otter untouched) if otter is missing
    or not the version this was written for."""
    try:
        import otter
        from otter.test_files import ok_test
    except ImportError:
        return False
    if not str(getattr(otter, "__version__", "")).startswith(WRITTEN_FOR) or not hasattr(ok_test, "run_doctest"):
        return False
    ok_test.run_doctest = run_doctest
    return True
