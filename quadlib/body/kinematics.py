"""Forward kinematics: where the body's joints, masses and feet are for given joint angles.

The chain of each leg mirrors ``Morphology.to_urdf`` link by link (docs/reference-model.md, "The three quirks"):

- ``"paper"``: the hip joint's origin is the torso's centre; the proximal capsule
  hangs at the leg's corner by its collision offset; the knee joint's origin is
  that same offset (the proximal capsule's centre); links carry their mass at
  their link frame: the proximal masses at the torso centre, the distal masses
  at the knees.
- ``"conventional"``: hip at the top of the leg, knee at the bottom of the
  proximal segment, masses at the capsules' centres.

All joints turn about the torso's y axis (every leg swings in the sagittal
plane). Angles are pybullet's: radians, positive about +y, which swings a
hanging foot backwards (towards -x). Points are in the torso frame (x forward,
y left, z up), metres. ``tests/test_anatomy.py`` checks these points against
pybullet's own link frames and centres of mass; ``quadlib.viz.anatomy`` draws them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from quadlib.gait import LEGS, GaitError
from quadlib.body.morphology import Morphology

PROX_COLUMNS = (0, 2, 4, 6)  # hip joints of LH, LF, RH, RF in the paper's joint order
DIST_COLUMNS = (1, 3, 5, 7)  # knee joints


@dataclass(frozen=True)
class LegChain:
    """One leg's links as the URDF builds them (all vectors torso- or link-frame, m)."""

    hip: np.ndarray  # hip joint origin, torso frame
    prox_collision: np.ndarray  # proximal capsule centre, proximal link frame
    knee: np.ndarray  # knee joint origin, proximal link frame
    dist_collision: np.ndarray  # distal capsule centre, distal link frame
    prox_com: np.ndarray  # proximal centre of mass, proximal link frame
    dist_com: np.ndarray  # distal centre of mass, distal link frame


def leg_chain(morphology: Morphology, leg: str) -> LegChain:
    """The link offsets of one leg, as ``Morphology.to_urdf`` writes them."""
    if leg not in LEGS:
        raise GaitError(f"unknown leg {leg!r}; legs are {list(LEGS)}")
    m = morphology
    x, y = m.leg_xy(leg)
    if m.hip_mode == "paper":
        corner = np.array([x, y, m.prox_center_z])
        return LegChain(hip=np.zeros(3), prox_collision=corner, knee=corner,
                        dist_collision=np.array([0.0, 0.0, m.dist_center_offset]),
                        prox_com=np.zeros(3), dist_com=np.zeros(3))
    top = m.prox_center_z + m.prox_height / 2
    prox_col = np.array([0.0, 0.0, -m.prox_height / 2])
    dist_col = np.array([0.0, 0.0, -m.gap - m.dist_height / 2])
    return LegChain(hip=np.array([x, y, top]), prox_collision=prox_col, knee=np.array([0.0, 0.0, -m.prox_height]),
                    dist_collision=dist_col, prox_com=prox_col, dist_com=dist_col)


def rotate_y(v, angle):
    """Rotate vectors ``v`` (..., 3) about +y by ``angle`` rad (broadcast over leading axes)."""
    v = np.asarray(v, dtype=float)
    angle = np.asarray(angle, dtype=float)
    c, s = np.cos(angle), np.sin(angle)
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    return np.stack(np.broadcast_arrays(x * c + z * s, y, -x * s + z * c), axis=-1)


@dataclass(frozen=True)
class LegPose:
    """One leg posed at given joint angles; every point in the torso frame, m."""

    leg: str
    hip: np.ndarray  # a point of the hip axis (the axis runs along y)
    knee: np.ndarray  # a point of the knee axis
    prox_ends: np.ndarray  # (2, 3) ends of the proximal capsule's cylinder part (top, bottom)
    dist_ends: np.ndarray  # (2, 3) same for the distal capsule
    prox_mass: np.ndarray  # where the proximal segment's mass sits
    dist_mass: np.ndarray
    foot: np.ndarray  # the distal capsule's far tip: the lowest point of a leg hanging straight


def leg_pose(morphology: Morphology, leg: str, hip_angle: float = 0.0, knee_angle: float = 0.0) -> LegPose:
    """Forward kinematics of one leg; angles in rad (pybullet's sign), 0 = hanging straight down."""
    chain = leg_chain(morphology, leg)
    m = morphology

    def in_prox(v):
        return chain.hip + rotate_y(v, hip_angle)

    knee = in_prox(chain.knee)

    def in_dist(v):
        return knee + rotate_y(v, hip_angle + knee_angle)

    half_p = np.array([0.0, 0.0, m.prox_length / 2])
    half_d = np.array([0.0, 0.0, m.dist_length / 2])
    tip = chain.dist_collision - [0.0, 0.0, m.dist_length / 2 + m.dist_radius]
    return LegPose(
        leg=leg, hip=chain.hip.copy(), knee=knee,
        prox_ends=np.stack([in_prox(chain.prox_collision + half_p), in_prox(chain.prox_collision - half_p)]),
        dist_ends=np.stack([in_dist(chain.dist_collision + half_d), in_dist(chain.dist_collision - half_d)]),
        prox_mass=in_prox(chain.prox_com), dist_mass=in_dist(chain.dist_com), foot=in_dist(tip))


def foot_positions(morphology: Morphology, joint_angles) -> np.ndarray:
    """Foot tips in the torso frame for many samples: (n, 8) joint angles (rad, paper order) -> (n, 4, 3).

    Legs in the order LH, LF, RH, RF. Vectorised ``leg_pose(...).foot``.
    """
    q = np.asarray(joint_angles, dtype=float)
    if q.ndim != 2 or q.shape[1] != 8:
        raise GaitError(f"joint_angles must have shape (n, 8) (paper joint order), got {q.shape}")
    m = morphology
    feet = []
    for i, leg in enumerate(LEGS):
        chain = leg_chain(m, leg)
        hip, knee = q[:, PROX_COLUMNS[i]], q[:, DIST_COLUMNS[i]]
        knee_point = chain.hip + rotate_y(chain.knee, hip)
        tip = chain.dist_collision - [0.0, 0.0, m.dist_length / 2 + m.dist_radius]
        feet.append(knee_point + rotate_y(tip, hip + knee))
    return np.stack(feet, axis=1)
