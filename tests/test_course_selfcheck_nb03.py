"""Notebook 03's self-checks: right answers pass, the usual mistakes are named, fallbacks pick the reference."""

import random
import re

import numpy as np
import pytest

from pathlib import Path

import nbformat

from quadlib.bounds import GeneBounds
from quadlib.evolution import GAConfig, GeneticAlgorithm, WorldSpec, evolve
from quadlib.evolution.operators import point_mutation, two_cut_crossover
from quadlib.course.selfcheck import nb03

NOTEBOOK = Path(__file__).resolve().parent.parent / "notebooks" / "03-genetic-algorithm.ipynb"

C = np.concatenate


def problems(capsys) -> list[str]:
    return [line[4:] for line in capsys.readouterr().out.splitlines() if line.startswith("  - ")]


def paper(p1, p2, c1, c2):
    return C([p1[:c1 + 1], p2[c1 + 1:c2 + 1], p1[c2 + 1:]]), C([p2[:c1 + 1], p1[c1 + 1:c2 + 1], p2[c2 + 1:]])


def right(rng, p1, p2):
    c1 = rng.integers(0, len(p1) - 1)
    c2 = rng.integers(c1 + 1, len(p1))
    return paper(p1, p2, c1, c2)


def test_a_right_crossover_passes(capsys):
    assert nb03.check_crossover(right) is True
    assert "checks passed" in capsys.readouterr().out


def test_quadlibs_own_operator_passes():
    assert nb03.check_crossover(two_cut_crossover) is True


def test_the_paper_listing_copied_onto_numpy_arrays_is_told_about_plus(capsys):
    def verbatim(rng, p1, p2):
        c1 = rng.integers(0, len(p1) - 1)
        c2 = rng.integers(c1 + 1, len(p1))
        return p1[0:c1 + 1] + p2[c1 + 1:c2 + 1] + p1[c2 + 1:], p2[0:c1 + 1] + p1[c1 + 1:c2 + 1] + p2[c2 + 1:]

    assert nb03.check_crossover(verbatim) is False
    assert "np.concatenate" in problems(capsys)[0]


def test_children_returned_as_lists_are_asked_for_as_arrays(capsys):
    def lists(rng, p1, p2):
        return tuple(list(child) for child in right(rng, p1, p2))

    assert nb03.check_crossover(lists) is False
    assert "Python lists" in problems(capsys)[0]


@pytest.mark.parametrize("draw, start", [
    (lambda rng, n: (rng.integers(0, n - 1, endpoint=True), None), "your cuts are drawn one too high"),
    (lambda rng, n: (rng.integers(0, n - 1), "equal"), "cut2 must come after cut1"),
])
def test_off_by_one_cut_ranges_are_named(capsys, draw, start):
    def crossover(rng, p1, p2):
        n = len(p1)
        c1, how = draw(rng, n)
        c2 = rng.integers(c1, n) if how == "equal" else rng.integers(c1 + 1, n, endpoint=True)
        return paper(p1, p2, c1, c2)

    assert nb03.check_crossover(crossover) is False
    assert problems(capsys)[0].startswith(start)


def test_a_first_cut_that_can_reach_the_last_gene_is_told_its_range(capsys):
    def crossover(rng, p1, p2):
        c1 = rng.integers(0, len(p1))
        return paper(p1, p2, c1, rng.integers(c1 + 1, len(p1)))

    assert nb03.check_crossover(crossover) is False
    assert "cut1 can be at most len(p1) - 2" in problems(capsys)[0]


def test_slices_without_the_plus_one_are_named(capsys):
    def crossover(rng, p1, p2):
        c1 = rng.integers(0, len(p1) - 1)
        c2 = rng.integers(c1 + 1, len(p1))
        return C([p1[:c1], p2[c1:c2], p1[c2:]]), C([p2[:c1], p1[c1:c2], p2[c2:]])

    assert nb03.check_crossover(crossover) is False
    assert problems(capsys)[0].startswith("your children swap genes cut1 .. cut2 - 1")


