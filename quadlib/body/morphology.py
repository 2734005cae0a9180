"""The quadruped's body: dimensions, masses, where the joints sit, and its URDF.

Two hip modes:

- ``"paper"``: the original simulator's body, quirks and all (docs/reference-model.md, "The three quirks"):
  every hip joint sits at the torso's centre, the proximal capsule is placed by
  its collision origin (so a hip swings its leg on an arc about the torso's
  centre line), the knee sits at the centre of the proximal capsule, and every
  link's mass sits at its link frame (the proximal masses at the torso centre,
  the distal masses at the knee points). The paper's gaits were evolved on it.
- ``"conventional"``: what a textbook body would be: hips at the top of each
  leg, knees at the bottom of the proximal segment, masses at segment centres.

Axes: x forward, y to the left, z up. All lengths in metres, masses in kg.
In Bullet a capsule's ``length`` is its cylinder part: a segment's overall
height is ``length + 2 * radius``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace

import numpy as np

from quadlib.gait import LEGS, GaitError

HIP_MODES = ("paper", "conventional")

# Link (and joint) order in the original URDF file: joint j is link j.
URDF_LEG_ORDER = ("RF", "LF", "RH", "LH")  # FR, FL, HR, HL in the original's names
URDF_LINKS = tuple(f"{leg}-{seg}" for leg in URDF_LEG_ORDER for seg in ("prox", "dist"))

_LEG_SIGNS = {"LH": (-1, +1), "LF": (+1, +1), "RH": (-1, -1), "RF": (+1, -1)}  # (x, y) signs


@dataclass(frozen=True)
class Morphology:
    """The body's numbers. Defaults are the paper's (its 'Design of Quadruped')."""

    torso_length: float = 0.3  # x, m
    torso_width: float = 0.2  # y, m
    torso_height: float = 0.1  # z, m
    torso_mass: float = 0.3  # kg
    prox_length: float = 0.05  # capsule cylinder length, m
    prox_radius: float = 0.02  # m
    prox_mass: float = 0.2  # kg
    dist_length: float = 0.02  # m
    dist_radius: float = 0.02  # m
    dist_mass: float = 0.2  # kg
    hip_mode: str = "paper"
    lateral_friction: float = 1.0  # the URDF's <contact> block
    inertia_scaling: float = 3.0  # the URDF's <contact> block
    gap: float = 0.01  # clearance between torso and leg, and between segments (the paper's 0.01)

    def __post_init__(self):
        if self.hip_mode not in HIP_MODES:
            raise GaitError(f"hip_mode must be one of {HIP_MODES}, got {self.hip_mode!r}")
        for f in fields(self):
            if f.name == "hip_mode":
                continue
            value = getattr(self, f.name)
            if not np.isfinite(value) or value < 0 or (value == 0 and f.name not in ("gap",)):
                raise GaitError(f"morphology field {f.name} must be a positive number, got {value!r}")

    # -- derived geometry ------------------------------------------------------------
    @property
    def total_mass(self) -> float:
        return self.torso_mass + 4 * (self.prox_mass + self.dist_mass)

    @property
    def prox_height(self) -> float:
        """Overall height of the proximal capsule, m."""
        return self.prox_length + 2 * self.prox_radius

    @property
    def dist_height(self) -> float:
        return self.dist_length + 2 * self.dist_radius

    def leg_xy(self, leg: str) -> tuple[float, float]:
        """(x, y) of a leg's centre line in the torso frame: inset by one radius from the corner."""
        sx, sy = _LEG_SIGNS[leg]
        return (sx * (self.torso_length / 2 - self.prox_radius),
                sy * (self.torso_width / 2 - self.prox_radius))

    @property
    def prox_center_z(self) -> float:
        """z of the proximal capsule's centre below the torso centre (-0.105 for the paper)."""
        return -self.torso_height / 2 - self.prox_length / 2 - self.prox_radius - self.gap

    @property
    def dist_center_offset(self) -> float:
        """z of the distal capsule's centre in the distal link frame in paper mode (-0.08)."""
        return -self.prox_length - self.prox_radius - self.gap

    def hip_point(self, leg: str) -> np.ndarray:
        """Where the hip axis passes, torso frame."""
        if self.hip_mode == "paper":
            return np.zeros(3)
        x, y = self.leg_xy(leg)
        return np.array([x, y, self.prox_center_z + self.prox_height / 2])

    def knee_point(self, leg: str) -> np.ndarray:
        """Where the knee axis passes, torso frame, standing pose."""
        x, y = self.leg_xy(leg)
        if self.hip_mode == "paper":
            # the knee joint's origin is the proximal collision offset, taken from the hip (torso centre)
            return np.array([x, y, self.prox_center_z])
        return np.array([x, y, self.prox_center_z - self.prox_height / 2])

    def segment_centers(self, leg: str) -> tuple[np.ndarray, np.ndarray]:
        """Centres of the proximal and distal capsules, torso frame, standing pose."""
        x, y = self.leg_xy(leg)
        prox = np.array([x, y, self.prox_center_z])
        if self.hip_mode == "paper":
            dist = self.knee_point(leg) + [0, 0, self.dist_center_offset]
        else:
            dist = self.knee_point(leg) - [0, 0, self.gap + self.dist_height / 2]
        return prox, dist

    def mass_points(self, leg: str) -> tuple[np.ndarray, np.ndarray]:
        """Where the proximal and distal masses sit, torso frame, standing pose."""
        if self.hip_mode == "paper":
            return self.hip_point(leg), self.knee_point(leg)
        return self.segment_centers(leg)

    @property
    def foot_depth(self) -> float:
        """How far the lowest point of a standing leg is below the torso centre, m."""
        _, dist = self.segment_centers("LH")
        return -(dist[2] - self.dist_height / 2)

    # -- variants ------------------------------------------------------------------------
    def replace(self, **changes) -> "Morphology":
        return replace(self, **changes)

    def scaled(self, **factors) -> "Morphology":
        """A copy with fields multiplied, e.g. ``scaled(prox_mass=1.05)``."""
        return replace(self, **{k: getattr(self, k) * v for k, v in factors.items()})

    def to_dict(self) -> dict:
        return asdict(self)

    # -- URDF ----------------------------------------------------------------------------
    def to_urdf(self, name: str = "quadruped") -> str:
        """URDF text for this body; link order FR, FL, HR, HL (prox, dist each) as the original."""
        lines = ['<?xml version="1.0"?>', f'<robot name="{name}">']
        lines += self._link("torso", self.torso_mass, None, TORSO_COLOUR,
                            f'<box size="{_f(self.torso_length)} {_f(self.torso_width)} {_f(self.torso_height)}"/>',
                            (0.0, 0.0, 0.0))
        for leg in URDF_LEG_ORDER:
            x, y = self.leg_xy(leg)
            if self.hip_mode == "paper":
                hip_origin = (0.0, 0.0, 0.0)
                prox_col = (x, y, self.prox_center_z)
                prox_com = None  # mass at the link frame: the torso centre
                knee_origin = prox_col
                dist_col = (0.0, 0.0, self.dist_center_offset)
                dist_com = None  # mass at the knee
            else:
                top = self.prox_center_z + self.prox_height / 2
                hip_origin = (x, y, top)
                prox_col = (0.0, 0.0, -self.prox_height / 2)
                prox_com = prox_col
                knee_origin = (0.0, 0.0, -self.prox_height)
                dist_col = (0.0, 0.0, -self.gap - self.dist_height / 2)
                dist_com = dist_col
            prox, dist = f"{leg}-prox", f"{leg}-dist"
            lines += self._link(prox, self.prox_mass, prox_com, _leg_colour(leg, 0),
                                f'<capsule length="{_f(self.prox_length)}" radius="{_f(self.prox_radius)}"/>', prox_col)
            lines += self._joint(f"{leg}-hip", "torso", prox, hip_origin)
            lines += self._link(dist, self.dist_mass, dist_com, _leg_colour(leg, 1),
                                f'<capsule length="{_f(self.dist_length)}" radius="{_f(self.dist_radius)}"/>', dist_col)
            lines += self._joint(f"{leg}-knee", prox, dist, knee_origin)
        lines.append("</robot>")
        return "\n".join(lines) + "\n"

    def _link(self, name, mass, com, colour, geometry, collision_origin):
        inertial_origin = "" if com is None else f'\n      <origin xyz="{_xyz(com)}"/>'
        return [
            f'  <link name="{name}">',
            "    <contact>",
            f'      <lateral_friction value="{_f(self.lateral_friction)}"/>',
            f'      <inertia_scaling value="{_f(self.inertia_scaling)}"/>',
            "    </contact>",
            f"    <inertial>{inertial_origin}",
            f'      <mass value="{_f(mass)}"/>',
            '      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>',
            "    </inertial>",
            "    <visual>",
            f'      <origin xyz="{_xyz(collision_origin)}"/>',
            f"      <geometry>{geometry}</geometry>",
            f'      <material name="{name}-colour"><color rgba="{colour}"/></material>',
            "    </visual>",
            "    <collision>",
            f'      <origin xyz="{_xyz(collision_origin)}"/>',
            f"      <geometry>{geometry}</geometry>",
            "    </collision>",
            "  </link>",
        ]

    @staticmethod
    def _joint(name, parent, child, origin):
        return [
            f'  <joint name="{name}" type="continuous">',
            f'    <parent link="{parent}"/>',
            f'    <child link="{child}"/>',
            f'    <origin xyz="{_xyz(origin)}"/>',
            '    <axis xyz="0 1 0"/>',
            "  </joint>",
        ]


