"""``quadlib evolve``: the contract of its options and of its JSON output (replays: test_cli_replay.py)."""

import json
import subprocess
import sys

import pytest

from quadlib.cli.main import main
from quadlib.evolution import without_timing
from quadlib.worlds import spec as worlds

FAST = ["--population", "4", "--generations", "2", "--steps", "300", "--seed", "3"]


def evolve_cli(tmp_path, *extra):
    out = tmp_path / "run.json"
    status = main(["evolve", *FAST, "--out", str(out), *extra])
    return status, out


def test_evolve_writes_history_best_genome_and_config(tmp_path, capsys):
    status, out = evolve_cli(tmp_path, "--world", "3d", "--frequency", "0.12", "--fitness", "abs_x_minus_abs_y")
    data = json.loads(out.read_text())
    assert status == 0
    assert [r["generation"] for r in data["history"]] == [0, 1]
    assert {"best_fitness", "mean_fitness"} <= set(data["history"][0])
    assert len(data["best_genome"]) == 26 and data["best_genome"][0] == 0.12
    assert data["config"]["seed"] == 3 and data["config"]["ga"]["population"] == 4
    assert data["config"]["world"]["fitness"] == "abs_x_minus_abs_y"
    assert data["command"].startswith("python -m quadlib evolve --world 3d --frequency 0.12")


def test_evolve_prints_one_line_per_generation(tmp_path, capsys):
    evolve_cli(tmp_path)
    lines = capsys.readouterr().out.splitlines()
    assert [line.split()[:2] for line in lines[:2]] == [["gen", "0"], ["gen", "1"]]
    assert all(word in lines[0] for word in ("best", "mean", "evals/s", "ETA"))


@pytest.mark.parametrize("fitness", ["x_minus_abs_y", "euclidean"])
def test_evolve_takes_the_other_fitnesses(tmp_path, fitness):
    status, out = evolve_cli(tmp_path, "--fitness", fitness, "--quiet", "--generations", "1")
    assert status == 0 and json.loads(out.read_text())["config"]["world"]["fitness"] == fitness


def test_the_mutation_can_be_swapped_and_is_recorded(tmp_path):
    status, out = evolve_cli(tmp_path, "--quiet", "--mutation", "gaussian", "--mutation-rate", "0.2")
    data = json.loads(out.read_text())
    assert status == 0 and (data["config"]["ga"]["mutation"], data["config"]["ga"]["mutation_rate"]) == ("gaussian", 0.2)
    assert "--mutation gaussian --mutation-rate 0.2" in data["command"]


def test_two_workers_write_the_serial_result(tmp_path):
    _, serial = evolve_cli(tmp_path, "--quiet")
    history = without_timing(json.loads(serial.read_text())["history"])
    _, pooled = evolve_cli(tmp_path, "--quiet", "--workers", "2")
    assert without_timing(json.loads(pooled.read_text())["history"]) == history


def test_resume_continues_the_checkpoint(tmp_path):
    ckpt = tmp_path / "run.ckpt.json"
    _, straight = evolve_cli(tmp_path, "--quiet", "--generations", "3")
    history = without_timing(json.loads(straight.read_text())["history"])
    evolve_cli(tmp_path, "--quiet", "--generations", "1", "--checkpoint", str(ckpt))
    status, resumed = evolve_cli(tmp_path, "--quiet", "--generations", "3", "--checkpoint", str(ckpt), "--resume")
    assert status == 0 and without_timing(json.loads(resumed.read_text())["history"]) == history


def test_a_resume_with_other_settings_exits_2_naming_the_difference(tmp_path, capsys):
    ckpt = tmp_path / "run.ckpt.json"
    evolve_cli(tmp_path, "--quiet", "--generations", "1", "--checkpoint", str(ckpt))
    capsys.readouterr()
    status, _ = evolve_cli(tmp_path, "--quiet", "--checkpoint", str(ckpt), "--resume", "--fitness", "euclidean")
    err = capsys.readouterr().err
    assert status == 2 and "world.fitness: 'abs_x_minus_abs_y' in the checkpoint, 'euclidean' now" in err


BAD_ARGUMENTS = {
    "population 0": (["--population", "0"], "--population"),
    "frequency nan": (["--frequency", "nan"], "--frequency"),
    "unknown fitness": (["--fitness", "speed"], "--fitness"),
    "unknown world": (["--world", "4d"], "--world"),
    "resume without checkpoint": (["--resume"], "--resume needs --checkpoint"),
    "resume of a missing checkpoint": (["--resume", "--checkpoint", "/nonexistent/c.json"], "no checkpoint"),
    "workers and scheduler": (["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "not both"),
    "seed not a number": (["--seed", "one"], "--seed"),
    "mutation rate above 1": (["--mutation-rate", "2"], "--mutation-rate"),
    "steps beyond ten simulated minutes": (["--steps", "144001"], "argument --steps: expected a whole number of "
                                           "simulation steps (settle included) in 200..144000, got 144001"),
    "workers beyond the bound": (["--workers", "100000"], "argument --workers: expected a number of processes in 1..256"),
}


@pytest.mark.parametrize("args, named", BAD_ARGUMENTS.values(), ids=BAD_ARGUMENTS.keys())
def test_bad_arguments_exit_2_with_one_line_naming_the_problem(tmp_path, capsys, args, named):
    status = main(["evolve", "--out", str(tmp_path / "run.json"), *args])
    err = capsys.readouterr().err
    assert status == 2 and named in err and len(err.strip().splitlines()) == 1


def test_a_missing_out_exits_2(capsys):
    assert main(["evolve", "--generations", "1"]) == 2
    assert "--out" in capsys.readouterr().err


def test_a_world_that_is_not_installed_exits_2_naming_it(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(worlds.WORLDS, "2d", "quadlib.no_such_world:World2D")
    status, _ = evolve_cli(tmp_path, "--world", "2d")
    err = capsys.readouterr().err
    assert status == 2 and "world '2d' is not available" in err


def test_bad_arguments_from_the_shell_print_no_traceback(tmp_path):
    done = subprocess.run([sys.executable, "-m", "quadlib", "evolve", "--out", str(tmp_path / "r.json"),
                           "--population", "-3"], capture_output=True, text=True)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


def test_an_out_whose_folder_cannot_be_made_exits_2_before_the_run(tmp_path, capsys):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    assert main(["evolve", *FAST, "--out", str(blocker / "run.json")]) == 2
    err = capsys.readouterr().err
    assert "a_file: is a file, not a folder (the folder of --out)" in err and len(err.strip().splitlines()) == 1


def test_an_out_that_is_a_folder_exits_2(tmp_path, capsys):
    assert main(["evolve", *FAST, "--out", str(tmp_path)]) == 2
    assert f"--out {tmp_path} is a folder, not a file" in capsys.readouterr().err