@pytest.mark.parametrize("mix, start", [
    (lambda a, b, p2: (b, a), "your children come out in the other order"),
    (lambda a, b, p2: (a, p2.copy()), "child 2 is parent 2 unchanged"),
    (lambda a, b, p2: (a, a.copy()), "both children are the same genome"),
])
def test_parents_mixed_the_wrong_way_are_named(capsys, mix, start):
    def crossover(rng, p1, p2):
        a, b = right(rng, p1, p2)
        return mix(a, b, p2)

    assert nb03.check_crossover(crossover) is False
    assert problems(capsys)[0].startswith(start)


def test_a_crossover_ignoring_the_rng_is_told_to_draw_from_it(capsys):
    def crossover(rng, p1, p2):
        c1 = random.randint(0, len(p1) - 2)
        return paper(p1, p2, c1, random.randint(c1 + 1, len(p1) - 1))

    assert nb03.check_crossover(crossover) is False
    assert "did not draw anything from the rng" in problems(capsys)[0]


def test_changing_the_parents_in_place_is_named(capsys):
    def crossover(rng, p1, p2):
        a, b = right(rng, p1, p2)
        p1[:] = a
        p2[:] = b
        return p1, p2

    assert nb03.check_crossover(crossover) is False
    assert "changes the parents" in problems(capsys)[0]


def test_drawing_more_than_the_two_cuts_is_named(capsys):
    def crossover(rng, p1, p2):
        children = right(rng, p1, p2)
        rng.random()
        return children

    assert nb03.check_crossover(crossover) is False
    assert "draws more random numbers" in problems(capsys)[0]


def test_an_unlisted_mistake_shows_quadlibs_cuts_for_the_first_differing_seed(capsys):
    def crossover(rng, p1, p2):
        c1, c2 = sorted(rng.choice(len(p1), 2, replace=False))
        return paper(p1, p2, c1, c2)

    assert nb03.check_crossover(crossover) is False
    assert problems(capsys)[0].startswith("with rng = np.random.default_rng(0)")


def test_the_stub_is_told_to_be_replaced(capsys):
    def stub(rng, p1, p2):
        raise NotImplementedError

    assert nb03.check_crossover(stub) is False
    assert "NotImplementedError" in problems(capsys)[0]


def test_returning_one_child_asks_for_a_pair(capsys):
    assert nb03.check_crossover(lambda rng, p1, p2: right(rng, p1, p2)[0]) is False
    assert problems(capsys)[0].startswith("return the two children as a pair")


def test_the_marked_parents_tell_each_gene_s_origin():
    p1, p2 = nb03.parent_pairs()[0]
    assert set(p1).isdisjoint(set(p2)) and p1.size == p2.size == 26



# -- roulette selection ----------------------------------------------------------------------------------
def roulette_by_cumsum(rng, fitness):
    """Right in distribution, drawn another way than quadlib (rng.random and a cumulative sum)."""
    fitness = np.asarray(fitness, dtype=float)
    finite = np.isfinite(fitness)
    weights = np.where(finite, fitness - fitness[finite].min(), 0.0)
    chosen = []
    for _ in range(2):
        if weights.sum() > 0:
            i = int(np.searchsorted(np.cumsum(weights) / weights.sum(), rng.random(), side="right"))
        else:
            left = [k for k in range(weights.size) if k not in chosen and finite[k]]
            i = left[int(rng.integers(len(left)))]
        chosen.append(min(i, weights.size - 1))
        weights[chosen[-1]] = 0.0
    return tuple(chosen)


def test_quadlibs_selection_passes_the_roulette_check():
    assert nb03.check_roulette(nb03.reference_roulette_pair) is True


def test_a_roulette_right_in_distribution_but_drawn_otherwise_passes():
    assert nb03.check_roulette(roulette_by_cumsum) is True


