"""Self-checks for the notebooks' exercises.

Each notebook has a module here (``quadlib.course.selfcheck.nb01`` ...). A check never
raises: it prints teaching messages (what is wrong and a hint) and returns True
when everything passes, so a stub cell run by a student (or CI) does not stop the
notebook.

The machinery here is the same for every exercise:

- an exercise still ``...`` is told it is not done yet, whatever its check: a function whose body is
  still ``...``, one that still holds a blank ``x = ...`` and fails (a ``TypeError`` about 'ellipsis', a
  ``...`` or ``None`` returned), or ``...`` passed instead of a function;
- messages print plain numbers (``0.5``, not ``np.float64(0.5)``; ``f(0.12)``, not ``f(0.12,)``);
- ``require`` is the graded form (otter's tests): silent when the check passes, else it raises
  ``CheckFailed`` carrying the report, which otter shows alone (``quadlib.course.otter_feedback``);
- ``otter_grader`` is the first cell of a student edition: otter's ``grader``, also when the notebook
  was saved under another name (one sentence says so, and the checks work).
"""

from __future__ import annotations

import ast
import contextlib
import dis
import glob
import inspect
import io
import os
import re
import sys
import textwrap
import types

NOT_DONE = "not done yet"
_NUMPY_SCALAR = re.compile(r"\bnp\.(?:float|int|uint|complex)(?:16|32|64|128)?\(([^()]*)\)")
_NUMPY_BOOL = re.compile(r"\bnp\.(True|False)_")
_NUMPY_STR = re.compile(r"\bnp\.str_\(('[^']*'|\"[^\"]*\")\)")
_CALL_COMMA = re.compile(r"(\w\()([^()]*?),\)")


def plain(message: str) -> str:
    """``message`` with numpy's scalar reprs as plain numbers and one-argument calls without a trailing comma."""
    message = _NUMPY_SCALAR.sub(r"\1", str(message))
    message = _NUMPY_STR.sub(r"\1", _NUMPY_BOOL.sub(r"\1", message))
    return _CALL_COMMA.sub(r"\1\2)", message)


class Report:
    """Collects the outcome of one exercise's checks and prints them."""

    def __init__(self, title: str):
        self.title = title
        self.problems: list[str] = []
        self.passed: list[str] = []
        self.unfinished = False

    def expect(self, ok: bool, success: str, failure: str) -> bool:
        (self.passed.append(plain(success)) if ok else self.problems.append(plain(failure)))
        return bool(ok)

    def fail(self, message: str) -> bool:
        self.problems.append(plain(message))
        return False

    def not_done(self, message: str) -> bool:
        """The exercise is not written yet: ``message`` says what is left, in place of every other problem."""
        self.problems, self.unfinished = [plain(message)], True
        return False

    def finish(self) -> bool:
        if self.problems:
            print(f"{self.title}: {NOT_DONE}." if self.unfinished else f"{self.title}: not yet.")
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
    _run(report, body)
    return report.finish()


def _run(report: Report, body) -> None:
    try:
        body(report)
    except NotImplementedError:
        report.not_done("the function still raises NotImplementedError: replace the stub with your code.")
    except Exception as exc:  # the student's code crashed: say how, don't stop the notebook
        if "ellipsis" in str(exc).lower():
            report.not_done(f"a blank `...` is still in your code ({type(exc).__name__}: {exc}): "
                            "fill it in, then run this cell again.")
        else:
            report.fail(f"your code raised {type(exc).__name__}: {exc}")


def check_function(title: str, fn, signature: str, make_body) -> bool:
    """Check a student's function: ``make_body(fn)`` gives the checks, run by ``run_check``.

    Something that is not a function (a student who passed its result, say) gets a
    message that shows the expected ``signature`` instead of a crash.
    """
    report = Report(title)
    if fn is Ellipsis:
        report.not_done(f"replace the `...` with your function, {signature}.")
    elif not callable(fn):
        report.fail(f"pass the function itself, {signature}, not {type(fn).__name__}.")
    elif is_skeleton(fn):
        report.not_done(f"the body of {_name(fn)} is still `...`: write its code, then run this cell again.")
    else:
        _run(report, make_body(fn))
        if report.problems and not report.unfinished and blanks(fn):
            report.not_done(f"{_name(fn)} still has a blank `...`: fill in each one, then run this cell again.")
    return report.finish()


def _name(fn) -> str:
    return f"`{getattr(fn, '__name__', 'your function')}`"


