"""``quadlib course build`` on a small synthetic master (two exercises, three predictions, five questionnaire
questions, a link to the docs and a figure), so it is specified apart from the course's own notebooks (those
are tests/test_course_editions.py). Grading with what it builds: tests/test_course_grade*.py."""

import subprocess
import sys

import nbformat
import pytest
from nbformat.v4 import new_code_cell as code, new_markdown_cell as md, new_notebook, new_raw_cell as raw

from quadlib.course.build import (CONFIG_MARK, broken_links, find_masters, instructions, linked_folders,
                                  masters_folder, read_master, relative_links)
from quadlib.errors import ConfigError

CONFIG = f"{CONFIG_MARK}\ninit_cell: true\ncheck_all_cell: false\nexport_cell: false\nrun_tests: false\n" \
         "requirements: null\nenvironment: null"
NAME = "01-synthetic"


def exercise(name, points, solution, test, fallback):
    body = f'def {name}(x):\n    """Docstring kept for the student."""\n    # BEGIN SOLUTION\n{solution}\n    # END SOLUTION'
    return [raw(f"# BEGIN QUESTION\nname: {name}\npoints: {points}"), md(f"### Exercise: {name} ({points} points)"),
            raw("# BEGIN SOLUTION"), code(body), raw("# END SOLUTION"),
            raw("# BEGIN TESTS"), code(test), code("# HIDDEN\n" + test), raw("# END TESTS"), raw("# END QUESTION"),
            code(fallback)]


def quiz(i):
    return [raw(f"# BEGIN QUESTION\nname: quiz_{i}\nmanual: true\npoints: 1"), md(f"**Q{i}.** Question {i}?"),
            raw("# BEGIN SOLUTION"), md(f"The secret answer number {i}."), raw("# END SOLUTION"), raw("# END QUESTION")]


DOCS_LINK, FIGURE = "../docs/paper.md#fitness", "figures/nb01-double.svg"


def synthetic_master(folder, name=NAME, with_config=True, with_tests=True, links=False):
    """Write a master following the course's conventions; return its path. ``links``: it links a page of
    ``folder/../docs`` and shows an image of ``folder/figures``, both written."""
    cells = [raw(CONFIG)] if with_config else []
    cells += [md("# Synthetic\nYou will be able to double."), code("import math")]
    if links:
        cells += [md(f"See [the paper]({DOCS_LINK}).\n\n![doubling, drawn]({FIGURE})")]
        (folder.parent / "docs").mkdir(parents=True, exist_ok=True)
        (folder.parent / "docs" / "paper.md").write_text("# The paper\n\n## Fitness\n")
        (folder / "figures").mkdir(parents=True, exist_ok=True)
        (folder / FIGURE).write_text('<svg xmlns="http://www.w3.org/2000/svg"/>')
    cells += exercise("double", 2, "    twice = x + x\n    return twice", 'assert double(3) == 6, "double(3) is 6"',
                      "doubling = double if double(1) == 2 else (lambda x: 2 * x)")
    for i in range(3):
        cells += [md(f"**Predict, then run.** What is twice {i}?"), md("*Your prediction:* ..."),
                  code(f"print(doubling({i}))")]
    cells += exercise("square", 3, "    squared = x * x\n    return squared", 'assert square(3) == 9, "square(3) is 9"',
                      "squaring = square if square(2) == 4 else (lambda x: x * x)")
    if not with_tests:
        start = next(i for i, c in enumerate(cells) if c.source == "# BEGIN TESTS")
        del cells[start:start + 4]
    for i in range(1, 6):
        cells += quiz(i)
    nb = new_notebook(cells=cells)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.ipynb"
    nbformat.write(nb, path)
    return path


def quadlib_cli(*args):
    return subprocess.run([sys.executable, "-m", "quadlib", *map(str, args)], capture_output=True, text=True)


# -- reading a master (no otter) ------------------------------------------------------------------
def test_a_master_counts_its_exercises_predictions_and_questionnaire(tmp_path):
    master = read_master(synthetic_master(tmp_path))
    assert [q.name for q in master.exercises] == ["double", "square"]
    assert [q.points for q in master.exercises] == [2, 3]
    assert master.predictions == 3
    assert [q.name for q in master.questionnaire] == [f"quiz_{i}" for i in range(1, 6)]


def test_each_exercise_counts_its_test_cells(tmp_path):
    assert [q.tests for q in read_master(synthetic_master(tmp_path)).exercises] == [2, 2]


def test_a_master_without_its_config_cell_is_refused_naming_it(tmp_path):
    with pytest.raises(ConfigError, match=f"{NAME}.ipynb: the first cell must be the raw '# ASSIGNMENT CONFIG'"):
        read_master(synthetic_master(tmp_path, with_config=False))


def test_a_graded_question_without_tests_is_refused_naming_it(tmp_path):
    with pytest.raises(ConfigError, match=f"{NAME}.ipynb: question double has no test"):
        read_master(synthetic_master(tmp_path, with_tests=False))


