"""Is a rollout sampled finely enough to measure a rhythm? And which samples to analyse.

A sinusoid sampled fewer than 2 times a cycle (Nyquist's limit) aliases: it looks
like a slower one and its phase means nothing. Quadlib asks for at least
``MIN_SAMPLES_PER_CYCLE`` = 4 samples a cycle (our choice: a quarter cycle, 90 deg,
is then resolved) before it measures phases or frequencies. The paper's Speed Boat
(0.755 rad/step, one cycle every 8.3 steps) needs ``sample_every`` <= 2; the other
gaits (>= 52 steps a cycle) are fine with the rollout default of 4.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from quadlib.gait import GaitError, hz

MIN_SAMPLES_PER_CYCLE = 4  # our choice; Nyquist's bare minimum is 2
TRANSIENT_STEPS = 240  # steps (1 s) after control starts that rhythm analysis skips: our choice


class SamplingError(GaitError):
    """A rollout sampled too coarsely (or too short) for the analysis asked of it."""


class SamplingWarning(UserWarning):
    """A picture or an integral drawn from a coarsely sampled rollout: read it with care."""


def samples_per_cycle(frequency: float, sample_every: int) -> float:
    """Samples in one cycle of ``frequency`` (rad/step) when sampling every ``sample_every`` steps."""
    if frequency <= 0:
        return math.inf
    return 2 * math.pi / (frequency * sample_every)


def recommended_sample_every(frequency: float, min_samples: int = MIN_SAMPLES_PER_CYCLE) -> int:
    """The largest ``sample_every`` that still gives ``min_samples`` samples a cycle (at least 1)."""
    if frequency <= 0:
        return 1 << 30
    return max(1, int(math.floor(2 * math.pi / (frequency * min_samples))))


def _sampling_message(rollout, frequency: float, what: str) -> str | None:
    n = samples_per_cycle(frequency, rollout.sample_every)
    if n >= MIN_SAMPLES_PER_CYCLE:
        return None
    name = rollout.gait.name or "this gait"
    verdict = "below Nyquist's limit of 2: the rhythm aliases" if n < 2 else "barely above Nyquist's limit of 2"
    return (f"{what} needs at least {MIN_SAMPLES_PER_CYCLE} samples per cycle: {name} runs at "
            f"{frequency:.4g} rad/step ({hz(frequency):.3g} Hz, one cycle every {2 * math.pi / frequency:.1f} steps) "
            f"and sample_every={rollout.sample_every} gives {n:.2f} samples per cycle, {verdict}. "
            f"Record the rollout with sample_every <= {recommended_sample_every(frequency)}.")


def require_sampling(rollout, frequency: float, what: str = "phase analysis") -> None:
    """Raise ``SamplingError`` if the rollout has fewer than 4 samples per cycle of ``frequency``."""
    message = _sampling_message(rollout, frequency, what)
    if message:
        raise SamplingError(message)


def warn_sampling(rollout, frequency: float, what: str) -> bool:
    """Warn (``SamplingWarning``) instead of raising; True if the sampling is fine."""
    message = _sampling_message(rollout, frequency, what)
    if message:
        warnings.warn(message, SamplingWarning, stacklevel=3)
    return message is None


def analysis_mask(rollout, transient_steps: int = TRANSIENT_STEPS, min_samples: int = 8) -> np.ndarray:
    """Samples to analyse: on the regular grid, from ``transient_steps`` after control starts.

    The last sample of a rollout may fall off the ``sample_every`` grid; it is left
    out so that the samples are evenly spaced.
    """
    since = rollout.step_index - rollout.settle_steps
    mask = (since >= transient_steps) & (since % rollout.sample_every == 0)
    if mask.sum() < min_samples:
        raise SamplingError(f"only {int(mask.sum())} samples after the first {transient_steps} steps of control: "
                            f"the rollout is too short for rhythm analysis (run more steps or lower transient_steps)")
    return mask
