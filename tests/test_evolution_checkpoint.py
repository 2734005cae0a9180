"""Checkpoints and resume: atomic JSON after every generation, resume == uninterrupted."""

import json

import numpy as np
import pytest

from quadlib.evolution import CheckpointError, GAConfig, GeneticAlgorithm, WorldSpec, evolve, load_result
from quadlib.evolution import checkpoint as ckpt

SPHERE = WorldSpec("sphere")


def quiet_evolve(**kwargs):
    kwargs.setdefault("spec", SPHERE)
    return evolve(stream=None, **kwargs)


def test_a_checkpoint_holds_the_whole_state(tmp_path):
    path = tmp_path / "run.ckpt.json"
    quiet_evolve(generations=2, seed=1, checkpoint=path)
    data = json.loads(path.read_text())
    assert set(data["settings"]) == {"ga", "world", "seed"}
    assert set(data["state"]) == {"generation", "population", "fitness", "rng", "history"}
    assert data["state"]["generation"] == 2 and len(data["state"]["population"]) == 30


def test_resuming_reaches_the_result_of_an_uninterrupted_run(tmp_path):
    path = tmp_path / "run.ckpt.json"
    straight = quiet_evolve(generations=4, seed=2)
    quiet_evolve(generations=2, seed=2, checkpoint=path)
    resumed = quiet_evolve(generations=4, seed=2, checkpoint=path, resume=True)
    assert resumed.history == straight.history
    assert resumed.best_genome == straight.best_genome


def test_the_ga_state_round_trips_through_json_bit_for_bit():
    ga = GeneticAlgorithm(seed=3)
    ga.ask()
    ga.tell(np.arange(30.0))
    again = GeneticAlgorithm.from_state(ga.config, json.loads(json.dumps(ga.state_dict())))
    assert np.array_equal(again.population, ga.population) and np.array_equal(again.fitness, ga.fitness)
    assert np.array_equal(again.ask(), ga.ask())


def test_non_finite_fitness_is_saved_as_null_and_loads_as_worst():
    ga = GeneticAlgorithm(seed=4)
    ga.ask()
    ga.tell(np.r_[np.arange(28.0), np.nan, np.inf])
    state = ga.state_dict()
    json.dumps(state, allow_nan=False)  # strict JSON
    assert state["fitness"][-2:] == [None, None]
    assert np.isnan(GeneticAlgorithm.from_state(ga.config, state).fitness[-1])


def test_a_resume_with_another_population_is_refused_naming_it(tmp_path):
    path = tmp_path / "run.ckpt.json"
    quiet_evolve(generations=1, seed=5, checkpoint=path)
    with pytest.raises(CheckpointError, match=r"ga\.population: 30 in the checkpoint, 20 now"):
        quiet_evolve(config=GAConfig(population=20), generations=2, seed=5, checkpoint=path, resume=True)


def test_a_resume_with_another_frequency_names_the_gene(tmp_path):
    path = tmp_path / "run.ckpt.json"
    quiet_evolve(generations=1, seed=6, checkpoint=path)
    with pytest.raises(CheckpointError, match=r"ga\.bounds\.high\[0\] \(frequency\): 0\.12 in the checkpoint, 0\.08"):
        quiet_evolve(config=GAConfig.paper(0.08), generations=2, seed=6, checkpoint=path, resume=True)


def test_a_resume_with_another_seed_or_fitness_is_refused(tmp_path):
    path = tmp_path / "run.ckpt.json"
    quiet_evolve(generations=1, seed=7, checkpoint=path)
    with pytest.raises(CheckpointError, match="seed: 7 in the checkpoint, 8 now"):
        quiet_evolve(generations=2, seed=8, checkpoint=path, resume=True)
    with pytest.raises(CheckpointError, match="world.fitness: 'abs_x_minus_abs_y' in the checkpoint, 'euclidean'"):
        quiet_evolve(spec=WorldSpec("sphere", fitness="euclidean"), generations=2, seed=7, checkpoint=path,
                     resume=True)


def test_resuming_a_missing_checkpoint_says_so(tmp_path):
    with pytest.raises(CheckpointError, match="no checkpoint to resume from"):
        quiet_evolve(generations=1, checkpoint=tmp_path / "absent.json", resume=True)


def test_a_file_that_is_not_a_checkpoint_is_refused(tmp_path):
    path = tmp_path / "other.json"
    path.write_text('{"history": []}')
    with pytest.raises(CheckpointError, match="not a quadlib evolution checkpoint"):
        ckpt.load_checkpoint(path)


def test_a_failed_write_leaves_the_previous_checkpoint_whole(tmp_path, monkeypatch):
    path = tmp_path / "run.ckpt.json"
    ckpt.write_json_atomic(path, {"kept": True})

    def broken_dump(data, handle, **kw):
        handle.write('{"half": ')
        raise OSError("disk full")

    monkeypatch.setattr(ckpt.json, "dump", broken_dump)
    with pytest.raises(OSError, match="disk full"):
        ckpt.write_json_atomic(path, {"kept": False})
    assert json.loads(path.read_text()) == {"kept": True}
    assert [p.name for p in tmp_path.iterdir()] == ["run.ckpt.json"]  # no temporary file left behind


def test_the_checkpoint_is_written_after_every_generation(tmp_path):
    path = tmp_path / "run.ckpt.json"
    seen = []
    quiet_evolve(generations=3, seed=9, checkpoint=path,
                 callback=lambda record, ga: seen.append(json.loads(path.read_text())["state"]["generation"]))
    assert seen == [1, 2, 3]


def test_a_saved_result_loads_back(tmp_path):
    result = quiet_evolve(generations=2, seed=10)
    result.save(tmp_path / "run.json")
    again = load_result(tmp_path / "run.json")
    assert again.history == result.history and again.best_genome == result.best_genome
    assert again.config == json.loads(json.dumps(result.config))


def test_the_shipped_reference_run_replays_to_its_best_fitness():
    result = load_result("paper_ga_trot_seed1")
    spec = WorldSpec.from_dict(result.config["world"])
    assert result.config["seed"] == 1 and result.config["ga"]["population"] == 30
    assert result.extras["command"].startswith("python -m quadlib evolve --world 3d --frequency 0.12")
    assert spec.score(spec.build().final_position(result.best_genome, steps=spec.steps)) == result.best_fitness


def test_a_written_file_has_ordinary_permissions(tmp_path):
    import os
    import stat
    path = tmp_path / "run.json"
    ckpt.write_json_atomic(path, {})
    plain = tmp_path / "plain.json"
    plain.write_text("{}")
    assert stat.S_IMODE(os.stat(path).st_mode) == stat.S_IMODE(os.stat(plain).st_mode)
