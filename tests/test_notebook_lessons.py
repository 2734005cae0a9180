"""The notebooks as lessons: the measures every master keeps (words, time budget, blanks, maths, pictures).

What a lesson needs, read from the committed masters (otter's format), as the course promises it:
short prose (<= 3,000 words a notebook, no markdown cell over 200, counted strictly: maths, code
and link targets too), a time budget (the objectives
give the notebook's minutes, every section heading its own, and they add up), exercises as
skeletons with small blanks, display equations where the formulas are used, at least one diagram
from a file in the repo, a slider and a "Think! (with a neighbour)" prompt.

``python tests/test_notebook_lessons.py`` prints the table of these measures for every notebook.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import nbformat
import pytest

REPO = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((REPO / "notebooks").glob("[0-9][0-9]-*.ipynb"))
each_notebook = pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name[:2])

MAX_WORDS = 3000
MAX_CELL_WORDS = 200
MAX_MINUTES = 90
MAX_BLANK_LINES = 10
MIN_EQUATIONS = 2
COURSE_EQUATIONS = 15
COURSE_EXERCISES = 25
COURSE_BLANKS = 60
THINK = "**Think! (with a neighbour)**"

WORD = re.compile(r"\w+")
DISPLAY_MATH = re.compile(r"\$\$.+?\$\$", re.S)
SECTION_MINUTES = re.compile(r"\((\d+)\s*min\)\s*$")
ESTIMATED = re.compile(r"Estimated time:\s*(\d+)\s*minutes")
FIGURE_LINK = re.compile(r"!\[[^\]]*\]\((figures/[^)\s]+)\)|<img[^>]+src=\"(figures/[^\"]+)\"")


def word_count(text: str) -> int:
    """Words as a reader's tool counts them in a markdown cell's source: every run of letters,
    digits and underscores, maths, inline code and link targets included. Stricter than counting
    prose alone (``np.sin(t)`` is three words, a link adds its address), so no way of counting finds more."""
    return len(WORD.findall(text))


def blank_sizes(code: str) -> list[int]:
    """The solution blanks of a master's code cell: a line ending in ``# SOLUTION`` is a one-line
    blank; the non-empty lines between ``# BEGIN SOLUTION`` and ``# END SOLUTION`` comments are one
    blank of that many lines (otter replaces each with ``...``)."""
    sizes, inside = [], None
    for line in code.splitlines():
        stripped = line.strip()
        if stripped.startswith("# BEGIN SOLUTION"):
            inside = 0
        elif stripped.startswith("# END SOLUTION"):
            if inside is not None:
                sizes.append(inside)
            inside = None
        elif inside is not None:
            inside += bool(stripped)
        elif re.search(r"#\s*SOLUTION\s*$", line):
            sizes.append(1)
    return sizes


def measures(path: Path) -> dict:
    cells = nbformat.read(path, as_version=4).cells
    markdown = [c.source for c in cells if c.cell_type == "markdown"]
    code = [c.source for c in cells if c.cell_type == "code"]
    raw = [c.source for c in cells if c.cell_type == "raw"]
    headings = [line for cell in markdown for line in cell.splitlines() if line.startswith("## ")]
    minutes = [SECTION_MINUTES.search(h) for h in headings]
    estimated = next((int(m.group(1)) for m in map(ESTIMATED.search, markdown[:1]) if m), None)
    blanks = [size for cell in code for size in blank_sizes(cell)]
    figures = [a or b for cell in markdown for a, b in FIGURE_LINK.findall(cell)]
    return {
        "words": sum(map(word_count, markdown)),
        "largest_cell_words": max(map(word_count, markdown), default=0),
        "estimated_minutes": estimated,
        "untimed_sections": [h for h, m in zip(headings, minutes) if m is None],
        "section_minutes": sum(int(m.group(1)) for m in minutes if m),
        "exercises": sum(r.startswith("# BEGIN TESTS") for r in raw),
        "blanks": len(blanks),
        "largest_blank": max(blanks, default=0),
        "equations": sum(len(DISPLAY_MATH.findall(cell)) for cell in markdown),
        "figures": figures,
        "sliders": sum("explore(" in cell for cell in code),
        "think": sum(cell.lstrip().startswith(THINK) for cell in markdown),
    }


@each_notebook
def test_prose_is_at_most_3000_words(path):
    words = measures(path)["words"]
    assert words <= MAX_WORDS, f"{path.name}: {words} words of prose; the limit is {MAX_WORDS}"


@each_notebook
def test_no_markdown_cell_is_over_200_words(path):
    long = [(i, word_count(c.source)) for i, c in enumerate(nbformat.read(path, as_version=4).cells)
            if c.cell_type == "markdown" and word_count(c.source) > MAX_CELL_WORDS]
    assert not long, f"{path.name}: markdown cells (index, words) over {MAX_CELL_WORDS} words: {long}"


@each_notebook
def test_the_objectives_give_the_time_and_every_section_its_minutes_which_add_up(path):
    m = measures(path)
    assert m["estimated_minutes"] is not None, f"{path.name}: the objectives cell says no 'Estimated time: N minutes'"
    assert m["estimated_minutes"] <= MAX_MINUTES, f"{path.name}: {m['estimated_minutes']} minutes; at most {MAX_MINUTES}"
    assert not m["untimed_sections"], f"{path.name}: sections without '(N min)': {m['untimed_sections']}"
    assert m["section_minutes"] == m["estimated_minutes"], (
        f"{path.name}: the sections add up to {m['section_minutes']} minutes, the objectives say {m['estimated_minutes']}")


@each_notebook
def test_has_a_diagram_from_a_file_in_the_repo(path):
    figures = measures(path)["figures"]
    assert figures, f"{path.name}: no diagram (![...](figures/...)) in its markdown"
    missing = [f for f in figures if not (path.parent / f).is_file()]
    assert not missing, f"{path.name}: figures that are not in notebooks/: {missing}"


def test_every_figure_is_drawn_by_a_committed_script():
    figures = sorted((REPO / "notebooks" / "figures").glob("nb[0-9][0-9]-*.svg"))
    assert figures, "no figures in notebooks/figures/"
    undrawn = [f.name for f in figures if not (f.parent / f"draw_{f.name[:4]}.py").is_file()]
    assert not undrawn, f"figures with no draw_nbNN.py beside them: {undrawn}"


@each_notebook
def test_has_display_equations(path):
    equations = measures(path)["equations"]
    assert equations >= MIN_EQUATIONS, f"{path.name}: {equations} display equations ($$...$$); at least {MIN_EQUATIONS}"


@each_notebook
def test_has_a_slider_and_a_think_prompt(path):
    m = measures(path)
    assert m["sliders"] >= 1, f"{path.name}: no explore(...) cell"
    assert m["think"] >= 1, f"{path.name}: no markdown cell starting {THINK}"


@each_notebook
def test_no_blank_is_over_10_lines(path):
    largest = measures(path)["largest_blank"]
    assert largest <= MAX_BLANK_LINES, f"{path.name}: a solution blank of {largest} lines; split it into steps"


def test_the_course_has_its_exercises_blanks_and_equations():
    rows = [measures(p) for p in NOTEBOOKS]
    totals = {k: sum(r[k] for r in rows) for k in ("exercises", "blanks", "equations")}
    assert totals["exercises"] >= COURSE_EXERCISES, totals
    assert totals["blanks"] >= COURSE_BLANKS, totals
    assert totals["equations"] >= COURSE_EQUATIONS, totals


def test_a_blank_is_counted_as_otter_replaces_it():
    code = "def f(x):\n    y = x + 1  # SOLUTION\n    # BEGIN SOLUTION\n    z = y * 2\n\n    w = z - 1\n    # END SOLUTION\n    return w\n"
    assert blank_sizes(code) == [1, 2]


def test_words_count_maths_code_and_links_too():
    text = "The $x_i$ target `np.sin(t)` is [here](https://example.org/a).\n$$y = a \\sin(b)$$"
    assert word_count(text) == 16
    assert word_count("don't stop: 0.12 rad/step") == 7  # don, t, stop, 0, 12, rad, step


if __name__ == "__main__":
    keys = ["words", "largest_cell_words", "estimated_minutes", "section_minutes", "exercises", "blanks",
            "largest_blank", "equations", "figures", "sliders", "think"]
    print("nb  " + " ".join(f"{k[:12]:>12}" for k in keys))
    for path in NOTEBOOKS if len(sys.argv) < 2 else map(Path, sys.argv[1:]):
        m = measures(path)
        m["figures"] = len(m["figures"])
        print(f"{path.name[:2]}  " + " ".join(f"{str(m[k]):>12}" for k in keys))
