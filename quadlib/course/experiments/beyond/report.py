"""Plain-text tables of the saved results, for the notebook (one function per experiment)."""

from __future__ import annotations

import numpy as np

from quadlib.viz.experiment_plots import curves_by_label


def _f(value, digits: int = 2) -> str:
    return "  n/a" if value is None or not np.isfinite(value) else f"{value:.{digits}f}"


def compare_table(result: dict, checkpoints=(30, 100, 200)) -> str:
    """Per method: best fitness so far at a few evaluation counts and at the end (median [min, max] over seeds)."""
    curves = curves_by_label(result["runs"])
    budget = result["settings"]["budget"]
    points = [c for c in checkpoints if c < budget] + [budget]
    lines = [f"{'method':>10}  " + "  ".join(f"{'after ' + str(n):>20}" for n in points)]
    for label, c in curves.items():
        cells = []
        for n in points:
            col = c[:, n - 1]
            cells.append(f"{np.median(col):6.2f} [{col.min():5.2f}, {col.max():5.2f}]")
        lines.append(f"{label:>10}  " + "  ".join(f"{cell:>20}" for cell in cells))
    return "\n".join(lines)


def coevolve_table(result: dict) -> str:
    """Per seed: the best fitness with and without body genes, and the body that won."""
    runs = {(r["label"], r["seed"]): r for r in result["runs"]}
    lines = [f"{'seed':>4}  {'gait only':>9}  {'body+gait':>9}  {'on paper body':>13}  {'prox_len':>8}  "
             f"{'dist_len':>8}  {'prox_kg':>7}  {'dist_kg':>7}  {'hips':>12}  {'worlds built':>12}"]
    for best in result["best_bodies"]:
        seed, body = best["seed"], best["body"]
        coevolved, gait_only = runs[("body+gait", seed)], runs[("gait only", seed)]
        lines.append(f"{seed:>4}  {_f(gait_only['best_fitness']):>9}  {_f(coevolved['best_fitness']):>9}  "
                     f"{_f(best['on_paper_body']['fitness']):>13}  {body['prox_length']:8.3f}  "
                     f"{body['dist_length']:8.3f}  {body['prox_mass']:7.2f}  {body['dist_mass']:7.2f}  "
                     f"{body['hip_mode']:>12}  {coevolved['worlds_built']:>5} / {coevolved['evaluations']}")
    return "\n".join(lines)


def robust_table(result: dict) -> str:
    """Per gait: fitness (|x| - |y|, m) in the paper's world and over the held-out worlds, and distance (m)."""
    lines = [f"{'gait':>11}  {'paper world':>11}  {'held-out mean':>13}  {'std':>5}  {'min':>6}  {'max':>6}  "
             f"{'distance: mean':>14}  {'std':>5}"]
    for name, entry in result["held_out"].items():
        s, d = entry["fitness_summary"], entry["distance_summary"]
        lines.append(f"{name:>11}  {_f(entry['nominal_fitness']):>11}  {_f(s['mean']):>13}  {_f(s['std']):>5}  "
                     f"{_f(s['min']):>6}  {_f(s['max']):>6}  {_f(d['mean']):>14}  {_f(d['std']):>5}")
    return "\n".join(lines)


def fidelity_table(agreement: list[dict]) -> str:
    """Per setting: rank agreement with the default, speed-up (CPU time), typical change of fitness.

    No wall-time speed-up: the saved measurements ran on a shared machine, where wall time
    counts the other work too; the CPU time of the one process that ran every setting in turn does not.
    """
    lines = [f"{'setting':>18}  {'Spearman':>8}  {'walkers':>8}  {'speed-up CPU':>12}  "
             f"{'median |change| (m)':>19}"]
    for row in agreement:
        lines.append(f"{row['label']:>18}  {_f(row['spearman']):>8}  {_f(row['spearman_walkers']):>8}  "
                     f"{_f(row['speedup_cpu']):>12}  {_f(row['median_abs_change']):>19}")
    return "\n".join(lines)


def best_of(result: dict, label: str) -> dict:
    """The saved run with the highest best fitness among those labelled ``label``."""
    runs = [r for r in result["runs"] if r["label"] == label]
    return max(runs, key=lambda r: -np.inf if r["best_fitness"] is None else r["best_fitness"])
