"""The course's notebooks as otter masters, their student editions, and how both grade.

Each master (notebooks/NN-name.ipynb) starts with the ASSIGNMENT CONFIG raw cell, asks at least 2
auto-graded exercises (the course at least 25), 3 predictions and a questionnaire of 5 questions graded
by hand. Its student edition, built once per session by ``quadlib course build``, keeps no solution
line and no questionnaire answer, never names a library function that solves one of its exercises
(``quadlib.course.selfcheck.nbNN.SOLVED_BY``), and every relative link and image of both editions leads to a
file of the build (docs/, figures/ copied beside them). Graded with its autograder (``otter run``, strict: a
cell that raises fails), the master's solutions score full marks on every exercise and the untouched
student edition runs to the end and scores 0 on every exercise. Grading runs every notebook again:
two at a time, and each run's time is printed.

``QUADLIB_COURSE_MASTERS=FOLDER`` points these tests at other masters (a branch's, a synthetic one).
"""

import importlib
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import pytest

from quadlib.course.build import PREDICTION_MARK, broken_links, marker, read_master, relative_links
from quadlib.course.grade import question_scores
from quadlib.errors import ConfigError

REPO = Path(__file__).resolve().parent.parent
MASTERS_DIR = Path(os.environ.get("QUADLIB_COURSE_MASTERS", REPO / "notebooks"))
MASTERS = sorted(MASTERS_DIR.glob("[0-9][0-9]-*.ipynb"))
MIN_EXERCISES, MIN_PREDICTIONS, MIN_QUESTIONNAIRE, MIN_COURSE_EXERCISES = 2, 3, 5, 25
POINTS = range(2, 6)  # the conventions: 2-5 points per exercise
JOBS = 2  # notebooks built or graded at once (the machines have 2 cores)
each_master = pytest.mark.parametrize("path", MASTERS, ids=lambda path: path.stem)
IDENTIFIER = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
SOLUTION_LINE = re.compile(r"^\s*#\s*(BEGIN|END) SOLUTION\b")
SOLUTION_SUFFIX = re.compile(r"#\s*SOLUTION\s*$")  # a one-line blank: otter keeps ``name = ...``


def master(path):
    try:
        return read_master(path)
    except ConfigError as exc:
        pytest.fail(str(exc))


def cells(path):
    return nbformat.read(path, as_version=4).cells


# -- the masters ---------------------------------------------------------------------------------
@each_master
def test_starts_with_the_assignment_config_raw_cell(path):
    first = cells(path)[0]
    assert first.cell_type == "raw" and first.source.startswith("# ASSIGNMENT CONFIG"), \
        f"{path.name}: the first cell must be the raw '# ASSIGNMENT CONFIG' cell (docs: the course conventions)"


@each_master
def test_asks_at_least_two_auto_graded_exercises(path):
    names = [q.name for q in master(path).exercises]
    assert len(names) >= MIN_EXERCISES, f"{path.name}: {len(names)} auto-graded exercises {names}"


@each_master
def test_each_exercise_is_worth_two_to_five_points(path):
    off = {q.name: q.points for q in master(path).exercises if q.points not in POINTS}
    assert not off, f"{path.name}: exercises outside 2-5 points: {off}"


@each_master
def test_question_names_are_unique_identifiers(path):
    names = [q.name for q in master(path).questions]
    assert len(set(names)) == len(names) and all(IDENTIFIER.match(n) for n in names), f"{path.name}: {names}"


@each_master
def test_asks_at_least_three_predictions(path):
    assert master(path).predictions >= MIN_PREDICTIONS, \
        f"{path.name}: {master(path).predictions} markdown cells start with {PREDICTION_MARK!r}"


@each_master
def test_every_prediction_is_followed_by_a_cell_for_the_student_s_prediction(path):
    nb = cells(path)
    bare = [i for i, cell in enumerate(nb[:-1]) if cell.cell_type == "markdown"
            and cell.source.lstrip().startswith(PREDICTION_MARK)
            and not (nb[i + 1].cell_type == "markdown" and nb[i + 1].source.lstrip().startswith("*Your prediction:*"))]
    assert not bare, f"{path.name}: predictions in cells {bare} are not followed by a '*Your prediction:*' cell"


