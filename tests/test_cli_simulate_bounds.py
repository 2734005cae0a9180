"""``quadlib simulate`` says on one stderr line when a gait lies outside the paper's bounds, and still runs it."""

import json

from quadlib.cli.main import main
from quadlib.cli.simulate import bounds_warning
from quadlib.gait import Gait, load_gait


def genes(frequency=0.12, force=3.0, first_angle=10.0):
    return [frequency, force, first_angle, 5.0, 90.0] + [10.0, 5.0, 90.0] * 7


def test_a_gait_inside_the_bounds_gets_no_warning():
    assert bounds_warning(Gait(genes())) is None and bounds_warning(load_gait("trot")) is None


def test_the_warning_names_every_gene_outside():
    line = bounds_warning(Gait(genes(frequency=1e6, force=1e308, first_angle=1e9)))
    assert "outside the paper's bounds" in line
    assert "frequency = 1e+06" in line and "force = 1e+308" in line and "LH-prox.max_angle = 1e+09" in line
    assert "\n" not in line


def test_simulate_warns_on_one_stderr_line_and_exits_0(tmp_path, capsys):
    path = tmp_path / "wild.json"
    path.write_text(json.dumps(genes(force=1e308)))
    assert main(["simulate", str(path), "--world", "2d", "--steps", "300"]) == 0
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "force = 1e+308" in err
