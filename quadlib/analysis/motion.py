"""Where a rollout went, how fast, which way it faced, and what it cost.

Measured over the whole controlled run: from the settled state (the first
sample, when the gait takes over) to the last sample.

Cost of transport (dimensionless)
    CoT = W / (m g d), with m the body's total mass (kg, 1.9 for the paper's body),
    g = 10 m/s^2 (the paper's gravity), d the net horizontal displacement (m), and W
    the joints' mechanical work (J)::

        W = sum over samples k >= 1 of  sum over joints j of |tau_j(k) * omega_j(k)| * (t_k - t_(k-1))

    from ``Rollout.joint_torques`` (N*m, the motor torque pybullet applied in the
    step) and ``Rollout.joint_velocities`` (rad/s at the end of it). The
    approximations: power is sampled, not integrated, so between samples it is
    taken as constant (exact only with ``sample_every=1``; coarse sampling of a fast
    gait misses its power peaks); negative work (a motor braking) counts as positive
    and nothing is recovered; motor heat losses (~ tau^2) and the work of friction
    are not counted. A gait that goes nowhere has an infinite cost of transport.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from quadlib.analysis.sampling import warn_sampling
from quadlib.analysis.signals import rollout_morphology

GRAVITY = 10.0  # m/s^2, the paper's |g|


@dataclass(frozen=True)
class Locomotion:
    duration_s: float  # controlled time
    dx: float  # net displacement along x (m); negative: towards -x, backwards
    dy: float  # net displacement along y (m): the lateral drift
    distance: float  # net horizontal displacement (m)
    path_length: float  # length of the horizontal torso path (m)
    speed: float  # distance / duration (m/s)
    velocity_x: float  # dx / duration (m/s)
    travel_direction_deg: float  # direction of the net displacement: 0 = +x (forward), +/-180 = backwards
    travel_vs_heading_deg: float  # that direction relative to where the torso faced at the start
    yaw_change_deg: float  # how far the torso turned (unwrapped), deg, positive = to the left
    mechanical_work: float  # J
    cost_of_transport: float  # dimensionless

    @property
    def backwards(self) -> bool:
        """True when the body travelled away from where it faced (more than 90 deg off)."""
        return abs(self.travel_vs_heading_deg) > 90

    def to_dict(self) -> dict:
        return asdict(self)


def torso_angles_deg(rollout) -> np.ndarray:
    """(n, 3) roll, pitch, yaw of the torso at each sample, deg (z-y-x Euler angles of its quaternion)."""
    x, y, z, w = np.asarray(rollout.base_orientation, dtype=float).T
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return np.degrees(np.stack([roll, pitch, yaw], axis=1))


def mechanical_work(rollout) -> float:
    """Joint mechanical work (J) over the controlled run: the rectangle rule on |tau * omega|."""
    control = rollout.control
    power = np.abs(rollout.joint_torques[control] * rollout.joint_velocities[control]).sum(axis=1)
    dt = np.diff(rollout.time[control])
    return float((power[1:] * dt).sum())


def cost_of_transport(rollout, gravity: float = GRAVITY) -> float:
    """Mechanical work / (weight x net horizontal displacement); inf for a gait that goes nowhere."""
    return _locomotion(rollout, gravity).cost_of_transport


def locomotion(rollout, gravity: float = GRAVITY) -> Locomotion:
    """Speed, drift, heading and cost of transport of a rollout (warns if sampled too coarsely for the work)."""
    if rollout.gait.frequency > 0:
        warn_sampling(rollout, rollout.gait.frequency, what="the mechanical work integral")
    return _locomotion(rollout, gravity)


def _locomotion(rollout, gravity: float) -> Locomotion:
    control = rollout.control
    xy = rollout.base_position[control, :2]
    times = rollout.time[control]
    duration = float(times[-1] - times[0])
    dx, dy = (xy[-1] - xy[0]).tolist()
    distance = math.hypot(dx, dy)
    path = float(np.hypot(*np.diff(xy, axis=0).T).sum())
    heading = np.unwrap(rollout.heading[control])
    direction = math.degrees(math.atan2(dy, dx)) if distance > 0 else math.nan
    relative = (direction - math.degrees(heading[0]) + 180.0) % 360.0 - 180.0 if distance > 0 else math.nan
    work = mechanical_work(rollout)
    weight = rollout_morphology(rollout).total_mass * gravity
    cot = work / (weight * distance) if distance > 0 else math.inf
    return Locomotion(duration_s=duration, dx=dx, dy=dy, distance=distance, path_length=path,
                      speed=distance / duration if duration > 0 else math.nan,
                      velocity_x=dx / duration if duration > 0 else math.nan,
                      travel_direction_deg=direction, travel_vs_heading_deg=relative,
                      yaw_change_deg=float(math.degrees(heading[-1] - heading[0])),
                      mechanical_work=work, cost_of_transport=cot)
