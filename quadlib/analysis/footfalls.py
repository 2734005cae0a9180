"""Footfalls: when each foot touches the ground, its duty factor, and the stride rate of its contacts.

A *footfall diagram* (Hildebrand's) has one row per foot, dark while it touches the
ground. The *duty factor* of a foot is the fraction of the time it touches the
ground: above 0.5 a walk (some foot always down), below 0.5 a run with flight
phases; 1.0 a foot that never lifts. Contacts come from ``Rollout.foot_contacts``
(the distal segment touching the plane, one column per leg LH, LF, RH, RF).
"""

from __future__ import annotations

import math

import numpy as np

from quadlib.gait import LEGS, GaitError
from quadlib.analysis.sampling import TRANSIENT_STEPS, analysis_mask

FLICKER_FRACTION = 0.1  # contacts or gaps shorter than this fraction of a cycle are merged: our choice


def _contacts_array(contacts) -> np.ndarray:
    contacts = getattr(contacts, "foot_contacts", contacts)
    arr = np.asarray(contacts)
    if arr.ndim != 2 or arr.shape[1] != len(LEGS):
        raise GaitError(f"contacts must have shape (n samples, 4 legs LH LF RH RF), got {arr.shape}")
    if arr.dtype != bool and not np.isin(arr, (0, 1)).all():
        raise GaitError("contacts must be booleans (or 0/1): True while a foot touches the ground")
    return arr.astype(bool)


def duty_factors(contacts) -> np.ndarray:
    """Fraction of samples each foot touches the ground: (n, 4) contacts -> (4,), legs LH LF RH RF.

    Accepts a contact array or a ``Rollout`` (all its samples; use ``rollout_duty_factors``
    to skip the start).
    """
    arr = _contacts_array(contacts)
    if not len(arr):
        raise GaitError("no contact samples: a duty factor needs at least one")
    return arr.mean(axis=0)


def rollout_duty_factors(rollout, transient_steps: int = TRANSIENT_STEPS) -> dict[str, float]:
    """Duty factor per leg over the analysed part of a rollout (after the transient)."""
    mask = analysis_mask(rollout, transient_steps)
    return dict(zip(LEGS, map(float, duty_factors(rollout.foot_contacts[mask]))))


def contact_runs(column) -> list[tuple[int, int]]:
    """(first, last + 1) sample indices of each run of True in one foot's contact column."""
    x = np.concatenate([[0], np.asarray(column, dtype=np.int8), [0]])
    edges = np.flatnonzero(np.diff(x))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2])]


def debounce(column, min_samples: int) -> np.ndarray:
    """Merge contacts and gaps shorter than ``min_samples`` into their surroundings (chatter at touchdown)."""
    col = np.asarray(column, dtype=bool).copy()
    if min_samples <= 1:
        return col
    for value in (False, True):  # fill short gaps first, then drop short contacts
        x = col if value else ~col
        for a, b in contact_runs(x):
            inner = a > 0 and b < len(col)
            if inner and b - a < min_samples:
                col[a:b] = not value
    return col


def touchdowns(column) -> np.ndarray:
    """Sample indices at which a foot lands (no contact, then contact)."""
    col = np.asarray(column, dtype=bool)
    return np.flatnonzero(~col[:-1] & col[1:]) + 1


def contact_stride_frequency(rollout, transient_steps: int = TRANSIENT_STEPS) -> dict[str, float]:
    """Touchdowns per second of each foot (Hz), over the analysed samples; NaN with fewer than 3.

    Contacts and gaps shorter than ``FLICKER_FRACTION`` of a commanded cycle are merged
    first, so that a foot bouncing as it lands counts once.
    """
    mask = analysis_mask(rollout, transient_steps)
    contacts = rollout.foot_contacts[mask]
    times = rollout.time[mask]
    frequency = rollout.gait.frequency
    min_samples = 1
    if frequency > 0:
        min_samples = int(math.floor(FLICKER_FRACTION * 2 * math.pi / frequency / rollout.sample_every))
    result = {}
    for k, leg in enumerate(LEGS):
        landed = touchdowns(debounce(contacts[:, k], min_samples))
        if len(landed) < 3:
            result[leg] = math.nan
        else:
            result[leg] = (len(landed) - 1) / float(times[landed[-1]] - times[landed[0]])
    return result
