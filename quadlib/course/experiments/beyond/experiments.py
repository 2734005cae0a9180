"""The four experiments by name, with the settings of the saved results as defaults.

``run_experiment("compare")`` runs what ``quadlib beyond compare`` runs;
keyword arguments override a setting (``run_experiment("compare", budget=60)``).
"""

from __future__ import annotations

from quadlib.course.experiments.beyond.results import EXPERIMENTS

DEFAULTS = {  # the saved results' settings (data/results/beyond_*.json)
    "coevolve": {"seeds": (1, 2, 3), "budget": 450, "steps": 2500, "workers": 2},
    "compare": {"seeds": (1, 2, 3), "budget": 450, "steps": 2500, "workers": 2},
    "robust": {"seed": 1, "budget": 450, "k": 4, "held_out": 30, "steps": 2500, "workers": 2},
    "fidelity": {"seed": 0, "n_random": 40, "steps": 2500},
}


def experiment_function(name: str):
    if name not in EXPERIMENTS:
        raise ValueError(f"unknown experiment {name!r}; experiments are {', '.join(EXPERIMENTS)}")
    if name == "coevolve":
        from quadlib.course.experiments.beyond.coevolve import coevolve_experiment as fn
    elif name == "compare":
        from quadlib.course.experiments.beyond.compare import compare_experiment as fn
    elif name == "robust":
        from quadlib.course.experiments.beyond.robust import robust_experiment as fn
    else:
        from quadlib.course.experiments.beyond.fidelity import fidelity_experiment as fn
    return fn


def run_experiment(name: str, **overrides) -> dict:
    """Run one experiment (minutes of CPU with the defaults) and return its result dict."""
    fn = experiment_function(name)
    unknown = sorted(set(overrides) - set(DEFAULTS[name]) - {"stream", "frequency", "settings", "methods", "spec",
                                                             "held_out_seed"})
    if unknown:
        raise ValueError(f"unknown setting(s) {unknown} for {name}; settings are {sorted(DEFAULTS[name])}")
    return fn(**{**DEFAULTS[name], **overrides})
