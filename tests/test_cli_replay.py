"""``quadlib simulate RESULT.json`` replays an evolution result as it was evolved: same world, steps, fitness."""

import json

import pytest

from quadlib.cli.main import main
from quadlib.gait import load_gait

SHORT_RUN = ["--population", "6", "--generations", "2", "--steps", "400", "--seed", "5", "--quiet"]


@pytest.fixture(scope="module")
def evolved(tmp_path_factory):
    """A short seeded run in each world, with a fitness other than the default in 2D."""
    folder = tmp_path_factory.mktemp("runs")
    runs = {}
    for world, fitness in (("2d", "x_minus_abs_y"), ("3d", "abs_x_minus_abs_y")):
        out = folder / f"run{world}.json"
        assert main(["evolve", "--world", world, "--fitness", fitness, *SHORT_RUN, "--out", str(out)]) == 0
        runs[world] = out
    return runs


def replay_json(path, capsys, *extra):
    capsys.readouterr()
    assert main(["simulate", str(path), "--json", *extra]) == 0
    return json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("world", ["2d", "3d"])
def test_a_replay_scores_what_the_evolution_reported(evolved, world, capsys):
    saved = json.loads(evolved[world].read_text())
    fitness = saved["config"]["world"]["fitness"]
    assert replay_json(evolved[world], capsys)["fitness"][fitness] == saved["best_fitness"]


def test_a_2d_result_replays_in_2d_not_3d(evolved, capsys):
    assert replay_json(evolved["2d"], capsys)["final_position"][1] == 0.0  # the 2D world has no y


@pytest.mark.parametrize("world", ["2d", "3d"])
def test_the_text_replay_ends_with_the_runs_fitness_and_the_reported_one(evolved, world, capsys):
    saved = json.loads(evolved[world].read_text())
    capsys.readouterr()
    assert main(["simulate", str(evolved[world])]) == 0
    last = capsys.readouterr().out.splitlines()[-1]
    reported = f"{saved['best_fitness']:.4f} m"
    assert last == (f"replayed as evolved: {world} world, 400 steps; {saved['config']['world']['fitness']} = "
                    f"{reported} (the evolution reported {reported})")


def test_a_world_that_contradicts_the_result_is_refused(evolved, capsys):
    assert main(["simulate", str(evolved["2d"]), "--world", "3d"]) == 2
    err = capsys.readouterr().err
    assert "--world 3d: run2d was evolved in the 2d world" in err and len(err.strip().splitlines()) == 1


def test_other_steps_are_allowed_and_the_replay_says_they_differ(evolved, capsys):
    capsys.readouterr()
    assert main(["simulate", str(evolved["2d"]), "--steps", "300"]) == 0
    assert "it was evolved with 400 steps, so the two need not agree" in capsys.readouterr().out


def test_the_evolve_command_names_a_replay_that_means_the_same(evolved, tmp_path, capsys):
    out = tmp_path / "r.json"
    assert main(["evolve", "--world", "2d", *SHORT_RUN[:-1], "--out", str(out)]) == 0
    assert f"simulate {out}" in capsys.readouterr().out.splitlines()[-1]


def test_a_checkpoint_is_refused_naming_what_it_is(tmp_path, capsys):
    ckpt = tmp_path / "c.json"
    main(["evolve", "--world", "2d", *SHORT_RUN, "--generations", "1", "--out", str(tmp_path / "r.json"),
          "--checkpoint", str(ckpt)])
    capsys.readouterr()
    assert main(["simulate", str(ckpt)]) == 2
    assert "c.json: this is an evolution checkpoint" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["nb02_sweep_trot", "beyond_compare", "nb03_ga_vs_random_2d", "paper_sensitivity"])
def test_a_shipped_result_of_another_kind_is_refused_not_run_in_3d(name, capsys):
    from importlib.resources import as_file

    from quadlib.io import shipped
    with pytest.MonkeyPatch.context() as patch:
        import quadlib.cli.simulate as simulate
        patch.setattr(simulate, "run_gait", lambda *a, **k: pytest.fail("ran a file that is not a gait"))
        with as_file(shipped("results", f"{name}.json")) as path:
            assert main(["simulate", str(path)]) == 2
    err = capsys.readouterr().err
    assert ", not a gait" in err and len(err.strip().splitlines()) == 1


def test_a_result_evolved_in_a_world_simulate_cannot_show_is_refused(tmp_path, capsys):
    path = tmp_path / "toy.json"
    path.write_text(json.dumps({"best_genome": load_gait("trot").to_vector(), "best_fitness": 1.0,
                                "config": {"world": {"world": "sphere", "steps": 400}}}))
    assert main(["simulate", str(path)]) == 2
    assert "evolved in the world 'sphere'; simulate replays 3d and 2d runs" in capsys.readouterr().err


def test_a_result_with_a_broken_world_record_names_it(tmp_path, capsys):
    path = tmp_path / "odd.json"
    path.write_text(json.dumps({"best_genome": load_gait("trot").to_vector(),
                                "config": {"world": {"world": "2d", "steps": -4}}}))
    assert main(["simulate", str(path)]) == 2
    assert "odd.json: config.world is not a world this quadlib can build: steps must be" in capsys.readouterr().err


@pytest.mark.parametrize("gene, value, reason", [
    ("force", 0.0, "the motors exert no torque"),
    ("frequency", 0.0, "every joint holds one angle"),
])
def test_a_gait_file_that_cannot_move_is_refused_with_the_reason(tmp_path, capsys, gene, value, reason):
    path = tmp_path / "still.json"
    path.write_text(load_gait("trot").with_gene(gene, value).to_json())
    assert main(["simulate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "still.json: gene" in err and reason in err


def test_a_gait_file_with_a_negative_force_is_refused(tmp_path, capsys):
    genes = load_gait("trot").to_vector()
    genes[1] = -2.0
    path = tmp_path / "neg.json"
    path.write_text(json.dumps(genes))
    assert main(["simulate", str(path)]) == 2
    assert "neg.json: gene 1 (force) is a motor torque limit in N*m, >= 0; got -2.0" in capsys.readouterr().err
