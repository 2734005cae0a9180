"""How the legs are coupled: phase differences between leg pairs, and the gait they name.

Measuring
    Each leg's signal (``signals.leg_signals``: by default the foot's fore-aft
    swing) is cut into overlapping windows of 2 cycles of the commanded frequency;
    in each window its Fourier coefficient at that frequency gives an amplitude and
    a phase. For each pair of legs (a, b):

    - ``phase_diff``: the phase of b minus the phase of a, from the averaged
      cross-spectrum, in degrees wrapped to [-180, 180): near 0 the two legs swing
      together, near +/-180 half a cycle apart (the convention of
      ``quadlib.viz.gait_plots.phase_differences``, which reads the commanded phases);
    - ``coherence``: the magnitude-squared coherence at that frequency (0..1): 1
      when the pair keeps the same phase relation in every window, near 0 when it
      wanders (for independent noise about 1 / number of windows).

Naming
    Four textbook patterns are fixed by which pairs move together (0 deg) and which
    in opposition (180 deg):

    ========  =========================  =========================  ==================
    pattern   lateral (LH-LF, RH-RF)     diagonal (LH-RF, LF-RH)    left-right (LH-RH, LF-RF)
    ========  =========================  =========================  ==================
    pronk     0                          0                          0
    pace      0                          180                        180
    trot      180                        0                          180
    bound     180                        180                        0
    ========  =========================  =========================  ==================

    ``classify`` names the pattern whose six expected differences are all within
    ``PHASE_TOLERANCE_DEG`` (45 deg, half way to a quarter-cycle walk) of the
    measured ones. Any two patterns differ by 180 deg on some pair, so at most one
    can match. It answers ``"none"`` instead when the evidence is weak: a leg whose
    rhythm amplitude is below ``MIN_AMPLITUDE`` for the signal (it barely moves at
    the commanded frequency), a pair whose coherence is below ``MIN_COHERENCE``
    (0.5), or no pattern within tolerance. The thresholds are our choices: round
    values from the patterns' geometry, not tuned to the paper's names. (The
    paper's Trot passes the 45 deg tolerance by 3 deg: a stricter one would call
    it none; the report says so with the worst pair's error.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from quadlib.gait import LEGS, GaitError
from quadlib.analysis.sampling import TRANSIENT_STEPS, analysis_mask, require_sampling
from quadlib.analysis.signals import SIGNAL_UNITS, WINDOW_CYCLES, leg_signals, window_coefficients

# (leg a, leg b, kind): the six pairs, in the order tables show them
LEG_PAIRS = (
    ("LH", "LF", "lateral"), ("RH", "RF", "lateral"),
    ("LH", "RF", "diagonal"), ("LF", "RH", "diagonal"),
    ("LH", "RH", "left-right"), ("LF", "RF", "left-right"),
)
PAIR_KINDS = ("lateral", "diagonal", "left-right")
PATTERNS = {  # expected phase difference (deg) per kind of pair
    "pronk": {"lateral": 0.0, "diagonal": 0.0, "left-right": 0.0},
    "pace": {"lateral": 0.0, "diagonal": 180.0, "left-right": 180.0},
    "trot": {"lateral": 180.0, "diagonal": 0.0, "left-right": 180.0},
    "bound": {"lateral": 180.0, "diagonal": 180.0, "left-right": 0.0},
}
PATTERN_DESCRIPTIONS = {
    "pronk": "all four legs in phase (the paper's Boogie is built this way)",
    "pace": "lateral pairs together (LH with LF, RH with RF), the two sides in opposition",
    "trot": "diagonal pairs together (LH with RF, LF with RH), the two diagonals in opposition",
    "bound": "front pair together, hind pair together, front and hind in opposition",
    "none": "no textbook pattern: weak or incoherent rhythm, or phases that fit none of the four",
}
PHASE_TOLERANCE_DEG = 45.0
MIN_COHERENCE = 0.5
MIN_AMPLITUDE = {"foot": 0.005, "hip": 2.0, "knee": 2.0, "contact": 0.1}  # m, deg, deg, fraction: our choices


def wrap_deg(angle):
    """Wrap degrees to [-180, 180)."""
    return (np.asarray(angle, dtype=float) + 180.0) % 360.0 - 180.0


@dataclass(frozen=True)
class LegRhythm:
    """One leg's motion at the analysed frequency."""

    leg: str
    amplitude: float  # of the sinusoid at that frequency, in the signal's unit
    phase_deg: float  # the genes' convention, on the command's clock
    periodicity: float  # share of the leg's (in-window) variance at that frequency, 0..1


