"""The course's two editions, built from its masters with Otter Assign (otter-grader 7).

The committed notebooks are otter masters (format v1: a raw ``# ASSIGNMENT CONFIG`` first cell,
questions between raw ``# BEGIN QUESTION`` / ``# END QUESTION`` cells). ``build_course(out)``
runs ``otter assign`` on each and writes::

    out/student/NN-name.ipynb      the student edition: solutions replaced by ``...``, outputs cleared
    out/autograder/NN-name.zip     its autograder, for ``otter run -a`` (otter's timestamped name, renamed)
    out/solutions/NN-name.ipynb    the master with its tests taken out: the instructor's copy (full marks)
    out/README.md                  how to hand the editions out and grade them
    out/docs/, out/student/figures/ ... what the masters link to, so that every link of an edition works

The editions stand alone: each relative link or image of a master (``../docs/paper.md#fitness``,
``figures/nb03-roulette.svg``) is resolved from the masters' folder, and the folder it lies in (``docs/``,
``figures/``) is copied to the same place relative to ``out/student/`` and ``out/solutions/``; a link to
nothing is refused, naming the notebook. The first cell of each edition, otter's ``grader`` set-up, asks
the student to keep the file name and gets the grader through ``quadlib.course.selfcheck.otter_grader``, so
that a renamed copy says so in one sentence and its checks still work.

Otter's own tests of the solutions are skipped (``--no-run-tests``): CI runs every master under nbval.
Two mistakes otter itself lets through are refused first, naming the notebook: a master whose first
cell is not the ASSIGNMENT CONFIG raw cell, and an auto-graded question without a test.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import nbformat

import quadlib
from quadlib.errors import ConfigError
from quadlib.io import check_writable_folder

CONFIG_MARK = "# ASSIGNMENT CONFIG"
PREDICTION_MARK = "**Predict, then run.**"
MASTER_NAME = re.compile(r"^(\d{2})-[a-z0-9-]+\.ipynb$")
# [text](target), ![alt](target "title"), <img src="target">, <a href="target">
_LINK = re.compile(r"\]\(\s*<?([^)\s>]+)>?(?:\s+[\"'][^)]*[\"'])?\s*\)|(?:src|href)\s*=\s*[\"']([^\"']+)[\"']")
_ABSOLUTE = re.compile(r"^([a-z][a-z0-9+.-]*:|#|/)", re.IGNORECASE)
INIT_CELL = re.compile(r"^\s*grader\s*=\s*otter\.Notebook\(", re.MULTILINE)
EDITIONS = ("student", "autograder", "solutions")
_MARKER = re.compile(r"^\s*#\s*(BEGIN|END)\s+(QUESTION|SOLUTION|TESTS|PROMPT)\b", re.IGNORECASE)


@dataclass
class Question:
    """One otter question of a master: its name, points, whether graded by hand, its test cells."""

    name: str
    points: float | None = None
    manual: bool = False
    tests: int = 0  # code cells between BEGIN TESTS and END TESTS


@dataclass
class Master:
    """A master notebook and what it asks: its questions (in order) and its predictions."""

    path: Path
    questions: list[Question] = field(default_factory=list)
    predictions: int = 0

    @property
    def number(self) -> str:
        return self.path.name[:2]

    @property
    def exercises(self) -> list[Question]:
        """The auto-graded questions."""
        return [q for q in self.questions if not q.manual]

    @property
    def questionnaire(self) -> list[Question]:
        """The questions graded by hand (``manual: true``)."""
        return [q for q in self.questions if q.manual]

    def summary(self) -> str:
        points = sum(q.points or 0 for q in self.exercises)
        return (f"{self.path.stem}: {len(self.exercises)} exercises ({points:g} points), "
                f"{self.predictions} predictions, {len(self.questionnaire)} questionnaire questions")


def marker(cell) -> tuple[str, str] | None:
    """``("BEGIN", "QUESTION")`` etc. for an otter raw marker cell, else None."""
    if cell.cell_type != "raw":
        return None
    found = _MARKER.match(cell.source)
    return (found.group(1).upper(), found.group(2).upper()) if found else None


def _question_config(cell, where: str) -> Question:
    import yaml  # comes with otter-grader

    text = cell.source.split("\n", 1)[1] if "\n" in cell.source else ""
    try:
        config = yaml.safe_load(text) or {}
    except yaml.YAMLError as exc:
        raise ConfigError(f"{where}: a BEGIN QUESTION cell is not YAML: {' '.join(str(exc).split())}") from None
    if not isinstance(config, dict) or not config.get("name"):
        raise ConfigError(f"{where}: a BEGIN QUESTION cell has no 'name:'")
    return Question(str(config["name"]), config.get("points"), bool(config.get("manual", False)))


def read_master(path) -> Master:
    """Read a master and check what otter does not: the config cell first, a test for every graded question."""
    path = Path(path)
    nb = nbformat.read(path, as_version=4)
    if not nb.cells or nb.cells[0].cell_type != "raw" or not nb.cells[0].source.lstrip().startswith(CONFIG_MARK):
        raise ConfigError(f"{path.name}: the first cell must be the raw '{CONFIG_MARK}' cell of an otter master")
    master = Master(path)
    current, in_tests = None, False
    for cell in nb.cells[1:]:
        mark = marker(cell)
        if mark == ("BEGIN", "QUESTION"):
            current = _question_config(cell, path.name)
            master.questions.append(current)
        elif mark == ("END", "QUESTION"):
            current = None
        elif mark in (("BEGIN", "TESTS"), ("END", "TESTS")):
            in_tests = mark[0] == "BEGIN"
        elif in_tests and current is not None and cell.cell_type == "code":
            current.tests += 1
        elif cell.cell_type == "markdown" and cell.source.lstrip().startswith(PREDICTION_MARK):
            master.predictions += 1
    untested = [q.name for q in master.exercises if q.tests == 0]
    if untested:
        raise ConfigError(f"{path.name}: question {', '.join(untested)} has no test (add a BEGIN TESTS block, "
                          "or 'manual: true' if it is graded by hand)")
    return master


def masters_folder(folder=None) -> Path:
    """The folder of the course's masters: ``folder`` if given, else ``notebooks/`` beside the package
    (a source checkout; an installed wheel ships no notebooks)."""
    found = Path(folder) if folder is not None else Path(quadlib.__file__).resolve().parent.parent / "notebooks"
    if not found.is_dir() or not any(found.glob("*.ipynb")):
        where = "" if folder is not None else " (quadlib is not a source checkout with notebooks/ beside the package)"
        raise ConfigError(f"no course notebooks in {found}{where}; give the masters' folder with --masters DIR")
    return found


def find_masters(folder=None, numbers=None) -> list[Path]:
    """The masters ``NN-name.ipynb`` in ``masters_folder(folder)``, all or those numbered ``numbers``."""
    folder = masters_folder(folder)
    masters = sorted(p for p in folder.glob("*.ipynb") if MASTER_NAME.match(p.name))
    if not numbers:
        return masters
    wanted = [f"{int(n):02d}" if str(n).isdigit() else str(n) for n in numbers]
    have = {p.name[:2]: p for p in masters}
    unknown = [n for n in wanted if n not in have]
    if unknown:
        raise ConfigError(f"no notebook numbered {', '.join(unknown)} in {folder} (there are {', '.join(have)})")
    return [have[n] for n in dict.fromkeys(wanted)]


def _otter_assign():
    try:
        from otter.assign import main
    except ImportError:
        raise ConfigError("otter-grader is not installed: pip install 'quadlib[course]' "
                          "(or the pinned environment.txt)") from None
    return main


def clear_outputs(path: Path) -> None:
    """Clear a notebook's outputs and execution counts, in place."""
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    nbformat.write(nb, path)