def test_raw_fitness_weights_are_told_to_subtract_the_minimum(capsys):
    def raw(rng, fitness):
        i, j = rng.choice(len(fitness), 2, replace=False, p=fitness / fitness.sum())
        return int(i), int(j)

    assert nb03.check_roulette(raw) is False
    assert "minus the generation's minimum" in problems(capsys)[0]


def test_a_pair_drawn_with_replacement_is_told_to_draw_distinct_parents(capsys):
    def with_replacement(rng, fitness):
        p = (fitness - fitness.min()) / (fitness - fitness.min()).sum()
        return int(rng.choice(len(fitness), p=p)), int(rng.choice(len(fitness), p=p))

    assert nb03.check_roulette(with_replacement) is False
    assert "distinct parents" in problems(capsys)[0]


def test_uniform_selection_fails_on_the_shares(capsys):
    def uniform(rng, fitness):
        others = np.flatnonzero(fitness > fitness.min())
        i, j = rng.choice(others, 2, replace=False)
        return int(i), int(j)

    assert nb03.check_roulette(uniform) is False
    assert "came first in" in problems(capsys)[0]


def test_a_roulette_that_divides_zero_by_zero_is_told_to_draw_uniformly(capsys):
    def no_guard(rng, fitness):
        weights = fitness - fitness.min()
        with np.errstate(invalid="ignore"):
            i = int(rng.choice(len(fitness), p=weights / weights.sum()))
        weights[i] = 0
        with np.errstate(invalid="ignore"):
            return i, int(rng.choice(len(fitness), p=weights / weights.sum()))

    assert nb03.check_roulette(no_guard) is False
    assert problems(capsys)[0].startswith("with all fitnesses equal your code raised ValueError")


def roulette_with(draw_first, draw_second=None):
    """A roulette right in distribution whose draws come from ``draw(n, p)`` instead of the rng it is given."""
    def roulette(rng, fitness):
        weights = nb03.selection_weights(fitness)
        i = int(draw_first(weights.size, weights / weights.sum()))
        weights[i] = 0.0
        return i, int((draw_second or draw_first)(weights.size, weights / weights.sum()))
    return roulette


@pytest.mark.parametrize("draw", [
    lambda n, p: np.random.choice(n, p=p),
    lambda n, p: random.choices(range(n), weights=p)[0]], ids=["global np.random", "Python's random"])
def test_a_roulette_ignoring_its_generator_is_told_to_draw_from_it(capsys, draw):
    assert nb03.check_roulette(roulette_with(draw)) is False
    assert "draw with the rng you are given" in problems(capsys)[0]


def test_a_roulette_with_a_generator_of_its_own_is_told_to_use_the_given_one(capsys):
    last = {"rng": None, "own": None}  # holds the last rng, so a new one is always a new object

    def roulette(rng, fitness):
        if last["rng"] is not rng:  # a new rng: its own generator starts again at seed 0
            last.update(rng=rng, own=np.random.default_rng(0))
        rng.random()  # it touches the given rng, but draws from its own generator
        return roulette_with(lambda n, p: last["own"].choice(n, p=p))(rng, fitness)

    assert nb03.check_roulette(roulette) is False
    assert "with seeds 3 and 4" in problems(capsys)[0]


def roulette_from_weights(weights_of, finite_fallback=True):
    """The skeleton's roulette with another weight rule (or a fallback that may pick a non-finite fitness)."""
    def roulette(rng, fitness):
        fitness = np.asarray(fitness, dtype=float)
        weights, finite = weights_of(fitness), np.isfinite(fitness)
        chosen = []
        for _ in range(2):
            if weights.sum() > 0:
                i = int(rng.choice(weights.size, p=weights / weights.sum()))
            else:
                left = [k for k in range(weights.size) if k not in chosen and (finite[k] or not finite_fallback)]
                i = left[int(rng.integers(len(left)))]
            chosen.append(i)
            weights[i] = 0.0
        return tuple(chosen)
    return roulette