@dataclass(frozen=True)
class PairCoupling:
    """The measured relation of two legs."""

    a: str
    b: str
    kind: str  # "lateral", "diagonal" or "left-right"
    phase_diff_deg: float  # phase of b minus phase of a, [-180, 180)
    coherence: float  # 0..1

    @property
    def label(self) -> str:
        return f"{self.a}-{self.b}"


@dataclass(frozen=True)
class Coupling:
    """Leg rhythms and pair couplings of one rollout, for one signal, at one frequency."""

    signal: str
    unit: str
    frequency: float  # rad/step
    windows: int
    legs: dict  # leg -> LegRhythm
    pairs: tuple  # PairCoupling, in LEG_PAIRS order

    def pair(self, a: str, b: str) -> PairCoupling:
        """The coupling of legs a and b (either order; reversed pairs flip the phase's sign)."""
        for pc in self.pairs:
            if (pc.a, pc.b) == (a, b):
                return pc
            if (pc.b, pc.a) == (a, b):
                return PairCoupling(a, b, pc.kind, float(wrap_deg(-pc.phase_diff_deg)), pc.coherence)
        raise GaitError(f"no leg pair {a}-{b}; legs are {list(LEGS)}")

    def relative_phases(self, reference: str = "LH") -> dict[str, float]:
        """Each leg's phase minus the reference leg's, deg in [-180, 180)."""
        ref = self.legs[reference].phase_deg
        return {leg: float(wrap_deg(r.phase_deg - ref)) for leg, r in self.legs.items()}

    def rows(self) -> list[dict]:
        """The coupling table as plain rows: pair, kind, phase difference, coherence, pattern expectations."""
        return [{"pair": pc.label, "kind": pc.kind, "phase_diff_deg": pc.phase_diff_deg,
                 "coherence": pc.coherence, **{name: PATTERNS[name][pc.kind] for name in PATTERNS}}
                for pc in self.pairs]

    def __str__(self) -> str:
        scale, unit = (1000.0, "mm") if self.unit == "m" else (1.0, "" if self.unit == "1" else self.unit)
        lines = [f"signal: {self.signal}, at {self.frequency:.4g} rad/step, {self.windows} windows",
                 "leg   amplitude  phase  periodicity"]
        for r in self.legs.values():
            lines.append(f"{r.leg:4}{r.amplitude * scale:8.3g} {unit:3}{r.phase_deg:6.0f}  {r.periodicity:8.2f}")
        lines.append(f"{'pair':7}{'kind':11}{'diff':>6}{'coher':>7}   " + " ".join(f"{p:>5}" for p in PATTERNS))
        for row in self.rows():
            lines.append(f"{row['pair']:7}{row['kind']:11}{row['phase_diff_deg']:6.0f}{row['coherence']:7.2f}   "
                         + " ".join(f"{row[p]:5.0f}" for p in PATTERNS))
        return "\n".join(lines)


def coupling(rollout, signal: str = "foot", frequency: float | None = None,
             transient_steps: int = TRANSIENT_STEPS, window_cycles: float = WINDOW_CYCLES) -> Coupling:
    """Measure leg rhythms and pair couplings of a rollout (default: at the commanded frequency).

    Raises ``SamplingError`` if the rollout has fewer than 4 samples per cycle.
    """
    frequency = rollout.gait.frequency if frequency is None else float(frequency)
    if not frequency > 0:
        raise GaitError(f"a coupling is measured at a positive frequency, got {frequency} rad/step")
    require_sampling(rollout, frequency, what="phase analysis")
    mask = analysis_mask(rollout, transient_steps)
    x = leg_signals(rollout, signal)[mask]
    t = (rollout.step_index[mask] - rollout.settle_steps).astype(float)
    c, power = window_coefficients(x, t, frequency, window_cycles=window_cycles)
    mean_sq = (np.abs(c) ** 2).mean(axis=0)
    legs = {}
    for k, leg in enumerate(LEGS):
        periodicity = 0.5 * mean_sq[k] / power[:, k].mean() if power[:, k].mean() > 0 else 0.0
        legs[leg] = LegRhythm(leg, float(math.sqrt(mean_sq[k])), float(np.degrees(np.angle(c[:, k].mean()))),
                              float(min(periodicity, 1.0)))
    pairs = []
    for a, b, kind in LEG_PAIRS:
        i, j = LEGS.index(a), LEGS.index(b)
        cross = (c[:, j] * np.conj(c[:, i])).mean()
        denom = mean_sq[i] * mean_sq[j]
        coherence = float(abs(cross) ** 2 / denom) if denom > 0 else 0.0
        pairs.append(PairCoupling(a, b, kind, float(wrap_deg(np.degrees(np.angle(cross)))), coherence))
    return Coupling(signal, SIGNAL_UNITS[signal], frequency, len(c), legs, tuple(pairs))