def assign_one(master: Master, out: Path, assign) -> None:
    """Run otter assign on one master into a scratch folder in ``out``, then file its three editions."""
    stem = master.path.stem
    with tempfile.TemporaryDirectory(prefix=f".assign-{master.number}-", dir=out) as scratch:
        try:
            assign(str(master.path), scratch, no_run_tests=True, no_pdfs=True)
        except Exception as exc:  # otter's errors are of every kind; the user needs one line
            raise ConfigError(f"{master.path.name}: otter assign failed: {type(exc).__name__}: {exc}") from None
        made = Path(scratch)
        zips = sorted((made / "autograder").glob(f"{stem}-autograder_*.zip"))
        if not zips or not (made / "student" / master.path.name).is_file():
            raise ConfigError(f"{master.path.name}: otter assign wrote no student edition or autograder zip")
        shutil.move(made / "student" / master.path.name, out / "student" / master.path.name)
        shutil.move(zips[-1], out / "autograder" / f"{stem}.zip")
        shutil.move(made / "autograder" / master.path.name, out / "solutions" / master.path.name)
    clear_outputs(out / "student" / master.path.name)
    for edition in ("student", "solutions"):
        set_init_cell(out / edition / master.path.name)


def init_source(name: str) -> str:
    """The first cell of an edition saved as ``name``: otter's grader, through ``otter_grader``."""
    return (f"# Initialize Otter. Keep this notebook's file name, {name}: the checks and the grader find it by it.\n"
            "from quadlib.course.selfcheck import otter_grader\n"
            f'grader = otter_grader("{name}")')