# Colours for pictures only (our choice): left legs blue, right legs red, distal segments darker.
TORSO_COLOUR = "0.85 0.65 0.3 1"


def _leg_colour(leg: str, segment: int) -> str:
    left = leg.startswith("L")
    shade = 0.55 if segment else 0.85
    rgb = (0.2 * shade, 0.45 * shade, shade) if left else (shade, 0.25 * shade, 0.2 * shade)
    return " ".join(f"{c:.3g}" for c in rgb) + " 1"


def _f(value: float) -> str:
    # str() of the computed float, as the original wrote its URDF: the proximal capsule's z is
    # "-0.10500000000000001", not "-0.105", and that last digit changes every trajectory.
    return str(float(value))


def _xyz(v) -> str:
    return " ".join(_f(c) for c in v)


PAPER_BODY = Morphology()
CONVENTIONAL_BODY = Morphology(hip_mode="conventional")

# For each URDF joint index, the paper-order joint it plays (docs/reference-model.md, "Joint order and mapping"):
# j0 <- RF-prox (6), j1 <- RF-dist (7), j2 <- LF-prox (2), j3 <- LF-dist (3),
# j4 <- RH-prox (4), j5 <- RH-dist (5), j6 <- LH-prox (0), j7 <- LH-dist (1).
def _paper_index_of_urdf_joints() -> tuple[int, ...]:
    from quadlib.gait import JOINT_NAMES
    return tuple(JOINT_NAMES.index(name) for name in URDF_LINKS)


PAPER_INDEX_OF_URDF_JOINT = _paper_index_of_urdf_joints()
assert PAPER_INDEX_OF_URDF_JOINT == (6, 7, 2, 3, 4, 5, 0, 1)
assert set(URDF_LEG_ORDER) == set(LEGS)
