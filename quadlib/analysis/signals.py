"""The signals a leg's rhythm is read from, and their frequency content.

Four signals per leg (legs LH, LF, RH, RF), chosen with ``signal=``:

- ``"foot"`` (default): the foot tip's fore-aft position in the torso frame (m),
  from the joint angles by forward kinematics of the rollout's body
  (``quadlib.body.kinematics.foot_positions``). It sums what the hip and the knee do, so
  it is the leg's swing whichever joint does the work (on the paper's body the
  knees do most of it).
- ``"hip"`` / ``"knee"``: the proximal / distal joint angle (deg).
- ``"contact"``: 1 while the foot touches the ground, else 0.

Phases follow the genes' convention: a signal ``A sin(frequency * t + phase)``, with
``t`` in steps since control started, has phase ``phase``.
"""

from __future__ import annotations

import math

import numpy as np

from quadlib.body.kinematics import DIST_COLUMNS, PROX_COLUMNS, foot_positions
from quadlib.gait import GaitError
from quadlib.body.morphology import PAPER_BODY, Morphology

SIGNALS = ("foot", "hip", "knee", "contact")
SIGNAL_UNITS = {"foot": "m", "hip": "deg", "knee": "deg", "contact": "1"}
WINDOW_CYCLES = 2.0  # cycles per analysis window: our choice
WINDOW_OVERLAP = 0.5  # Welch's usual half-window overlap
MOVING_JOINT_DEG = 0.5  # a joint whose angle varies less (standard deviation, deg) is not moving: our choice


def rollout_morphology(rollout) -> Morphology:
    """The body a rollout ran on (recorded in ``extras["morphology"]``; the paper's if absent)."""
    data = rollout.extras.get("morphology") if rollout.extras else None
    return Morphology(**data) if data else PAPER_BODY


def leg_signals(rollout, signal: str = "foot") -> np.ndarray:
    """(n, 4) array: the chosen signal of each leg at every sample (units in ``SIGNAL_UNITS``)."""
    if signal == "foot":
        return foot_positions(rollout_morphology(rollout), rollout.joint_angles)[:, :, 0]
    if signal == "hip":
        return np.degrees(rollout.joint_angles[:, list(PROX_COLUMNS)])
    if signal == "knee":
        return np.degrees(rollout.joint_angles[:, list(DIST_COLUMNS)])
    if signal == "contact":
        return rollout.foot_contacts.astype(float)
    raise GaitError(f"unknown signal {signal!r}; choose one of {', '.join(SIGNALS)}")


def window_coefficients(x, t, frequency: float, window_cycles: float = WINDOW_CYCLES,
                        overlap: float = WINDOW_OVERLAP):
    """Fourier coefficients at one frequency in overlapping Hann windows (Welch's method at one bin).

    ``x`` (n, m) evenly sampled at steps ``t`` (n,); ``frequency`` in rad/step. Each
    window spans ``window_cycles`` cycles; its mean is removed. Returns
    ``(coefficients (K, m) complex, power (K, m))``: a coefficient's modulus is the
    sinusoid's amplitude, its angle the phase in the genes' convention (radians);
    ``power`` is each window's (Hann-weighted) variance, for the share of the
    motion the rhythm explains.
    """
    x = np.asarray(x, dtype=float)
    t = np.asarray(t, dtype=float)
    spacing = float(t[1] - t[0])
    length = max(4, int(round(window_cycles * 2 * math.pi / frequency / spacing)))
    if length > len(t):
        raise GaitError(f"one analysis window ({length} samples, {window_cycles:g} cycles) is longer than the "
                        f"{len(t)} samples analysed: run more steps")
    hop = max(1, int(round(length * (1 - overlap))))
    weights = np.hanning(length + 2)[1:-1]  # no zero end points
    weights = weights / weights.sum()
    coefficients, power = [], []
    for start in range(0, len(t) - length + 1, hop):
        seg = x[start:start + length]
        seg = seg - seg.mean(axis=0)
        phasor = np.exp(-1j * frequency * t[start:start + length])
        c = 2 * (weights[:, None] * seg * phasor[:, None]).sum(axis=0)
        coefficients.append(c * 1j)  # A sin(wt + phi) = A cos(wt + phi - 90 deg): turn back by 90 deg
        power.append((weights[:, None] * seg ** 2).sum(axis=0))
    return np.array(coefficients), np.array(power)


def dominant_frequency(x, spacing: float, pad: int = 8) -> np.ndarray:
    """Frequency (rad/step) of the largest spectral peak of each column of ``x`` (n, m), DC excluded.

    ``spacing``: steps between samples. Hann window, zero-padded ``pad`` times; NaN
    for a column that does not vary.
    """
    x = np.asarray(x, dtype=float)
    x = x - x.mean(axis=0)
    n = len(x)
    spectrum = np.abs(np.fft.rfft(x * np.hanning(n)[:, None], n=pad * n, axis=0))
    freqs = np.fft.rfftfreq(pad * n, d=spacing) * 2 * math.pi
    spectrum[: 2 * pad] = 0.0  # below two cycles per record: drift, not rhythm
    peak = freqs[spectrum.argmax(axis=0)]
    return np.where(x.std(axis=0) > 0, peak, np.nan)