def set_init_cell(path: Path) -> None:
    """Replace otter's ``grader = otter.Notebook(...)`` first code cell of an edition by ``init_source``."""
    nb = nbformat.read(path, as_version=4)
    cell = next((c for c in nb.cells if c.cell_type == "code"), None)
    if cell is None or not INIT_CELL.search(cell.source):
        raise ConfigError(f"{path.name}: otter assign wrote no 'grader = otter.Notebook(...)' first cell "
                          "(is 'init_cell: true' in the ASSIGNMENT CONFIG?)")
    cell.source = init_source(path.name)
    nbformat.write(nb, path)


def relative_links(path) -> list[str]:
    """Every relative link and image target of a notebook's markdown cells, as written (anchors kept)."""
    found = []
    for cell in nbformat.read(path, as_version=4).cells:
        if cell.cell_type == "markdown":
            found += [a or b for a, b in _LINK.findall(cell.source) if not _ABSOLUTE.match(a or b)]
    return found


def link_target(link: str) -> str:
    """The file part of a link: ``../docs/paper.md#fitness`` -> ``../docs/paper.md``."""
    return re.split(r"[#?]", link, maxsplit=1)[0]


def broken_links(path) -> list[str]:
    """The relative links of a notebook that lead to no file or folder, from the notebook's folder."""
    folder = Path(path).parent
    return [link for link in relative_links(path) if link_target(link) and not (folder / link_target(link)).exists()]


def linked_folders(masters: list[Master]) -> list[tuple[Path, Path]]:
    """(what to copy, where it goes relative to ``out/student/``) for the masters' relative links: the
    top folder (or file) each link leads into, from the masters' folder. Refuses a link to nothing, or to
    a place above the masters' parent folder."""
    copies = {}
    for master in masters:
        folder = master.path.parent.resolve()
        for link in relative_links(master.path):
            target = link_target(link)
            if not target or target.endswith(".ipynb"):
                continue  # an anchor in the notebook itself, or another notebook of the course
            where = (folder / target).resolve()
            if not where.exists():
                raise ConfigError(f"{master.path.name}: the link {link} leads to nothing ({where})")
            if where.is_relative_to(folder):
                top = folder / where.relative_to(folder).parts[0]
            elif where.is_relative_to(folder.parent):
                top = folder.parent / where.relative_to(folder.parent).parts[0]
            else:
                raise ConfigError(f"{master.path.name}: the link {link} leads out of the course ({where})")
            copies[top] = Path(os.path.relpath(top, folder))
    return sorted(copies.items())


