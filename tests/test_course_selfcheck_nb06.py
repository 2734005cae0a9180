"""Notebook 06's exercises: the process pool and the straight-distance fitness; their checks and fallbacks.

(The first-generation exercise's check is specified in test_selfcheck_nb06.py.)
"""

import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor, as_completed
from pathlib import Path

import nbformat
import numpy as np
import pytest

from quadlib.course.experiments.evolved_gaits import first_generation_beating
from quadlib.course.selfcheck import nb06
from quadlib.gait import Gait
from quadlib.worlds.spec import fitness_of

NOTEBOOK = Path(__file__).resolve().parents[1] / "notebooks" / "06-evolving-3d-gaits.ipynb"


def problems(capsys) -> list[str]:
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def spawn_pool(workers):
    return ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))


# -- the pool ------------------------------------------------------------------------------------------------
def pool_right(spec, genomes, workers=2):
    with spawn_pool(workers) as pool:
        futures = [pool.submit(fitness_of, spec, g) for g in genomes]
        return np.array([f.result() for f in futures], dtype=float)


def pool_as_completed(spec, genomes, workers=2):
    with spawn_pool(workers) as pool:
        futures = [pool.submit(fitness_of, spec, g) for g in genomes]
        return np.array([f.result() for f in as_completed(futures)], dtype=float)


def pool_of_threads(spec, genomes, workers=2):
    with ThreadPoolExecutor(workers) as pool:
        return np.array(list(pool.map(fitness_of, [spec] * len(genomes), genomes)))


def pool_per_genome(spec, genomes, workers=2):
    fitness = []
    for g in genomes:
        with spawn_pool(workers) as pool:
            fitness.append(pool.submit(fitness_of, spec, g).result())
    return np.array(fitness)


def serial_list(spec, genomes, workers=2):
    return [fitness_of(spec, g) for g in genomes]


def pool_stub(spec, genomes, workers=2):
    raise NotImplementedError


def test_the_probe_world_says_which_process_ran_which_genome():
    world = nb06.ProbeWorld()
    x, y, _ = world.final_position(Gait(nb06.probe_genome(4, 0.0)))
    assert (x, y) == (os.getpid() * 1000 + 4, 0.0)


def test_the_probe_batch_puts_its_slowest_genome_first():
    _, genomes = nb06.probe_batch()
    assert genomes[0, 2] == nb06.SLOW_FIRST_S * 100 and np.all(genomes[1:, 2] < genomes[0, 2])


def test_a_spawned_pool_kept_for_the_batch_passes(capsys):
    assert nb06.check_evaluate_in_pool(pool_right) is True
    assert "checks passed" in capsys.readouterr().out


def test_the_reference_pool_passes_its_own_check():
    assert nb06.check_evaluate_in_pool(nb06._reference_evaluate_in_pool) is True


@pytest.mark.parametrize("wrong, start", [
    (pool_as_completed, "the fitness values come back in the order the workers finished"),
    (pool_of_threads, "the genomes ran in this process"),
    (pool_per_genome, "6 different processes ran 6 genomes with workers=2"),
    (serial_list, "return a numpy array of floats"),
    (lambda spec, genomes, workers=2: None, "your function returned None"),
    (pool_stub, "the function still raises NotImplementedError"),
])
def test_each_wrong_pool_gets_its_own_message(capsys, wrong, start):
    assert nb06.check_evaluate_in_pool(wrong) is False
    found = problems(capsys)
    assert len(found) == 1 and found[0].startswith(start), found


def test_a_pool_is_checked_once_per_function(capsys, monkeypatch):
    assert nb06.check_evaluate_in_pool(pool_right) is True
    monkeypatch.setattr(nb06, "probe_batch", lambda: pytest.fail("the pool was started again"))
    assert nb06.check_evaluate_in_pool(pool_right) is True
    assert capsys.readouterr().out.count("checks passed") == 2


def test_an_unfinished_pool_falls_back_to_the_reference(capsys):
    chosen = nb06.use_evaluate_in_pool(pool_stub)
    assert chosen is nb06._reference_evaluate_in_pool
    assert "reference implementation" in capsys.readouterr().out


def test_a_finished_pool_is_used(capsys):
    assert nb06.use_evaluate_in_pool(pool_right) is pool_right


