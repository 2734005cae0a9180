"""``python -m quadlib.course.experiments.beyond``: writes plain JSON with the command that made it; the saved results load."""

import json
import pytest

from quadlib.course.experiments.beyond.__main__ import main
from quadlib.course.experiments.beyond.experiments import run_experiment
from quadlib.course.experiments.beyond.results import EXPERIMENTS, load_result, result_path


def test_the_result_records_the_exact_command(tmp_path, capsys):
    out = tmp_path / "fid.json"
    argv = ["fidelity", "--out", str(out), "--seeds", "3", "--n-random", "1", "--steps", "300"]
    assert main(argv) == 0
    data = json.loads(out.read_text())
    assert data["command"] == "python -m quadlib.course.experiments.beyond " + " ".join(argv)
    assert data["settings"]["seed"] == 3 and len(data["labels"]) == 5
    default = next(a for a in load_result(out)["agreement"] if a["label"] == "50 it, dt 1/240 s")
    assert default["spearman"] == 1.0


def test_an_option_the_experiment_does_not_have_is_refused(tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:
        main(["fidelity", "--out", str(tmp_path / "x.json"), "--workers", "2"])
    assert stop.value.code == 2
    assert "--workers" in capsys.readouterr().err


def test_one_seed_experiments_refuse_several(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["robust", "--out", str(tmp_path / "x.json"), "--seeds", "1", "2"])
    assert "takes one seed" in capsys.readouterr().err


def test_run_experiment_names_an_unknown_setting():
    with pytest.raises(ValueError, match="population"):
        run_experiment("compare", population=10)


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_the_shipped_result_loads_and_says_how_it_was_made(name):
    data = load_result(name)
    assert data["experiment"] == name
    assert data["command"].startswith(f"python -m quadlib.course.experiments.beyond {name} --out data/results/beyond_{name}.json")


def test_an_unknown_experiment_name_is_refused():
    with pytest.raises(ValueError, match="experiments are"):
        result_path("walk")
