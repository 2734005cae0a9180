"""``quadlib``'s top level: the version, the commands it lists, and the bounds every sub-command shares."""

import argparse

import pytest

from quadlib import __version__
from quadlib.cli import args
from quadlib.cli.main import main


def test_version_prints_the_package_version(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"quadlib {__version__}"


def test_help_lists_every_command(capsys):
    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    for command in ("reproduce", "simulate", "evolve", "sweep2d", "ga-baseline", "sensitivity", "beyond"):
        assert command in out


def test_beyond_help_lists_its_four_experiments(capsys):
    assert main(["beyond", "--help"]) == 0
    out = capsys.readouterr().out
    assert all(name in out for name in ("coevolve", "compare", "robust", "fidelity"))


def test_no_command_exits_2_with_one_line(capsys):
    assert main([]) == 2
    err = capsys.readouterr().err
    assert "COMMAND" in err and len(err.strip().splitlines()) == 1


def test_the_step_bound_is_ten_simulated_minutes():
    assert args.MAX_STEPS == 240 * 600


def test_the_lowest_step_count_is_the_settle_of_both_worlds():
    from quadlib.worlds import world2d, world3d
    assert args.SETTLE_STEPS == world3d.SETTLE_STEPS == world2d.SETTLE_STEPS


@pytest.mark.parametrize("text", ["199", "144001", "1e3", "", "-5"])
def test_steps_outside_the_bounds_are_refused_naming_them(text):
    with pytest.raises(argparse.ArgumentTypeError, match=r"in 200\.\.144000"):
        args.steps(text)


def test_an_out_file_in_a_folder_that_cannot_be_made_is_refused(tmp_path):
    blocker = tmp_path / "plain_file"
    blocker.write_text("")
    with pytest.raises(args.CliError, match="plain_file: is a file, not a folder"):
        args.out_file(blocker / "result.json")


def test_an_out_file_makes_its_folder(tmp_path):
    target = tmp_path / "new" / "result.json"
    assert args.out_file(target) == target and target.parent.is_dir() and not target.exists()