def test_a_roulette_that_gives_nan_and_inf_a_weight_picks_them_and_is_told(capsys):
    def nan_blind(fitness):
        finite = np.isfinite(fitness)
        return np.where(finite, fitness - fitness[finite].min(), 1.0)

    assert nb03.check_roulette(roulette_from_weights(nan_blind)) is False
    assert "picked #[1, 3, 6]" in problems(capsys)[0]


def test_a_roulette_whose_minimum_is_nan_is_told_to_use_the_finite_minimum(capsys):
    assert nb03.check_roulette(roulette_from_weights(lambda fitness: fitness - np.min(fitness))) is False
    message = problems(capsys)[0]
    assert message.startswith("with fitness [3, nan, 1, inf, 2, 5, -inf] individual #")
    assert "fitness minus the finite minimum (1)" in message


def test_a_uniform_fallback_that_may_pick_a_nan_is_told_to_skip_it(capsys):
    assert nb03.check_roulette(roulette_from_weights(nb03.selection_weights, finite_fallback=False)) is False
    assert problems(capsys)[0].startswith("with fitness [0, nan, 5, 0] the second parent must be drawn uniformly")


def roulette_by_rejection(rng, fitness):
    """Right in distribution, drawn otherwise: the second parent re-drawn from all weights until it differs."""
    weights = nb03.selection_weights(fitness)
    finite = np.isfinite(np.asarray(fitness, dtype=float))
    if weights.sum() == 0:
        i, j = rng.choice(np.flatnonzero(finite), 2, replace=False)
        return int(i), int(j)
    i = int(rng.choice(weights.size, p=weights / weights.sum()))
    if weights.sum() == weights[i]:  # nothing else has weight: uniform among the other finite ones
        others = [k for k in np.flatnonzero(finite) if k != i]
        return i, int(others[rng.integers(len(others))])
    j = i
    while j == i:
        j = int(rng.choice(weights.size, p=weights / weights.sum()))
    return i, j


def test_a_roulette_drawn_by_rejection_passes_but_draws_other_pairs_than_quadlibs():
    assert nb03.check_roulette(roulette_by_rejection) is True
    assert not nb03.draws_like_reference(roulette_by_rejection)


def test_rng_choice_and_a_cumulative_sum_draw_the_same_pairs_as_quadlib():
    assert nb03.draws_like_reference(nb03.reference_roulette_pair)
    assert nb03.draws_like_reference(roulette_by_cumsum)


def test_the_exact_pair_shares_sum_to_one_each():
    first, second = nb03.pair_shares(nb03.ROULETTE_FITNESS)
    assert np.isclose(first.sum(), 1) and np.isclose(second.sum(), 1) and first[2] == second[2] == 0


# -- mutation -----------------------------------------------------------------------------------------------
def test_quadlibs_point_mutation_passes_the_mutation_check():
    assert nb03.check_mutation(point_mutation) is True


def test_mutating_every_gene_with_probability_rate_is_named(capsys):
    def per_gene(rng, genome, bounds, rate):
        hit = rng.random(len(genome)) < rate
        return np.where(hit, bounds.low + rng.random(len(genome)) * bounds.width, genome)

    assert nb03.check_mutation(per_gene) is False
    assert "ONE gene" in problems(capsys)[0]


def test_a_value_drawn_outside_the_bound_is_named(capsys):
    def unbounded(rng, genome, bounds, rate):
        genome = np.array(genome, dtype=float)
        if rng.random() < rate:
            i = int(rng.integers(genome.size))
            genome[i] = rng.random() * 400
        return genome

    assert nb03.check_mutation(unbounded) is False
    assert "out of its bound" in problems(capsys)[0]


def test_a_mutation_in_place_is_named(capsys):
    def in_place(rng, genome, bounds, rate):
        if rng.random() < rate:
            i = int(rng.integers(genome.size))
            genome[i] = bounds.low[i] + rng.random() * bounds.width[i]
        return genome

    assert nb03.check_mutation(in_place) is False
    assert "in place" in problems(capsys)[0]


