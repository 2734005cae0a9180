"""Made-up rollouts whose right answers are known: for tests, exercises and sanity checks.

``synthetic_rollout`` builds a ``Rollout`` without simulating anything: every hip
(and, if asked, knee) follows ``amplitude * sin(frequency * t + leg phase)``, each
foot touches the ground for the first ``duty`` fraction of its leg's cycle, and
the torso slides at a constant velocity. Torques and joint velocities can be given
to check the cost of transport.
"""

from __future__ import annotations

import numpy as np

from quadlib.gait import LEGS, GaitError, Gait
from quadlib.body.morphology import PAPER_BODY
from quadlib.rollout import Rollout

TEXTBOOK_PHASES = {  # deg per leg LH, LF, RH, RF: the patterns of quadlib.analysis.phases
    "pronk": (0.0, 0.0, 0.0, 0.0),
    "pace": (0.0, 0.0, 180.0, 180.0),
    "trot": (0.0, 180.0, 180.0, 0.0),
    "bound": (0.0, 180.0, 0.0, 180.0),
}


def synthetic_rollout(leg_phases_deg=TEXTBOOK_PHASES["trot"], frequency: float = 0.12, steps: int = 2500,
                      settle_steps: int = 200, sample_every: int = 1, hip_amplitude_deg: float = 15.0,
                      knee_amplitude_deg: float = 0.0, duty: float = 0.5, noise_deg: float = 0.0, seed=None,
                      velocity=(0.0, 0.0), joint_torques=None, joint_velocities=None, dt: float = 1 / 240,
                      name: str = "synthetic") -> Rollout:
    """A ``Rollout`` of a perfect rhythm (angles rad, paper joint order), no physics involved.

    ``leg_phases_deg``: four phases (LH, LF, RH, RF), or a pattern name of
    ``TEXTBOOK_PHASES``. ``noise_deg``: standard deviation of white noise added to
    every joint angle (needs ``seed``). ``velocity``: torso (vx, vy), m/s.
    ``joint_torques`` / ``joint_velocities``: (n, 8) arrays (default zero torques
    and the angles' exact derivative).
    """
    if isinstance(leg_phases_deg, str):
        if leg_phases_deg not in TEXTBOOK_PHASES:
            raise GaitError(f"unknown pattern {leg_phases_deg!r}; patterns are {list(TEXTBOOK_PHASES)}")
        leg_phases_deg = TEXTBOOK_PHASES[leg_phases_deg]
    phases = np.radians(np.asarray(leg_phases_deg, dtype=float))
    if phases.shape != (len(LEGS),):
        raise GaitError(f"leg_phases_deg needs 4 phases (LH, LF, RH, RF), got {phases.shape}")
    if not 0 <= duty <= 1:
        raise GaitError(f"duty must be between 0 and 1, got {duty}")
    step_index = np.arange(settle_steps, steps + 1, sample_every)
    t = (step_index - settle_steps).astype(float)
    arg = frequency * t[:, None] + phases[None, :]  # (n, 4)
    hip, knee = np.radians(hip_amplitude_deg), np.radians(knee_amplitude_deg)
    angles = np.empty((len(t), 8))
    angles[:, 0::2] = hip * np.sin(arg)
    angles[:, 1::2] = knee * np.sin(arg)
    rates = np.empty_like(angles)
    rates[:, 0::2] = hip * frequency / dt * np.cos(arg)
    rates[:, 1::2] = knee * frequency / dt * np.cos(arg)
    if noise_deg:
        angles = angles + np.radians(noise_deg) * np.random.default_rng(seed).standard_normal(angles.shape)
    contacts = (arg / (2 * np.pi)) % 1.0 < duty
    time = t * dt
    position = np.zeros((len(t), 3))
    position[:, 0], position[:, 1], position[:, 2] = velocity[0] * time, velocity[1] * time, 0.2
    orientation = np.tile([0.0, 0.0, 0.0, 1.0], (len(t), 1))
    torques = np.zeros_like(angles) if joint_torques is None else _shaped(joint_torques, angles.shape, "joint_torques")
    rates = rates if joint_velocities is None else _shaped(joint_velocities, angles.shape, "joint_velocities")
    gait = Gait.from_parts(frequency, 1.0, [hip_amplitude_deg, knee_amplitude_deg] * 4, [0.0] * 8,
                           np.repeat(np.degrees(phases), 2), name=name)
    return Rollout(world="synthetic", gait=gait, steps=int(steps), settle_steps=int(settle_steps), dt=dt,
                   sample_every=int(sample_every), step_index=step_index, base_position=position,
                   base_orientation=orientation, joint_angles=angles, joint_velocities=rates,
                   joint_torques=torques, foot_contacts=contacts, final_position=position[-1].copy(),
                   final_orientation=orientation[-1].copy(), fell=False, nonfinite=False,
                   extras={"morphology": PAPER_BODY.to_dict()})


def _shaped(values, shape, name):
    try:
        return np.array(np.broadcast_to(np.asarray(values, dtype=float), shape))
    except ValueError:
        raise GaitError(f"{name} must broadcast to (samples, 8 joints) = {shape}, "
                        f"got shape {np.shape(values)}") from None
