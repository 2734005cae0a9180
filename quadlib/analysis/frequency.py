"""Stride frequency measured two ways, to compare with the frequency the gait commands.

- from the joint angles: the dominant spectral peak of each moving joint
  (``signals.dominant_frequency``), median over the joints;
- from the contacts: touchdowns per second of each foot
  (``footfalls.contact_stride_frequency``), median over the feet that land.

A body that follows its command moves at the commanded frequency
(``hz(gait.frequency)``); a foot may still land only every other cycle, or never.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from quadlib.gait import JOINT_NAMES, hz
from quadlib.analysis.footfalls import contact_stride_frequency
from quadlib.analysis.sampling import TRANSIENT_STEPS, analysis_mask, require_sampling
from quadlib.analysis.signals import MOVING_JOINT_DEG, dominant_frequency


@dataclass(frozen=True)
class StrideFrequency:
    """Commanded and measured stride frequencies, Hz (NaN where nothing moves or lands)."""

    commanded_hz: float
    joints_hz: float
    contacts_hz: float
    per_joint_hz: dict
    per_leg_contact_hz: dict

    def __str__(self) -> str:
        return (f"commanded {self.commanded_hz:.3g} Hz, joints {self.joints_hz:.3g} Hz, "
                f"contacts {self.contacts_hz:.3g} Hz")


def _median(values) -> float:
    values = [v for v in values if np.isfinite(v)]
    return float(np.median(values)) if values else math.nan


def stride_frequency(rollout, transient_steps: int = TRANSIENT_STEPS) -> StrideFrequency:
    """Measure a rollout's stride frequency from its joints and its contacts (needs fine sampling)."""
    frequency = rollout.gait.frequency
    require_sampling(rollout, frequency, what="stride frequency")
    mask = analysis_mask(rollout, transient_steps)
    angles = np.degrees(rollout.joint_angles[mask])
    peaks = dominant_frequency(angles, spacing=rollout.sample_every)
    per_joint = {name: float(hz(w, 1.0 / rollout.dt)) if moving else math.nan
                 for name, w, moving in zip(JOINT_NAMES, peaks, angles.std(axis=0) > MOVING_JOINT_DEG)}
    contacts = contact_stride_frequency(rollout, transient_steps)
    return StrideFrequency(commanded_hz=hz(frequency, 1.0 / rollout.dt), joints_hz=_median(per_joint.values()),
                           contacts_hz=_median(contacts.values()), per_joint_hz=per_joint,
                           per_leg_contact_hz=contacts)
