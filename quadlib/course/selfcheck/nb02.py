"""Self-check for notebook 02's exercise: one change that makes the Trot walk farther in 2D.

The student writes ``make_farther(trot)``: it returns the Trot with exactly one
gene changed (``trot.with_gene(name, value)``), within the bounds a motor and the
paper's driver allow, so that the gait goes at least ``MARGIN`` m farther than
the Trot in the 2D world (distance = |final x|, the paper's |x| - |y| with no y).
The check runs both gaits in ``World2D`` and answers with what went wrong.
"""

from __future__ import annotations

import numpy as np

from quadlib.bounds import PAPER_ANGLE_MAX, PAPER_FORCE_MAX, PAPER_PHASE_MAX
from quadlib.gait import GENE_NAMES, N_GENES, Gait, GaitError, load_gait
from quadlib.course.selfcheck import run_check

TITLE = "make_farther"
MARGIN = 1.0  # m farther than the Trot: well clear of a lucky wobble
FREQUENCY_MAX = 1.0  # rad/step: the paper's driver's bound on the frequency


def _limits(index: int) -> tuple[float, float, str]:
    """(low, high, why) for one gene in this exercise."""
    name = GENE_NAMES[index]
    if name == "frequency":
        return 0.0, FREQUENCY_MAX, "the paper's driver bounds the frequency by 1 rad/step"
    if name == "force":
        return 0.0, PAPER_FORCE_MAX, "the paper's motors give at most 5 N*m"
    if name.endswith(".phase"):
        return -PAPER_PHASE_MAX, PAPER_PHASE_MAX, "a phase beyond 360 deg is the same phase again"
    return -PAPER_ANGLE_MAX, PAPER_ANGLE_MAX, "the paper keeps angles within 25 deg so the legs stay under the body"


def _distance(gait: Gait, world) -> tuple[float, bool]:
    rollout = world.rollout(gait, sample_every=50)
    return abs(float(rollout.final_position[0])), rollout.fell


def _as_gait(result, report):
    if result is None:
        report.fail("make_farther returned None: did you forget the `return`?")
        return None
    if isinstance(result, Gait):
        return result
    try:
        return Gait(result)
    except GaitError as exc:
        report.fail(f"make_farther should return a Gait (e.g. trot.with_gene('force', 4.0)); "
                    f"what it returned is not one: {exc}")
        return None


def check_farther(make_farther, world=None) -> bool:
    """Call ``make_farther(load_gait("trot"))`` and check its gait; prints what it finds."""

    def body(report):
        from quadlib.worlds.world2d import World2D

        w = World2D() if world is None else world
        trot = load_gait("trot")
        gait = _as_gait(make_farther(load_gait("trot")), report)
        if gait is None:
            return
        changed = [i for i in range(N_GENES) if not np.isclose(gait.genes[i], trot.genes[i], rtol=0, atol=1e-12)]
        if not report.expect(len(changed) == 1, f"one gene changed: {_names(changed)}",
                             _count_message(changed)):
            return
        i = changed[0]
        low, high, why = _limits(i)
        value = float(gait.genes[i])
        if GENE_NAMES[i] == "frequency" and value <= 0:
            report.fail(f"frequency = {value:.4g}: with no frequency the sinusoids stand still, and nothing walks. "
                        "Pick a frequency > 0 rad/step.")
            return
        if not report.expect(low <= value <= high,
                             f"{GENE_NAMES[i]} = {value:.4g} is within [{low:g}, {high:g}]",
                             f"{GENE_NAMES[i]} = {value:.4g} is outside [{low:g}, {high:g}]: {why}. "
                             "Find a value inside the range."):
            return
        base, _ = _distance(trot, w)
        far, fell = _distance(gait, w)
        if not report.expect(not fell, "it ends on its feet",
                             f"it went {far:.2f} m but ended upside down: a fall is no walk. Try a gentler value."):
            return
        report.expect(far >= base + MARGIN,
                      f"it went {far:.2f} m, the Trot {base:.2f} m ({far / max(base, 1e-9):.0f} x as far)",
                      _short_message(far, base, GENE_NAMES[i]))

    return run_check(TITLE, body)


def _names(indices) -> str:
    return ", ".join(GENE_NAMES[i] for i in indices)


def _count_message(changed) -> str:
    if not changed:
        return ("nothing changed: the gait you returned is the Trot itself. Use trot.with_gene(name, value), "
                "e.g. trot.with_gene('force', 4.0).")
    return (f"you changed {len(changed)} genes ({_names(changed)}): change just one, so that you know which "
            "change made the difference.")


def _short_message(far: float, base: float, name: str) -> str:
    if far <= base:
        return (f"it went {far:.2f} m, no farther than the Trot's {base:.2f} m. Look at the heat map: at the "
                f"Trot's force, which frequencies go far? (You changed {name}.)")
    return (f"it went {far:.2f} m against the Trot's {base:.2f} m: farther, but by less than {MARGIN:g} m. "
            "The heat map has cells several metres farther: try another value.")
