"""One rule finds every saved result (``quadlib.io.saved_file``), whichever loader asks."""

import pytest

from quadlib.course.experiments.beyond.results import load_result as load_experiment
from quadlib.course.experiments.ga_baseline import load_comparison
from quadlib.course.experiments.sweep2d import load_sweep
from quadlib.errors import MissingResultError, ResultError
from quadlib.evolution.run import load_result as load_run
from quadlib.io import saved_file

# (loader, a name shipped for it, the file that name is, a name shipped for another loader)
LOADERS = [
    (load_run, "paper_ga_trot_seed1", "evolved/paper_ga_trot_seed1.json", "nb02_sweep_trot"),
    (load_experiment, "compare", "results/beyond_compare.json", "paper_ga_trot_seed1"),
    (load_comparison, "nb03_ga_vs_random_2d", "results/nb03_ga_vs_random_2d.json", "paper_ga_trot_seed1"),
    (load_sweep, "nb02_sweep_trot", "results/nb02_sweep_trot.json", "paper_ga_trot_seed1"),
]
IDS = ["evolution run", "experiment", "comparison", "sweep"]


@pytest.mark.parametrize("load, name, _file, _other", LOADERS, ids=IDS)
def test_a_shipped_name_and_an_existing_copy_of_its_file_load_the_same(load, name, _file, _other, tmp_path):
    shipped = saved_file(name, _file.split("/")[0], prefix="beyond_" if load is load_experiment else "")
    assert shipped.as_posix().endswith(_file) and shipped.is_file()
    copy = tmp_path / "copy.json"
    copy.write_bytes(shipped.read_bytes())
    assert repr(load(copy)) == repr(load(name)) or load(copy) == load(name)


@pytest.mark.parametrize("load, name, _file, _other", LOADERS, ids=IDS)
def test_a_missing_path_is_named_and_never_swapped_for_a_shipped_file_of_the_same_name(load, name, _file, _other,
                                                                                        tmp_path):
    missing = tmp_path / "elsewhere" / _file.split("/")[-1]  # the shipped file's name, in a folder without it
    with pytest.raises(MissingResultError, match=f"no .* at {missing}"):
        load(missing)


@pytest.mark.parametrize("load, name, _file, other", LOADERS, ids=IDS)
def test_an_unknown_name_lists_the_names_shipped_for_that_loader(load, name, _file, other):
    with pytest.raises(MissingResultError) as raised:
        load("no_such_result")
    message = str(raised.value)
    assert "'no_such_result'" in message and name in message and other not in message


def test_missing_results_are_both_result_errors_for_the_cli_and_file_not_found_errors():
    with pytest.raises(ResultError):
        load_run("no_such_result")
    with pytest.raises(FileNotFoundError):
        load_sweep("no_such_result")


def test_an_unreadable_file_is_a_result_error_naming_it(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    for load in (load_run, load_experiment, load_comparison, load_sweep):
        with pytest.raises(ResultError, match="bad.json"):
            load(bad)
