"""``quadlib beyond <experiment>``: writes plain JSON with the command that made it; the saved results load."""

import json

import pytest

from quadlib.cli.main import main
from quadlib.course.experiments.beyond.experiments import run_experiment
from quadlib.course.experiments.beyond.results import EXPERIMENTS, load_result, result_path


def test_the_result_records_the_exact_command(tmp_path, capsys):
    out = tmp_path / "fid.json"
    argv = ["beyond", "fidelity", "--out", str(out), "--seeds", "3", "--n-random", "1", "--steps", "300"]
    assert main(argv) == 0
    data = json.loads(out.read_text())
    assert data["command"] == "quadlib " + " ".join(argv)
    assert data["settings"]["seed"] == 3 and len(data["labels"]) == 5
    default = next(a for a in load_result(out)["agreement"] if a["label"] == "50 it, dt 1/240 s")
    assert default["spearman"] == 1.0


def test_an_option_the_experiment_does_not_have_is_refused(tmp_path, capsys):
    assert main(["beyond", "fidelity", "--out", str(tmp_path / "x.json"), "--workers", "2"]) == 2
    err = capsys.readouterr().err
    assert "--workers" in err and len(err.strip().splitlines()) == 1


def test_one_seed_experiments_refuse_several(tmp_path, capsys):
    assert main(["beyond", "robust", "--out", str(tmp_path / "x.json"), "--seeds", "1", "2"]) == 2
    assert "argument --seeds: robust takes one seed, got 2" in capsys.readouterr().err


def test_run_experiment_names_an_unknown_setting():
    with pytest.raises(ValueError, match="population"):
        run_experiment("compare", population=10)


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_the_shipped_result_loads_and_says_how_it_was_made(name):
    data = load_result(name)
    assert data["experiment"] == name
    assert data["command"].startswith(f"quadlib beyond {name} --out data/results/beyond_{name}.json")


def test_an_unknown_experiment_name_is_refused():
    with pytest.raises(ValueError, match="experiments are"):
        result_path("walk")


def test_a_missing_result_file_says_how_to_make_it(tmp_path):
    with pytest.raises(FileNotFoundError, match="make it with `quadlib beyond <experiment> --out"):
        load_result(tmp_path / "none.json")


def test_a_result_file_that_is_not_json_is_a_result_error(tmp_path):
    from quadlib.errors import ResultError
    bad = tmp_path / "bad.json"
    bad.write_bytes(b"\x00\x01")
    with pytest.raises(ResultError, match="bad.json: not valid JSON"):
        load_result(bad)
