"""What one run of a gait records: the same shape in the 2D and the 3D world.

Arrays are sampled every ``sample_every`` simulation steps, from the settled
state (step ``settle_steps``, when the gait takes over) to the last step, which
is always sampled; ``step_index`` says which step each sample is. Joint arrays
use the paper's joint order (LH-prox, LH-dist, LF-prox, ...), foot arrays the
paper's leg order (LH, LF, RH, RF).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from quadlib.fitness import all_fitnesses
from quadlib.gait import Gait


@dataclass
class Rollout:
    world: str  # "3d" or "2d"
    gait: Gait
    steps: int  # simulation steps in all, settle included
    settle_steps: int  # steps before control starts
    dt: float  # s per step
    sample_every: int
    step_index: np.ndarray  # (n,) simulation step of each sample
    base_position: np.ndarray  # (n, 3) m, world frame (2D: x forward, y = 0, z up)
    base_orientation: np.ndarray  # (n, 4) quaternion x, y, z, w
    joint_angles: np.ndarray  # (n, 8) rad, paper joint order
    joint_velocities: np.ndarray  # (n, 8) rad/s
    joint_torques: np.ndarray  # (n, 8) N*m applied by the motors
    foot_contacts: np.ndarray  # (n, 4) bool, feet (distal segments) touching the ground, LH LF RH RF
    final_position: np.ndarray  # (3,) m, after the last step
    final_orientation: np.ndarray  # (4,)
    fell: bool  # torso upside down at the end
    nonfinite: bool  # the simulation state became NaN or inf
    frames: list = field(default_factory=list)  # rendered RGB frames (H, W, 3) uint8, if asked for
    extras: dict = field(default_factory=dict)  # world-specific records

    @property
    def fitness(self) -> dict[str, float]:
        """The three fitness measures of the final position (NaN if the state is not finite)."""
        if self.nonfinite:
            return all_fitnesses((np.nan, np.nan))
        return all_fitnesses(self.final_position)

    @property
    def time(self) -> np.ndarray:
        """Seconds of simulated time of each sample."""
        return self.step_index * self.dt

    @property
    def control(self) -> np.ndarray:
        """Mask of the samples taken once the gait drives the joints (all, when sampling starts settled)."""
        return self.step_index >= self.settle_steps

    @property
    def up_z(self) -> np.ndarray:
        """z component of the torso's up axis per sample (1 upright, < 0 upside down)."""
        x, y, z, w = self.base_orientation.T
        return 1 - 2 * (x * x + y * y)

    @property
    def heading(self) -> np.ndarray:
        """Yaw of the torso's forward axis per sample, rad."""
        x, y, z, w = self.base_orientation.T
        return np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))

    def summary(self) -> dict:
        """The JSON contract of the CLI: final position, the three fitnesses, fell."""
        return {
            "final_position": [float(v) for v in self.final_position],
            "fitness": self.fitness,
            "fell": bool(self.fell),
        }

    def __repr__(self) -> str:
        x, y, z = self.final_position
        name = self.gait.name or "gait"
        return (f"Rollout({self.world}, {name}, {self.steps} steps, final=({x:.3f}, {y:.3f}, {z:.3f}) m, "
                f"fell={self.fell})")


def format_table(rollouts: dict) -> str:
    """The reproduce table: gait, frequency, final x and y, the three fitnesses, fell."""
    header = (f"{'gait':<12} {'freq':>7} {'x (m)':>9} {'y (m)':>9} {'|x|-|y|':>9} {'x-|y|':>9} "
              f"{'euclid':>9}  fell")
    lines = [header, "-" * len(header)]
    for name, r in rollouts.items():
        f = r.fitness
        x, y = r.final_position[0], r.final_position[1]
        lines.append(f"{name:<12} {r.gait.frequency:>7.4g} {x:>9.3f} {y:>9.3f} {f['abs_x_minus_abs_y']:>9.3f} "
                     f"{f['x_minus_abs_y']:>9.3f} {f['euclidean']:>9.3f}  {'yes' if r.fell else 'no'}")
    return "\n".join(lines)
