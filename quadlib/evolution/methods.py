"""The optimisers by name: one registry, settings as data, and several methods at equal evaluations.

- ``EVOLVE_METHODS``: name -> ``Method(text, settings)``, what ``evolve(..., method=NAME)``
  and ``quadlib evolve --method NAME`` run. A method's settings are plain JSON (saved in
  every result) and say everything it does: ``optimizer`` ("ga", "cmaes" or "random", the
  builder in ``OPTIMIZERS``), its own numbers, ``space`` (``spaces.SPACES``: what it
  searches), and, when present, ``check_step`` / ``keep_fraction`` / ``cache`` (it evaluates
  through a ``screening.ScreenedEvaluator``).
- ``build_optimizer(settings, bounds, seed)``: the optimiser of some settings -- the only
  place an optimiser is built.
- ``METHODS`` / ``optimizer_for(method, config, seed)``: the short names notebooks 03 and
  07 compare -- "ga" (the paper's GA with the config given, whole), "cma-es" (the
  ``cmaes`` method on the config's bounds), "random" (the ``random`` method, a batch of
  the config's population).
- ``at_equal_evaluations(...)``: every method with every seed for exactly the same
  number of evaluations on one evaluator.

"Equal evaluations" counts simulations, not generations: the GA does not
re-simulate its elites (28 new genomes a generation after the first 30), CMA-ES
asks 13 at a time in 25 dimensions; a last batch that would go over is cut.
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from quadlib.bounds import GeneBounds
from quadlib.errors import ConfigError
from quadlib.io import shipped
from quadlib.evolution.cmaes import CMA_SIGMA0, CMAES
from quadlib.evolution.config import GAConfig
from quadlib.evolution.driver import Limits, Run, drive
from quadlib.evolution.ga import GeneticAlgorithm
from quadlib.evolution.history import evaluations_done
from quadlib.evolution.random_search import RANDOM_BATCH, RandomSearch
from quadlib.evolution.screening import ScreenedEvaluator
from quadlib.evolution.spaces import InSpace, get_space

REPORT_EVERY = 100  # evaluations between two progress lines of a compared run


class Method(NamedTuple):
    """A named method: what it is, in a sentence, and its settings (plain JSON)."""

    text: str
    settings: dict


GA_DEFAULTS = {"optimizer": "ga", "population": 30, "elites": 2, "pairs": 9, "space": "full", "restart_after": None,
               "restart_keep": None}
SCREENED = {"check_step": 400, "keep_fraction": 0.3, "cache": True}
# live-v1 (the first round's live): the paper's GA's shape (2 elites, 9 pairs, 10 random immigrants) with
# Gaussian mutation, every rollout looked at after 400 of its 2500 steps and only the top 30% (by the
# batch before) run to the end; measured one lever at a time in benchmarks/README.md ("Beat the Trot").
LIVE_V1_SETTINGS = {**GA_DEFAULTS, "mutation": "gaussian", "mutation_rate": 0.1, **SCREENED}
# live-v2 (round 2's live, issue 18): live-v1 searching the mirror space (14 numbers: the right legs copy the left
# ones, their phases shifted by one shared number). At 200 episodes its best was above live-v1's on each of seeds 1-5
# (median 7.50 against 4.59; benchmarks/README.md, "Round 2").
LIVE_V2_SETTINGS = {**LIVE_V1_SETTINGS, "space": "mirror"}
# live (issue 18, round 3): live-v2 that starts afresh (a whole new random population, the best ever kept as the
# run's best) once its best has not improved for 10 generations. Seeds 1-5 passed the Trot within 1440 episodes
# (live-v2: 3 of 5 within 1132; benchmarks/README.md, "Round 3").
LIVE_SETTINGS = {**LIVE_V2_SETTINGS, "restart_after": 10, "restart_keep": 0}
EVOLVE_METHODS = {
    "paper-ga": Method("the paper's GA: population 30, 2 elites, 18 children, 10 immigrants, point mutation 1% "
                       "per child", {**GA_DEFAULTS, "mutation": "point", "mutation_rate": 0.01}),
    "gaussian-ga": Method("the paper's GA with Gaussian mutation (each gene with probability 0.1 moves by "
                          "N(0, (0.1 x its range)^2))", {**GA_DEFAULTS, "mutation": "gaussian", "mutation_rate": 0.1}),
    "cmaes": Method("CMA-ES (the cma package), population 13, sigma0 0.25 of each gene's range",
                    {"optimizer": "cmaes", "population": None, "sigma0": CMA_SIGMA0, "space": "full"}),
    "random": Method("random search: 30 genomes a batch, uniform in the space searched",
                     {"optimizer": "random", "population": RANDOM_BATCH, "space": "full"}),
    "live": Method("the recommended method for a live run: the paper's GA (10 immigrants) with Gaussian mutation "
                   "in the mirror space (right legs copy the left ones, phases shifted), a fitness cache, rollouts "
                   "screened at step 400 (only the top 30% go on; every reported fitness is the full 2500-step one), "
                   "and a fresh start after 10 generations without a better best", LIVE_SETTINGS),
    "live-v2": Method("round 2's live method: live without restarts (kept to compare)", LIVE_V2_SETTINGS),
    "live-v1": Method("the first round's live method: live-v2 in the full space (kept to compare)", LIVE_V1_SETTINGS),
}
ALIASES = {"ga": "paper-ga", "cma-es": "cmaes", "random": "random"}  # the short names of the comparisons
METHODS = tuple(ALIASES)
GA_FIELDS = ("population", "elites", "pairs", "mutation", "mutation_rate")
SCREEN_FIELDS = tuple(SCREENED)


def method_settings(method: str, **changes) -> dict:
    """The settings of ``method`` (a key of ``EVOLVE_METHODS``), with ``changes`` (each one a setting of it)."""
    if method not in EVOLVE_METHODS:
        raise ConfigError(f"unknown method {method!r}; methods are {', '.join(EVOLVE_METHODS)}")
    settings = dict(EVOLVE_METHODS[method].settings)
    unknown = sorted(set(changes) - set(settings))
    if unknown:
        raise ConfigError(f"method {method!r} has no setting(s) {unknown}; its settings are {sorted(settings)}")
    settings.update(changes)
    get_space(settings["space"])  # an unknown space fails here, naming the known ones
    return settings


def _ga(settings, bounds, seed, config=None):
    config = GAConfig(bounds=bounds, **{k: settings[k] for k in GA_FIELDS}) if config is None else \
        config.replace(bounds=bounds)
    return GeneticAlgorithm(config, seed=seed, restart_after=settings.get("restart_after"),
                            restart_keep=settings.get("restart_keep"))


def _cmaes(settings, bounds, seed, config=None):
    if seed is None:
        raise ConfigError("cmaes needs a whole-number seed >= 1")
    return CMAES(bounds, seed=seed, sigma0=settings["sigma0"], popsize=settings["population"])


def _random(settings, bounds, seed, config=None):
    return RandomSearch(bounds, seed=seed, batch=settings["population"])


OPTIMIZERS = {"ga": _ga, "cmaes": _cmaes, "random": _random}  # settings["optimizer"] -> its builder


def build_optimizer(settings: dict, bounds: GeneBounds, seed, config: GAConfig | None = None):
    """The optimiser ``settings`` describe, over ``bounds`` (a GA: ``config`` whole, if given).

    In a space other than "full" the optimiser searches the space's unit cube and is wrapped
    in ``spaces.InSpace`` (it asks and reports 26 genes); the bounds must then be the paper's
    with the frequency fixed.
    """
    space = get_space(settings.get("space", "full"))
    build = OPTIMIZERS[settings["optimizer"]]
    if space.name == "full":
        return build(settings, bounds, seed, config)
    frequency = float(bounds.low[0])
    if bounds != GeneBounds.paper(frequency=frequency):
        raise ConfigError(f"space {space.name!r} maps to the paper's bounds with a fixed frequency, not to {bounds!r}")
    return InSpace(build(settings, space.bounds(), seed, config), space, frequency)


def method_optimizer(method: str, settings: dict, bounds, seed):
    """The optimiser of ``method`` with ``settings`` (from ``method_settings``) over ``bounds``."""
    return build_optimizer({**EVOLVE_METHODS[method].settings, **settings}, bounds, seed)


def optimizer_for(method: str, config: GAConfig, seed):
    """The optimiser named ``method`` (one of ``METHODS``) over ``config``'s bounds, seeded with ``seed``."""
    if method not in ALIASES:
        raise ConfigError(f"unknown method {method!r}; methods are {', '.join(METHODS)}")
    settings = method_settings(ALIASES[method])
    if method == "random":
        settings["population"] = config.population
    return build_optimizer(settings, config.bounds, seed, config if method == "ga" else None)