@each_master
def test_ends_with_a_questionnaire_of_at_least_five_questions(path):
    quiz = master(path).questionnaire
    assert len(quiz) >= MIN_QUESTIONNAIRE, f"{path.name}: {len(quiz)} manual questions"


def test_the_course_asks_at_least_25_auto_graded_exercises():
    counts = {path.stem: len(master(path).exercises) for path in MASTERS}
    assert sum(counts.values()) >= MIN_COURSE_EXERCISES, f"auto-graded exercises per notebook: {counts}"


# -- the student editions ----------------------------------------------------------------------
def solution_lines(path) -> set[str]:
    """The lines otter must remove: inside the ``# BEGIN/END SOLUTION`` comments of a solution cell and its
    lines ending in ``# SOLUTION`` (the whole cell if it has neither), and the answer cells of manual
    questions; minus lines the master also has outside its solutions (a ``return`` a given cell has too)
    and blank ones."""
    inside, outside, in_solution = set(), set(), False
    for cell in cells(path):
        mark = marker(cell)
        if mark is not None:
            in_solution = mark == ("BEGIN", "SOLUTION") if mark[1] == "SOLUTION" else in_solution
            continue
        lines = cell.source.splitlines()
        if not in_solution:
            outside.update(line.strip() for line in lines)
            continue
        if cell.cell_type == "code" and any(SOLUTION_LINE.match(line) or SOLUTION_SUFFIX.search(line)
                                            for line in lines):
            keep = True
            for line in lines:
                if SOLUTION_LINE.match(line):
                    keep = "END" in line
                elif SOLUTION_SUFFIX.search(line):
                    inside.add(line.strip())
                else:
                    (outside if keep else inside).add(line.strip())
        else:
            inside.update(line.strip() for line in lines)
    return {line for line in inside - outside if len(line) > 3}


def quadlib_course(*args) -> tuple[float, str | None]:
    """Run ``quadlib course ARGS``: (seconds, None) or (seconds, its error line)."""
    started = time.perf_counter()
    run = subprocess.run([sys.executable, "-m", "quadlib", "course", *map(str, args)], capture_output=True, text=True)
    error = (run.stderr.strip().splitlines() or ["no message"])[-1] if run.returncode else None
    return time.perf_counter() - started, error


def two_at_a_time(work, jobs) -> list:
    with ThreadPoolExecutor(JOBS) as pool:
        return list(pool.map(work, jobs))


@pytest.fixture(scope="session")
def report(pytestconfig):
    """Print past pytest's capture: the build and grading times belong in CI's log."""
    capture = pytestconfig.pluginmanager.getplugin("capturemanager")

    def say(line: str) -> None:
        with capture.global_and_fixture_disabled():
            print(f"[course editions] {line}", flush=True)
    return say


@pytest.fixture(scope="session")
def editions(tmp_path_factory, report):
    """Each master's editions: {number: the build folder, or the build's error line}. One build of the whole
    course; if it fails, one build per notebook, so that a broken master fails its own tests only."""
    out = tmp_path_factory.mktemp("course-editions")
    seconds, error = quadlib_course("build", "--out", out / "course", "--masters", MASTERS_DIR)
    report(f"built {len(MASTERS)} notebooks in {seconds:.0f} s" + (f": {error}" if error else ""))
    if error is None:
        return {path.name[:2]: out / "course" for path in MASTERS}

    def build(path):
        seconds, error = quadlib_course("build", "--out", out / path.stem, "--masters", MASTERS_DIR,
                                        "--notebooks", path.name[:2])
        report(f"built {path.stem} in {seconds:.0f} s" + (f": {error}" if error else ""))
        return error or out / path.stem
    return dict(zip((path.name[:2] for path in MASTERS), two_at_a_time(build, MASTERS)))


def edition(editions, path, folder="student") -> Path:
    made = editions[path.name[:2]]
    if isinstance(made, str):
        pytest.fail(f"quadlib course build failed: {made}")
    return made / folder / path.name


@each_master
def test_the_student_edition_keeps_no_solution_line(editions, path):
    student = {line.strip() for cell in cells(edition(editions, path)) for line in cell.source.splitlines()}
    left = sorted(solution_lines(path) & student)
    assert not left, f"{path.name}: the student edition still has solution lines {left[:5]}"


