"""Search spaces: short genome encodings that map a point of the unit cube to the paper's 26 genes.

A search space is what an optimiser searches: ``dim`` numbers, each in [0, 1]. Its
``to_genes(u)`` turns them into an ordinary 26-gene gait (``quadlib.gait``'s layout)
inside the paper's bounds (``GeneBounds.paper``: force in [0, 5] N*m, max angle and
offset in [0, 25] deg, phase in [0, 360] deg), with the frequency fixed at the value
the experiment fixes (``frequency``, rad/step; the paper's driver: 0.12). So a gait found
in any space replays with ``quadlib simulate`` and is scored exactly as any other.

::

    from quadlib.evolution.spaces import SPACES, get_space
    space = get_space("mirror")
    genes = space.random_genes(np.random.default_rng(7), 300)      # (300, 26)
    genes = space.to_genes(np.full(space.dim, 0.5), frequency=0.12)  # (26,)

The spaces (``SPACES``; issue 18 measured their random genomes and evolution in them):

- ``full`` (25 numbers): the paper's free genes, each scaled to [0, 1]; today's GA and
  CMA-ES search exactly this.
- ``mirror`` (14 numbers): the left legs' 12 joint numbers and one shared phase shift; each
  right leg copies its left twin's max angle and offset, its phases are the left's plus the shift.
- ``template`` (10 numbers): one proximal and one distal (max angle, offset) shared by all
  legs, one phase per leg, and one lag of the distal joint behind its proximal one.

The exact map of each is in its class's docstring. Phases that are sums wrap around 360
deg (``(a + b) mod 360``, in [0, 360)).
"""

from __future__ import annotations

import numpy as np

from quadlib.bounds import PAPER_ANGLE_MAX, PAPER_FORCE_MAX, PAPER_FREQUENCY, PAPER_PHASE_MAX, GeneBounds
from quadlib.errors import ConfigError
from quadlib.evolution.history import best_in_history
from quadlib.gait import GENE_NAMES, N_GENES, gene_index

FREE = tuple(GENE_NAMES[1:])  # the paper's 25 free genes: force and the 8 joints' triplets
LEFT_JOINTS = ("LH-prox", "LH-dist", "LF-prox", "LF-dist")
RIGHT_TWIN = {"LH": "RH", "LF": "RF"}  # each left leg's right twin (hind with hind, front with front)
LEGS_IN_ORDER = ("LH", "LF", "RH", "RF")
SCALE = {"force": PAPER_FORCE_MAX, "max_angle": PAPER_ANGLE_MAX, "offset": PAPER_ANGLE_MAX,
         "phase": PAPER_PHASE_MAX, "shift": PAPER_PHASE_MAX, "lag": PAPER_PHASE_MAX}  # u = 1 means this


def _unit(u, dim: int, space: str) -> np.ndarray:
    """``u`` as a float array of shape (n, dim), checked to lie in the unit cube."""
    u = np.asarray(u, dtype=float)
    if u.ndim not in (1, 2) or u.shape[-1] != dim:
        raise ConfigError(f"space {space!r} maps vectors of {dim} numbers (or an (n, {dim}) array), "
                          f"got shape {u.shape}")
    flat = u.reshape(-1)
    bad = np.flatnonzero(~((flat >= 0.0) & (flat <= 1.0)))  # NaN is outside too
    if bad.size:
        i = int(bad[0])
        raise ConfigError(f"space {space!r} maps points of the unit cube: number {i % dim} of point {i // dim} "
                          f"is {flat[i]!r}, not in [0, 1]")
    return np.atleast_2d(u)


def _frequency(frequency) -> float:
    frequency = float(frequency)
    if not np.isfinite(frequency):
        raise ConfigError(f"the frequency must be a finite number of rad/step, got {frequency!r}")
    return frequency


class Space:
    """A genome encoding: ``dim`` numbers in [0, 1] (named ``names``) -> the 26 genes.

    Subclasses define ``_fill(u, genes)``: write the 25 free genes of ``genes`` (n, 26)
    from ``u`` (n, dim); gene 0, the frequency, is set by ``to_genes``.
    """

    name: str = ""
    names: tuple = ()

    @property
    def dim(self) -> int:
        """How many numbers a point of this space has."""
        return len(self.names)

    def bounds(self) -> GeneBounds:
        """The unit cube of this space, as the bounds an optimiser searches: [0, 1] per number."""
        return GeneBounds(np.zeros(self.dim), np.ones(self.dim), names=self.names)

    def to_genes(self, u, frequency: float = PAPER_FREQUENCY) -> np.ndarray:
        """The 26 genes of ``u`` (dim,) -> (26,), or of each row of ``u`` (n, dim) -> (n, 26).

        frequency: rad/step, the experiment's fixed value. Every number of ``u`` must lie in
        [0, 1] (a ``ConfigError`` names the first that does not); the genes then lie in
        ``GeneBounds.paper(frequency)``.
        """
        points = _unit(u, self.dim, self.name)
        genes = np.empty((len(points), N_GENES))
        genes[:, 0] = _frequency(frequency)
        self._fill(points, genes)
        return genes[0] if np.ndim(u) == 1 else genes

    def random_genes(self, rng: np.random.Generator, n: int, frequency: float = PAPER_FREQUENCY) -> np.ndarray:
        """``n`` random gaits, uniform in this space: ``to_genes(rng.random((n, dim)))``, shape (n, 26)."""
        return self.to_genes(rng.random((int(n), self.dim)), frequency)

    def _fill(self, u: np.ndarray, genes: np.ndarray) -> None:
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"<search space {self.name!r}: {self.dim} numbers>"


