"""Checkpoints and resume: atomic JSON after every generation, resume == uninterrupted."""

import json

import numpy as np
import pytest

import quadlib.io
from quadlib.evolution import (CheckpointError, EvolutionResult, GAConfig, GeneticAlgorithm, WorldSpec, evolve,
                               load_result, without_timing)
from quadlib.evolution import checkpoint as ckpt
from quadlib.io import shipped_names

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
    assert without_timing(resumed.history) == without_timing(straight.history)
    assert resumed.best_genome == straight.best_genome


def test_a_resumed_history_keeps_counting_evaluations_and_time(tmp_path):
    path = tmp_path / "run.ckpt.json"
    quiet_evolve(generations=2, seed=2, checkpoint=path)
    resumed = quiet_evolve(generations=4, seed=2, checkpoint=path, resume=True)
    assert [r["evaluations"] for r in resumed.history] == [30, 58, 86, 114]
    elapsed = [r["elapsed_s"] for r in resumed.history]
    assert elapsed == sorted(elapsed) and len(resumed.wall_s) == 2  # wall_s: this session's generations
    assert resumed.evaluations == 114 and resumed.elapsed_s >= elapsed[-1]  # the whole run's, as in the rows


def test_a_version_1_checkpoint_resumes_with_its_history_upgraded(tmp_path):
    path = tmp_path / "run.ckpt.json"
    straight = quiet_evolve(generations=3, seed=3)
    quiet_evolve(generations=2, seed=3, checkpoint=path)
    data = json.loads(path.read_text())
    data["version"] = 1  # as written before: evaluations per generation, no elapsed_s
    data["state"]["history"] = [{**{k: v for k, v in r.items() if k != "elapsed_s"}, "evaluations": n}
                                for r, n in zip(data["state"]["history"], (30, 28))]
    path.write_text(json.dumps(data))
    resumed = quiet_evolve(generations=3, seed=3, checkpoint=path, resume=True)
    assert [r["evaluations"] for r in resumed.history] == [30, 58, 86]
    assert without_timing(resumed.history)[2] == without_timing(straight.history)[2]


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


def refused_untouched(path, text: str, match: str):
    """Resuming ``path`` holding ``text`` raises a one-line CheckpointError matching ``match``; the file stays."""
    path.write_text(text)
    with pytest.raises(CheckpointError, match=match) as refusal:
        quiet_evolve(generations=3, seed=1, checkpoint=path, resume=True)
    assert path.read_text() == text and str(path) in str(refusal.value)
    assert len(str(refusal.value).splitlines()) == 1


def test_a_truncated_checkpoint_is_refused_and_not_overwritten(tmp_path):
    path = tmp_path / "run.ckpt.json"
    quiet_evolve(generations=1, seed=1, checkpoint=path)
    whole = path.read_text()
    refused_untouched(path, whole[: len(whole) // 2], r"not valid JSON .* at line 1, column \d+")


def test_an_empty_checkpoint_is_refused_and_not_overwritten(tmp_path):
    refused_untouched(tmp_path / "run.ckpt.json", "", "the file is empty")


def damaged(tmp_path, change) -> tuple:
    path = tmp_path / "run.ckpt.json"
    quiet_evolve(generations=2, seed=1, checkpoint=path)
    data = json.loads(path.read_text())
    change(data["state"])
    return path, json.dumps(data)


def test_a_checkpoint_with_a_genome_missing_is_refused_and_not_overwritten(tmp_path):
    path, text = damaged(tmp_path, lambda state: state["population"].pop())
    refused_untouched(path, text, "is damaged: the population has 29 genomes, the settings say 30")


def test_a_checkpoint_with_a_short_genome_is_refused_naming_it(tmp_path):
    path, text = damaged(tmp_path, lambda state: state["population"][3].pop())
    refused_untouched(path, text, "is damaged: a genome of the population does not have 26 genes")


def test_a_checkpoint_whose_history_does_not_match_its_generation_is_refused(tmp_path):
    path, text = damaged(tmp_path, lambda state: state["history"].pop())
    refused_untouched(path, text, "is damaged: the history has 1 rows for 2 generations")


def test_a_checkpoint_with_a_broken_random_state_is_refused(tmp_path):
    path, text = damaged(tmp_path, lambda state: state["rng"].update(bit_generator="Nonsense"))
    refused_untouched(path, text, "is damaged: the random generator's state")


def test_a_checkpoint_without_its_rng_is_refused(tmp_path):
    path, text = damaged(tmp_path, lambda state: state.pop("rng"))
    refused_untouched(path, text, "is damaged: the state has no rng")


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

    monkeypatch.setattr(quadlib.io.json, "dump", broken_dump)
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


def test_every_history_row_records_generation_fitness_evaluations_and_time():
    history = quiet_evolve(generations=3, seed=11).history
    assert all({"generation", "best_fitness", "mean_fitness", "evaluations", "elapsed_s"} <= set(r) for r in history)
    assert [r["evaluations"] for r in history] == [30, 58, 86]
    assert all(isinstance(r["elapsed_s"], float) for r in history)


def test_an_older_result_loads_with_cumulative_evaluations(tmp_path):
    result = quiet_evolve(generations=3, seed=12)
    old = result.to_dict()
    old["history"] = [{**{k: v for k, v in r.items() if k != "elapsed_s"}, "evaluations": n}
                      for r, n in zip(old["history"], (30, 28, 28))]
    (tmp_path / "old.json").write_text(json.dumps(old))
    again = EvolutionResult.load(tmp_path / "old.json")
    assert [r["evaluations"] for r in again.history] == [30, 58, 86]
    assert [r["elapsed_s"] for r in again.history] == old["wall_s"]  # one session: its wall_s is the run's time


@pytest.mark.parametrize("name", shipped_names("evolved"))
def test_every_shipped_run_loads(name):
    result = load_result(name)
    evaluations = [r["evaluations"] for r in result.history]
    assert evaluations[0] == result.config["ga"]["population"] and evaluations == sorted(evaluations)
    assert all("elapsed_s" in r for r in result.history)


def test_the_shipped_reference_run_replays_to_its_best_fitness(reference_build):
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