def test_a_mutation_returning_the_parent_itself_when_nothing_mutates_is_told_to_copy(capsys):
    def no_copy(rng, genome, bounds, rate):
        if rng.random() < rate:
            child = np.array(genome, dtype=float)
            i = int(rng.integers(child.size))
            child[i] = bounds.low[i] + rng.random() * bounds.width[i]
            return child
        return genome

    assert nb03.check_mutation(no_copy) is False
    assert "not a copy" in problems(capsys)[0]


def test_an_unlisted_mutation_difference_names_the_child_and_gene(capsys):
    def uniform_call(rng, genome, bounds, rate):
        genome = np.array(genome, dtype=float)
        if rng.random() < rate:
            i = int(rng.integers(genome.size))
            genome[i] = bounds.high[i] - rng.random() * bounds.width[i]  # same range, mirrored draw
        return genome

    assert nb03.check_mutation(uniform_call) is False
    assert problems(capsys)[0].startswith("with rng = np.random.default_rng(0) and rate 1.0, your child 0")


# -- one generation ---------------------------------------------------------------------------------------
def test_the_reference_generation_is_the_genetic_algorithms_own():
    config = GAConfig.paper(frequency=0.12, mutation_rate=0.5)
    ga = GeneticAlgorithm(config, seed=3)
    ga.ask()
    ga.tell(np.random.default_rng(4).random(config.population))
    rng = np.random.default_rng()
    rng.bit_generator.state = ga.rng.bit_generator.state
    ours = nb03.reference_next_generation(rng, ga.population, ga.fitness, config, nb03.reference_roulette_pair,
                                          two_cut_crossover, point_mutation)
    assert np.array_equal(ours[config.n_elites:], ga.ask())
    assert np.array_equal(ours[:config.n_elites], ga.population[:config.n_elites])


def test_the_reference_generation_passes_its_check():
    assert nb03.check_next_generation(nb03.reference_next_generation) is True


@pytest.mark.parametrize("check, mistakes, k", [(nb03.check_mutation, nb03._mutation_mistakes, k) for k in range(3)]
                         + [(nb03.check_next_generation, nb03._generation_mistakes, k) for k in range(3)])
def test_each_listed_mistake_of_mutation_and_generation_is_named(capsys, check, mistakes, k):
    message, mistaken = mistakes()[k]
    assert check(mistaken) is False
    assert problems(capsys)[0] == message


def test_a_generation_without_its_elites_is_told_to_keep_them(capsys):
    def no_elites(rng, population, fitness, config, select_pair, crossover, mutate):
        new = nb03.reference_next_generation(rng, population, fitness, config, select_pair, crossover, mutate)
        return np.concatenate([new[config.n_elites:], new[:config.n_elites]])

    assert nb03.check_next_generation(no_elites) is False
    assert "must be the elites" in problems(capsys)[0]


def test_a_generation_of_the_wrong_size_names_the_parts(capsys):
    def too_small(rng, population, fitness, config, select_pair, crossover, mutate):
        return nb03.reference_next_generation(rng, population, fitness, config, select_pair, crossover, mutate)[:-1]

    assert nb03.check_next_generation(too_small) is False
    assert "elites +" in problems(capsys)[0]


