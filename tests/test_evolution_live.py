"""The ``live`` method and its parts: screened rollouts, the fitness cache, named methods, the notebook-06 API."""

import io
import math

import numpy as np
import pytest

from quadlib.bounds import GeneBounds
from quadlib.errors import ConfigError, PhysicsError
from quadlib.evolution import Limits, SerialEvaluator, WorldSpec, evolve
from quadlib.evolution.methods import EVOLVE_METHODS, TROT_FITNESS, method_settings
from quadlib.evolution.screening import ScreenedEvaluator
from quadlib.worlds.spec import fitness_of
from quadlib.worlds.world3d import World3D

SHORT_3D = WorldSpec("3d", steps=500)  # a short exact episode: the same loop, fewer steps
FLAT_2D = WorldSpec("2d", steps=300)


def genomes(n, seed=0):
    return GeneBounds.paper(frequency=0.12).sample(np.random.default_rng(seed), n)


@pytest.fixture(scope="module")
def world():
    with World3D() as w:
        yield w


def test_a_screened_rollout_that_goes_on_ends_at_the_bits_of_the_full_one(world):
    genome = genomes(1)[0]
    position, ran = world.final_position_screened(genome, 500, 350, keep=lambda p: True)
    assert ran == 500 and position.tolist() == world.final_position(genome, steps=500).tolist()


def test_a_screened_rollout_that_stops_holds_the_first_steps_of_the_full_one(world):
    genome = genomes(1)[0]
    position, ran = world.final_position_screened(genome, 500, 350, keep=lambda p: False)
    assert ran == 350 and position.tolist() == world.final_position(genome, steps=350).tolist()


def test_a_check_step_outside_the_episode_is_refused(world):
    with pytest.raises(PhysicsError, match="check_step"):
        world.final_position_screened(genomes(1)[0], 500, 100, keep=lambda p: True)


def test_a_rollout_that_goes_on_past_several_looks_ends_at_the_bits_of_the_full_one(world):
    genome = genomes(1)[0]
    position, ran = world.final_position_screened(genome, 500, [300, 380, 450], keep=lambda p: True)
    assert ran == 500 and position.tolist() == world.final_position(genome, steps=500).tolist()


def test_a_rollout_stopped_at_its_second_look_holds_the_first_steps_of_the_full_one(world):
    genome, looks = genomes(1)[0], []
    position, ran = world.final_position_screened(genome, 500, [300, 380], keep=lambda p: looks.append(p) or
                                                  len(looks) < 2)
    assert ran == 380 and position.tolist() == world.final_position(genome, steps=380).tolist()


def test_looks_out_of_order_are_refused(world):
    with pytest.raises(PhysicsError, match="increasing"):
        world.final_position_screened(genomes(1)[0], 500, [380, 300], keep=lambda p: True)


def test_successive_looks_screen_more_and_every_reported_fitness_is_still_the_full_episodes():
    batch = genomes(10)
    exact = SerialEvaluator(SHORT_3D).evaluate(batch)
    halving = ScreenedEvaluator(SerialEvaluator(SHORT_3D), SHORT_3D, check_step=[300, 400], keep_fraction=[0.6, 0.5])
    halving.evaluate(batch[:5])  # sets both looks' thresholds for the next batch
    values = halving.evaluate(batch)
    kept = np.isfinite(values)
    assert 0 < kept.sum() < len(batch) and values[kept].tolist() == exact[kept].tolist()
    assert halving.thresholds[1] > -math.inf


def test_one_keep_fraction_per_look_or_one_for_all():
    with pytest.raises(ConfigError, match="one share per check step"):
        ScreenedEvaluator(SerialEvaluator(SHORT_3D), SHORT_3D, check_step=[300, 400], keep_fraction=[0.5, 0.5, 0.5])
    assert ScreenedEvaluator(SerialEvaluator(SHORT_3D), SHORT_3D, check_step=[300, 400],
                             keep_fraction=0.5).keep_fractions == [0.5, 0.5]


