"""Self-checks for the notebooks' exercises.

Each notebook has a module here (``quadlib.course.selfcheck.nb01`` ...). A check never
raises: it prints teaching messages (what is wrong and a hint) and returns True
when everything passes, so a stub cell run by a student (or CI) does not stop the
notebook.
"""

from __future__ import annotations

import contextlib
import io


class Report:
    """Collects the outcome of one exercise's checks and prints them."""

    def __init__(self, title: str):
        self.title = title
        self.problems: list[str] = []
        self.passed: list[str] = []

    def expect(self, ok: bool, success: str, failure: str) -> bool:
        (self.passed.append(success) if ok else self.problems.append(failure))
        return bool(ok)

    def fail(self, message: str) -> bool:
        self.problems.append(message)
        return False

    def finish(self) -> bool:
        if self.problems:
            print(f"{self.title}: not yet.")
            for message in self.problems:
                print(f"  - {message}")
            return False
        print(f"{self.title}: all {len(self.passed)} checks passed.")
        for message in self.passed:
            print(f"  + {message}")
        return True


def run_check(title: str, body) -> bool:
    """Run ``body(report)``; an exception inside the student's code becomes a message."""
    report = Report(title)
    try:
        body(report)
    except NotImplementedError:
        report.fail("the function still raises NotImplementedError: replace the stub with your code.")
    except Exception as exc:  # the student's code crashed: say how, don't stop the notebook
        report.fail(f"your code raised {type(exc).__name__}: {exc}")
    return report.finish()


def check_function(title: str, fn, signature: str, make_body) -> bool:
    """Check a student's function: ``make_body(fn)`` gives the checks, run by ``run_check``.

    Something that is not a function (a student who passed its result, say) gets a
    message that shows the expected ``signature`` instead of a crash.
    """
    if not callable(fn):
        return run_check(title, lambda report: report.fail(
            f"pass the function itself, {signature}, not {type(fn).__name__}."))
    return run_check(title, make_body(fn))


def yours_or_reference(name: str, fn, reference, check):
    """The function the cells below an exercise use: the student's ``fn`` once ``check(fn)`` passes, else ``reference``.

    ``check`` is the exercise's self-check (it prints a report and returns True when all
    passes); here it runs quietly, and one line says which implementation the notebook goes on
    with. So a student edition left untouched (its stubs return ``None``) still runs top to
    bottom, on the reference implementation, and says so.
    """
    quiet = io.StringIO()
    with contextlib.redirect_stdout(quiet):
        try:
            ok = callable(fn) and bool(check(fn))
        except Exception:  # a check never raises; a crashing student function just fails it
            ok = False
    if ok:
        print(f"{name}: your implementation passes its checks; the cells below use it.")
        return fn
    print(f"{name}: your implementation is not finished (or fails its checks), so the cells below use "
          f"the reference implementation. Run the check cell above to see what is missing.")
    return reference


def require(check, fn, *args, **kwargs) -> None:
    """Run ``check(fn, ...)`` silently; raise ``AssertionError`` carrying its report when it fails.

    The graded test cells use this form: an otter test case must print nothing when it passes
    (its doctest expects no output), and a failing one shows the check's teaching messages.
    """
    report = io.StringIO()
    with contextlib.redirect_stdout(report):
        ok = bool(check(fn, *args, **kwargs))
    if not ok:
        raise AssertionError("\n" + report.getvalue().rstrip())
