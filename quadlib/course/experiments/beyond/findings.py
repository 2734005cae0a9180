"""What the saved experiments show, as printed statements computed from the results (notebook 07).

Each function takes a saved result (the dict ``load_result`` returns) and returns
lines of text: the numbers a reader would otherwise find typed in the prose, so
that they can never drift from the data. Fitness is the paper's |x| - |y| (m).
"""

from __future__ import annotations

import math

import numpy as np

from quadlib.body.morphology import PAPER_BODY
from quadlib.course.experiments.beyond.fidelity import DEFAULT
from quadlib.viz.experiment_plots import curves_by_label
from quadlib.io import floats_from_json


def _range(values, digits: int = 2) -> str:
    return f"{min(values):.{digits}f} to {max(values):.{digits}f}"


def _per_seed_best(result: dict) -> dict:
    """{label: {seed: best fitness}} over a result's runs (None counts as -inf)."""
    out: dict = {}
    for run in result["runs"]:
        best = -math.inf if run["best_fitness"] is None else run["best_fitness"]
        out.setdefault(run["label"], {})[run["seed"]] = best
    return out


def _wins(bests: dict, label: str, baseline: str) -> str:
    seeds = sorted(bests[baseline])
    won = sum(bests[label][s] > bests[baseline][s] for s in seeds)
    return f"{label} beat {baseline} on {won} of {len(seeds)} seeds"


def compare_findings(result: dict, trot_fitness: float) -> list[str]:
    """GA, CMA-ES and random search at equal budgets: final medians, seed-by-seed wins, distance to the Trot."""
    curves = curves_by_label(result["runs"])
    final = {label: c[:, -1] for label, c in curves.items()}
    lines = [f"after {curves[label].shape[1]} evaluations, {label:>7}: median {np.median(f):.2f} m, "
             f"range [{f.min():.2f}, {f.max():.2f}] over {f.size} seeds" for label, f in final.items()]
    bests = _per_seed_best(result)
    lines += [_wins(bests, label, "random") for label in bests if label != "random" and "random" in bests]
    top = max(float(f.max()) for f in final.values())
    lines.append(f"best of all runs: {top:.2f} m = {top / trot_fitness:.0%} of the Trot's {trot_fitness:.2f} m")
    return lines


def coevolve_findings(result: dict) -> list[str]:
    """Body+gait against gait only, seed by seed; what the winning bodies share; worlds built.

    No wall times: the saved runs were timed on a shared machine, so their seconds say nothing
    about the method (the counts do).
    """
    bests = _per_seed_best(result)
    co, alone = bests["body+gait"], bests["gait only"]
    seeds = sorted(co)
    lines = [", ".join(f"seed {s}: {co[s]:.2f} m with body genes, {alone[s]:.2f} m without" for s in seeds),
             f"medians {np.median([co[s] for s in seeds]):.2f} m and {np.median([alone[s] for s in seeds]):.2f} m; "
             + _wins(bests, "body+gait", "gait only")]
    bodies = [b["body"] for b in result["best_bodies"]]
    hips = [b["hip_mode"] for b in bodies]
    lines.append(f"winners' prox_length {_range([b['prox_length'] for b in bodies], 3)} m (paper "
                 f"{PAPER_BODY.prox_length} m), dist_length {_range([b['dist_length'] for b in bodies], 3)} m "
                 f"(paper {PAPER_BODY.dist_length} m); hips: "
                 + ", ".join(f"{hips.count(m)} {m}" for m in sorted(set(hips))))
    built = [r for r in result["runs"] if r["label"] == "body+gait"]
    lines.append(f"new worlds: {_range([r['worlds_built'] for r in built], 0)} of {built[0]['evaluations']} "
                 "evaluations")
    lines.append("each winner's gait on the paper's body: " + ", ".join(
        f"seed {b['seed']} {b['on_paper_body']['fitness']:.2f} m (on its own body {b['fitness']:.2f} m, "
        f"{b['body']['hip_mode']} hips)" for b in result["best_bodies"]))
    return lines


def _off_axis_deg(positions) -> np.ndarray:
    p = np.asarray(positions, dtype=float)
    return np.degrees(np.arctan2(np.abs(p[:, 1]), np.abs(p[:, 0])))


def robust_findings(result: dict) -> list[str]:
    """Each gait's held-out fitness and distance against its score in the paper's world, and how far off axis it ends."""
    lines = []
    for name, entry in result["held_out"].items():
        s, d = entry["fitness_summary"], entry["distance_summary"]
        lines.append(f"{name:>10}: {entry['nominal_fitness']:.2f} m in the paper's world; held out "
                     f"{s['mean']:.2f} ± {s['std']:.2f} m (from {s['min']:.2f} to {s['max']:.2f}); distance "
                     f"{d['mean']:.2f} ± {d['std']:.2f} m; median {np.median(_off_axis_deg(entry['final_positions'])):.0f}"
                     f" deg off the x axis")
    held, runs = result["held_out"], result["runs"]
    if {"nominal GA", "robust GA"} <= set(held):
        ratio = held["robust GA"]["fitness_summary"]["std"] / held["nominal GA"]["fitness_summary"]["std"]
        lines.append(f"the robust winner's held-out spread is {ratio:.2f} times the nominal winner's")
    if "robust" in runs:
        train = runs["robust"]["best_fitness"]
        lines.append(f"the robust winner scored {train:.2f} m on its {result['settings']['k']} training worlds and "
                     f"{held['robust GA']['fitness_summary']['mean']:.2f} m on the held-out ones")
        lines.append(f"simulations: the robust arm ran {result['settings']['k']} per evaluation, the nominal arm 1")
    return lines


def fidelity_findings(result: dict, agreement_rows: list[dict], gaits=("trot", "speed_boat")) -> list[str]:
    """Cheaper settings: the fastest, the best-agreeing, and what each does to some of the paper's gaits."""
    others = [a for a in agreement_rows if a["label"] != DEFAULT.label]
    fast = max(others, key=lambda a: a["speedup_cpu"])
    close = max(others, key=lambda a: _finite_or_worst(a["spearman"]))
    walkers = max(others, key=lambda a: _finite_or_worst(a["spearman_walkers"]))
    default = next(r for r in result["rows"] if r["setting"]["label"] == DEFAULT.label)
    lines = [f"default ({DEFAULT.label}): {default['cpu_s_per_eval']:.3f} s of CPU per evaluation",
             f"fastest: {fast['label']}, {fast['speedup_cpu']:.1f} times faster (CPU), Spearman {_num(fast['spearman'])}",
             f"closest order: {close['label']}, Spearman {_num(close['spearman'])}, "
             f"{close['speedup_cpu']:.1f} times faster",
             f"closest order over the {walkers['walkers']} walkers: {walkers['label']}, "
             f"Spearman {_num(walkers['spearman_walkers'])}"]
    for gait in gaits:
        j = result["labels"].index(gait)
        lines.append(f"{gait}: " + ", ".join(f"{r['setting']['label']} {_num(floats_from_json(r['fitness'])[j])}"
                                             for r in result["rows"]))
    return lines


def _num(value) -> str:
    """A number to 2 decimals; "n/a" for a missing (null) or non-finite one."""
    return "n/a" if value is None or not np.isfinite(value) else f"{value:.2f}"


def _finite_or_worst(value) -> float:
    return value if value is not None and np.isfinite(value) else -math.inf