def test_every_fitness_the_screened_evaluator_reports_is_the_full_episodes():
    batch = genomes(8)
    exact = SerialEvaluator(SHORT_3D).evaluate(batch)
    screened = ScreenedEvaluator(SerialEvaluator(SHORT_3D), SHORT_3D, check_step=350, keep_fraction=0.5)
    screened.evaluate(batch[:4])  # sets the threshold for the next batch
    values = screened.evaluate(batch)
    kept = np.isfinite(values)
    assert 0 < kept.sum() < len(batch)
    assert values[kept].tolist() == exact[kept].tolist()


def test_screened_out_genomes_cost_part_of_an_episode():
    screened = ScreenedEvaluator(SerialEvaluator(SHORT_3D), SHORT_3D, check_step=350, keep_fraction=0.5)
    screened.evaluate(genomes(4))
    screened.evaluate(genomes(4, seed=1))
    assert screened.screened > 0 and screened.episodes == pytest.approx(8 - screened.screened * 150 / 500)


def test_after_a_restart_the_next_batch_is_run_whole_as_the_first_is():
    screened = ScreenedEvaluator(SerialEvaluator(SHORT_3D), SHORT_3D, check_step=350, keep_fraction=0.3)
    screened.evaluate(genomes(6))
    screened.restart()
    values = screened.evaluate(genomes(6, seed=1))
    assert screened.screened == 0 and np.isfinite(values).all()


def test_a_genome_seen_before_is_answered_from_the_cache_without_a_simulation():
    screened = ScreenedEvaluator(SerialEvaluator(FLAT_2D), FLAT_2D)
    batch = genomes(3)
    first = screened.evaluate(batch)
    again = screened.evaluate(np.vstack([batch[1], batch[1]]))
    assert again.tolist() == [first[1], first[1]]
    assert (screened.evaluations, screened.hits, screened.costs[-2:]) == (3, 2, [0.0, 0.0])


def test_the_live_methods_best_fitness_is_what_a_fresh_simulation_of_its_genome_gives():
    result = evolve(SHORT_3D, method="live", seed=2, generations=2, stream=None,
                    method_options={"population": 8, "pairs": 3, "check_step": 350})
    assert result.best_fitness == fitness_of(SHORT_3D, result.best_genome)


def test_live_rows_count_simulations_episodes_and_screened_genomes():
    result = evolve(SHORT_3D, method="live", seed=2, generations=2, stream=None,
                    method_options={"population": 8, "pairs": 3, "check_step": 350})
    last = result.history[-1]
    assert {"episodes", "cache_hits", "screened"} <= set(last)
    assert last["episodes"] < last["evaluations"] and last["nonfinite"] == 0


def test_live_with_successive_looks_reports_full_episode_fitness_only():
    result = evolve(SHORT_3D, method="live", seed=2, generations=3, stream=None,
                    method_options={"population": 8, "pairs": 3, "check_step": [300, 400], "keep_fraction": [0.5, 0.5]})
    assert result.config["method_settings"]["check_step"] == [300, 400]
    assert result.best_fitness == SerialEvaluator(SHORT_3D).evaluate(np.array([result.best_genome]))[0]
    assert result.history[-1]["screened"] > 0


def test_a_target_records_the_exact_evaluation_that_first_reached_it():
    options = {"population": 6}
    free = evolve(FLAT_2D, method="gaussian-ga", seed=1, generations=6, stream=None, method_options=options)
    target = free.best_fitness  # reached by the same run, first at this generation:
    first = next(r["generation"] for r in free.history if r["best_fitness"] >= target)
    result = evolve(FLAT_2D, method="gaussian-ga", seed=1, target=target, generations=6, stream=None,
                    method_options=options)
    reached, rows = result.extras["reached"], result.history
    assert (reached["fitness"], reached["generation"], len(rows)) == (target, first, first + 1)
    before = rows[first - 1]["evaluations"] if first else 0
    assert before < reached["evaluations"] <= rows[first]["evaluations"]
    assert reached["episodes"] == reached["evaluations"]