class FullSpace(Space):
    """``full``: the paper's 25 free genes, each scaled to its bound (25 numbers).

    ``u[k]`` is gene ``k + 1`` (``GENE_NAMES[k + 1]``: force, then LH-prox max angle, offset,
    phase, ... RF-dist phase) as a fraction of its range: ``gene = low + u[k] * width``
    (force 5 u, max angle and offset 25 u, phase 360 u). This is the map ``CMAES.to_genomes``
    applies to the free genes.

    ``random_genes`` draws as the paper's driver does (``GeneBounds.sample``): 26 uniform
    numbers per genome, the first one (the frequency's) used with width 0, so a seed gives
    the same genomes as today's GA and random search, bit for bit.
    """

    name = "full"
    names = FREE

    def _fill(self, u, genes):
        bounds = GeneBounds.paper(frequency=float(genes[0, 0]))
        genes[:, 1:] = bounds.low[1:] + u * bounds.width[1:]

    def random_genes(self, rng, n, frequency=PAPER_FREQUENCY):
        return GeneBounds.paper(frequency=_frequency(frequency)).sample(rng, int(n))


class MirrorSpace(Space):
    """``mirror``: left legs free, right legs their twins with one phase shift (14 numbers).

    ``u`` = [force, LH-prox (max angle, offset, phase), LH-dist (...), LF-prox (...),
    LF-dist (...), shift]. Genes: force = 5 u[0]; each left joint's max angle and offset
    = 25 u, phase = 360 u; shift = 360 u[13] deg. Each right joint (RH twin of LH, RF of LF,
    prox with prox, dist with dist) has its twin's max angle and offset, and phase
    (twin's phase + shift) mod 360.
    """

    name = "mirror"
    names = ("force",) + tuple(f"{j}.{f}" for j in LEFT_JOINTS for f in ("max_angle", "offset", "phase")) + ("shift",)

    def _fill(self, u, genes):
        genes[:, 1] = SCALE["force"] * u[:, 0]
        shift = SCALE["shift"] * u[:, 13]
        for k, joint in enumerate(LEFT_JOINTS):
            amplitude, offset, phase = (SCALE[f] * u[:, 1 + 3 * k + i] for i, f in
                                        enumerate(("max_angle", "offset", "phase")))
            right = RIGHT_TWIN[joint[:2]] + joint[2:]
            for name, values in ((joint, (amplitude, offset, phase)),
                                 (right, (amplitude, offset, np.mod(phase + shift, PAPER_PHASE_MAX)))):
                first = gene_index(f"{name}.max_angle")
                genes[:, first:first + 3] = np.stack(values, axis=1)


class TemplateSpace(Space):
    """``template``: one proximal and one distal joint for all legs, one phase per leg, one lag (10 numbers).

    ``u`` = [force, prox max angle, prox offset, dist max angle, dist offset, phase LH, phase
    LF, phase RH, phase RF, lag]. Genes: force = 5 u[0]; every leg's proximal joint has max
    angle 25 u[1], offset 25 u[2] and phase 360 u[5 + leg] (legs in the order LH, LF, RH, RF);
    its distal joint max angle 25 u[3], offset 25 u[4] and phase (its proximal phase +
    360 u[9]) mod 360.
    """

    name = "template"
    names = ("force", "prox.max_angle", "prox.offset", "dist.max_angle", "dist.offset",
             *(f"{leg}.phase" for leg in LEGS_IN_ORDER), "lag")

    def _fill(self, u, genes):
        genes[:, 1] = SCALE["force"] * u[:, 0]
        lag = SCALE["lag"] * u[:, 9]
        for k, leg in enumerate(LEGS_IN_ORDER):
            phase = SCALE["phase"] * u[:, 5 + k]
            for segment, first_u, joint_phase in (("prox", 1, phase), ("dist", 3, np.mod(phase + lag, PAPER_PHASE_MAX))):
                first = gene_index(f"{leg}-{segment}.max_angle")
                genes[:, first] = SCALE["max_angle"] * u[:, first_u]
                genes[:, first + 1] = SCALE["offset"] * u[:, first_u + 1]
                genes[:, first + 2] = joint_phase


SPACES = {space.name: space for space in (FullSpace(), MirrorSpace(), TemplateSpace())}


def get_space(name: str) -> Space:
    """The space named ``name`` (a key of ``SPACES``); an unknown name is a ``ConfigError`` listing the known ones."""
    if name not in SPACES:
        raise ConfigError(f"unknown search space {name!r}; spaces are {', '.join(SPACES)}")
    return SPACES[name]


class InSpace:
    """An optimiser searching ``space``'s unit cube, seen from outside as one over the 26 genes.

    ``inner`` is any optimiser built over ``space.bounds()``; ``ask`` returns the genes of its
    points (``space.to_genes`` at ``frequency``), ``tell`` passes the fitness on, and every
    history row's ``best_genome`` is turned into its 26 genes, so the history, ``best`` and a
    saved result hold gaits that replay as they are.
    """

    def __init__(self, inner, space: Space, frequency: float):
        self.inner, self.space, self.frequency = inner, space, _frequency(frequency)

    @property
    def generation(self) -> int:
        return self.inner.generation

    @property
    def history(self) -> list:
        return self.inner.history

    @property
    def restarting(self) -> bool:
        return getattr(self.inner, "restarting", False)

    def ask(self) -> np.ndarray:
        return self.space.to_genes(self.inner.ask(), self.frequency)

    def tell(self, fitness) -> dict:
        row = self.inner.tell(fitness)
        row["best_genome"] = [float(g) for g in self.space.to_genes(np.asarray(row["best_genome"]), self.frequency)]
        return row

    @property
    def best(self):
        """The best (26 genes, fitness) evaluated so far; (None, nan) while no fitness was finite."""
        return best_in_history(self.history)