def test_a_generation_with_n_children_halved_is_told_an_odd_count_needs_one_more_pair(capsys):
    def halved(rng, population, fitness, config, select_pair, crossover, mutate):
        pairs = [select_pair(rng, fitness) for _ in range(config.n_children // 2)]
        children = [mutate(rng, child, config.bounds, config.mutation_rate)
                    for i, j in pairs for child in crossover(rng, population[i], population[j])]
        return np.concatenate([population[:config.n_elites], np.reshape(children, (-1, population.shape[1])),
                               config.bounds.sample(rng, config.n_immigrants)])

    assert nb03.check_next_generation(halved) is False
    assert "(n_children + 1) // 2 pairs" in problems(capsys)[0]


def test_an_unlisted_generation_difference_names_row_role_and_gene(capsys):
    def immigrants_reversed(rng, population, fitness, config, select_pair, crossover, mutate):
        new = nb03.reference_next_generation(rng, population, fitness, config, select_pair, crossover, mutate)
        new[config.n_elites + config.n_children:] = new[config.n_elites + config.n_children:][::-1]
        return new  # the immigrants' gene 0 is the fixed frequency: they first differ at gene 1

    assert nb03.check_next_generation(immigrants_reversed) is False
    assert "immigrant 0, gene 1:" in problems(capsys)[0]


# -- fallbacks, the library's GA, the notebook -------------------------------------------------------------
@pytest.mark.parametrize("use, reference", [
    (nb03.use_roulette, nb03.reference_roulette_pair), (nb03.use_crossover, two_cut_crossover),
    (nb03.use_mutation, point_mutation), (nb03.use_next_generation, nb03.reference_next_generation),
    (nb03.use_ga_loop, nb03.reference_run_ga)])
def test_an_unfinished_stub_falls_back_to_the_reference_and_says_so(capsys, use, reference):
    def stub(*args):
        ...

    assert use(stub) is reference
    assert "use the reference implementation" in capsys.readouterr().out


def test_a_passing_answer_is_the_one_the_notebook_goes_on_with(capsys):
    assert nb03.use_roulette(roulette_by_cumsum) is roulette_by_cumsum
    assert "passes its checks" in capsys.readouterr().out


def test_the_library_ga_curve_is_the_engines_run():
    spec, config = WorldSpec("sphere"), GAConfig.paper()
    curve = nb03.library_ga_curve(spec, config, 4, seed=5)
    run = evolve(spec, config, generations=4, seed=5, stream=None)
    assert curve["best"] == [r["best_fitness"] for r in run.history] and curve["best_fitness"] == run.best_fitness
    assert curve["evaluations"] == [30, 58, 86, 114]


def test_the_notebook_never_names_a_function_that_solves_its_exercises():
    cells = nbformat.read(NOTEBOOK, as_version=4).cells
    named = {(i, name) for i, cell in enumerate(cells) for name in nb03.SOLVED_BY
             if re.search(rf"\b{name}\b", cell.source)}
    assert not named, f"cells name what the exercises solve: {sorted(named)}"


def test_the_paper_bounds_used_by_the_checks_fix_only_the_frequency():
    assert GeneBounds.paper(frequency=0.12).fixed.tolist() == [True] + [False] * 25


# -- the GA loop -------------------------------------------------------------------------------------------
def test_the_reference_loop_passes_and_is_quadlibs_run():
    assert nb03.check_ga_loop(nb03.reference_run_ga) is True


def test_a_loop_that_simulates_the_elites_again_is_told_they_keep_their_fitness(capsys):
    def resimulates(evaluate, config, generations, seed, breed):  # slices no elites off: simulates all 30
        return nb03.reference_run_ga(evaluate, config.replace(elites=0), generations, seed, breed)

    assert nb03.check_ga_loop(resimulates) is False
    assert "the elites keep their fitness" in problems(capsys)[0]


def test_a_loop_that_records_the_worst_first_is_told_to_sort_best_first(capsys):
    def worst_first(evaluate, config, generations, seed, breed):  # sorts -fitness best first: the worst first
        curves = nb03.reference_run_ga(lambda genomes: -np.asarray(evaluate(genomes)), config, generations, seed, breed)
        return {**curves, "best": [-b for b in curves["best"]], "mean": [-m for m in curves["mean"]]}

    assert nb03.check_ga_loop(worst_first) is False
    message = problems(capsys)[0]
    assert "at generation 0" in message and "np.argsort(-fitness" in message
