"""``quadlib reproduce``'s verdict: bit for bit on the reference build; on another build, which gaits differ,
by how much and why, the outputs still written, exit 0, and ``--strict`` exit 1 (docs/platforms.md).

A build whose floats differ is played here by shifting the original's positions the verdict compares
against (``original_final_positions`` as ``quadlib.worlds.reference`` sees it), so these tests run on any build.
"""

import json

import pytest

from quadlib.cli.main import main
from quadlib.gait import PAPER_GAITS
from quadlib.worlds import reference
from quadlib.worlds.reference import GaitDifference, compare_with_original, the_verdict
from quadlib.worlds.world3d import World3D, original_final_positions


def _this_machines_positions() -> dict:
    if reference.reproduces_the_original():
        return original_final_positions()
    with World3D() as world:
        return {name: [float(v) for v in world.final_position(name)] for name in PAPER_GAITS}


@pytest.fixture
def another_build(monkeypatch):
    """The original's positions as a build whose floats differ sees them: this machine's, the Trot's x 0.375 m off."""
    here = _this_machines_positions()
    original = {**here, "trot": [here["trot"][0] + 0.375, *here["trot"][1:]]}
    monkeypatch.setattr(reference, "original_final_positions", lambda: original)
    return original


def test_reproduce_says_its_final_positions_are_the_originals_bit_for_bit(reference_build, tmp_path, capsys):
    assert main(["reproduce", "--out", str(tmp_path), "--no-gif", "--strict"]) == 0
    assert "all 4 final positions equal the original simulator's own, bit for bit" in capsys.readouterr().out
    written = json.loads((tmp_path / "paper_gaits.json").read_text())
    assert written["trot"]["final_position"][0] == -9.272925479395665


def test_on_another_build_reproduce_names_the_gait_that_differs_and_by_how_much(another_build, tmp_path, capsys):
    assert main(["reproduce", "--out", str(tmp_path), "--no-gif"]) == 0
    out = capsys.readouterr().out
    assert "DIFFERENT from the original simulator's final positions: 1 of 4 gaits" in out
    assert "  trot: x " in out and "(+0.375)" in out and "pacing:" not in out.split("DIFFERENT")[1]


def test_on_another_build_reproduce_says_why(another_build, tmp_path, capsys):
    main(["reproduce", "--out", str(tmp_path), "--no-gif"])
    out = capsys.readouterr().out
    assert "does not reproduce the paper's runs bit for bit. Why: the 3D gaits are chaotic" in out
    assert "pybullet 3.2.7" in out


def test_on_another_build_reproduce_still_writes_this_machines_table(another_build, tmp_path):
    main(["reproduce", "--out", str(tmp_path), "--no-gif"])
    written = json.loads((tmp_path / "paper_gaits.json").read_text())
    assert set(written) == {"boogie", "pacing", "trot", "speed_boat"}
    assert written["trot"]["final_position"] != another_build["trot"]


def test_strict_exits_1_on_another_build(another_build, tmp_path, capsys):
    assert main(["reproduce", "--out", str(tmp_path), "--no-gif", "--strict"]) == 1
    assert "DIFFERENT" in capsys.readouterr().out
    assert (tmp_path / "paper_gaits.json").is_file()


def test_strict_with_other_steps_exits_2_before_running(tmp_path, capsys):
    assert main(["reproduce", "--out", str(tmp_path), "--strict", "--steps", "300"]) == 2
    assert "--strict compares with the original's runs of 2500 steps" in capsys.readouterr().err
    assert not (tmp_path / "paper_gaits.json").exists()


def test_a_difference_reports_both_fitnesses_and_the_distance_apart():
    line = GaitDifference("trot", (-9.0, 0.2, 0.2), (-9.4, -0.1, 0.2)).line()
    assert line == "trot: x -9.000 -> -9.400, y 0.200 -> -0.100, |x|-|y| 8.800 -> 9.300 (+0.500), 0.5 m apart"


def test_equal_floats_are_bit_for_bit_and_a_last_bit_is_not():
    original = original_final_positions()["pacing"]
    nudged = [original[0] + abs(original[0]) * 2.0 ** -52, *original[1:]]
    assert compare_with_original({"pacing": original})[0].equal
    assert not compare_with_original({"pacing": nudged})[0].equal


def test_the_verdict_counts_every_gait_it_compares():
    same = [GaitDifference(n, (1.0, 0.0, 0.2), (1.0, 0.0, 0.2)) for n in ("boogie", "pacing")]
    assert the_verdict(same).startswith("all 2 final positions equal the original simulator's own, bit for bit")
