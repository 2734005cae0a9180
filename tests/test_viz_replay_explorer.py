"""Notebook 06's slider callback: pick a generation of a saved run, replay its best gait, draw it."""

from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from quadlib.errors import ResultError  # noqa: E402
from quadlib.evolution import load_result  # noqa: E402
from quadlib.gait import Gait, as_gait  # noqa: E402
from quadlib.rollout import Rollout  # noqa: E402
from quadlib.viz.replay_explorer import GenerationReplay, RunReplays  # noqa: E402

WORLD = {"world": "3d", "steps": 2500, "fitness": "abs_x_minus_abs_y", "morphology": None, "options": {}}


def genome(force: float) -> list[float]:
    return [0.12, force] + [1.0] * 24


def fake_rollout(gait, steps: int = 2500, world: str = "3d") -> Rollout:
    """A made-up run: the torso walks straight to x = -force m (so each genome ends somewhere of its own)."""
    gait = as_gait(gait)
    n = 5
    x = np.linspace(0.0, -gait.force, n)
    return Rollout(world=world, gait=gait, steps=steps, settle_steps=200, dt=1 / 240, sample_every=10,
                   step_index=np.arange(n) * 10 + 200, base_position=np.column_stack([x, np.zeros(n), np.full(n, 0.2)]),
                   base_orientation=np.tile([0.0, 0.0, 0.0, 1.0], (n, 1)), joint_angles=np.zeros((n, 8)),
                   joint_velocities=np.zeros((n, 8)), joint_torques=np.zeros((n, 8)),
                   foot_contacts=np.ones((n, 4), bool), final_position=np.array([x[-1], 0.0, 0.2]),
                   final_orientation=np.array([0.0, 0.0, 0.0, 1.0]), fell=False, nonfinite=False)


class CountingWorld:
    """Replays with ``fake_rollout`` and counts them."""

    def __init__(self):
        self.replayed = []

    def rollout(self, gait, steps, sample_every):
        self.replayed.append(as_gait(gait).force)
        return fake_rollout(gait, steps)


def fake_run(forces=(1.0, 1.5, 1.5, 2.0)):
    history = [{"generation": g, "best_fitness": f, "mean_fitness": f / 2, "evaluations": 30 + 28 * g,
                "best_genome": genome(f)} for g, f in enumerate(forces)]
    return SimpleNamespace(history=history, config={"world": dict(WORLD)})


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def test_a_draw_shows_the_history_and_the_champions_path():
    replay = GenerationReplay(fake_run(), world=CountingWorld())
    fig = replay(1)
    history_ax, path_ax = fig.axes
    assert history_ax.get_xlabel() == "generation"
    assert "top view" in path_ax.get_title()
    assert np.allclose(path_ax.lines[0].get_xdata(), np.linspace(0.0, -1.5, 5))


def test_the_chosen_generation_is_marked_with_its_best_fitness():
    fig = GenerationReplay(fake_run(), world=CountingWorld())(2)
    labels = [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    assert "generation 2: 1.50" in labels


def test_generations_sharing_a_champion_are_replayed_once():
    world = CountingWorld()
    replay = GenerationReplay(fake_run(), world=world)
    replay(1)
    replay(2)
    replay(1)
    assert world.replayed == [1.5]


def test_minus_one_draws_the_last_generation():
    world = CountingWorld()
    GenerationReplay(fake_run(), world=world)(-1)
    assert world.replayed == [2.0]


def test_the_reference_is_drawn_beside_the_champion_and_scored_on_the_history():
    replay = GenerationReplay(fake_run(), reference=Gait(genome(3.0), name="ref"), world=CountingWorld())
    fig = replay(0)
    history_labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    path_labels = [t.get_text() for t in fig.axes[1].get_legend().get_texts()]
    assert "ref: 3.00" in history_labels
    assert "ref: 3.00 m" in path_labels


def test_known_rollouts_are_drawn_without_a_replay():
    world = CountingWorld()
    replay = GenerationReplay(fake_run(), reference=Gait(genome(3.0)), world=world,
                              known=[fake_rollout(genome(2.0)), fake_rollout(genome(3.0))])
    replay(3)
    assert world.replayed == []


def test_a_known_rollout_of_another_world_or_length_is_refused():
    with pytest.raises(ResultError, match="2d rollout of 2500 steps"):
        GenerationReplay(fake_run(), known=[fake_rollout(genome(2.0), world="2d")])
    with pytest.raises(ResultError, match="1200 steps"):
        GenerationReplay(fake_run(), known=[fake_rollout(genome(2.0), steps=1200)])


def test_a_generation_outside_the_run_names_the_saved_range():
    with pytest.raises(ResultError, match="generation 7 is not in the run: it saved generations 0 to 3"):
        GenerationReplay(fake_run(), world=CountingWorld())(7)


def test_a_history_without_genomes_is_refused():
    run = fake_run()
    del run.history[1]["best_genome"]
    with pytest.raises(ResultError, match="no best_genome"):
        GenerationReplay(run)


def test_a_world_handed_in_is_left_open_by_close():
    world = CountingWorld()
    world.close = lambda: pytest.fail("the caller's world was closed")
    GenerationReplay(fake_run(), world=world).close()


def test_a_saved_run_replays_its_champion_at_its_saved_fitness(reference_build):
    run = load_result("paper_ga_trot_seed1")
    replay = GenerationReplay(run)
    try:
        last = replay.generations[-1]
        assert replay.score(replay.rollout(replay.champion(last))) == run.history[-1]["best_fitness"]
    finally:
        replay.close()


def test_several_runs_share_one_world_and_the_known_rollouts():
    world = CountingWorld()
    replays = RunReplays({"a": fake_run((1.0, 2.0)), "b": fake_run((3.0, 4.0, 5.0))}, world=world,
                         known=[fake_rollout(genome(2.0))])
    replays("a", 1)
    replays("b", 1)
    assert world.replayed == [4.0]
    assert replays.labels == ["a", "b"] and replays.last_shared_generation == 1


def test_a_run_that_is_not_there_is_named_with_the_ones_that_are():
    with pytest.raises(ResultError, match="no saved run 'c'; the runs are a, b"):
        RunReplays({"a": fake_run(), "b": fake_run()}, world=CountingWorld())("c", 0)


def test_runs_of_different_bodies_are_refused():
    other = fake_run()
    other.config["world"]["morphology"] = {"torso_mass": 2.0}
    with pytest.raises(ResultError, match="different worlds or bodies"):
        RunReplays({"a": fake_run(), "b": other})