@each_master
def test_the_student_edition_has_no_solution_markers_or_outputs(editions, path):
    nb = cells(edition(editions, path))
    assert not [c for c in nb if "BEGIN SOLUTION" in c.source or "END SOLUTION" in c.source]
    assert not [c for c in nb if c.cell_type == "code" and c.outputs]


@each_master
@pytest.mark.parametrize("folder", ["student", "solutions"])
def test_every_relative_link_and_image_of_an_edition_resolves_beside_it(editions, path, folder):
    made = edition(editions, path, folder)
    assert len(relative_links(made)) == len(relative_links(path)), f"{made.name}: the edition lost links"
    assert not broken_links(made), f"{folder}/{made.name}: links to nothing {broken_links(made)}"


def mentions(cell, name: str) -> bool:
    """A code cell that has ``name`` as a word, or a markdown cell that has it in a code span (`...`): prose
    may say "targets" as an English word, not `targets` as a function's name."""
    word = re.compile(rf"\b{re.escape(name)}\b")
    if cell.cell_type == "code":
        return bool(word.search(cell.source))
    return any(word.search(span) for span in re.findall(r"`([^`]+)`", cell.source))


@each_master
def test_the_student_edition_never_names_a_function_that_solves_an_exercise(editions, path):
    module = importlib.import_module(f"quadlib.course.selfcheck.nb{path.name[:2]}")
    if not hasattr(module, "SOLVED_BY"):
        pytest.skip(f"{module.__name__} declares no SOLVED_BY yet (the names of the library functions that "
                    "solve its exercises)")
    found = {name: i for i, cell in enumerate(cells(edition(editions, path))) for name in module.SOLVED_BY
             if mentions(cell, name)}
    assert not found, f"{path.name}: the student edition names {found} (name: cell), which solve its exercises"


# -- grading -------------------------------------------------------------------------------------
@pytest.fixture(scope="session")
def grades(editions, request, tmp_path_factory, report):
    """{(number, "solutions" | "student"): the per-question scores, or the error line of the run}, by
    ``quadlib course grade --strict`` (a cell that raises stops the run), for the masters this session
    tests, two at a time."""
    wanted = {item.callspec.params["path"] for item in request.session.items
              if "grades" in getattr(item, "fixturenames", ()) and hasattr(item, "callspec")}
    jobs = [(path, folder) for path in MASTERS if path in wanted and not isinstance(editions[path.name[:2]], str)
            for folder in ("solutions", "student")]
    out = tmp_path_factory.mktemp("course-grades")

    def grade(job):
        path, folder = job
        results = out / f"{path.stem}-{folder}"
        seconds, error = quadlib_course("grade", "--strict", "--autograder", edition(editions, path, "autograder")
                                        .with_suffix(".zip"), "--out", results, edition(editions, path, folder))
        report(f"graded {path.stem} ({folder}) in {seconds:.0f} s" + (f": {error}" if error else ""))
        return error or question_scores(results / folder / "results.json")  # the student: the folder's name
    started = time.perf_counter()
    runs = two_at_a_time(grade, jobs)
    report(f"graded {len(jobs)} editions in {time.perf_counter() - started:.0f} s")
    return {(path.name[:2], folder): run for (path, folder), run in zip(jobs, runs)}


def graded(grades, editions, path, folder) -> dict:
    edition(editions, path)  # fails with the build's error, if the build failed
    run = grades[(path.name[:2], folder)]
    if isinstance(run, str):
        pytest.fail(f"{path.name}: grading the {folder} edition stopped: {run}")
    return run


@each_master
def test_grading_scores_every_exercise_of_the_master(grades, editions, path):
    assert set(graded(grades, editions, path, "solutions")) == {q.name for q in master(path).exercises}


@each_master
def test_the_master_grades_at_full_marks(grades, editions, path):
    short = {name: score for name, score in graded(grades, editions, path, "solutions").items()
             if score[0] != score[1]}
    assert not short, f"{path.name}: the master's solutions lose points on (score, max) {short}"


@each_master
def test_the_untouched_student_edition_runs_to_the_end(grades, editions, path):
    assert set(graded(grades, editions, path, "student")) == {q.name for q in master(path).exercises}


@each_master
def test_the_untouched_student_edition_scores_zero_on_every_exercise(grades, editions, path):
    scored = {name: score for name, score in graded(grades, editions, path, "student").items() if score[0] != 0}
    assert not scored, f"{path.name}: the untouched student edition scores (score, max) {scored}"
