"""The experiments as ``quadlib`` sub-commands: bounds checked before any work, results that record their command."""

import json

import pytest

import quadlib.course.experiments.beyond.experiments as beyond_experiments
import quadlib.course.experiments.ga_baseline as ga_baseline
import quadlib.course.experiments.sensitivity as sensitivity
import quadlib.course.experiments.sweep2d as sweep2d
from quadlib.cli.main import main

WORK = {  # the function each command hands the work to
    "sweep2d": (sweep2d, "sweep_force_frequency"),
    "ga-baseline": (ga_baseline, "compare_with_random"),
    "sensitivity": (sensitivity, "sweep"),
    "beyond": (beyond_experiments, "run_experiment"),
}


@pytest.fixture
def no_work(monkeypatch):
    """Fail the test if a command starts its work."""
    for module, name in WORK.values():
        monkeypatch.setattr(module, name, lambda *a, **k: pytest.fail("the work started"))


BAD = {
    "sweep2d grid of 0": (["sweep2d", "--forces", "1", "2", "0"], "argument --forces: expected LOW HIGH N"),
    "sweep2d grid too fine": (["sweep2d", "--frequencies", "0.1", "0.2", "501"], "N a whole number in 1..500"),
    "sweep2d negative force": (["sweep2d", "--forces", "-1", "2", "3"], "LOW and HIGH finite numbers >= 0 N*m"),
    "sweep2d nan frequency": (["sweep2d", "--frequencies", "nan", "0.2", "3"], "argument --frequencies"),
    "sweep2d workers 0": (["sweep2d", "--workers", "0"], "argument --workers: expected a number of processes in 1..256"),
    "sweep2d steps too many": (["sweep2d", "--steps", "999999"], "argument --steps"),
    "sweep2d unknown gait": (["sweep2d", "--gait", "gallop"], "unknown gait 'gallop'"),
    "ga-baseline negative seed": (["ga-baseline", "--seeds", "1", "-2"], "argument --seeds: expected a seed, "
                                  "a whole number >= 0, got -2"),
    "ga-baseline generations 0": (["ga-baseline", "--generations", "0"], "argument --generations"),
    "ga-baseline frequency 0": (["ga-baseline", "--frequency", "0"], "argument --frequency"),
    "ga-baseline unknown fitness": (["ga-baseline", "--fitness", "speed"], "argument --fitness"),
    "sensitivity n 0": (["sensitivity", "--n", "0"], "argument --n: expected a whole number >= 1, got 0"),
    "sensitivity scale 1": (["sensitivity", "--scales", "1"], "argument --scales: expected a relative scale in [0, 1)"),
    "sensitivity unknown gait": (["sensitivity", "--gaits", "gallop"], "argument --gaits"),
    "sensitivity seed text": (["sensitivity", "--seed", "x"], "argument --seed"),
    "beyond budget 0": (["beyond", "compare", "--budget", "0"], "argument --budget"),
    "beyond seeds text": (["beyond", "coevolve", "--seeds", "one"], "argument --seeds"),
    "beyond k 0": (["beyond", "robust", "--k", "0"], "argument --k"),
    "beyond held-out 0": (["beyond", "robust", "--held-out", "0"], "argument --held-out"),
    "beyond n-random 0": (["beyond", "fidelity", "--n-random", "0"], "argument --n-random"),
    "beyond workers huge": (["beyond", "compare", "--workers", "1000"], "argument --workers"),
    "beyond unknown experiment": (["beyond", "walk"], "argument EXPERIMENT: invalid choice: 'walk'"),
}


@pytest.mark.parametrize("argv, named", BAD.values(), ids=BAD.keys())
def test_a_bad_argument_exits_2_with_one_line_naming_it_before_any_work(no_work, tmp_path, capsys, argv, named):
    assert main([*argv, "--out", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err
    assert named in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("argv", [["sweep2d"], ["ga-baseline"], ["sensitivity"], ["beyond", "compare"],
                                  ["beyond", "fidelity"]], ids=lambda a: " ".join(a))
def test_an_out_folder_that_cannot_be_written_is_refused_before_any_work(no_work, tmp_path, capsys, argv):
    blocker = tmp_path / "plain_file"
    blocker.write_text("")
    assert main([*argv, "--out", str(blocker / "r.json")]) == 2
    assert "plain_file: is a file, not a folder (the folder of --out)" in capsys.readouterr().err


def test_sweep2d_writes_a_loadable_sweep_that_records_its_command(tmp_path, capsys):
    out = tmp_path / "sweep.json"
    argv = ["sweep2d", "--gait", "boogie", "--forces", "1", "2", "2", "--frequencies", "0.04", "0.08", "2",
            "--steps", "400", "--out", str(out)]
    assert main(argv) == 0
    saved = sweep2d.load_sweep(out)
    assert saved.x.shape == (2, 2) and saved.command == "quadlib " + " ".join(argv)
    assert "farthest" in capsys.readouterr().out


def test_ga_baseline_writes_a_comparison_that_records_its_command(tmp_path, capsys):
    out = tmp_path / "cmp.json"
    argv = ["ga-baseline", "--generations", "1", "--seeds", "4", "--steps", "300", "--out", str(out)]
    assert main(argv) == 0
    data = json.loads(out.read_text())
    assert data["command"] == "quadlib " + " ".join(argv) and [r["seed"] for r in data["runs"]] == [4]


def test_sensitivity_writes_a_sweep_that_records_its_command(tmp_path, capsys):
    out = tmp_path / "sens.json"
    argv = ["sensitivity", "--n", "1", "--gaits", "boogie", "--kinds", "mass", "--scales", "0.01", "--out", str(out)]
    assert main(argv) == 0
    data = sensitivity.load_results(out)
    assert data["command"] == "quadlib " + " ".join(argv) and len(data["runs"]) == 1


def test_a_command_with_spaces_is_recorded_quoted_for_a_shell(tmp_path, capsys):
    out = tmp_path / "a folder" / "sweep.json"
    assert main(["sweep2d", "--forces", "1", "1", "1", "--frequencies", "0.1", "0.1", "1", "--steps", "300",
                 "--out", str(out)]) == 0
    assert sweep2d.load_sweep(out).command.endswith(f"--out '{out}'")


def test_the_experiment_modules_have_no_command_line_of_their_own():
    for module in (sweep2d, ga_baseline, sensitivity):
        assert not hasattr(module, "main")
    import importlib.util
    assert importlib.util.find_spec("quadlib.course.experiments.beyond.__main__") is None


def shipped_commands():
    from quadlib.io import shipped, shipped_names
    for folder in ("results", "evolved"):
        for name in shipped_names(folder):
            data = json.loads(shipped(folder, f"{name}.json").read_text())
            if isinstance(data, dict) and "command" in data:
                yield f"{folder}/{name}", data["command"]



SHIPPED_COMMANDS = dict(shipped_commands())


@pytest.mark.parametrize("name", SHIPPED_COMMANDS)
def test_every_shipped_result_records_a_command_quadlib_parses(name):
    import shlex

    from quadlib.cli.main import build_parser
    words = shlex.split(SHIPPED_COMMANDS[name])
    if words[:3] == ["python", "-m", "quadlib"]:  # the same program as `quadlib`
        words = ["quadlib", *words[3:]]
    assert words[0] == "quadlib", SHIPPED_COMMANDS[name]
    build_parser().parse_args(words[1:])