def _function_node(fn):
    """The ``def`` of ``fn`` in its source (a notebook cell's too), or None where there is no source (and for
    a lambda, whose source is the line around it)."""
    if getattr(fn, "__name__", "<lambda>") == "<lambda>":
        return None
    try:
        tree = ast.parse(textwrap.dedent(inspect.getsource(fn)))
    except (OSError, TypeError, SyntaxError, IndentationError):
        return None
    return next((node for node in ast.walk(tree) if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))), None)


def is_skeleton(fn) -> bool:
    """Is ``fn``'s body nothing but a docstring and ``...`` (or ``pass``)? An untouched exercise."""
    node = _function_node(fn)
    if node is not None:
        body = node.body[1:] if ast.get_docstring(node) is not None else node.body
        return all(isinstance(s, ast.Pass) or (isinstance(s, ast.Expr) and isinstance(s.value, ast.Constant)
                                               and s.value.value is Ellipsis) for s in body)
    code = getattr(fn, "__code__", None)
    if not isinstance(code, types.CodeType) or code.co_name == "<lambda>":
        return False
    busy = [i for i in dis.get_instructions(code) if i.opname not in ("RESUME", "NOP", "CACHE")]
    return all(i.opname in ("LOAD_CONST", "RETURN_VALUE", "RETURN_CONST") and
               (i.opname == "RETURN_VALUE" or i.argval is None) for i in busy)


def blanks(fn) -> int:
    """How many blanks ``...`` are left in ``fn`` (an Ellipsis used to index an array, ``a[..., 0]``, is not one)."""
    node = _function_node(fn)
    if node is not None:
        indexing = {id(n) for sub in ast.walk(node) if isinstance(sub, ast.Subscript) for n in ast.walk(sub.slice)}
        return sum(1 for n in ast.walk(node) if isinstance(n, ast.Constant) and n.value is Ellipsis
                   and id(n) not in indexing)
    code, count = getattr(fn, "__code__", None), 0
    todo = [code] if isinstance(code, types.CodeType) else []
    while todo:
        code = todo.pop()
        todo += [c for c in code.co_consts if isinstance(c, types.CodeType)]
        ops = [i for i in dis.get_instructions(code) if i.opname != "CACHE"]
        count += sum(1 for i, op in enumerate(ops) if op.opname == "LOAD_CONST" and op.argval is Ellipsis
                     and not (i + 1 < len(ops) and ops[i + 1].opname.endswith("SUBSCR")))
    return count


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
        raise CheckFailed(report.getvalue())


class CheckFailed(AssertionError):
    """A graded check that failed; ``report`` is what the check printed (its teaching messages)."""

    def __init__(self, report: str):
        self.report = report.strip()
        super().__init__("\n" + self.report)


def _this_notebook(expected: str) -> str | None:
    """The notebook this kernel runs, when it is not saved as ``expected``: Jupyter's session path, else the
    newest notebook beside it with otter's tests in its metadata (a renamed or duplicated copy has them)."""
    session = os.environ.get("JPY_SESSION_NAME", "")
    if session.endswith(".ipynb") and os.path.isfile(session):
        return session
    import nbformat

    def has_tests(path):
        try:
            return "tests" in nbformat.read(path, as_version=4).metadata.get("otter", {})
        except Exception:  # not a notebook nbformat can read
            return False
    found = sorted((p for p in glob.glob("*.ipynb") if p != expected and has_tests(p)), key=os.path.getmtime)
    return found[-1] if found else None


def otter_grader(name: str):
    """otter's ``grader`` (``otter.Notebook``) for a student edition saved as ``name``: the first cell's.

    Saved under another name (renamed, or JupyterLab's Duplicate), the notebook says so in one sentence
    and the checks still work, with the tests in the copy's metadata. It also makes otter report a failed
    check by its message (``quadlib.course.otter_feedback``).
    """
    import otter

    from quadlib.course import otter_feedback
    otter_feedback.install()
    if os.path.isfile(name):
        return otter.Notebook(name)
    found = _this_notebook(name)
    saved = f"is saved as {os.path.basename(found)}" if found else "is not saved"
    print(f"This notebook {saved}, not as {name}: the checks work, but save it as {name} (File > Rename) "
          f"before you hand it in.")
    return otter.Notebook(found)


if "otter" in sys.modules:  # a notebook's kernel, or otter grading one: failed checks report their message
    from quadlib.course import otter_feedback as _feedback
    _feedback.install()
