"""Bounds on the 26 genes: the paper's GA ranges, checked, clipped and sampled.

The paper's driver draws force from U[0, 5) N*m, max angle and offset from
U[0, 25) deg (offsets are never negative) and phase from U[0, 360) deg, and it
keeps the frequency fixed (0.12 rad/step in the driver; the paper set it per
gait). Speed Boat lies outside these bounds (offsets up to 125 deg): it came from
a run with wider bounds, so loading a gait never checks bounds; ask for it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .gait import GENE_NAMES, N_GENES, N_JOINTS, Gait, GaitError, as_gait, describe_gene

PAPER_FORCE_MAX = 5.0  # N*m
PAPER_ANGLE_MAX = 25.0  # deg, for both max_angle and offset
PAPER_PHASE_MAX = 360.0  # deg
PAPER_FREQUENCY = 0.12  # rad/step, the driver's fixed value


@dataclass(frozen=True)
class Violation:
    """One gene outside its bound."""

    index: int
    value: float
    low: float
    high: float

    @property
    def name(self) -> str:
        return GENE_NAMES[self.index]

    def __str__(self) -> str:
        return f"{describe_gene(self.index)} = {self.value:.6g} is outside [{self.low:.6g}, {self.high:.6g}]"


class GeneBounds:
    """Closed intervals [low, high] per gene; a gene with low == high is fixed.

    The paper draws from half-open ranges [low, high); ``sample`` does the same,
    ``check`` and ``clip`` use the closed interval.
    """

    def __init__(self, low, high):
        low = np.asarray(low, dtype=float).reshape(-1)
        high = np.asarray(high, dtype=float).reshape(-1)
        for label, arr in (("low", low), ("high", high)):
            if arr.size != N_GENES:
                raise GaitError(f"bounds.{label} needs {N_GENES} values, got {arr.size}")
            bad = np.flatnonzero(~np.isfinite(arr))
            if bad.size:
                raise GaitError(f"bounds.{label} of {describe_gene(int(bad[0]))} is not finite")
        inverted = np.flatnonzero(low > high)
        if inverted.size:
            i = int(inverted[0])
            raise GaitError(f"bounds of {describe_gene(i)}: low {low[i]} is above high {high[i]}")
        low.setflags(write=False)
        high.setflags(write=False)
        self.low, self.high = low, high

    @classmethod
    def paper(cls, frequency: float = PAPER_FREQUENCY, force_max: float = PAPER_FORCE_MAX,
              angle_max: float = PAPER_ANGLE_MAX, phase_max: float = PAPER_PHASE_MAX) -> "GeneBounds":
        """The paper's GA bounds with the frequency fixed at ``frequency``."""
        low = np.zeros(N_GENES)
        high = np.empty(N_GENES)
        low[0] = high[0] = frequency
        high[1] = force_max
        triplet_high = np.tile([angle_max, angle_max, phase_max], N_JOINTS)
        high[2:] = triplet_high
        return cls(low, high)

    @property
    def width(self) -> np.ndarray:
        return self.high - self.low

    @property
    def fixed(self) -> np.ndarray:
        """Boolean mask of the genes that cannot vary (zero-width bounds)."""
        return self.width == 0

    def violations(self, gait) -> list[Violation]:
        genes = as_gait(gait).genes
        out = np.flatnonzero((genes < self.low) | (genes > self.high))
        return [Violation(int(i), float(genes[i]), float(self.low[i]), float(self.high[i])) for i in out]

    def contains(self, gait) -> bool:
        return not self.violations(gait)

    def check(self, gait) -> Gait:
        """Return the gait if it is within bounds, else raise naming every gene outside."""
        gait = as_gait(gait)
        bad = self.violations(gait)
        if bad:
            listed = "; ".join(map(str, bad[:5])) + (f"; and {len(bad) - 5} more" if len(bad) > 5 else "")
            raise GaitError(f"{len(bad)} gene(s) out of bounds: {listed}")
        return gait

    def clip(self, gait) -> Gait:
        gait = as_gait(gait)
        return Gait(np.clip(gait.genes, self.low, self.high), name=gait.name)

    def sample(self, rng: np.random.Generator, n: int | None = None) -> np.ndarray:
        """Uniform genes in [low, high) (fixed genes take their value): shape (26,) or (n, 26)."""
        shape = (N_GENES,) if n is None else (int(n), N_GENES)
        return self.low + rng.random(shape) * self.width

    def to_dict(self) -> dict:
        return {"low": self.low.tolist(), "high": self.high.tolist()}

    @classmethod
    def from_dict(cls, data) -> "GeneBounds":
        return cls(data["low"], data["high"])

    def __eq__(self, other) -> bool:
        return (isinstance(other, GeneBounds) and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high))

    def __repr__(self) -> str:
        return f"GeneBounds(frequency={self.low[0]:.4g}..{self.high[0]:.4g}, force<={self.high[1]:.4g}, ...)"
