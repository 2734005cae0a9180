"""``quadlib evolve --method / --time-limit / --target``: the grown contract (the old one: test_evolution_cli.py)."""

import json

import pytest

from quadlib.cli.main import main
from quadlib.evolution.methods import EVOLVE_METHODS

FAST = ["--world", "2d", "--steps", "300", "--seed", "3", "--quiet"]


def evolve_cli(tmp_path, *extra):
    out = tmp_path / "run.json"
    status = main(["evolve", *FAST, "--out", str(out), *extra])
    return status, (json.loads(out.read_text()) if out.exists() else None)


def test_help_lists_every_method(capsys):
    assert main(["evolve", "--help"]) == 0
    text = " ".join(capsys.readouterr().out.split())
    assert all(name in text for name in EVOLVE_METHODS)


def test_the_default_method_is_the_papers_ga_with_population_30(tmp_path):
    status, data = evolve_cli(tmp_path, "--generations", "1")
    assert status == 0
    assert data["config"]["method"] == "paper-ga" and data["config"]["ga"]["population"] == 30
    assert data["config"]["ga"]["mutation"] == "point"
    assert "--method" not in data["command"]


@pytest.mark.parametrize("method", ["gaussian-ga", "cmaes", "live"])
def test_each_method_runs_with_its_own_population_and_records_its_settings(tmp_path, method):
    status, data = evolve_cli(tmp_path, "--method", method, "--generations", "2")
    assert status == 0
    assert data["config"]["method"] == method
    assert data["config"]["method_settings"] == EVOLVE_METHODS[method][1]
    assert f"--method {method}" in data["command"] and "--population" not in data["command"]


def test_population_changes_the_methods_population(tmp_path):
    status, data = evolve_cli(tmp_path, "--method", "live", "--population", "6", "--generations", "1")
    assert status == 0 and data["config"]["method_settings"]["population"] == 6
    assert data["history"][0]["evaluations"] == 6


@pytest.mark.parametrize("method", ["paper-ga", "live", "cmaes"])
def test_every_row_records_elapsed_seconds_and_cumulative_evaluations(tmp_path, method):
    _, data = evolve_cli(tmp_path, "--method", method, "--population", "5", "--generations", "3")
    rows = data["history"]
    assert all(isinstance(r["elapsed_s"], float) for r in rows)
    counts = [r["evaluations"] for r in rows]
    assert counts == sorted(counts) and counts[0] >= 1 and counts[-1] > counts[0]


def test_a_reached_target_stops_the_run_and_says_when(tmp_path):
    status, data = evolve_cli(tmp_path, "--method", "live", "--population", "5", "--target", "-100")
    assert status == 0 and len(data["history"]) == 1
    assert data["stopped_by"] == "target_fitness" and data["reached"]["evaluations"] == 1


def test_a_time_limit_stops_the_run(tmp_path):
    status, data = evolve_cli(tmp_path, "--method", "gaussian-ga", "--population", "4", "--time-limit", "0.01")
    elapsed = [row["elapsed_s"] for row in data["history"]]
    assert status == 0 and data["stopped_by"] == "time_s"
    assert elapsed[-1] >= 0.01 and all(e <= 0.01 for e in elapsed[:-1])  # checked between generations (ms rounding)
    assert "--time-limit 0.01" in data["command"]


@pytest.mark.parametrize("args, named", [
    (["--method", "nope"], "--method"),
    (["--time-limit", "0"], "--time-limit"),
    (["--time-limit", "inf"], "--time-limit"),
    (["--target", "nan"], "--target"),
    (["--method", "live", "--mutation", "gaussian"], "--mutation"),
    (["--method", "cmaes", "--checkpoint", "CKPT"], "checkpoint"),
    (["--method", "cmaes", "--seed", "0"], "seed"),
])
def test_bad_values_exit_2_with_one_line_naming_the_problem(tmp_path, capsys, args, named):
    args = [str(tmp_path / "c.json") if a == "CKPT" else a for a in args]
    status, _ = evolve_cli(tmp_path, *args, "--generations", "1")
    err = capsys.readouterr().err.strip()
    assert status == 2 and len(err.splitlines()) == 1 and named in err


def test_space_is_recorded_in_the_result_and_its_command_and_the_best_is_26_genes(tmp_path):
    status, data = evolve_cli(tmp_path, "--method", "live", "--space", "mirror", "--population", "5",
                              "--generations", "2")
    assert status == 0 and data["config"]["space"] == "mirror" and "--space mirror" in data["command"]
    assert len(data["best_genome"]) == 26


def test_without_space_the_method_searches_its_own(tmp_path):
    _, data = evolve_cli(tmp_path, "--generations", "1")
    assert data["config"]["space"] == EVOLVE_METHODS["paper-ga"][1]["space"] and "--space" not in data["command"]


def test_an_unknown_space_exits_2_naming_the_known_ones(tmp_path, capsys):
    status, _ = evolve_cli(tmp_path, "--space", "diagonal", "--generations", "1")
    err = capsys.readouterr().err
    assert status == 2 and "--space" in err and "mirror" in err