def test_an_episode_budget_stops_the_run():
    result = evolve(FLAT_2D, method="live", seed=1, episodes=10, stream=None, method_options={"population": 4})
    assert result.extras["stopped_by"] == "episodes" and result.history[-1]["episodes"] >= 10


def test_the_old_call_still_runs_the_papers_ga_for_20_generations_by_default():
    result = evolve(FLAT_2D, seed=1, stream=None, config=None)
    assert len(result.history) == 20 and result.config["method"] == "paper-ga"


def test_an_unknown_method_or_setting_is_a_config_error_naming_it():
    with pytest.raises(ConfigError, match="nope"):
        method_settings("nope")
    with pytest.raises(ConfigError, match="sigma"):
        method_settings("live", sigma=2)


def test_live_keeps_no_checkpoints(tmp_path):
    with pytest.raises(ConfigError, match="checkpoint"):
        evolve(FLAT_2D, method="live", generations=1, checkpoint=tmp_path / "c.json", stream=None)


def test_limits_take_an_episode_budget():
    assert Limits(episodes=5).reached(0, 3, 0.0, math.nan, episodes=5.5) == "episodes"
    assert Limits(episodes=5).reached(0, 3, 0.0, math.nan) is None


def test_the_trot_fitness_is_the_reference_positions():
    assert TROT_FITNESS == pytest.approx(9.0576, abs=1e-4)
    assert set(EVOLVE_METHODS) >= {"paper-ga", "gaussian-ga", "cmaes", "live"}


# -- notebook 06's API ---------------------------------------------------------------------------
def test_beat_the_trot_runs_live_with_a_plain_progress_line(monkeypatch):
    from quadlib.course.experiments import live
    monkeypatch.setattr(live, "WorldSpec", lambda: FLAT_2D)
    out = io.StringIO()
    result = live.beat_the_trot(seconds=0.01, seed=1, workers=1, stream=out)
    assert result.config["method"] == "live" and result.extras["reached"] is None
    line = out.getvalue().splitlines()[0]
    assert "generation" in line and "Trot 9.058" in line and "\r" not in out.getvalue()


def test_plot_race_draws_the_run_the_trot_and_a_saved_run():
    import matplotlib
    matplotlib.use("Agg")
    from quadlib.evolution import load_result
    from quadlib.viz.evolution_plots import plot_race
    result = evolve(FLAT_2D, method="live", seed=1, generations=2, stream=None, method_options={"population": 4})
    ax = plot_race(result, saved=load_result("paper_ga_trot_seed1"))
    assert len(ax.lines) == 3 and ax.lines[2].get_ydata()[0] == TROT_FITNESS


def test_success_rate_of_a_method_with_no_saved_runs_says_which_are_saved():
    from quadlib.course.experiments.live import success_rate
    with pytest.raises(KeyError, match="no saved runs"):
        success_rate("nope")


