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

from quadlib.gait import GENE_NAMES, N_GENES, N_JOINTS, Gait, GaitError, as_gait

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
    name: str

    def __str__(self) -> str:
        return f"gene {self.index} ({self.name}) = {self.value:.6g} is outside [{self.low:.6g}, {self.high:.6g}]"


class GeneBounds:
    """Closed intervals [low, high] per gene; a gene with low == high is fixed.

    The paper draws from half-open ranges [low, high); ``sample`` does the same,
    ``check`` and ``clip`` use the closed interval.
    """

    def __init__(self, low, high, names=None):
        """``names`` (one per gene) lets a genome carry more than the gait's 26 genes,
        e.g. body genes for co-evolution; by default the genes are the gait's."""
        self.names = tuple(GENE_NAMES if names is None else names)
        n = len(self.names)
        low = np.asarray(low, dtype=float).reshape(-1)
        high = np.asarray(high, dtype=float).reshape(-1)
        for label, arr in (("low", low), ("high", high)):
            if arr.size != n:
                raise GaitError(f"bounds.{label} needs {n} values, got {arr.size}")
            bad = np.flatnonzero(~np.isfinite(arr))
            if bad.size:
                raise GaitError(f"bounds.{label} of {self.describe(int(bad[0]))} is not finite")
        inverted = np.flatnonzero(low > high)
        if inverted.size:
            i = int(inverted[0])
            raise GaitError(f"bounds of {self.describe(i)}: low {low[i]} is above high {high[i]}")
        low.setflags(write=False)
        high.setflags(write=False)
        self.low, self.high = low, high

    def __len__(self) -> int:
        return len(self.names)

    def describe(self, index: int) -> str:
        """``'gene 4 (LH-prox.phase)'``."""
        return f"gene {index} ({self.names[index]})"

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

    def _genes(self, genome) -> np.ndarray:
        if len(self) == N_GENES:
            return as_gait(genome).genes
        genes = np.asarray(genome, dtype=float).reshape(-1)
        if genes.size != len(self):
            raise GaitError(f"a genome for these bounds has {len(self)} genes, got {genes.size}")
        return genes

    def violations(self, genome) -> list[Violation]:
        genes = self._genes(genome)
        out = np.flatnonzero((genes < self.low) | (genes > self.high))
        return [Violation(int(i), float(genes[i]), float(self.low[i]), float(self.high[i]), self.names[i])
                for i in out]

    def contains(self, gait) -> bool:
        return not self.violations(gait)

    def check(self, gait):
        """Return the gait if it is within bounds, else raise naming every gene outside."""
        gait = as_gait(gait) if len(self) == N_GENES else self._genes(gait)
        bad = self.violations(gait)
        if bad:
            listed = "; ".join(map(str, bad[:5])) + (f"; and {len(bad) - 5} more" if len(bad) > 5 else "")
            raise GaitError(f"{len(bad)} gene(s) out of bounds: {listed}")
        return gait

    def clip(self, gait) -> Gait:
        """A copy inside the bounds (a Gait for the gait's 26 genes, else an array)."""
        if len(self) != N_GENES:
            return np.clip(self._genes(gait), self.low, self.high)
        gait = as_gait(gait)
        return Gait(np.clip(gait.genes, self.low, self.high), name=gait.name)

    def sample(self, rng: np.random.Generator, n: int | None = None) -> np.ndarray:
        """Uniform genes in [low, high) (fixed genes take their value): shape (genes,) or (n, genes)."""
        shape = (len(self),) if n is None else (int(n), len(self))
        return self.low + rng.random(shape) * self.width

    def to_dict(self) -> dict:
        data = {"low": self.low.tolist(), "high": self.high.tolist()}
        if self.names != GENE_NAMES:
            data["names"] = list(self.names)
        return data

    @classmethod
    def from_dict(cls, data) -> "GeneBounds":
        return cls(data["low"], data["high"], names=data.get("names"))

    def __eq__(self, other) -> bool:
        return (isinstance(other, GeneBounds) and self.names == other.names
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    def __repr__(self) -> str:
        return f"GeneBounds(frequency={self.low[0]:.4g}..{self.high[0]:.4g}, force<={self.high[1]:.4g}, ...)"