@dataclass(frozen=True)
class GaitName:
    """The classifier's verdict, with the evidence for it."""

    name: str  # "pronk", "pace", "trot", "bound" or "none"
    nearest: str  # the pattern with the smallest worst-pair error (even when name is "none")
    worst_error_deg: dict  # pattern -> largest |measured - expected| phase difference over the six pairs
    reasons: tuple = field(default_factory=tuple)  # why "none", or why the name holds

    @property
    def description(self) -> str:
        return PATTERN_DESCRIPTIONS[self.name]

    def __str__(self) -> str:
        return f"{self.name} ({'; '.join(self.reasons)})"


def _amount(value: float, unit: str) -> str:
    """A signal amplitude for messages: metres shown in mm, a contact fraction bare."""
    if unit == "m":
        return f"{value * 1000:.2g} mm"
    return f"{value:.2g}" if unit == "1" else f"{value:.2g} {unit}"


def pattern_errors(cp: Coupling) -> dict[str, float]:
    """For each pattern, the largest angular distance (deg) between a measured and an expected pair phase."""
    return {name: float(max(abs(wrap_deg(pc.phase_diff_deg - expected[pc.kind])) for pc in cp.pairs))
            for name, expected in PATTERNS.items()}


def classify(cp: Coupling) -> GaitName:
    """Name the gait a coupling shows (see the module docstring for the rule and thresholds)."""
    errors = pattern_errors(cp)
    nearest = min(errors, key=errors.get)
    floor = MIN_AMPLITUDE[cp.signal]
    weak = [r.leg for r in cp.legs.values() if r.amplitude < floor]
    reasons = [f"{leg} barely moves at the commanded frequency (amplitude {_amount(cp.legs[leg].amplitude, cp.unit)}"
               f" < {_amount(floor, cp.unit)})" for leg in weak]
    reasons += [f"{pc.label} is incoherent (coherence {pc.coherence:.2f} < {MIN_COHERENCE})"
                for pc in cp.pairs if pc.coherence < MIN_COHERENCE and pc.a not in weak and pc.b not in weak]
    if reasons:
        return GaitName("none", nearest, errors, tuple(reasons))
    if errors[nearest] > PHASE_TOLERANCE_DEG:
        worst = max(cp.pairs, key=lambda pc: abs(wrap_deg(pc.phase_diff_deg - PATTERNS[nearest][pc.kind])))
        return GaitName("none", nearest, errors, (
            f"nearest pattern {nearest}, but {worst.label} is {worst.phase_diff_deg:.0f} deg where a {nearest} "
            f"has {PATTERNS[nearest][worst.kind]:.0f} (off by {errors[nearest]:.0f} > {PHASE_TOLERANCE_DEG:g})",))
    low = min(pc.coherence for pc in cp.pairs)
    return GaitName(nearest, nearest, errors, (
        f"all six pairs within {errors[nearest]:.0f} deg of a {nearest} (tolerance {PHASE_TOLERANCE_DEG:g}), "
        f"coherence >= {low:.2f}",))


def classify_rollout(rollout, signal: str = "foot", transient_steps: int = TRANSIENT_STEPS) -> GaitName:
    """``classify(coupling(rollout, signal))``; "none" for a gait that commands no oscillation."""
    if not rollout.gait.frequency > 0:
        return GaitName("none", "pronk", {name: math.nan for name in PATTERNS},
                        ("the gait commands no oscillation (frequency 0)",))
    return classify(coupling(rollout, signal, transient_steps=transient_steps))