def copy_linked(masters: list[Master], out: Path) -> None:
    """Copy what the masters link to (``linked_folders``) to the same place relative to student/ and solutions/."""
    out = out.resolve()
    reserved = {out / "README.md", *(out / edition for edition in EDITIONS)}
    for source, relative in linked_folders(masters):
        for edition in ("student", "solutions"):
            target = (out / edition / relative).resolve()
            if target in reserved or not target.is_relative_to(out):
                raise ConfigError(f"a master links into {source}, which a build cannot copy to {target}")
            if source.is_dir():
                shutil.copytree(source, target, dirs_exist_ok=True)
            else:
                shutil.copy2(source, target)


def build_course(out, masters=None, numbers=None, progress=None) -> list[Master]:
    """Build the student edition and the autograder of each master (all, or those numbered ``numbers``)
    into ``out`` (see the module docstring). Every master is read and checked before otter runs."""
    out = check_writable_folder(out, "course build folder")
    read = [read_master(path) for path in find_masters(masters, numbers)]
    linked_folders(read)  # a broken link is refused before otter runs
    assign = _otter_assign()
    for edition in EDITIONS:
        (out / edition).mkdir(exist_ok=True)
    for master in read:
        assign_one(master, out, assign)
        if progress is not None:
            print(master.summary(), file=progress, flush=True)
    copy_linked(read, out)
    (out / "README.md").write_text(instructions(read))
    return read


def instructions(masters: list[Master]) -> str:
    """The README written beside the editions: what each folder holds, how to hand out and grade."""
    rows = "\n".join(f"| {m.path.stem} | {len(m.exercises)} ({sum(q.points or 0 for q in m.exercises):g} points) "
                     f"| {m.predictions} | {len(m.questionnaire)} |" for m in masters)
    example = masters[0].path.stem if masters else "01-name"
    return f"""# The course's editions

Built by `quadlib course build` (Otter Assign, otter-grader 7) from the course's master notebooks.

| folder | what it holds |
|---|---|
| `student/` | the notebooks to hand out: solutions replaced by `...`, questionnaire answers removed, no outputs |
| `autograder/` | one autograder per notebook (`NN-name.zip`), for `otter run` |
| `solutions/` | the masters without their test cells: the instructor's copy (it grades at full marks) |

| notebook | graded exercises | predictions | questionnaire (graded by hand) |
|---|---|---|---|
{rows}

## Hand out

Give students the files in `student/`, with `docs/` beside the folder (the notebooks link to it). They
need the course's environment (quadlib and otter-grader installed, a `python3` Jupyter kernel). A student
edition runs top to bottom as it is: where an exercise is unfinished, the cells after it use the reference
implementation and say so. `grader.check("name")` cells run the public tests of an exercise inside the
notebook.

## Collect

Ask for the notebook back under its own name (`{example}.ipynb`), in a folder named after the student,
e.g. `submissions/alice/{example}.ipynb` (or name each file's student in a CSV `file,student`: `--roster`).

## Grade

```bash
quadlib course grade --autograder autograder/{example}.zip --out RESULTS --jobs 2 submissions/*/{example}.ipynb
```

It prints one line per submission, starting with the student's name (total, per question, the cells that
raised), then each question's mean and the checks that failed most; it writes `RESULTS/<student>/results.json`
(otter's: every auto-graded question's `score` and `max_score`, hidden tests included, and the messages of
the failed checks), `RESULTS/<student>/grade.json` and `RESULTS/gradebook.csv` (one row per student). A
submission that runs past `--timeout` (600 s) or whose kernel dies scores zero, with its reason; an earlier
result of a student moves to `RESULTS/<student>/earlier-N/`. Each submission's code runs with your rights:
for a class whose code you do not trust, grade in containers with `otter grade` (see the course's README).
One submission with otter itself (the results folder must exist):

```bash
mkdir -p RESULTS
otter run -a autograder/{example}.zip -o RESULTS SUBMISSION.ipynb
```

The questionnaire questions (`manual: true`) are not in `results.json`: read the answers in the submitted
notebook.
"""