def at_equal_evaluations(config: GAConfig, evaluator, evaluations: int, seeds, methods=METHODS,
                         stream=sys.stdout) -> list[Run]:
    """Every method with every seed (seed by seed, methods in the order given) for ``evaluations`` evaluations.

    Each ``Run`` is labelled with its method; one shared ``evaluator``.
    """
    runs = []
    for seed in seeds:
        for method in methods:
            runs.append(drive(optimizer_for(method, config, seed), evaluator, Limits(evaluations=evaluations),
                              label=method, seed=seed, stream=stream, report_every=REPORT_EVERY))
    return runs


def reference_fitness(gait: str = "trot", fitness: str = "abs_x_minus_abs_y") -> float:
    """A paper gait's fitness after 2500 steps in the exact world, as the original simulator measured it
    (``data/reference_positions.json``): the Trot's |x| - |y| is the live method's target."""
    data = json.loads(shipped("", "reference_positions.json").read_text())
    return float(data["gaits"][gait][fitness])


TROT_FITNESS = reference_fitness("trot")  # 9.0576..., |x| - |y| of the paper's Trot


@dataclass(frozen=True)
class MethodPlan:
    """How ``evolve`` runs a method: its name, GA config (the bounds; for a GA its settings), settings."""

    name: str
    config: GAConfig
    settings: dict
    whole_config: bool = False  # the paper's GA given as a GAConfig, operators and all

    @property
    def screened(self) -> bool:
        """Whether the run evaluates through a ``ScreenedEvaluator`` (its settings name a check step)."""
        return "check_step" in self.settings

    @property
    def checkpoints(self) -> bool:
        """Only a GA over the paper's genes without screening or restarts keeps checkpoints."""
        s = self.settings
        return (s["optimizer"] == "ga" and not self.screened and s.get("space", "full") == "full"
                and s.get("restart_after") is None)

    def optimizer(self, seed):
        """A fresh optimiser of this plan."""
        return build_optimizer(self.settings, self.config.bounds, seed, self.config if self.whole_config else None)

    def wrap(self, evaluator, spec):
        """The evaluator the optimiser sees: the cache and screening around ``evaluator``, else itself."""
        if not self.screened:
            return evaluator
        check, keep = self.settings["check_step"], self.settings["keep_fraction"]
        if check is not None:  # looks at or past a short episode's end are left out
            checks, keeps = np.atleast_1d(check).tolist(), np.atleast_1d(keep).tolist()
            keeps = keeps * len(checks) if len(keeps) == 1 else keeps
            if len(keeps) == len(checks):  # (else the evaluator names the mismatch)
                looks = [(c, f) for c, f in zip(checks, keeps) if c < spec.steps]
                check, keep = ([c for c, _ in looks], [f for _, f in looks]) if looks else (None, keep)
        return ScreenedEvaluator(evaluator, spec, check_step=check, keep_fraction=keep, cache=self.settings["cache"])