def test_a_saved_live_runs_best_fitness_is_what_quadlib_simulate_gives(reference_build, capsys):
    import json
    from importlib import resources
    from quadlib.cli.main import main
    from quadlib.course.experiments.live import saved_runs
    best = saved_runs()["live"][0]
    with resources.as_file(resources.files("quadlib.data").joinpath("live", "live_seed1.json")) as path:
        assert main(["simulate", str(path), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["fitness"]["abs_x_minus_abs_y"] == best.best_fitness


def test_saved_runs_are_grouped_by_method_and_carry_their_command_and_budget():
    from quadlib.course.experiments.live import saved_runs, success_rate
    runs = saved_runs()
    assert runs.get("live") and all(rs for rs in runs.values()) and all(r.config["method"] == m for m, rs in runs.items() for r in rs)
    assert all("command" in r.extras and r.extras["budget_episodes"] > 0 for rs in runs.values() for r in rs)
    assert 0.0 <= success_rate("live") <= 1.0


def test_the_paper_ga_sentence_counts_its_races_and_the_saved_long_run():
    from quadlib.course.experiments.live import paper_ga_reach
    sentence = paper_ga_reach()
    assert sentence.startswith("The paper's GA reached its own Trot (9.058) in ") and "paper_ga_trot_seed1" in sentence


def _race(reached_episodes, budget=566, best=9.5):
    from quadlib.evolution.run import EvolutionResult
    reached = None if reached_episodes is None else {"episodes": reached_episodes, "elapsed_s": 3 * reached_episodes}
    return EvolutionResult(history=[], best_genome=[], best_fitness=best, config={},
                           extras={"reached": reached, "budget_episodes": budget, "quiet_rate": 5.0,
                                   "load_before": 1.0, "load_after": 2.0})


def test_the_race_table_counts_passes_within_the_budget_and_takes_the_median_over_every_seed():
    from quadlib.course.experiments.live import race_row
    row = race_row("m", [_race(100), _race(300), _race(None, best=7.0), _race(600)])  # 600 > the budget: failed
    assert (row["runs"], row["passed"]) == (4, 2)
    assert row["median_episodes"] == float("inf")  # 2 of 4 passed: the median lies beyond the budget
    assert row["episodes"] == (100, 300) and row["quiet_s"] == (20.0, 60.0) and row["within_180_quiet_s"] == 2
    assert race_row("m", [_race(100), _race(300), _race(None)])["median_quiet_s"] == 60.0
    assert row["within_180_wall_s"] == 0 and race_row("m", [_race(50), _race(61)])["within_180_wall_s"] == 1
    assert row["time_limit_s"] is None


def test_a_saved_run_that_is_the_start_of_a_race_is_that_race_and_not_one_more_run():
    from quadlib.course.experiments.live import paper_ga_reach
    from quadlib.evolution.run import load_result
    same = load_result("paper_ga_trot_seed1")  # the race of seed 1 is this run, continued
    same.extras.update(budget_episodes=1132, reached=None)
    sentence = paper_ga_reach({"paper-ga": [same]})
    assert " in 0 of 1 race from scratch " in sentence and "same run as the race of seed 1" in sentence
    other = load_result("gaussian_ga_trot_seed1")  # same seed, another GA: a different run
    other.extras.update(budget_episodes=1132, reached=None)
    assert " in 0 of 2 runs: 1 race from scratch " in paper_ga_reach({"paper-ga": [other]})


def test_the_frontier_is_the_best_reached_by_each_wall_time_over_the_seeds():
    import io
    from quadlib.course.experiments.live import best_within, print_frontier
    from quadlib.evolution.run import EvolutionResult

    def run(*rows):
        return EvolutionResult(history=[{"generation": g, "best_fitness": b, "elapsed_s": t, "evaluations": 30}
                                        for g, (t, b) in enumerate(rows)], best_genome=[], best_fitness=rows[-1][1],
                              config={})
    slow, fast = run((70, 1.0), (130, 2.0)), run((10, 3.0), (50, 5.0), (200, 6.0))
    assert best_within(slow, 60) is None and best_within(slow, 120) == 1.0 and best_within(fast, 300) == 6.0
    out = io.StringIO()
    print_frontier({"m": [slow, fast]}, seconds=(60, 180), stream=out)
    assert out.getvalue().splitlines()[-1] == "| m | 2 | 5.00 (5.00-5.00) | 3.50 (2.00-5.00) |"


def test_a_race_row_gives_the_time_limit_its_runs_had():
    from quadlib.course.experiments.live import race_row
    limited = _race(100)
    limited.extras["time_limit_s"] = 180.0
    assert race_row("m", [limited, _race(None)])["time_limit_s"] == 180.0
