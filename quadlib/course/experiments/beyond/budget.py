"""Run any ask/tell optimiser for a fixed number of evaluations: the engine's one driver with a budget.

``run_budget(optimizer, evaluator, budget, ...)`` is ``quadlib.evolution.drive``
with ``Limits(evaluations=budget)``; its result (the engine's
``Run``) holds every evaluation's fitness in order. Comparing methods "at equal
evaluations" means counting simulations, not generations: the GA does not
re-simulate its 2 elites (28 new genomes a generation after the first 30),
CMA-ES asks 13 at a time in 25 dimensions. When the last batch would go over
the budget only its first genomes are evaluated, and they are not told (the
optimiser's state stops at the last whole batch).
"""

from __future__ import annotations

import sys

from quadlib.evolution.driver import Limits, Run, drive


def run_budget(optimizer, evaluator, budget: int, label: str = "", seed=None, stream=sys.stdout,
               report_every: int = 100) -> Run:
    """Ask, evaluate and tell until ``budget`` genomes are evaluated.

    ``evaluator.evaluate(genomes) -> fitness`` (any engine ``Evaluator``). A
    progress line goes to ``stream`` (None: silent) about every ``report_every`` evaluations.
    """
    if isinstance(budget, bool) or int(budget) != budget or budget < 1:
        raise ValueError(f"budget must be a whole number of evaluations >= 1, got {budget!r}")
    return drive(optimizer, evaluator, Limits(evaluations=int(budget)), label=label, seed=seed, stream=stream,
                 report_every=report_every)
