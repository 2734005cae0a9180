"""The course's notebooks as committed: clean, numbered, importable as a user would, shaped as lessons.

Every notebooks/*.ipynb is checked; with no notebook yet, these tests skip. Running
the notebooks is nbval's job (``pytest notebooks/``); this file reads them only.
The last tests specify .ci/strip_notebooks.py, the tool that cleans them.
"""

import importlib.util
import re
from pathlib import Path

import nbformat
import pytest

REPO = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((REPO / "notebooks").glob("*.ipynb"))
each_notebook = pytest.mark.parametrize(
    "path", NOTEBOOKS or [pytest.param(None, marks=pytest.mark.skip(reason="no notebooks in notebooks/ yet"))],
    ids=lambda path: path.name if path else "none")

NUMBERED_NAME = re.compile(r"^\d{2}-[a-z0-9]+(-[a-z0-9]+)*\.ipynb$")
SYS_PATH = re.compile(r"\bsys\.path\b")
TQDM_WIDGETS = re.compile(r"tqdm\.(auto|notebook)|from\s+tqdm\s+import\s+(auto|notebook)|tqdm_notebook")
PYBULLET_GUI = re.compile(r"connect\s*\(\s*(\w+\.)?GUI\b|\b(p|pb|pybullet|bullet)\.GUI\b|GUI_SERVER|SHARED_MEMORY")
WRAPPING_UP = re.compile(r"^#{1,6}\s*Wrapping up\b", re.IGNORECASE | re.MULTILINE)
SELFCHECK = re.compile(r"\bquadlib\.course\.selfcheck\b|from\s+quadlib\.course\s+import\s+selfcheck\b")
LONG_FLAG = re.compile(r"^RUN_LONG\s*=\s*False\b", re.MULTILINE)


def read(path):
    return nbformat.read(path, as_version=4)


def code_cells(path):
    return [(i, cell) for i, cell in enumerate(read(path).cells) if cell.cell_type == "code"]


def cells_matching(path, pattern):
    return [i for i, cell in code_cells(path) if pattern.search(cell.source)]


@each_notebook
def test_is_valid_nbformat_4(path):
    nb = nbformat.read(path, as_version=nbformat.NO_CONVERT)
    assert nb.nbformat == 4, f"{path.name} is nbformat {nb.nbformat}; save it as nbformat 4"
    nbformat.validate(nb)


@each_notebook
def test_has_a_numbered_file_name(path):
    assert NUMBERED_NAME.match(path.name), f"{path.name}: name it NN-lower-case-words.ipynb, e.g. 01-gaits.ipynb"


@each_notebook
def test_is_committed_without_outputs(path):
    dirty = [i for i, cell in code_cells(path) if cell.outputs]
    assert not dirty, f"{path.name}: cells {dirty} have outputs; run python .ci/strip_notebooks.py {path.name}"


@each_notebook
def test_is_committed_without_execution_counts(path):
    counted = [i for i, cell in code_cells(path) if cell.execution_count is not None]
    assert not counted, f"{path.name}: cells {counted} have execution counts; run python .ci/strip_notebooks.py"


@each_notebook
def test_stripping_would_change_nothing(path, strip_tool):
    assert not strip_tool.strip(read(path)), f"{path.name}: run python .ci/strip_notebooks.py {path.name}"


@each_notebook
def test_imports_quadlib_without_sys_path_edits(path):
    assert not cells_matching(path, SYS_PATH), f"{path.name}: import the installed quadlib; no sys.path edits"


@each_notebook
def test_does_not_use_tqdm_widgets(path):
    found = cells_matching(path, TQDM_WIDGETS)
    assert not found, f"{path.name}: cells {found} use tqdm.auto/tqdm.notebook, which break nbval; print lines instead"


@each_notebook
def test_does_not_open_a_pybullet_gui(path):
    found = cells_matching(path, PYBULLET_GUI)
    assert not found, f"{path.name}: cells {found} open a pybullet GUI; CI has no display, use DIRECT"


@each_notebook
def test_opens_with_its_objectives(path):
    cells = read(path).cells
    # an otter master opens with its raw ASSIGNMENT CONFIG cell (not in the student edition)
    first = cells[1] if cells[0].cell_type == "raw" and cells[0].source.startswith("# ASSIGNMENT CONFIG") else cells[0]
    assert first.cell_type == "markdown", f"{path.name}: the first cell is markdown saying what the notebook covers"
    assert re.match(r"#\s+\S", first.source), f"{path.name}: the first cell starts with a '# title'"
    assert "be able to" in first.source, f"{path.name}: the first cell says what the student will be able to do"


@each_notebook
def test_has_a_wrapping_up_section(path):
    headings = [cell for cell in read(path).cells if cell.cell_type == "markdown" and WRAPPING_UP.search(cell.source)]
    assert headings, f"{path.name}: end with a '## Wrapping up' heading: what was learned, what comes next"


@each_notebook
def test_has_an_exercise_checked_by_quadlib_selfcheck(path):
    assert cells_matching(path, SELFCHECK), f"{path.name}: give an exercise a check from quadlib.course.selfcheck"


@each_notebook
def test_a_long_run_flag_is_set_off_in_the_first_code_cell(path):
    if not cells_matching(path, re.compile(r"\bRUN_LONG\b")):
        pytest.skip("no RUN_LONG flag")
    first_code = code_cells(path)[0][1]
    assert LONG_FLAG.search(first_code.source), f"{path.name}: set RUN_LONG = False in the first code cell"


def test_notebook_numbers_are_unique():
    numbers = [path.name[:2] for path in NOTEBOOKS]
    assert len(numbers) == len(set(numbers)), f"two notebooks share a number: {[p.name for p in NOTEBOOKS]}"


# -- .ci/strip_notebooks.py ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def strip_tool():
    spec = importlib.util.spec_from_file_location("strip_notebooks", REPO / ".ci" / "strip_notebooks.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run_notebook_like(tmp_path):
    """A notebook as Jupyter saves it after a run: outputs, counts, timing metadata, a tag."""
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("print(1)", execution_count=3,
                                     outputs=[nbformat.v4.new_output("stream", text="1\n")])
    cell.metadata.update({"tags": ["keep-me"], "execution": {"iopub.status.idle": "2024-01-01T00:00:00"}})
    nb.cells = [nbformat.v4.new_markdown_cell("# Title"), cell]
    path = tmp_path / "01-example.ipynb"
    nbformat.write(nb, path)
    return path


def test_strip_clears_outputs_and_execution_counts_in_place(strip_tool, tmp_path):
    path = run_notebook_like(tmp_path)
    assert strip_tool.main([str(path)]) == 0
    cell = read(path).cells[1]
    assert cell.outputs == [] and cell.execution_count is None and "execution" not in cell.metadata


def test_strip_keeps_sources_and_tags(strip_tool, tmp_path):
    path = run_notebook_like(tmp_path)
    strip_tool.main([str(path)])
    nb = read(path)
    assert [c.source for c in nb.cells] == ["# Title", "print(1)"]
    assert nb.cells[1].metadata["tags"] == ["keep-me"]


def test_strip_check_reports_a_dirty_notebook_without_changing_it(strip_tool, tmp_path):
    path = run_notebook_like(tmp_path)
    before = path.read_bytes()
    assert strip_tool.main(["--check", str(path)]) == 1
    assert path.read_bytes() == before


def test_strip_check_passes_a_stripped_notebook(strip_tool, tmp_path):
    path = run_notebook_like(tmp_path)
    strip_tool.main([str(path)])
    assert strip_tool.main(["--check", str(path)]) == 0
