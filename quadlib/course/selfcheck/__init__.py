"""Self-checks for the notebooks' exercises.

Each notebook has a module here (``quadlib.course.selfcheck.nb01`` ...). A check never
raises: it prints teaching messages (what is wrong and a hint) and returns True
when everything passes, so a stub cell run by a student (or CI) does not stop the
notebook.
"""

from __future__ import annotations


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