# -- straight_distance -----------------------------------------------------------------------------------------
def right_fitness(trajectory):
    xy = np.asarray(trajectory, dtype=float)[:, :2]
    path = np.hypot(*np.diff(xy, axis=0).T).sum()
    return 0.0 if path == 0 else float(np.hypot(*(xy[-1] - xy[0])) ** 2 / path)


def net(t):
    t = np.asarray(t, float)
    return float(np.hypot(*(t[-1, :2] - t[0, :2])))


def path(t, columns=2):
    return float(np.linalg.norm(np.diff(np.asarray(t, float)[:, :columns], axis=0), axis=1).sum())


def test_a_right_fitness_passes_the_public_and_the_hidden_check():
    assert nb06.check_straight_distance(right_fitness) is True
    assert nb06.check_straight_distance_hidden(right_fitness) is True


def test_the_reference_passes_its_checks():
    assert nb06.check_straight_distance(nb06._reference_straight_distance) is True
    assert nb06.check_straight_distance_hidden(nb06._reference_straight_distance) is True


def test_the_known_answers_are_the_displacement_squared_over_the_path_length():
    answers = {description[:12]: expected for description, _, expected in nb06.fitness_cases()}
    assert answers["a straight 4"] == 4.0 and answers["2 m out and "] == 0.0
    assert abs(answers["a quarter ci"] - 8 / np.pi) < 1e-5


@pytest.mark.parametrize("wrong, start", [
    (net, "you returned the net displacement"),
    (lambda t: net(t) / path(t) if path(t) else 0.0, "you returned the straightness"),
    (path, "you returned the path length"),
    (lambda t: 0.0 if not path(t, 3) else net(t) ** 2 / path(t, 3), "measure the path in the ground plane"),
    (lambda t: 0.0 if not path(t) else (t[-1, 0] - t[0, 0]) ** 2 / path(t), "you used only x"),
    (lambda t: net(t) ** 2 / path(t), "a body that never moved has path length 0"),
    (lambda t: None, "your function returned None"),
])
def test_each_wrong_fitness_gets_its_own_message(capsys, wrong, start):
    assert nb06.check_straight_distance(wrong) is False
    found = problems(capsys)
    assert len(found) == 1 and found[0].startswith(start), found


def test_a_fitness_that_changes_the_trajectory_is_told_so(capsys):
    def sorts(t):
        t.sort(axis=0)
        return right_fitness(t)

    assert nb06.check_straight_distance(sorts) is False
    assert problems(capsys)[0].startswith("your function changed the trajectory")


def test_an_unfinished_fitness_falls_back_to_the_reference():
    assert nb06.use_straight_distance(lambda t: None) is nb06._reference_straight_distance


def test_a_finished_fitness_is_used():
    assert nb06.use_straight_distance(right_fitness) is right_fitness


# -- first_generation's fallback, and what the notebook may not name ----------------------------------------
def test_an_unfinished_first_generation_falls_back_to_the_library():
    chosen = nb06.use_first_generation(lambda history, threshold: None)
    history = [{"generation": 3, "best_fitness": 2.0}]
    assert chosen(history, 1.0) == first_generation_beating(history, 1.0) == 3


def test_the_notebook_never_names_what_solves_its_exercises():
    cells = nbformat.read(NOTEBOOK, as_version=4).cells
    named = {name: [i for i, c in enumerate(cells) if name in c.source] for name in nb06.SOLVED_BY}
    assert not any(named.values()), {name: where for name, where in named.items() if where}


def test_a_failed_pool_is_checked_again(capsys, monkeypatch):
    assert nb06.check_evaluate_in_pool(serial_list) is False
    capsys.readouterr()

    def probe_again():
        raise RuntimeError("the probe ran again")

    monkeypatch.setattr(nb06, "probe_batch", probe_again)
    assert nb06.check_evaluate_in_pool(serial_list) is False
    assert "the probe ran again" in capsys.readouterr().out


def test_first_generation_feedback_names_the_students_function_not_a_library_helper(capsys):
    nb06.check_first_generation(lambda history, threshold: -1)
    out = capsys.readouterr().out
    assert out.startswith("first_generation: not yet.")
    assert "first_generation_beating" not in out


def test_first_generation_feedback_prints_plain_numbers_not_numpy_reprs(capsys):
    nb06.check_first_generation(lambda history, threshold: np.int64(99))
    out = capsys.readouterr().out
    assert "got 99" in out and "np." not in out