def plan_method(method: str | None, config: GAConfig | None = None, options: dict | None = None,
                space: str | None = None) -> MethodPlan:
    """The plan of ``method`` (None: "paper-ga"), searching ``space`` (None: the method's own).

    For "paper-ga" a given ``config`` is the GA, whole (``evolve(spec, config)`` as
    always); for the other methods only its bounds are used and ``options`` change
    the method's settings (``method_settings``).
    """
    name = "paper-ga" if method is None else method
    options = dict(options or {})
    if space is not None:
        options["space"] = space
    if name == "paper-ga" and config is not None:
        if set(options) - {"space"}:
            raise ConfigError("give the paper's GA either a config or method options, not both")
        settings = {**method_settings(name, **options), **{k: config.to_dict()[k] for k in GA_FIELDS}}
        return MethodPlan(name, config, settings, whole_config=True)
    settings = method_settings(name, **options)
    bounds = config.bounds if config is not None else GAConfig().bounds
    if settings["optimizer"] != "ga":
        return MethodPlan(name, GAConfig(bounds=bounds), settings)
    return MethodPlan(name, GAConfig(bounds=bounds, **{k: settings[k] for k in GA_FIELDS}), settings)


def record_costs(history, engine) -> None:
    """``live``'s bookkeeping in the row just told: rollouts run (cache hits are not simulations), episodes.

    The row's ``evaluations`` becomes the rollouts actually run, ``episodes`` what they
    cost in whole episodes, ``cache_hits`` and ``screened`` the cumulative counts; the
    screened-out genomes leave ``nonfinite`` (they have no fitness, by design).
    """
    row = history[-1]
    row.update(evaluations=int(engine.evaluations), episodes=round(float(engine.episodes), 3),
               cache_hits=int(engine.hits), screened=int(engine.screened),
               nonfinite=int(row["nonfinite"]) - int(engine.last_screened))


def first_reached(run: Run, history, target: float, costs=None) -> dict | None:
    """When the best first reached ``target`` in ``run`` (None: never).

    ``evaluations`` and ``episodes`` count up to and including that genome (exact, in
    the order evaluated; ``costs``: each genome's cost in episodes, 0 for a cache
    hit, default 1); ``generation`` and ``elapsed_s`` are those of its generation's row.
    """
    fitness = np.where(np.isfinite(run.fitness), run.fitness, -np.inf)
    hits = np.flatnonzero(fitness >= target)
    if not hits.size:
        return None
    i = int(hits[0])
    spent = np.ones(i + 1) if costs is None else np.asarray(costs, dtype=float)[:i + 1]
    before = evaluations_done(history[:len(history) - run.batches])
    row = next(r for r in history if r["best_fitness"] is not None and r["best_fitness"] >= target)
    return {"target": float(target), "fitness": float(run.fitness[i]), "genome": [float(g) for g in run.genomes[i]],
            "evaluations": before + int(np.count_nonzero(spent)), "episodes": round(before + float(spent.sum()), 3),
            "generation": int(row["generation"]), "elapsed_s": row.get("elapsed_s")}