def test_masters_are_chosen_by_number(tmp_path):
    for name in ("01-one", "02-two", "03-three"):
        synthetic_master(tmp_path, name)
    assert [p.name for p in find_masters(tmp_path, ["3", "01"])] == ["03-three.ipynb", "01-one.ipynb"]


def test_an_unknown_notebook_number_is_refused_listing_the_numbers(tmp_path):
    synthetic_master(tmp_path)
    with pytest.raises(ConfigError, match=r"no notebook numbered 09 .*\(there are 01\)"):
        find_masters(tmp_path, ["9"])


def test_a_folder_without_notebooks_is_refused(tmp_path):
    with pytest.raises(ConfigError, match="no course notebooks in"):
        masters_folder(tmp_path)


def test_the_source_checkout_s_notebooks_are_the_default_masters():
    assert masters_folder().name == "notebooks"


def test_the_instructions_give_the_otter_run_command_of_each_autograder(tmp_path):
    text = instructions([read_master(synthetic_master(tmp_path))])
    assert f"otter run -a autograder/{NAME}.zip -o RESULTS SUBMISSION.ipynb" in text
    assert "mkdir -p RESULTS" in text


# -- links (no otter) -------------------------------------------------------------------------------
def test_a_master_s_relative_links_and_images_are_found(tmp_path):
    assert relative_links(synthetic_master(tmp_path / "notebooks", links=True)) == [DOCS_LINK, FIGURE]


def test_each_link_is_carried_by_the_top_folder_it_leads_into(tmp_path):
    master = read_master(synthetic_master(tmp_path / "notebooks", links=True))
    assert [(str(source.relative_to(tmp_path)), str(where)) for source, where in linked_folders([master])] == [
        ("docs", "../docs"), ("notebooks/figures", "figures")]


def test_a_link_to_nothing_is_refused_naming_the_notebook_and_the_link(tmp_path):
    path = synthetic_master(tmp_path / "notebooks", links=True)
    (tmp_path / "docs" / "paper.md").unlink()
    with pytest.raises(ConfigError, match=f"{NAME}.ipynb: the link {DOCS_LINK} leads to nothing"):
        linked_folders([read_master(path)])


# -- the commands, end to end with otter -----------------------------------------------------------
@pytest.fixture(scope="module")
def built(tmp_path_factory):
    masters = tmp_path_factory.mktemp("course") / "notebooks"
    synthetic_master(masters, links=True)
    out = tmp_path_factory.mktemp("editions")
    result = quadlib_cli("course", "build", "--out", out, "--masters", masters)
    assert result.returncode == 0, result.stderr
    return out


def test_build_writes_the_student_edition_the_autograder_and_the_readme(built):
    assert (built / "student" / f"{NAME}.ipynb").is_file()
    assert (built / "autograder" / f"{NAME}.zip").is_file()
    assert (built / "solutions" / f"{NAME}.ipynb").is_file()
    assert "otter run -a" in (built / "README.md").read_text()


def test_build_leaves_the_three_editions_the_readme_and_what_they_link(built):
    assert sorted(p.name for p in built.iterdir()) == ["README.md", "autograder", "docs", "solutions", "student"]


@pytest.mark.parametrize("folder", ["student", "solutions"])
def test_every_relative_link_of_an_edition_resolves_beside_it(built, folder):
    path = built / folder / f"{NAME}.ipynb"
    assert relative_links(path) == [DOCS_LINK, FIGURE] and broken_links(path) == []


@pytest.mark.parametrize("folder", ["student", "solutions"])
def test_the_first_cell_asks_to_keep_the_file_name_and_gets_the_grader_through_quadlib(built, folder):
    first = nbformat.read(built / folder / f"{NAME}.ipynb", as_version=4).cells[0].source
    assert f"Keep this notebook's file name, {NAME}.ipynb" in first
    assert f'grader = otter_grader("{NAME}.ipynb")' in first


def test_the_student_edition_keeps_the_docstring_and_drops_the_solution(built):
    text = (built / "student" / f"{NAME}.ipynb").read_text()
    assert "Docstring kept for the student." in text
    assert "twice = x + x" not in text and "The secret answer number" not in text


@pytest.mark.parametrize("options, message", [
    ((), "01-synthetic.ipynb: the first cell must be the raw '# ASSIGNMENT CONFIG' cell"),
    (("--notebooks", "7"), "no notebook numbered 07"),
])
def test_build_errors_are_one_line_and_exit_2(tmp_path, options, message):
    synthetic_master(tmp_path / "masters", with_config=False)
    result = quadlib_cli("course", "build", "--out", tmp_path / "out", "--masters", tmp_path / "masters", *options)
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and message in result.stderr


def test_build_into_a_file_is_refused_with_exit_2(tmp_path):
    synthetic_master(tmp_path / "masters")
    (tmp_path / "taken").write_text("")
    result = quadlib_cli("course", "build", "--out", tmp_path / "taken", "--masters", tmp_path / "masters")
    assert result.returncode == 2 and "is a file, not a folder" in result.stderr
