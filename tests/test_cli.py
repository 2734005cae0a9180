"""The command line: a contract for instructors' scripts."""

import json
import subprocess
import sys

import pytest

from quadlib.cli.main import main


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "quadlib", *args], capture_output=True, text=True, timeout=300)


def test_simulate_json_prints_the_contract_object():
    out = run_cli("simulate", "boogie", "--steps", "400", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert set(data) == {"final_position", "fitness", "fell"}
    assert set(data["fitness"]) == {"abs_x_minus_abs_y", "x_minus_abs_y", "euclidean"}
    assert len(data["final_position"]) == 3 and data["fell"] is False


def test_cli_output_carries_no_pybullet_banner():
    out = run_cli("simulate", "trot", "--steps", "300")
    assert "pybullet build time" not in out.stdout + out.stderr
    assert out.stdout.splitlines()[0].startswith("gait")


def test_simulate_reads_a_gait_file(tmp_path):
    from quadlib.gait import load_gait
    path = tmp_path / "g.json"
    path.write_text(json.dumps(load_gait("pacing").to_vector()))
    assert main(["simulate", str(path), "--steps", "300", "--json"]) == 0


@pytest.mark.parametrize("args, message", [
    (["simulate", "gallop"], "unknown gait 'gallop'"),
    (["simulate", "missing.json"], "missing.json: no such gait or evolution result file"),
    (["simulate", "trot", "--steps", "ten"], "argument --steps: expected a whole number"),
    (["simulate", "trot", "--steps", "50"], "argument --steps: expected a whole number of simulation steps "
                                            "(settle included) in 200..144000, got 50"),
    (["simulate", "trot", "--steps", "100000000"], "in 200..144000, got 100000000"),
    (["reproduce"], "--out"),
])
def test_bad_input_exits_2_with_one_line_and_no_traceback(args, message, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("content, message", [
    ("[0.1, 2", "not valid JSON"),
    ("[1, 2, 3]", "26 genes, got 3"),
    ("[0.12, 3, NaN" + ", 1" * 23 + "]", "gene 2 (LH-prox.max_angle) is not finite"),
])
def test_bad_gait_files_exit_2_naming_the_problem(tmp_path, content, message):
    path = tmp_path / "bad.json"
    path.write_text(content)
    out = run_cli("simulate", str(path))
    assert out.returncode == 2
    assert message in out.stderr and "Traceback" not in out.stderr


def test_reproduce_writes_the_json_contract_and_gifs(tmp_path):
    out = run_cli("reproduce", "--out", str(tmp_path), "--steps", "400")
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "paper_gaits.json").read_text())
    assert list(data) == ["boogie", "pacing", "trot", "speed_boat"]
    for entry in data.values():
        assert set(entry) == {"final_position", "fitness", "fell"}
    for name in data:
        assert (tmp_path / f"{name}.gif").read_bytes()[:6] == b"GIF89a"
    assert "speed_boat" in out.stdout and "|x|-|y|" in out.stdout


def test_reproduce_without_gifs_writes_none(tmp_path):
    assert main(["reproduce", "--out", str(tmp_path), "--no-gif", "--steps", "300"]) == 0
    assert not list(tmp_path.glob("*.gif"))


BAD_FILES = {
    "empty": (b"", "bad.json: the file is empty"),
    "blank": (b"  \n", "bad.json: the file is empty"),
    "binary": (b"\x89PNG\r\n\x1a\n\x00", "bad.json: not a text (UTF-8) gait or evolution result file"),
    "latin-1 text": ("[0.12, caf\xe9]".encode("latin-1"), "not a text (UTF-8)"),
    "json null": (b"null", "bad.json: a gait is a list of 26 numbers or a gait object, got null"),
    "json string": (b'"trot"', "got str"),
    "nested junk": (b'[[[1, 2]], {"a": [null]}]', "bad.json: gene 0 (frequency) is not a number"),
    "deep nesting": (b"[" * 100000 + b"]" * 100000, "bad.json: JSON nested too deeply"),
}


@pytest.mark.parametrize("content, message", BAD_FILES.values(), ids=BAD_FILES.keys())
def test_a_file_that_is_not_a_gait_exits_2_with_one_line_naming_it(tmp_path, capsys, content, message):
    path = tmp_path / "bad.json"
    path.write_bytes(content)
    assert main(["simulate", str(path)]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1


def test_a_gif_path_that_is_a_folder_exits_2_before_the_run(tmp_path, capsys):
    assert main(["simulate", "trot", "--gif", str(tmp_path)]) == 2
    assert f"--gif {tmp_path} is a folder, not a file" in capsys.readouterr().err


def test_reproduce_refuses_an_out_folder_it_cannot_write(tmp_path, capsys):
    blocker = tmp_path / "plain_file"
    blocker.write_text("")
    assert main(["reproduce", "--out", str(blocker), "--no-gif"]) == 2
    assert "plain_file: is a file, not a folder (the --out folder)" in capsys.readouterr().err
